/* log.c - lab logs read by column name into SI arrays, or streamed.
 *
 * Built on the whisker_csv_* reader (csv.c), whose rules it keeps: column
 * choice by name, alias or 1-based index (two candidates are an error
 * naming both), header units converted to the column's SI unit (a unit of
 * the wrong dimension is an error), strict numbers.  On top: optional
 * columns, "one of" groups, text cells, --skip-bad-rows, the time-axis
 * checks and each sample's file line.  The stream keeps only the current
 * row, so a 1e7-row voltage record costs no more memory than ten rows. */
#include "whisker.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct whisker_log_stream {
	whisker_csv *csv;
	whisker_log info;         /* header facts; no arrays */
	whisker_log_col *spec;    /* a copy of the caller's specs */
	whisker_log_opts o;
	double prev_t;            /* last kept time and its line */
	long prev_line;
	int done;
};

void whisker_log_defaults(whisker_log_opts *o)
{
	memset(o, 0, sizeof *o);
	o->time = -1;
	o->time_check = WHISKER_LOG_TIME_NONE;
}

/* ---- header ------------------------------------------------------------ */

static whisker_status nomem(whisker_error *err)
{
	return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
}

/* fmt with each "%s" (at most two) replaced by a quoted-free name and
 * "%%" by "%". */
static void subst(char *buf, size_t size, const char *fmt, const char *a,
                  const char *b)
{
	size_t n = 0;
	int k = 0;

	for (; *fmt && n + 1 < size; fmt++) {
		if (fmt[0] == '%' && fmt[1] == 's') {
			const char *x = k++ == 0 ? a : k == 2 ? b : "";
			n += (size_t)snprintf(buf + n, size - n, "%.100s", x ? x : "");
			if (n >= size)
				n = size - 1;
			fmt++;
			continue;
		}
		if (fmt[0] == '%' && fmt[1] == '%')
			fmt++;
		buf[n++] = *fmt;
	}
	buf[n] = '\0';
}

/* Two columns of one group, or none of a required group. */
static whisker_status group_fail(whisker_log_stream *s, size_t g, long a,
                                 long b, whisker_error *err)
{
	const whisker_log_group *gr = &s->o.groups[g];
	const char *name = gr->name ? gr->name : "";
	char msg[600];

	if (a >= 0) {
		const char *x = whisker_csv_colname(s->csv, (size_t)a);
		const char *y = whisker_csv_colname(s->csv, (size_t)b);
		if (gr->many) {
			subst(msg, sizeof msg, gr->many, x, y);
		} else {
			snprintf(msg, sizeof msg, "two %.60s%scolumns (\"%.100s\" and "
			         "\"%.100s\"): keep one", name, *name ? " " : "", x, y);
		}
	} else if (gr->none) {
		snprintf(msg, sizeof msg, "%s", gr->none);
	} else {
		size_t n, j, k = 0, m = 0;
		for (j = 0; j < s->info.ncols; j++)
			m += s->spec[j].group == (int)g + 1;
		n = (size_t)snprintf(msg, sizeof msg, "no %.60s%scolumn: expected ",
		                     name, *name ? " " : "");
		for (j = 0; j < s->info.ncols && n < sizeof msg; j++) {
			if (s->spec[j].group != (int)g + 1)
				continue;
			n += (size_t)snprintf(msg + n, sizeof msg - n, "%s%.60s",
			                      k == 0 ? "" : k + 1 == m ? " or " : ", ",
			                      s->spec[j].name);
			k++;
		}
	}
	return whisker_fail(err, WHISKER_EDATA, s->info.path, s->info.header_line,
	                    NULL, "%s", msg);
}

/* Find every column (in spec order, with the group rules), then declare
 * the units (in spec order). */
