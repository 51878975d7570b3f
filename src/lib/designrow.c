/* designrow.c - design rows of a CSV file: which columns name design
 * parameters (by the vocabulary, units in headers), their u_ columns, a
 * preset and a medium; and the design of each row.  whisker-design's batch
 * files, and any program that takes designs from a file, read them here. */
#include "whisker.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

static long header_line(const whisker_csv *csv)
{
	long l = whisker_csv_line(csv);
	return l > 0 ? l : 1;
}

/* Edit distance of a and b, case-insensitive, an adjacent transposition
 * counting one ("lenght" -> "length": 1); stops counting above 9. */
static size_t edit_distance(const char *a, const char *b)
{
	size_t na = strlen(a), nb = strlen(b);
	size_t d[3][65];

	if (na > 64 || nb > 64)
		return 10;
	for (size_t j = 0; j <= nb; j++)
		d[0][j] = j;
	for (size_t i = 1; i <= na; i++) {
		size_t *r = d[i % 3], *p = d[(i - 1) % 3], *pp = d[(i + 1) % 3];
		r[0] = i;
		for (size_t j = 1; j <= nb; j++) {
			int ca = tolower((unsigned char)a[i - 1]), cb = tolower((unsigned char)b[j - 1]);
			size_t v = p[j - 1] + (ca != cb);
			if (p[j] + 1 < v)
				v = p[j] + 1;
			if (r[j - 1] + 1 < v)
				v = r[j - 1] + 1;
			if (i > 1 && j > 1 && ca == tolower((unsigned char)b[j - 2]) &&
			    tolower((unsigned char)a[i - 2]) == cb && pp[j - 2] + 1 < v)
				v = pp[j - 2] + 1;
			r[j] = v;
		}
	}
	return d[na % 3][nb] > 9 ? 10 : d[na % 3][nb];
}

static int in_table(const whisker_column *t, size_t n, const char *name)
{
	for (size_t i = 0; i < n; i++)
		if (t[i].name && !strcasecmp(t[i].name, name))
			return 1;
	return 0;
}

/* Every output column table of the programs: predictions, fit results,
 * simulations and frequency responses, calibration records, reports and
 * applied streams. */
typedef const whisker_column *(*column_table)(size_t *);
static const column_table tables[] = {
	whisker_prediction_columns, whisker_rd_columns, whisker_scale_columns,
	whisker_module_columns, whisker_sim_columns, whisker_freq_columns,
	whisker_calib_columns, whisker_calib_bench_columns, whisker_report_columns,
	whisker_report_speed_columns, whisker_apply_columns
};
#define NTABLES (sizeof tables / sizeof tables[0])

/* A column one of the programs writes (the tables above, a design's
 * solution, a materials ranking, file, line and warning columns), so that
 * their output, with or without units in the header, reads back in as
 * design rows. */
static int output_column(const char *name)
{
	static const char *const extra[] = {
		"status", "solved", "solved_value", "alt_value", "limit", "warnings", "file", "line",
		"model", "module", "n_k", "n_b", "kv_ratio", "name", "note", "label",
		"rank", "material", "modulus_kind", "damping", "value", "distance", NULL
	};
	size_t n;

	for (size_t i = 0; extra[i]; i++)
		if (!strcasecmp(name, extra[i]))
			return 1;
	if (!strncasecmp(name, "target_", 7) || whisker_target_lookup(name) >= 0)
		return 1;
	for (size_t i = 0; i < NTABLES; i++) {
		const whisker_column *t = tables[i](&n);
		if (in_table(t, n, name))
			return 1;
	}
	/* u_X: the uncertainty of an output column X */
	return !strncasecmp(name, "u_", 2) && name[2] && output_column(name + 2);
}

/* An output column (of 6 or more characters: short names such as t, v,
 * fd lie within an edit of too many plain words) within one edit of name
 * (two for names over 7 characters), other than its plural or singular;
 * NULL if none. */
