/* layout.c - a program's output columns: tables of whisker_column rows
 * read from the records of a row, the echoed input columns of a batch
 * file, --columns (select and order) and --units (unit in the header). */
#include "frame.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void cli_layout_init(cli_layout *L)
{
	memset(L, 0, sizeof *L);
}

void cli_layout_free(cli_layout *L)
{
	for (size_t i = 0; L->hdr && i < L->nsel; i++)
		free(L->hdr[i]);
	free(L->hdr);
	free(L->sel);
	free(L->cols);
	free(L->shadow);
	memset(L, 0, sizeof *L);
}

static cli_outcol *grow(cli_layout *L)
{
	if (L->n == L->cap) {
		size_t cap = L->cap ? 2 * L->cap : 64;
		cli_outcol *p = realloc(L->cols, cap * sizeof *p);
		if (!p)
			return NULL;
		L->cols = p;
		L->cap = cap;
	}
	memset(&L->cols[L->n], 0, sizeof L->cols[0]);
	return &L->cols[L->n++];
}

whisker_status cli_layout_add(cli_layout *L, const whisker_column *t, size_t n, int slot)
{
	for (size_t i = 0; i < n; i++) {
		cli_outcol *o = grow(L);
		if (!o)
			return WHISKER_ENOMEM;
		o->col = t[i];
		o->slot = slot;
	}
	return WHISKER_OK;
}

whisker_status cli_layout_add1(cli_layout *L, const char *name, const char *unit,
                               const char *help, whisker_col_kind kind, size_t offset,
                               int slot)
{
	cli_outcol *o = grow(L);
	if (!o)
		return WHISKER_ENOMEM;
	snprintf(o->name, sizeof o->name, "%s", name);
	o->col = (whisker_column){ NULL, unit, help, kind, offset, 0, NULL };
	o->slot = slot;
	return WHISKER_OK;
}

whisker_status cli_layout_add_input(cli_layout *L, const whisker_csv *csv)
{
	for (size_t f = 0; f < whisker_csv_ncols(csv); f++) {
		cli_outcol *o = grow(L);
		if (!o)
			return WHISKER_ENOMEM;
		/* the raw header cell, unit and all, is echoed as it came */
		snprintf(o->name, sizeof o->name, "%s", whisker_csv_colraw(csv, f));
		snprintf(o->key, sizeof o->key, "%s", whisker_csv_colname(csv, f));
		o->col = (whisker_column){ NULL, NULL, "input column", WHISKER_COL_TEXT, 0, 0, NULL };
		o->slot = CLI_SLOT_INPUT;
		o->field = f;
	}
	return WHISKER_OK;
}

static const char *colname(const cli_outcol *o)
{
	return o->col.name ? o->col.name : o->name;
}

/* what --columns matches */
static const char *colkey(const cli_outcol *o)
{
	return o->key[0] ? o->key : colname(o);
}

/* --columns a,b,c: indices of the named columns, in that order */
static whisker_status select_columns(cli *c, cli_layout *L, whisker_error *err)
{
	char *list = strdup(c->columns), *save = NULL;
	size_t cap = 8;

	L->sel = malloc(cap * sizeof *L->sel);
	if (!list || !L->sel) {
		free(list);
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	}
	L->nsel = 0;
	for (char *tok = strtok_r(list, ",", &save); tok; tok = strtok_r(NULL, ",", &save)) {
		size_t i, k;
		while (*tok == ' ')
			tok++;
		for (k = strlen(tok); k && tok[k - 1] == ' '; k--)
			tok[k - 1] = '\0';
		for (i = 0; i < L->n && (L->cols[i].hidden || strcasecmp(colkey(&L->cols[i]), tok)); i++)
			;
		if (i == L->n) {
			const char *near = NULL, **names = malloc((L->n + 1) * sizeof *names);
			for (size_t j = 0; names && j < L->n; j++)
				names[j] = L->cols[j].hidden ? "" : colkey(&L->cols[j]);
			if (names)
				near = cli_nearest(tok, names, L->n);
			free(names);
			whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			             "--columns: no output column \"%s\"%s%s%s", tok,
			             near ? "; did you mean \"" : "", near ? near : "", near ? "\"?" : "");
			free(list);
			return WHISKER_EUSAGE;
		}
		for (k = 0; k < L->nsel; k++)
			if (L->sel[k] == i) {
				whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
				             "--columns: \"%s\" is listed twice", tok);
				free(list);
				return WHISKER_EUSAGE;
			}
		if (L->nsel == cap) {
			size_t *p = realloc(L->sel, 2 * cap * sizeof *p);
			if (!p) {
				free(list);
				return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
			}
			L->sel = p;
			cap *= 2;
		}
		L->sel[L->nsel++] = i;
	}
	free(list);
	if (!L->nsel)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "--columns: empty list");
	return WHISKER_OK;
}