static whisker_status resolve(whisker_log_stream *s, whisker_error *err)
{
	size_t j, g, nc = s->info.ncols;
	whisker_status st;

	for (j = 0; j < nc; j++) {
		const whisker_log_col *c = &s->spec[j];
		int ov = c->override != NULL;
		long col = -1;
		if (c->group < 0 || (size_t)c->group > s->o.ngroups)
			return whisker_fail(err, WHISKER_EINTERNAL, NULL, 0, NULL,
			                    "column \"%s\": no group %d", c->name ? c->name : "",
			                    c->group);
		st = whisker_csv_find(s->csv, ov ? c->override : c->name,
		                      ov ? NULL : c->aliases,
		                      ov || (c->required && !c->group), &col, err);
		if (st)
			return st;
		if (col >= 0 && c->group) {
			size_t k;
			for (k = 0; k < j; k++)
				if (s->spec[k].group == c->group && s->info.column[k] >= 0)
					return group_fail(s, (size_t)c->group - 1,
					                  s->info.column[k], col, err);
		}
		s->info.column[j] = col;
		if (col >= 0) {
			s->info.header[j] = strdup(whisker_csv_colname(s->csv, (size_t)col));
			if (!s->info.header[j])
				return nomem(err);
			{
				const char *u = whisker_csv_colunit(s->csv, (size_t)col);
				if (u && *u && j < 8 * sizeof s->info.unit_given)
					s->info.unit_given |= 1ul << j;
			}
		}
	}
	for (g = 0; g < s->o.ngroups; g++) {
		int any = 0;
		if (!s->o.groups[g].required)
			continue;
		for (j = 0; j < nc; j++)
			any |= s->spec[j].group == (int)g + 1 && s->info.column[j] >= 0;
		if (!any)
			return group_fail(s, g, -1, -1, err);
	}
	for (j = 0; j < nc; j++) {
		const whisker_log_col *c = &s->spec[j];
		if (s->info.column[j] < 0 || !c->si_unit || (c->flags & WHISKER_LOG_TEXT))
			continue;
		st = whisker_csv_set_unit(s->csv, (size_t)s->info.column[j],
		                          c->si_unit, err);
		if (st)
			return st;
	}
	if (s->o.time >= 0 && ((size_t)s->o.time >= nc ||
	                       (s->spec[s->o.time].flags & WHISKER_LOG_TEXT &&
	                        !s->spec[s->o.time].parse)))
		return whisker_fail(err, WHISKER_EINTERNAL, NULL, 0, NULL,
		                    "time column %ld is not a numeric spec", s->o.time);
	return WHISKER_OK;
}

whisker_status whisker_log_open(whisker_log_stream **out, const char *path,
                                const whisker_log_col *cols, size_t ncols,
                                const whisker_log_opts *o, whisker_error *err)
{
	whisker_log_stream *s;
	whisker_status st;
	size_t j;
	long hl;

	*out = NULL;
	s = calloc(1, sizeof *s);
	if (!s)
		return nomem(err);
	if (o)
		s->o = *o;
	else
		whisker_log_defaults(&s->o);
	s->info.ncols = ncols;
	s->spec = malloc((ncols ? ncols : 1) * sizeof *s->spec);
	s->info.column = malloc((ncols ? ncols : 1) * sizeof *s->info.column);
	s->info.header = calloc(ncols ? ncols : 1, sizeof *s->info.header);
	if (!s->spec || !s->info.column || !s->info.header) {
		whisker_log_close(s);
		return nomem(err);
	}
	for (j = 0; j < ncols; j++) {
		s->spec[j] = cols[j];
		s->info.column[j] = -1;
	}
	st = whisker_csv_open(&s->csv, path, err);
	if (st) {
		whisker_log_close(s);
		return st;
	}
	snprintf(s->info.path, sizeof s->info.path, "%s", whisker_csv_path(s->csv));
	hl = whisker_csv_line(s->csv);
	s->info.header_line = hl > 0 ? hl : 1;
	st = resolve(s, err);
	if (st) {
		whisker_log_close(s);
		return st;
	}
	*out = s;
	return WHISKER_OK;
}

void whisker_log_close(whisker_log_stream *s)
{
	size_t j;

	if (!s)
		return;
	whisker_csv_close(s->csv);
	if (s->info.header)
		for (j = 0; j < s->info.ncols; j++)
			free(s->info.header[j]);
	free(s->info.header);
	free(s->info.column);
	free(s->spec);
	free(s);
}

const whisker_log *whisker_log_info(const whisker_log_stream *s)
{
	return &s->info;
}

long whisker_log_line(const whisker_log_stream *s)
{
	return whisker_csv_line(s->csv);
}

const char *whisker_log_text(const whisker_log_stream *s, size_t j)
{
	if (j >= s->info.ncols || s->info.column[j] < 0)
		return "";
	return whisker_csv_field(s->csv, (size_t)s->info.column[j]);
}

/* ---- rows -------------------------------------------------------------- */