static const char *near_output(const char *name)
{
	size_t len = strlen(name), lim = len > 7 ? 2 : 1, n;

	for (size_t i = 0; i < NTABLES; i++) {
		const whisker_column *t = tables[i](&n);
		for (size_t k = 0; k < n; k++) {
			size_t m = t[k].name ? strlen(t[k].name) : 0;
			if (m < 6)
				continue;
			/* a plural or singular is a word of its own ("sample") */
			if ((m == len + 1 && t[k].name[len] == 's' && !strncasecmp(name, t[k].name, len)) ||
			    (len == m + 1 && (name[m] == 's' || name[m] == 'S') && !strncasecmp(name, t[k].name, m)))
				continue;
			if (edit_distance(name, t[k].name) <= lim)
				return t[k].name;
		}
	}
	return NULL;
}

/* The symbols of whisker(7) for the parameters (exact case: l is the
 * follicle length, L the shaft's), each with its batch column: a header
 * "L" means length, not the k1 one edit away. */
static const char *const symbols[][2] = {
	{ "L", "length" }, { "l", "follicle_length" }, { "D", "membrane_diameter" },
	{ "h", "membrane_thickness" }, { "d", "whisker_diameter" }, { "d_tip", "tip_diameter" },
	{ "L_wet", "wetted_length" }, { "rho_w", "whisker_density" }, { "E_w", "whisker_modulus" },
	{ "rho", "fluid_density" }, { "nu", "kinematic_viscosity" }, { "Ca", "added_mass" },
	{ "cd", "drag_coefficient" }, { "St", "strouhal" }, { "E1", "modulus" }, { "E", "modulus" },
	{ "mu1", "viscosity" }, { "mu", "viscosity" }, { "n", "boundary_constant" },
	{ "k2", "sensor_stiffness" }, { "b2", "sensor_damping" }, { "C", "calibration" },
	{ "theta_max", "max_angle" }, { "dv", "resolution" }, { "J", "inertia" },
	{ "c_w", "shaft_coefficient" }, { "U", "speed" }, { "f", "frequency" },
	{ "F0", "force_amplitude" },
};

const char *whisker_design_input_meaning(const char *name)
{
	/* the totals of eq 1, set through their membrane parts */
	static const char *const totals[][2] = {
		{ "K", "k1 (K = k1 + k2 l^2)" }, { "B", "b1 (B = b1 + b2 l^2)" },
	};
	for (size_t i = 0; i < sizeof totals / sizeof totals[0]; i++)
		if (!strcmp(name, totals[i][0]))
			return totals[i][1];
	for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++)
		if (!strcmp(name, symbols[i][0]))
			return symbols[i][1];
	return NULL;
}

/* The vocabulary name (batch spelling) nearest to name, and its distance. */
static const char *nearest_name(const char *name, size_t *dist)
{
	static const char *const other[] = { "preset", "medium", NULL };
	const char *best = NULL;
	size_t bd = 11;

	for (size_t i = 0; i < sizeof symbols / sizeof symbols[0]; i++)
		if (!strcmp(name, symbols[i][0])) {
			*dist = 0;
			return symbols[i][1];
		}

	for (size_t id = 0; id < whisker_param_count(); id++) {
		const whisker_param_info *p = whisker_param_get(id);
		size_t d1 = edit_distance(name, p->column), d2 = edit_distance(name, p->name);
		if (d2 < d1)
			d1 = d2;
		if (d1 < bd) {
			bd = d1;
			best = p->column;
		}
	}
	for (size_t i = 0; other[i]; i++) {
		size_t d = edit_distance(name, other[i]);
		if (d < bd) {
			bd = d;
			best = other[i];
		}
	}
	*dist = bd;
	return best;
}

/* A header cell that is none of ours: a misspelling when it carries a
 * unit or lies close to a vocabulary name (1 edit for names up to 5
 * characters, 2 above); plain text columns (name, note) pass. */
static whisker_status check_unknown(const whisker_csv *csv, size_t col, whisker_error *err)
{
	const char *name = whisker_csv_colname(csv, col);
	const char *unit = whisker_csv_colunit(csv, col);
	const char *base = !strncasecmp(name, "u_", 2) && name[2] ? name + 2 : name;
	size_t d, len = strlen(base);
	const char *near;

	if (!*name || output_column(name))
		return WHISKER_OK;
	near = nearest_name(base, &d);
	if (!near || ((!unit || !*unit) && d > (len > 5 ? 2u : 1u)) || ((!unit || !*unit) && d >= len)) {
		/* a near miss of a column our programs write ("sensitivty") */
		if (len >= 6 && (near = near_output(base)))
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv), NULL,
			                    "column \"%s\": neither a parameter nor a column the whisker programs write; did you mean \"%s%s\"?",
			                    name, base != name ? "u_" : "", near);
		return WHISKER_OK;
	}
	return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv), NULL,
	                    "column \"%s\": not a parameter; did you mean \"%s%s\"?", name,
	                    base != name ? "u_" : "", near);
}