whisker_status cli_layout_select(cli *c, cli_layout *L, whisker_error *err)
{
	whisker_status st;

	free(L->sel);
	L->sel = NULL;
	if (c->columns) {
		if ((st = select_columns(c, L, err)))
			return st;
	} else {
		L->sel = malloc((L->n ? L->n : 1) * sizeof *L->sel);
		if (!L->sel)
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		L->nsel = 0;
		for (size_t i = 0; i < L->n; i++)
			if (!L->cols[i].hidden)
				L->sel[L->nsel++] = i;
	}
	return WHISKER_OK;
}

whisker_status cli_layout_open(cli *c, cli_layout *L, whisker_error *err)
{
	whisker_status st;
	const char **names;

	if (!L->sel && (st = cli_layout_select(c, L, err)))
		return st;
	L->hdr = calloc(L->nsel ? L->nsel : 1, sizeof *L->hdr);
	names = calloc(L->nsel ? L->nsel : 1, sizeof *names);
	if (!L->hdr || !names) {
		free(names);
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	}
	for (size_t k = 0; k < L->nsel; k++) {
		const cli_outcol *o = &L->cols[L->sel[k]];
		whisker_column h = o->col;
		/* a header names each column once (readers rename or drop) */
		for (size_t j = 0; j < k; j++)
			if (!strcmp(colname(&L->cols[L->sel[j]]), colname(o))) {
				free(names);
				return whisker_fail(err, WHISKER_EINTERNAL, NULL, 0, NULL,
				                    "two output columns named \"%s\"", colname(o));
			}
		char buf[160];
		h.name = colname(o);
		whisker_column_header(&h, c->units, buf, sizeof buf);
		if (!(L->hdr[k] = strdup(buf))) {
			free(names);
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		}
		names[k] = L->hdr[k];
	}
	st = cli_open_output(c, L->nsel, names, err);
	free(names);
	return st;
}

whisker_status cli_layout_hide_inputs(cli_layout *L)
{
	for (size_t i = 0; i < L->n; i++) {
		cli_outcol *in = &L->cols[i];
		if (in->slot != CLI_SLOT_INPUT || in->hidden)
			continue;
		for (size_t j = 0; j < L->n && !in->hidden; j++) {
			const cli_outcol *o = &L->cols[j];
			if (o->slot == CLI_SLOT_INPUT || strcmp(colname(o), colkey(in)))
				continue;
			in->hidden = 1;
			if (o->col.kind != WHISKER_COL_NUM)
				continue; /* text (warnings, status): the program's own */
			cli_shadow *p = realloc(L->shadow, (L->nshadow + 1) * sizeof *p);
			if (!p)
				return WHISKER_ENOMEM;
			L->shadow = p;
			memset(&p[L->nshadow], 0, sizeof *p);
			p[L->nshadow].col = j;
			p[L->nshadow].incol = i;
			p[L->nshadow].means = whisker_design_input_meaning(colkey(in));
			p[L->nshadow++].field = in->field;
		}
	}
	return WHISKER_OK;
}

whisker_status cli_layout_bind_input(const cli_layout *L, whisker_csv *csv, whisker_error *err)
{
	whisker_status st = WHISKER_OK;
	for (size_t k = 0; k < L->nshadow && !st; k++) {
		const char *unit = L->cols[L->shadow[k].col].col.unit;
		if (unit && *unit)
			st = whisker_csv_set_unit(csv, L->shadow[k].field, unit, err);
	}
	return st;
}

/* The relative rounding of a number as written: half a unit of its last
 * digit over its value ("64.67" -> 0.005/64.67); 0 for no digits. */
static double text_rounding(const char *s, size_t len, double *absol)
{
	char buf[64];
	const char *p = buf;
	long frac = 0, ex = 0;
	int dot = 0, digits = 0;

	*absol = 0;
	if (len >= sizeof buf)
		len = sizeof buf - 1;
	memcpy(buf, s, len);
	buf[len] = '\0';
	while (*p == ' ' || *p == '+' || *p == '-')
		p++;
	for (; (*p >= '0' && *p <= '9') || *p == '.'; p++) {
		if (*p == '.')
			dot = 1;
		else {
			digits = 1;
			frac += dot;
		}
	}
	if (!digits)
		return 0;
	if (*p == 'e' || *p == 'E')
		ex = strtol(p + 1, NULL, 10);
	*absol = 0.5 * pow(10, (double)(ex - frac));
	double x = fabs(strtod(buf, NULL));
	return x > 0 ? *absol / x : 0;
}