/* The used cells of the current row, in spec order. */
static whisker_status cells(whisker_log_stream *s, double *v, whisker_error *err)
{
	size_t j;
	whisker_status st;
	whisker_error sub;

	for (j = 0; j < s->info.ncols; j++) {
		const whisker_log_col *c = &s->spec[j];
		long col = s->info.column[j];
		size_t len;
		v[j] = NAN;
		if (col < 0)
			continue;
		len = whisker_csv_field_len(s->csv, (size_t)col);
		if ((c->flags & WHISKER_LOG_TEXT) && !c->parse)
			continue;
		if (len == 0 && (c->flags & WHISKER_LOG_EMPTY_NAN) && (long)j != s->o.time)
			continue;
		if (c->flags & WHISKER_LOG_TEXT) {
			if (len == 0)
				return whisker_fail(err, WHISKER_EDATA, s->info.path,
				                    whisker_csv_line(s->csv), s->info.header[j],
				                    "empty cell");
			whisker_error_clear(&sub);
			st = c->parse(whisker_csv_field(s->csv, (size_t)col), &v[j], &sub);
			if (st) /* the parser's message, placed */
				return whisker_fail(err, st, s->info.path,
				                    whisker_csv_line(s->csv), s->info.header[j],
				                    "%s", sub.msg);
			continue;
		}
		st = whisker_csv_number(s->csv, (size_t)col, &v[j], err);
		if (st)
			return st;
		if (c->max_abs > 0 && fabs(v[j]) > c->max_abs) {
			char a[WHISKER_NUMBUF], b[WHISKER_NUMBUF];
			const char *u = c->si_unit && strcmp(c->si_unit, "1") ? c->si_unit : "";
			whisker_format_double(v[j], 0, a);
			whisker_format_double(c->max_abs, 0, b);
			return whisker_fail(err, WHISKER_EDATA, s->info.path,
			                    whisker_csv_line(s->csv), s->info.header[j],
			                    "%s%s%s is out of range for %s (|%s| <= %s%s%s): a slip of a digit or of the column's unit?%s",
			                    a, *u ? " " : "", u, c->name, c->name, b, *u ? " " : "", u,
			                    !strcmp(c->si_unit ? c->si_unit : "", "s") && fabs(v[j]) > 1e8 ?
			                    " (clock time stamps, such as seconds since 1970: subtract the first)" : "");
		}
	}
	return WHISKER_OK;
}

static whisker_status time_axis(whisker_log_stream *s, const double *v,
                                whisker_error *err)
{
	long tj = s->o.time;
	double t;
	char a[WHISKER_NUMBUF], b[WHISKER_NUMBUF];
	const char *u;

	if (tj < 0 || s->o.time_check == WHISKER_LOG_TIME_NONE ||
	    s->info.column[tj] < 0)
		return WHISKER_OK;
	t = v[tj];
	u = s->spec[tj].si_unit ? s->spec[tj].si_unit : "";
	if (!isfinite(t))
		return whisker_fail(err, WHISKER_EDATA, s->info.path,
		                    whisker_csv_line(s->csv), s->info.header[tj],
		                    "time is not a finite number");
	if (s->info.n > 0) {
		whisker_format_double(t, 0, a);
		whisker_format_double(s->prev_t, 0, b);
		if (t < s->prev_t)
			return whisker_fail(err, WHISKER_EDATA, s->info.path,
			                    whisker_csv_line(s->csv), s->info.header[tj],
			                    "time goes backwards: %s%s%s after %s%s%s on "
			                    "line %ld", a, *u ? " " : "", u, b,
			                    *u ? " " : "", u, s->prev_line);
		if (t == s->prev_t && s->o.time_check == WHISKER_LOG_TIME_INCREASING)
			return whisker_fail(err, WHISKER_EDATA, s->info.path,
			                    whisker_csv_line(s->csv), s->info.header[tj],
			                    "duplicate time %s%s%s (also on line %ld)", a,
			                    *u ? " " : "", u, s->prev_line);
	}
	s->prev_t = t;
	s->prev_line = whisker_csv_line(s->csv);
	return WHISKER_OK;
}

whisker_status whisker_log_next(whisker_log_stream *s, int *got,
                                double *values, whisker_error *err)
{
	whisker_status st;

	*got = 0;
	if (s->done)
		return WHISKER_OK;
	for (;;) {
		int g;
		st = whisker_csv_next(s->csv, &g, err);
		if (st)
			return st; /* ragged rows too: the columns cannot be trusted */
		if (!g)
			break;
		st = cells(s, values, err);
		if (st == WHISKER_EDATA && s->o.skip_bad_rows) {
			if (s->info.skipped < WHISKER_LOG_SKIPPED_LINES)
				s->info.skipped_line[s->info.skipped] = whisker_csv_line(s->csv);
			s->info.skipped++;
			continue;
		}
		if (st)
			return st;
		if ((st = time_axis(s, values, err)))
			return st;
		s->info.n++;
		*got = 1;
		return WHISKER_OK;
	}
	s->done = 1;
	if (s->info.n == 0 && !s->o.allow_empty)
		return whisker_fail(err, WHISKER_EDATA, s->info.path,
		                    s->info.header_line, NULL, "no data rows");
	return WHISKER_OK;
}