/* A row's parameter column: the vocabulary's names, and C, the
 * calibration constant as whisker-calib's calibration record names it
 * (exact case), so that record pipes in. */
static long row_param(const char *name)
{
	long id = whisker_param_lookup(name);
	if (id < 0 && !strcmp(name, "C"))
		id = whisker_param_lookup("calibration");
	return id;
}

whisker_status whisker_design_map_header(whisker_design_map *m, whisker_csv *csv,
                                         whisker_error *err)
{
	size_t nc = whisker_csv_ncols(csv);
	const char *path = whisker_csv_path(csv);
	whisker_status st;

	m->preset_col = m->medium_col = -1;
	m->solved_col = m->solved_value_col = -1;
	m->known = 0;
	m->has_u = 0;
	m->row_preset[0] = '\0';
	for (size_t id = 0; id < WHISKER_MAX_PARAMS; id++) {
		m->param_col[id] = m->u_col[id] = -1;
		m->u_scale[id] = 1;
		m->u_rel[id] = NAN;
	}
	for (size_t col = 0; col < nc; col++) {
		const char *name = whisker_csv_colname(csv, col);
		long id = row_param(name);

		if (id >= 0 && id < WHISKER_MAX_PARAMS) {
			if (m->param_col[id] >= 0)
				return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), NULL,
				                    "two columns for parameter %s: \"%s\" and \"%s\"",
				                    whisker_param_get((size_t)id)->column,
				                    whisker_csv_colraw(csv, (size_t)m->param_col[id]),
				                    whisker_csv_colraw(csv, col));
			if ((st = whisker_csv_set_unit(csv, col, whisker_param_get((size_t)id)->si_unit, err)))
				return st;
			m->param_col[id] = (long)col;
			m->known++;
		} else if (!strncasecmp(name, "u_", 2) && (id = row_param(name + 2)) >= 0 &&
		           id < WHISKER_MAX_PARAMS) {
			if ((st = whisker_csv_set_unit(csv, col, whisker_param_get((size_t)id)->si_unit, err)))
				return st;
			m->u_col[id] = (long)col;
			m->has_u = 1;
		} else if (!strcasecmp(name, "preset")) {
			m->preset_col = (long)col;
			m->known++;
		} else if (!strcasecmp(name, "medium")) {
			m->medium_col = (long)col;
			m->known++;
		} else if (!strcasecmp(name, "solved")) {
			m->solved_col = (long)col;
		} else if (!strcasecmp(name, "solved_value")) {
			m->solved_value_col = (long)col;
		} else if ((st = check_unknown(csv, col, err))) {
			return st;
		}
	}
	/* a u_NAME column without a unit is in NAME's column unit: modulus[kPa]
	 * and u_modulus read u_modulus in kPa (an uncertainty is a difference:
	 * the factor alone, no offset) */
	for (size_t id = 0; id < WHISKER_MAX_PARAMS; id++) {
		const char *pu, *uu;
		double off;
		if (m->u_col[id] < 0 || m->param_col[id] < 0)
			continue;
		pu = whisker_csv_colunit(csv, (size_t)m->param_col[id]);
		uu = whisker_csv_colunit(csv, (size_t)m->u_col[id]);
		if (!pu || !*pu || (uu && *uu))
			continue;
		if ((st = whisker_unit_factor(pu, whisker_param_get(id)->si_unit, &m->u_scale[id], &off, err)))
			return st;
	}
	return WHISKER_OK;
}