/* A name that means an input (n, J, K, B) matches its computed column
 * within the rounding of its text but 0.5 % at most (the output of
 * --precision 3 or more reads back) */
#define SHADOW_INPUT_RTOL 5e-3

/* The input value of shadow s against the computed one; marks s fresh. */
static void check_shadow(const cli_layout *L, cli_shadow *s, const void *const *recs)
{
	whisker_csv *csv = (whisker_csv *)recs[CLI_SLOT_INPUT];
	const cli_outcol *o = &L->cols[s->col];
	const char *text = whisker_csv_field(csv, s->field);
	size_t len = whisker_csv_field_len(csv, s->field);
	whisker_error e;
	double in, out = whisker_column_value(&o->col, recs[o->slot]), absol, tol;

	if (!len || whisker_csv_number(csv, s->field, &in, &e) != WHISKER_OK)
		return; /* empty or not a number: the input claims no value */
	if (isnan(out) && !strncmp(colname(o), "u_", 2))
		return; /* an uncertainty not computed: none to differ from */
	tol = text_rounding(text, len, &absol);
	if (tol < 1e-9)
		tol = 1e-9; /* the computation's own rounding */
	if (s->means && tol > SHADOW_INPUT_RTOL) {
		/* "J = 1e-6" is a value meant, not 9.7e-7 rounded to one digit */
		tol = SHADOW_INPUT_RTOL;
		absol = fmin(absol, SHADOW_INPUT_RTOL * fabs(in));
	}
	if (isfinite(out) && (in == 0 ? fabs(out) <= absol :
	    fabs(in - out) <= tol * fmax(fabs(in), fabs(out))))
		return;
	if (s->means && isfinite(out)) {
		/* a value meant as an input, and another one computed */
		snprintf(s->cin, sizeof s->cin, "%.*s", (int)(len < 63 ? len : 63), text);
		s->cout = out;
		s->conflict = 1;
		return;
	}
	if (!s->rows++) {
		snprintf(s->where, sizeof s->where, "%s:%ld", whisker_csv_path(csv), whisker_csv_line(csv));
		snprintf(s->in, sizeof s->in, "%.*s", (int)(len < 63 ? len : 63), text);
		s->out = out;
	}
	s->fresh = 1;
}

void cli_layout_shadows(const cli *c, const cli_layout *L)
{
	if (c->warn_mode == CLI_WARN_NONE)
		return;
	for (size_t k = 0; k < L->nshadow; k++) {
		const cli_shadow *s = &L->shadow[k];
		if (s->rows)
			fprintf(stderr, "%s: %s: warning: input column %s = %s differs from the computed %s = %.10g "
			        "in %lu row%s; the computed value is written\n", c->prog, s->where,
			        L->cols[s->incol].name, s->in, colname(&L->cols[s->col]), s->out,
			        s->rows, s->rows == 1 ? "" : "s");
	}
}

long cli_layout_find(const cli_layout *L, const char *name)
{
	for (size_t k = 0; k < L->nsel; k++)
		if (!strcmp(colname(&L->cols[L->sel[k]]), name))
			return (long)k;
	return -1;
}

void cli_layout_write(const cli_layout *L, whisker_writer *w, const void *const *recs)
{
	double v[64];
	size_t nv = 0;

	for (size_t k = 0; k < L->nsel; k++) {
		const cli_outcol *o = &L->cols[L->sel[k]];
		/* runs of numbers go out in one call (the hot path of sweeps) */
		if (o->slot != CLI_SLOT_INPUT && o->col.kind == WHISKER_COL_NUM && nv < 64) {
			v[nv++] = whisker_column_value(&o->col, recs[o->slot]);
			continue;
		}
		if (nv) {
			whisker_writer_nums(w, v, nv);
			nv = 0;
		}
		if (o->slot == CLI_SLOT_INPUT) {
			const whisker_csv *csv = recs[CLI_SLOT_INPUT];
			whisker_writer_raw(w, whisker_csv_field(csv, o->field), whisker_csv_field_len(csv, o->field));
		} else {
			whisker_writer_column(w, &o->col, recs[o->slot]);
		}
	}
	if (nv)
		whisker_writer_nums(w, v, nv);
	for (size_t k = 0; k < L->nshadow && recs[CLI_SLOT_INPUT]; k++)
		check_shadow(L, &L->shadow[k], recs);
}

void cli_help_columns(FILE *f, const whisker_column *t, size_t n)
{
	for (size_t i = 0; i < n; i++) {
		fprintf(f, "  %-12s %s", t[i].name, t[i].help);
		if (t[i].unit && strcmp(t[i].unit, "1"))
			fprintf(f, " [%s]", t[i].unit);
		fputc('\n', f);
	}
}