/* ---- whole logs -------------------------------------------------------- */

void whisker_log_free(whisker_log *log)
{
	size_t j, i;

	if (!log)
		return;
	for (j = 0; j < log->ncols; j++) {
		if (log->col)
			free(log->col[j]);
		if (log->text && log->text[j]) {
			for (i = 0; i < log->n; i++)
				free(log->text[j][i]);
			free(log->text[j]);
		}
		if (log->header)
			free(log->header[j]);
	}
	free(log->col);
	free(log->text);
	free(log->line);
	free(log->column);
	free(log->header);
	memset(log, 0, sizeof *log);
}

/* Room for one more sample in every array of out. */
static int grow(whisker_log *out, size_t *cap)
{
	size_t j, c = *cap ? 2 * *cap : 1024;
	long *l;

	if (out->n < *cap)
		return 0;
	for (j = 0; j < out->ncols; j++) {
		if (out->col[j]) {
			double *p = realloc(out->col[j], c * sizeof *p);
			if (!p)
				return -1;
			out->col[j] = p;
		}
		if (out->text[j]) {
			char **p = realloc(out->text[j], c * sizeof *p);
			if (!p)
				return -1;
			out->text[j] = p;
		}
	}
	l = realloc(out->line, c * sizeof *l);
	if (!l)
		return -1;
	out->line = l;
	*cap = c;
	return 0;
}

whisker_status whisker_log_read(const char *path, const whisker_log_col *cols,
                                size_t ncols, const whisker_log_opts *o,
                                whisker_log *out, whisker_error *err)
{
	whisker_log_stream *s;
	whisker_status st;
	double *v;
	size_t j, cap = 0;

	memset(out, 0, sizeof *out);
	st = whisker_log_open(&s, path, cols, ncols, o, err);
	if (st)
		return st;
	/* the header facts move to out; the stream keeps reading rows */
	*out = s->info;
	out->n = 0;
	v = malloc((ncols ? ncols : 1) * sizeof *v);
	out->col = calloc(ncols ? ncols : 1, sizeof *out->col);
	out->text = calloc(ncols ? ncols : 1, sizeof *out->text);
	if (!v || !out->col || !out->text) {
		st = nomem(err);
		goto fail;
	}
	/* a non-NULL array marks a column to keep (realloc'd from 1) */
	for (j = 0; j < ncols; j++) {
		if (s->info.column[j] < 0)
			continue;
		if (!(cols[j].flags & WHISKER_LOG_TEXT) || cols[j].parse)
			out->col[j] = malloc(sizeof **out->col);
		if (cols[j].flags & WHISKER_LOG_TEXT)
			out->text[j] = malloc(sizeof **out->text);
		if ((!(cols[j].flags & WHISKER_LOG_TEXT) || cols[j].parse) && !out->col[j])
			st = WHISKER_ENOMEM;
		if ((cols[j].flags & WHISKER_LOG_TEXT) && !out->text[j])
			st = WHISKER_ENOMEM;
	}
	if (st) {
		st = nomem(err);
		goto fail;
	}
	for (;;) {
		int got;
		if ((st = whisker_log_next(s, &got, v, err)) || !got)
			break;
		if (grow(out, &cap)) {
			st = nomem(err);
			break;
		}
		for (j = 0; j < ncols; j++) {
			if (out->col[j])
				out->col[j][out->n] = v[j];
			if (out->text[j]) {
				out->text[j][out->n] = strdup(whisker_log_text(s, j));
				if (!out->text[j][out->n]) {
					size_t k;
					for (k = 0; k < j; k++)
						if (out->text[k])
							free(out->text[k][out->n]);
					st = nomem(err);
					break;
				}
			}
		}
		if (st)
			break;
		out->line[out->n++] = whisker_log_line(s);
	}
	if (st)
		goto fail;
	out->skipped = s->info.skipped;
	memcpy(out->skipped_line, s->info.skipped_line, sizeof out->skipped_line);
	/* the arrays of header facts are out's now */
	s->info.column = NULL;
	s->info.header = NULL;
	whisker_log_close(s);
	free(v);
	return WHISKER_OK;
fail:
	s->info.column = NULL;
	s->info.header = NULL;
	whisker_log_close(s);
	free(v);
	whisker_log_free(out);
	return st;
}

whisker_status whisker_log_locate(const whisker_log *log, whisker_status st,
                                  whisker_error *err)
{
	if (st && err && !err->file[0]) {
		snprintf(err->file, sizeof err->file, "%s", log->path);
		err->line = err->line > 0 && (size_t)err->line <= log->n ?
		            log->line[err->line - 1] : log->header_line;
	}
	return st;
}
