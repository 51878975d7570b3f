/* materials.c - the membrane materials library (data/materials.csv) and
 * the ranking of its materials for a design target: each material's modulus
 * (and viscosity, when known) put into the base design, predicted, and
 * sorted by the distance of the target quantity from the goal. */

#include "whisker.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#ifndef WHISKER_DATADIR
#define WHISKER_DATADIR "/usr/local/share/whisker"
#endif

const char *whisker_materials_default_path(void)
{
	const char *env = getenv("WHISKER_MATERIALS");
	return (env && *env) ? env : WHISKER_DATADIR "/materials.csv";
}

const char *whisker_materials_locate(char *buf, size_t size)
{
	const char *def = whisker_materials_default_path();
	ssize_t n;
	char *slash;

	if (getenv("WHISKER_MATERIALS") || access(def, R_OK) == 0 || size < 64)
		return def;
	/* a program run from the build tree: build/bin/../../data */
	n = readlink("/proc/self/exe", buf, size - 32);
	if (n <= 0)
		return def;
	buf[n] = '\0';
	if (!(slash = strrchr(buf, '/')))
		return def;
	strcpy(slash, "/../../data/materials.csv");
	return access(buf, R_OK) == 0 ? buf : def;
}

void whisker_materials_free(whisker_material *m)
{
	free(m);
}

static void copy_field(whisker_csv *csv, long col, char *buf, size_t size)
{
	size_t len;

	buf[0] = '\0';
	if (col < 0 || (size_t)col >= whisker_csv_nfields(csv))
		return;
	len = whisker_csv_field_len(csv, (size_t)col);
	if (len >= size)
		len = size - 1;
	memcpy(buf, whisker_csv_field(csv, (size_t)col), len);
	buf[len] = '\0';
}

/* empty cell: unknown (NAN); otherwise a strict number in the column's unit */
static whisker_status cell_number(whisker_csv *csv, long col, double *out,
                                  whisker_error *err)
{
	*out = NAN;
	if (col < 0 || (size_t)col >= whisker_csv_nfields(csv) ||
	    whisker_csv_field_len(csv, (size_t)col) == 0)
		return WHISKER_OK;
	return whisker_csv_number(csv, (size_t)col, out, err);
}

enum { C_NAME, C_E1, C_KIND, C_M100, C_MU1, C_TAN, C_RHO, C_SHORE, C_NOTES, NCOL };

whisker_status whisker_materials_read(const char *path, whisker_material **out,
                                      size_t *n, whisker_error *err)
{
	static const struct { const char *name, *unit; } cols[NCOL] = {
		{ "material", NULL }, { "modulus", "Pa" }, { "modulus_kind", NULL },
		{ "modulus_100", "Pa" }, { "viscosity", "Pa s" }, { "loss_tangent", "1" },
		{ "density", "kg/m3" }, { "shore", NULL }, { "notes", NULL },
	};
	static const char *const name_alias[] = { "name", NULL };
	whisker_csv *csv = NULL;
	whisker_material *m = NULL;
	size_t cap = 0, cnt = 0;
	long col[NCOL];
	whisker_status st;
	int got;

	*out = NULL;
	*n = 0;
	st = whisker_csv_open(&csv, path, err);
	if (st != WHISKER_OK)
		return st;
	for (int k = 0; k < NCOL && st == WHISKER_OK; k++) {
		st = whisker_csv_find(csv, cols[k].name, k == C_NAME ? name_alias : NULL,
		                      k == C_NAME, &col[k], err);
		if (st == WHISKER_OK && col[k] >= 0 && cols[k].unit)
			st = whisker_csv_set_unit(csv, (size_t)col[k], cols[k].unit, err);
	}
	while (st == WHISKER_OK && (st = whisker_csv_next(csv, &got, err)) == WHISKER_OK && got) {
		whisker_material *r;
		if (cnt == cap) {
			size_t ncap = cap ? 2 * cap : 32;
			whisker_material *nm = realloc(m, ncap * sizeof *m);
			if (!nm) {
				st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
				break;
			}
			m = nm;
			cap = ncap;
		}
		r = &m[cnt];
		memset(r, 0, sizeof *r);
		r->line = whisker_csv_line(csv);
		copy_field(csv, col[C_NAME], r->name, sizeof r->name);
		copy_field(csv, col[C_KIND], r->modulus_kind, sizeof r->modulus_kind);
		copy_field(csv, col[C_SHORE], r->shore, sizeof r->shore);
		copy_field(csv, col[C_NOTES], r->notes, sizeof r->notes);
		if (!r->name[0]) {
			st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), r->line,
			                  "material", "empty material name");
			break;
		}
		if ((st = cell_number(csv, col[C_E1], &r->E1, err)) != WHISKER_OK ||
		    (st = cell_number(csv, col[C_M100], &r->modulus_100, err)) != WHISKER_OK ||
		    (st = cell_number(csv, col[C_MU1], &r->mu1, err)) != WHISKER_OK ||
		    (st = cell_number(csv, col[C_TAN], &r->loss_tangent, err)) != WHISKER_OK ||
		    (st = cell_number(csv, col[C_RHO], &r->density, err)) != WHISKER_OK)
			break;
		if (!(r->E1 > 0) && !isnan(r->E1)) {
			st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), r->line,
			                  "modulus", "modulus of \"%s\" must be positive", r->name);
			break;
		}
		if (r->mu1 < 0 || r->density <= 0 || r->loss_tangent < 0) {
			st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), r->line, NULL,
			                  "\"%s\": viscosity and loss_tangent must not be negative, density must be positive",
			                  r->name);
			break;
		}
		cnt++;
	}
	whisker_csv_close(csv);
	if (st != WHISKER_OK) {
		free(m);
		return st;
	}
	if (cnt == 0) {
		free(m);
		return whisker_fail(err, WHISKER_EDATA, path, 0, NULL, "no materials in the file");
	}
	*out = m;
	*n = cnt;
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */

