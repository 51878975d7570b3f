/* designrow.c - design rows of a CSV file: which columns name design
 * parameters (by the vocabulary, units in headers), their u_ columns, a
 * preset and a medium; and the design of each row.  whisker-design's batch
 * files, and any program that takes designs from a file, read them here. */
#include "whisker.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

static long header_line(const whisker_csv *csv)
{
	long l = whisker_csv_line(csv);
	return l > 0 ? l : 1;
}

whisker_status whisker_design_map_header(whisker_design_map *m, whisker_csv *csv,
                                         whisker_error *err)
{
	size_t nc = whisker_csv_ncols(csv);
	const char *path = whisker_csv_path(csv);
	whisker_status st;

	m->preset_col = m->medium_col = -1;
	m->known = 0;
	m->has_u = 0;
	m->row_preset[0] = '\0';
	for (size_t id = 0; id < WHISKER_MAX_PARAMS; id++)
		m->param_col[id] = m->u_col[id] = -1;
	for (size_t col = 0; col < nc; col++) {
		const char *name = whisker_csv_colname(csv, col);
		long id = whisker_param_lookup(name);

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
		} else if (!strncasecmp(name, "u_", 2) && (id = whisker_param_lookup(name + 2)) >= 0 &&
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
		}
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
		if (m->u_col[id] >= 0) {
			if ((st = whisker_csv_number(csv, (size_t)m->u_col[id], &u[id], err)))
				return st;
			if (u[id] < 0)
				return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
				                    whisker_csv_colraw(csv, (size_t)m->u_col[id]),
				                    "an uncertainty must not be negative");
		}
	}
	return WHISKER_OK;
}