whisker_status whisker_design_map_row(whisker_design_map *m, whisker_csv *csv,
                                      whisker_design *d, double *u, whisker_error *err)
{
	const char *preset = m->preset_col >= 0 ? whisker_csv_field(csv, (size_t)m->preset_col) : NULL;
	whisker_status st;

	if (!preset || !*preset) {
		*d = m->base;
	} else if (!strcmp(preset, m->row_preset)) {
		*d = m->row_base;
	} else {
		if ((st = m->preset_base(m->ctx, preset, d, err))) {
			char msg[sizeof err->msg];
			snprintf(msg, sizeof msg, "%s", err->msg);
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
			                    "preset", "%s", msg);
		}
		snprintf(m->row_preset, sizeof m->row_preset, "%s", preset);
		m->row_base = *d;
	}
	if (m->medium_col >= 0) {
		const char *med = whisker_csv_field(csv, (size_t)m->medium_col);
		if (!strcasecmp(med, "water"))
			whisker_medium_apply(d, WHISKER_WATER, WHISKER_SRC_ROW);
		else if (!strcasecmp(med, "air"))
			whisker_medium_apply(d, WHISKER_AIR, WHISKER_SRC_ROW);
		else if (*med)
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
			                    "medium", "expected water or air: \"%s\"", med);
	}
	for (size_t id = 0; id < WHISKER_MAX_PARAMS && id < whisker_param_count(); id++) {
		double v;
		if (m->param_col[id] >= 0) {
			if ((st = whisker_csv_number(csv, (size_t)m->param_col[id], &v, err)))
				return st;
			if (whisker_param_check(id, v, err) != WHISKER_OK) {
				char msg[sizeof err->msg];
				snprintf(msg, sizeof msg, "%s", err->msg);
				return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
				                    whisker_csv_colraw(csv, (size_t)m->param_col[id]), "%s", msg);
			}
			whisker_param_set(d, id, v, WHISKER_SRC_ROW);
		}
		if (!u)
			continue;
		u[id] = m->u_base ? m->u_base[id] : 0;
		m->u_rel[id] = NAN;
		if (m->u_col[id] >= 0) {
			const char *f = whisker_csv_field(csv, (size_t)m->u_col[id]);
			size_t len = whisker_csv_field_len(csv, (size_t)m->u_col[id]);
			while (len && (f[len - 1] == ' ' || f[len - 1] == '\t'))
				len--;
			if (len > 1 && f[len - 1] == '%') {
				/* "10%": of the value the row's design has */
				double pct;
				if (whisker_parse_double_n(f, len - 1, &pct) != 0 || !isfinite(pct))
					return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
					                    whisker_csv_colraw(csv, (size_t)m->u_col[id]),
					                    "not a relative uncertainty: \"%.*s\" (write P%%, e.g. 10%%)",
					                    (int)(len < 40 ? len : 40), f);
				if (pct < 0)
					return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
					                    whisker_csv_colraw(csv, (size_t)m->u_col[id]),
					                    "an uncertainty must not be negative");
				m->u_rel[id] = pct / 100;
				u[id] = 0;
				continue;
			}
			if ((st = whisker_csv_number(csv, (size_t)m->u_col[id], &u[id], err)))
				return st;
			u[id] *= m->u_scale[id];
			if (u[id] < 0)
				return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
				                    whisker_csv_colraw(csv, (size_t)m->u_col[id]),
				                    "an uncertainty must not be negative");
		}
	}
	if (m->solved_col >= 0 && m->solved_value_col >= 0 &&
	    *whisker_csv_field(csv, (size_t)m->solved_col) &&
	    whisker_csv_field_len(csv, (size_t)m->solved_value_col)) {
		/* a row of an inversion's output: its design has the solved
		 * value (the parameter's own column echoes the start) */
		static const long pid[] = { [WHISKER_SOLVE_MODULUS] = WHISKER_P_MODULUS,
		                            [WHISKER_SOLVE_LENGTH] = WHISKER_P_LENGTH,
		                            [WHISKER_SOLVE_THICKNESS] = WHISKER_P_MEMBRANE_THICKNESS };
		whisker_solve_for sf;
		double v;
		if (whisker_solve_parse(whisker_csv_field(csv, (size_t)m->solved_col), &sf))
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
			                    "solved", "expected modulus, length or thickness: \"%s\"",
			                    whisker_csv_field(csv, (size_t)m->solved_col));
		if ((st = whisker_csv_number(csv, (size_t)m->solved_value_col, &v, err)))
			return st;
		if (whisker_param_check((size_t)pid[sf], v, err) != WHISKER_OK) {
			char msg[sizeof err->msg];
			snprintf(msg, sizeof msg, "%s", err->msg);
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
			                    "solved_value", "%s", msg);
		}
		whisker_param_set(d, (size_t)pid[sf], v, WHISKER_SRC_ROW);
	}
	return WHISKER_OK;
}