static void set_user(whisker_design *d, size_t id, double v)
{
	whisker_param_set(d, id, v, WHISKER_SRC_USER);
}

static int cmp_rows(const void *a, const void *b)
{
	const whisker_rank_row *x = a, *y = b;
	int rx = x->status != WHISKER_RANK_OK || !isfinite(x->distance);
	int ry = y->status != WHISKER_RANK_OK || !isfinite(y->distance);

	if (rx != ry)
		return rx - ry;
	if (!rx) {
		double dx = fabs(x->distance), dy = fabs(y->distance);
		if (dx != dy)
			return dx < dy ? -1 : 1;
	}
	/* ties and unranked rows: file order */
	return x->mat < y->mat ? -1 : x->mat > y->mat;
}

whisker_status whisker_materials_rank(const whisker_design *base,
                                      const whisker_target *t,
                                      const whisker_material *mats, size_t n,
                                      whisker_rank_row *rows, size_t *nranked,
                                      whisker_error *err)
{
	whisker_prediction pb;
	whisker_status st;
	double goal = t->kind == WHISKER_TARGET_RANGE ? t->value2 : t->value;
	size_t ranked = 0;

	*nranked = 0;
	if (!isfinite(base->memb.n))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "ranking materials needs the boundary constant n (boundary-constant or a preset): k1 = n E1 I/h");
	if (!(goal > 0) || !isfinite(goal) ||
	    (t->kind == WHISKER_TARGET_SENS && !(t->value2 > 0)))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "the ranking target must be positive (a sensitivity also needs its reference speed)");
	st = whisker_predict(base, &pb, err);
	if (st != WHISKER_OK)
		return st;
	for (size_t i = 0; i < n; i++) {
		whisker_rank_row *r = &rows[i];
		const whisker_material *m = &mats[i];
		whisker_design d = *base;
		whisker_error e;

		memset(r, 0, sizeof *r);
		r->mat = m;
		r->value = r->distance = NAN;
		if (!(m->E1 > 0)) {
			r->status = WHISKER_RANK_NO_MODULUS;
			if (m->modulus_100 > 0)
				snprintf(r->note, sizeof r->note,
				         "not ranked: no Young's modulus (the datasheet 100 %% modulus, %.3g kPa, is not one)",
				         m->modulus_100 / 1e3);
			else
				snprintf(r->note, sizeof r->note, "not ranked: no modulus");
			continue;
		}
		/* eq 5 with the base's n: modulus (and viscosity) rule k1 (and b1) */
		set_user(&d, WHISKER_P_MODULUS, m->E1);
		set_user(&d, WHISKER_P_K1, NAN);
		if (isfinite(m->mu1)) {
			set_user(&d, WHISKER_P_VISCOSITY, m->mu1);
			set_user(&d, WHISKER_P_B1, NAN);
		} else {
			/* fixed damping: the base's b1, said so */
			set_user(&d, WHISKER_P_B1, pb.b1);
			set_user(&d, WHISKER_P_VISCOSITY, NAN);  /* no stale mu1/E1 in W08 */
			r->damping_from_base = 1;
			snprintf(r->note, sizeof r->note,
			         "viscosity unknown: the base design's b1 = %.4g N m s/rad kept (fixed damping)", pb.b1);
		}
		if (whisker_predict(&d, &r->pred, &e) != WHISKER_OK) {
			char why[1200];
			whisker_error_format(&e, why, sizeof why);  /* "modulus: ..." */
			r->status = WHISKER_RANK_FAILED;
			snprintf(r->note, sizeof r->note, "not ranked: %.200s", why);
			continue;
		}
		r->status = WHISKER_RANK_OK;
		r->value = whisker_target_value(t, &r->pred);
		if (isfinite(r->value)) {
			r->distance = (r->value - goal) / goal;
			ranked++;
		} else {
			size_t k = strlen(r->note);
			snprintf(r->note + k, sizeof r->note - k, "%starget quantity undefined (%s)",
			         k ? "; " : "", r->pred.zeta >= M_SQRT1_2 ? "zeta >= 1/sqrt 2: no resonance peak" : "no value");
		}
		if (t->kind == WHISKER_TARGET_RANGE && isfinite(r->pred.umin)) {
			size_t k = strlen(r->note);
			snprintf(r->note + k, sizeof r->note - k, "%sumin = %.3g m/s %s the target %.3g m/s",
			         k ? "; " : "", r->pred.umin, r->pred.umin <= t->value ? "meets" : "misses", t->value);
		}
	}
	qsort(rows, n, sizeof *rows, cmp_rows);
	*nranked = ranked;
	return WHISKER_OK;
}
