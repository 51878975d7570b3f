/* rows.c - the row engine: sweeps (Cartesian products of --sweep ranges,
 * streamed, in --jobs threads), batch files (one result per input row),
 * --shard K/N of either, --skip-bad-rows, and the warnings of many rows:
 * one line per code, or fatal under --strict. */
#include "frame.h"
#include "round_decimal.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* Warnings over many rows                                             */

typedef struct {
	long rows[WHISKER_NWARN];
	char where[WHISKER_NWARN][300];
	char text[WHISKER_NWARN][200];
} tally;

static void tally_print(const cli *c, const tally *t, const char *what)
{
	if (c->warn_mode == CLI_WARN_NONE)
		return;
	for (int code = 1; code < WHISKER_NWARN; code++) {
		if (!t->rows[code])
			continue;
		fprintf(stderr, "%s: %s%swarning: W%02d in %ld %s%s (first: %s)\n", c->prog,
		        t->where[code], t->where[code][0] ? ": " : "", code, t->rows[code], what,
		        t->rows[code] == 1 ? "" : "s", t->text[code]);
	}
}

/* The --strict failure for warnings w (texts filled). */
static int strict_fail(cli *c, const whisker_warnings *w, const char *where)
{
	whisker_error err;
	int code = 1, more = -1;

	while (code < WHISKER_NWARN && !(w->mask & (1u << code)))
		code++;
	for (int k = 1; k < WHISKER_NWARN; k++)
		more += (w->mask >> k) & 1;
	whisker_fail(&err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
	             "%s%s--strict: warning W%02d: %s%s", where ? where : "",
	             where ? ": " : "", code, code < WHISKER_NWARN ? w->text[code] : "",
	             more > 0 ? " (and more warnings)" : "");
	return cli_fail(c, WHISKER_ENOSOLUTION, &err);
}

int cli_check_warnings(cli *c, const whisker_warnings *w, const char *where)
{
	if (!w->mask)
		return 0;
	if (c->strict)
		return strict_fail(c, w, where);
	if (c->warn_mode != CLI_WARN_NONE)
		cli_warnings(c, w, where);
	return 0;
}

int cli_check_given(cli *c, const whisker_design *d)
{
	whisker_warnings w;

	memset(&w, 0, sizeof w);
	whisker_warn_plausible(d, &w);
	whisker_warnings_merge(&w, &c->optwarn);
	return cli_check_warnings(c, &w, NULL);
}

/* ------------------------------------------------------------------ */
/* Sweeps                                                              */

uint64_t cli_sweep_rows(const cli *c)
{
	uint64_t total = 1;
	for (int i = 0; i < c->nsweep; i++)
		total *= c->sw[i].count;
	return total;
}

static double sweep_value(const cli_sweep *sw, unsigned long long i)
{
	double t, m;
	if (sw->count == 1)
		return sw->a;
	if (i == 0)
		return sw->a;
	if (i == sw->count - 1)
		return sw->b;
	/* by index, not by accumulation: every shard computes the same values */
	if (sw->log) {
		t = (double)i / (double)(sw->count - 1);
		return sw->a * pow(sw->b / sw->a, t);
	}
	/* weighted mean of the end points: symmetric, and within them */
	m = (double)(sw->count - 1);
	return cli_round_decimal((sw->a * (m - (double)i) + sw->b * (double)i) / m);
}

/* The last value of each sweep, per thread: in a Cartesian product every
 * sweep but the last keeps its value for many rows in a row. */
static _Thread_local struct {
	const cli_sweep *sw;
	unsigned long long i;
	double v;
} last_point[CLI_MAX_SWEEPS];

/* The indices of the row before, per thread: the next row's are one
 * step on (no division per row). */
static _Thread_local struct {
	const cli *c;
	uint64_t r;
	unsigned long long k[CLI_MAX_SWEEPS];
} last_row;

void cli_sweep_point(const cli *c, uint64_t r, double *v)
{
	unsigned long long *ix = last_row.k;

	if (last_row.c == c && r == last_row.r + 1 && r != 0) {
		for (int i = c->nsweep - 1; i >= 0 && ++ix[i] == c->sw[i].count; i--)
			ix[i] = 0;
	} else {
		uint64_t q = r;
		for (int i = c->nsweep - 1; i >= 0; i--) {
			ix[i] = q % c->sw[i].count;
			q /= c->sw[i].count;
		}
		last_row.c = c;
	}
	last_row.r = r;
	for (int i = c->nsweep - 1; i >= 0; i--) {
		const cli_sweep *sw = &c->sw[i];
		unsigned long long k = ix[i];
		if (sw->grid) {
			v[i] = sw->grid[k];
			continue;
		}
		if (last_point[i].sw != sw || last_point[i].i != k) {
			last_point[i].v = sweep_value(sw, k);
			last_point[i].sw = sw;
			last_point[i].i = k;
		}
		v[i] = last_point[i].v;
	}
}

/* A sweep of at most this many values keeps them all (8 bytes each):
 * the innermost sweep changes every row, and a log one costs a pow. */
#define SWEEP_GRID_MAX 65536ULL

/* The values of every short sweep, once, before the rows (every thread
 * and shard reads the same values sweep_value gives). */
static void grids_make(cli *c)
{
	last_row.c = NULL;   /* this thread's: the sweeps may have changed */
	for (int i = 0; i < c->nsweep; i++) {
		cli_sweep *sw = &c->sw[i];
		sw->grid = NULL;
		if (sw->count > SWEEP_GRID_MAX || !(sw->grid = malloc(sw->count * sizeof *sw->grid)))
			continue;
		for (unsigned long long k = 0; k < sw->count; k++)
			sw->grid[k] = sweep_value(sw, k);
	}
}

static void grids_free(cli *c)
{
	for (int i = 0; i < c->nsweep; i++) {
		free(c->sw[i].grid);
		c->sw[i].grid = NULL;
	}
}

whisker_status cli_layout_add_sweeps(cli_layout *L, const cli *c, int slot, size_t offset)
{
	for (int i = 0; i < c->nsweep; i++) {
		long id = c->sw[i].id;
		const char *unit = id >= 0 && id < CLI_SWEEP_OWN ? whisker_param_get((size_t)id)->si_unit : NULL;
		whisker_status st = cli_layout_add1(L, c->sw[i].column, unit, "swept value",
		                                    WHISKER_COL_NUM, offset + (size_t)i * sizeof(double), slot);
		if (st)
			return st;
	}
	return WHISKER_OK;
}

/* Rows [lo, hi) of shard k of n: contiguous, so the parts concatenate. */
static void shard_range(uint64_t total, unsigned long long k, unsigned long long n,
                        uint64_t *lo, uint64_t *hi)
{
	if (!n) {
		*lo = 0;
		*hi = total;
		return;
	}
	*lo = (uint64_t)((unsigned __int128)total * (k - 1) / n);
	*hi = (uint64_t)((unsigned __int128)total * k / n);
}

typedef struct {
	cli_row_fn row;
	void *ctx;
	whisker_writer *w;
	long warn_rows[WHISKER_NWARN];
	uint64_t first_warn[WHISKER_NWARN];
	uint64_t fail_row;
	int failed;               /* 1 error, 2 strict warning */
	whisker_status fail_st;   /* the row's status when failed == 1 */
	const char *prog, *what;
	int full;                 /* --warnings full: stop at each warned row */
	whisker_error err;
	uint64_t lo, hi;          /* the block to do next */
	uint64_t next;            /* full mode: the row to resume from */
} part;

static void part_rows(part *P)
{
	for (uint64_t r = P->lo; r < P->hi && !P->failed; r++) {
		whisker_warnings wo;
		wo.mask = wo.severe = 0;
		wo.notext = 1;
		if ((P->fail_st = P->row(P->ctx, r, P->w, &wo, &P->err)) != WHISKER_OK) {
			P->failed = 1;
			P->fail_row = r;
			break;
		}
		if (!wo.mask)
			continue;
		if (P->full == 2) {
			P->failed = 2;
			P->fail_row = r;
			break;
		}
		for (int code = 1; code < WHISKER_NWARN; code++)
			if ((wo.mask >> code) & 1)
				if (!P->warn_rows[code]++)
					P->first_warn[code] = r;
		if (P->full == 1) {
			/* print this row's warnings now, in row order */
			whisker_warnings wt;
			whisker_error e;
			char where[96];
			memset(&wt, 0, sizeof wt);
			if (P->row(P->ctx, r, NULL, &wt, &e) == WHISKER_OK) {
				snprintf(where, sizeof where, "%s %llu", P->what, (unsigned long long)r + 1);
				for (int code = 1; code < WHISKER_NWARN; code++)
					if ((wt.mask >> code) & 1)
						fprintf(stderr, "%s: %s: warning: W%02d%s: %s\n", P->prog,
						        where, code, (wt.severe >> code) & 1 ? " (severe)" : "", wt.text[code]);
			}
		}
	}
}

static void *part_worker(void *arg)
{
	part_rows(arg);
	return NULL;
}

/* Rows per block and thread: big enough that a round's synchronisation is
 * noise, small enough that memory stays flat (a few MB per thread). */
#define SWEEP_BLOCK 8192ULL

/* The warnings of row r with their texts. */
static void row_texts(cli_row_fn row, void *ctx, uint64_t r, whisker_warnings *wt)
{
	whisker_error e;
	memset(wt, 0, sizeof *wt);
	if (row(ctx, r, NULL, wt, &e) != WHISKER_OK)
		wt->mask = 0;
}

/* Before the first byte: every corner of the sweep's box (each sweep at
 * its START and STOP) must compute, so that a range running out of a
 * parameter's domain fails at once, and every shard agrees.  Returns the
 * failing row + 1, or 0. */
static uint64_t preflight(const cli *c, cli_row_fn row, void *ctx, whisker_error *err)
{
	int nd = c->nsweep > 12 ? 0 : c->nsweep;
	uint64_t total = cli_sweep_rows(c);

	for (uint64_t m = 0; m < (1ULL << nd) || (!nd && m < 2); m++) {
		uint64_t r = 0;
		whisker_warnings wo;
		if (nd) {
			for (int i = 0; i < nd; i++)
				r = r * c->sw[i].count + (((m >> i) & 1) ? c->sw[i].count - 1 : 0);
		} else {
			r = m ? total - 1 : 0;
		}
		memset(&wo, 0, sizeof wo);
		wo.notext = 1;
		/* a value out of its domain (a usage error); whatever else a
		 * row may meet is reported when the row is computed */
		if (row(ctx, r, NULL, &wo, err) == WHISKER_EUSAGE)
			return r + 1;
	}
	return 0;
}

static int sweep_rows(cli *c, cli_layout *L, cli_row_fn row, void *ctx, const char *what)
{
	part *parts;
	pthread_t tid[CLI_MAX_JOBS];
	int started[CLI_MAX_JOBS];
	whisker_error err;
	whisker_status st;
	uint64_t total = 1, lo, hi;
	int jobs = c->jobs > 0 ? c->jobs : 1, nparts, cur = 0, prev_used = 0;
	tally t;

	for (int i = 0; i < c->nsweep; i++) {
		if (total > (1ULL << 53) / c->sw[i].count) {
			whisker_fail(&err, WHISKER_EUSAGE, NULL, 0, NULL, "--sweep: more than 2^53 rows");
			return cli_usage_fail(c, &err);
		}
		total *= c->sw[i].count;
	}
	/* --warnings full prints each row's warnings in row order: one thread */
	if (c->warn_mode == CLI_WARN_FULL && !c->strict)
		jobs = 1;
	shard_range(total, c->shard_k, c->shard_n, &lo, &hi);
	whisker_error_clear(&err);
	if ((lo = preflight(c, row, ctx, &err)) != 0) {
		char msg[1200];
		whisker_error_format(&err, msg, sizeof msg);   /* "length: must be ..." */
		whisker_fail(&err, WHISKER_EUSAGE, NULL, 0, NULL, "%s %llu: %s", what, (unsigned long long)lo, msg);
		return cli_usage_fail(c, &err);
	}
	shard_range(total, c->shard_k, c->shard_n, &lo, &hi);
	st = cli_layout_open(c, L, &err);
	/* two sets of parts: one being formatted, one being written */
	nparts = jobs > 1 ? 2 * jobs : 1;
	parts = calloc((size_t)nparts, sizeof *parts);
	if (!parts && st == WHISKER_OK)
		st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	for (int k = 0; k < nparts && st == WHISKER_OK; k++) {
		parts[k].row = row;
		parts[k].ctx = ctx;
		parts[k].full = c->strict ? 2 : c->warn_mode == CLI_WARN_FULL;
		parts[k].prog = c->prog;
		parts[k].what = what;
		if (jobs == 1)
			parts[k].w = c->w;
		else if ((st = whisker_writer_open_mem(&parts[k].w, c->format, c->precision, &err)) == WHISKER_OK)
			st = whisker_writer_header(parts[k].w, L->nsel, (const char *const *)L->hdr, &err);
	}
	/* Rounds: thread k formats block k of a round into memory; while the
	 * workers do a round the main thread writes the previous one out, in
	 * row order, so the output is the same whatever the number of threads
	 * and the kernel's copying overlaps the formatting. */
	for (uint64_t r0 = lo; st == WHISKER_OK && (r0 < hi || prev_used);) {
		part *P = parts + cur * jobs, *Q = parts + (1 - cur) * jobs, *bp = NULL;
		int used = 0;
		for (int k = 0; k < jobs && r0 < hi; k++, used++) {
			uint64_t step = jobs == 1 ? hi - r0 : SWEEP_BLOCK;
			P[k].lo = r0;
			P[k].hi = hi - r0 < step ? hi : r0 + step;
			r0 = P[k].hi;
		}
		if (jobs == 1) {
			part_rows(&P[0]);
			if (P[0].failed)
				bp = &P[0];
		} else {
			for (int k = 0; k < used; k++)
				started[k] = pthread_create(&tid[k], NULL, part_worker, &P[k]) == 0;
			for (int k = 0; k < prev_used && !bp; k++) {
				size_t len;
				const char *buf;
				if (Q[k].failed) {
					bp = &Q[k];
					break;
				}
				buf = whisker_writer_mem(Q[k].w, &len);
				whisker_writer_bytes(c->w, buf, len);
				whisker_writer_mem_reset(Q[k].w);
			}
			for (int k = 0; k < used; k++) {
				if (started[k])
					pthread_join(tid[k], NULL);
				else
					part_rows(&P[k]); /* no thread: do it here */
			}
			/* a failure in this round is found when it is written */
			prev_used = used;
			cur = 1 - cur;
		}
		if (!bp)
			continue;
		if (bp->failed == 2) {
			whisker_warnings wt;
			row_texts(row, ctx, bp->fail_row, &wt);
			for (int k = 0; jobs > 1 && k < nparts; k++)
				whisker_writer_close(parts[k].w, 0, NULL);
			free(parts);
			return strict_fail(c, &wt, NULL);
		}
		if (bp->fail_st == WHISKER_EIO || bp->fail_st == WHISKER_ENOMEM) {
			err = bp->err;
			st = bp->fail_st;
		} else {
			char msg[1200];
			whisker_error_format(&bp->err, msg, sizeof msg);
			/* a usage error stays one (64); no solution (1) and bad
			 * data (65) keep their codes */
			whisker_status fst = bp->fail_st == WHISKER_ENOSOLUTION || bp->fail_st == WHISKER_EDATA ?
			                     bp->fail_st : WHISKER_EUSAGE;
			st = whisker_fail(&err, fst, NULL, 0, NULL, "%s %llu: %s", what,
			                  (unsigned long long)bp->fail_row + 1, msg);
		}
	}
	/* merge the warning counts; the first row of each code gives the text */
	memset(&t, 0, sizeof t);
	for (int code = 1; st == WHISKER_OK && code < WHISKER_NWARN; code++) {
		uint64_t first = 0;
		long rows = 0;
		whisker_warnings wt;
		for (int k = 0; k < nparts; k++) {
			if (!parts[k].warn_rows[code])
				continue;
			if (!rows || parts[k].first_warn[code] < first)
				first = parts[k].first_warn[code];
			rows += parts[k].warn_rows[code];
		}
		if (!rows)
			continue;
		row_texts(row, ctx, first, &wt);
		t.rows[code] = rows;
		snprintf(t.text[code], sizeof t.text[code], "%.199s", wt.text[code]);
	}
	if (st == WHISKER_OK && c->warn_mode != CLI_WARN_FULL)
		tally_print(c, &t, what);
	for (int k = 0; parts && jobs > 1 && k < nparts; k++)
		if (parts[k].w)
			whisker_writer_close(parts[k].w, 0, NULL);
	free(parts);
	return cli_finish(c, st, &err);
}

int cli_run_sweep(cli *c, cli_layout *L, cli_row_fn row, void *ctx, const char *what)
{
	int rc;

	grids_make(c);
	rc = sweep_rows(c, L, row, ctx, what);
	grids_free(c);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Batch files                                                         */

static long header_line(const whisker_csv *csv)
{
	long l = whisker_csv_line(csv);
	return l > 0 ? l : 1;
}

/* Data rows of a file (a first pass, for --shard). */
static whisker_status count_rows(const char *path, uint64_t *n, whisker_error *err)
{
	whisker_csv *csv;
	whisker_status st = whisker_csv_open(&csv, path, err);
	int got = 1;

	*n = 0;
	while (st == WHISKER_OK) {
		st = whisker_csv_next(csv, &got, err);
		if (st != WHISKER_OK || !got)
			break;
		++*n;
	}
	if (csv)
		whisker_csv_close(csv);
	return st;
}

typedef struct {
	char **hdr;             /* raw header of the first file */
	size_t ncols;
	uint64_t row, lo, hi;   /* global row index and shard range */
	tally t;
} batch_state;

/* Copy of a message, so that err can be refilled from it. */
static whisker_status fail_at(whisker_error *err, whisker_status st, const whisker_csv *csv)
{
	char msg[sizeof err->msg], col[sizeof err->column];
	int param = err->param;   /* about a parameter: name its column */
	snprintf(msg, sizeof msg, "%s", err->msg);
	snprintf(col, sizeof col, "%s", err->column);
	st = whisker_fail(err, st, whisker_csv_path(csv), whisker_csv_line(csv), param ? col : NULL, "%s", msg);
	err->param = param;
	return st;
}

static whisker_status batch_file(cli *c, cli_layout *L, const cli_batch *B, void *ctx,
                                 batch_state *S, const char *path, int first, int *rc,
                                 whisker_error *err)
{
	whisker_csv *csv;
	whisker_status st = whisker_csv_open(&csv, path, err);
	long rows = 0;

	if (st != WHISKER_OK)
		return st;
	if (first) {
		size_t nc = whisker_csv_ncols(csv);
		S->ncols = nc;
		S->hdr = calloc(nc ? nc : 1, sizeof *S->hdr);
		for (size_t col = 0; S->hdr && col < nc; col++)
			S->hdr[col] = strdup(whisker_csv_colraw(csv, col));
		/* echoed, an input header naming a column twice would be written so */
		for (size_t col = 0; B->echo && st == WHISKER_OK && col < nc; col++)
			for (size_t k = 0; k < col && st == WHISKER_OK; k++)
				if (!strcmp(whisker_csv_colname(csv, k), whisker_csv_colname(csv, col)))
					st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv), NULL,
					                  "two columns named \"%s\" (columns %zu and %zu)",
					                  whisker_csv_colname(csv, col), k + 1, col + 1);
		if (B->echo && st == WHISKER_OK)
			st = cli_layout_add_input(L, csv);
		if (st == WHISKER_OK)
			st = B->header(ctx, csv, 1, L, err);
		if (st == WHISKER_OK && cli_layout_hide_inputs(L))
			st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		if (st == WHISKER_OK)
			st = cli_layout_bind_input(L, csv, err);
		if (st == WHISKER_OK)
			st = cli_layout_open(c, L, err);
	} else {
		int same = whisker_csv_ncols(csv) == S->ncols;
		for (size_t col = 0; same && col < S->ncols; col++)
			same = S->hdr[col] && !strcmp(S->hdr[col], whisker_csv_colraw(csv, col));
		if (!same)
			st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv), NULL,
			                  "columns differ from those of the first file");
		else
			st = B->header(ctx, csv, 0, L, err);
		if (st == WHISKER_OK)
			st = cli_layout_bind_input(L, csv, err);
	}
	while (st == WHISKER_OK) {
		whisker_warnings wo;
		int got;

		st = whisker_csv_next(csv, &got, err);
		if (st != WHISKER_OK || !got)
			break;
		rows++;
		if (S->row++ < S->lo || S->row > S->hi)
			continue; /* another shard's row */
		wo.mask = wo.severe = 0;
		wo.notext = 1;
		st = B->row(ctx, csv, c->w, &wo, err);
		if (st != WHISKER_OK) {
			/* a bad value in a row is a data error at that row */
			if (st == WHISKER_EUSAGE)
				st = fail_at(err, WHISKER_EDATA, csv);
			if (st == WHISKER_EDATA && c->skip_bad) {
				long line = whisker_csv_line(csv);
				cli_skipped(c, whisker_csv_path(csv), 1, &line);
				st = WHISKER_OK;
				continue;
			}
			break;
		}
		for (size_t k = 0; k < L->nshadow; k++) {
			cli_shadow *sh = &L->shadow[k];
			if (sh->conflict) {
				/* n = 1.2 in a design file means the boundary constant:
				 * writing another n would be a silent wrong number */
				const char *cn = L->cols[sh->col].name[0] ? L->cols[sh->col].name : L->cols[sh->col].col.name;
				whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
				             L->cols[sh->incol].name,
				             "%s differs from the computed %s = %.10g: a column %s writes is read "
				             "back only as a check; use %s to set %s, or drop the column",
				             sh->cin, cn, sh->cout, c->prog, sh->means, cn);
				whisker_csv_close(csv);
				*rc = cli_fail(c, WHISKER_EDATA, err);
				return WHISKER_OK;
			}
			if (sh->fresh && c->strict) {
				whisker_fail(err, WHISKER_ENOSOLUTION, whisker_csv_path(csv), whisker_csv_line(csv),
				             L->cols[sh->incol].name, "--strict: the input value %s differs from the computed %s = %.10g",
				             sh->in, L->cols[sh->col].name[0] ? L->cols[sh->col].name : L->cols[sh->col].col.name,
				             sh->out);
				whisker_csv_close(csv);
				*rc = cli_fail(c, WHISKER_ENOSOLUTION, err);
				return WHISKER_OK;
			}
			sh->fresh = 0;
		}
		if (wo.mask) {
			char where[300];
			whisker_warnings wt;
			int need = c->strict || c->warn_mode == CLI_WARN_FULL;
			snprintf(where, sizeof where, "%s:%ld", whisker_csv_path(csv), whisker_csv_line(csv));
			for (int code = 1; !need && code < WHISKER_NWARN; code++)
				need = ((wo.mask >> code) & 1) && !S->t.rows[code];
			if (need) {
				whisker_error e;
				memset(&wt, 0, sizeof wt);
				if (B->row(ctx, csv, NULL, &wt, &e) != WHISKER_OK)
					wt = wo;
			}
			if (c->strict) {
				whisker_csv_close(csv);
				*rc = strict_fail(c, &wt, where);
				return WHISKER_OK;
			}
			if (c->warn_mode == CLI_WARN_FULL)
				cli_warnings(c, &wt, where);
			for (int code = 1; code < WHISKER_NWARN; code++) {
				if (!((wo.mask >> code) & 1) || S->t.rows[code]++)
					continue;
				snprintf(S->t.where[code], sizeof S->t.where[code], "%s", where);
				snprintf(S->t.text[code], sizeof S->t.text[code], "%s", wt.text[code]);
			}
		}
	}
	if (st == WHISKER_OK && rows == 0)
		st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv),
		                  NULL, "no data rows");
	whisker_csv_close(csv);
	return st;
}

int cli_run_batch(cli *c, cli_layout *L, const cli_batch *B, void *ctx)
{
	static char *stdin_only[] = { "-" };
	char **files = c->nfiles ? c->files : stdin_only;
	int nf = c->nfiles ? c->nfiles : 1, rc = -1;
	batch_state *S = calloc(1, sizeof *S);
	whisker_error err;
	whisker_status st = WHISKER_OK;

	whisker_error_clear(&err);
	if (!S)
		return cli_fail(c, WHISKER_ENOMEM, NULL);
	S->hi = ~0ULL;
	if (c->shard_n) {
		uint64_t total = 0;
		for (int i = 0; i < nf; i++)
			if (!strcmp(files[i], "-")) {
				whisker_fail(&err, WHISKER_EUSAGE, NULL, 0, NULL,
				             "--shard needs files it can read twice (to count rows), not standard input");
				free(S);
				return cli_usage_fail(c, &err);
			}
		for (int i = 0; i < nf && st == WHISKER_OK; i++) {
			uint64_t n;
			st = count_rows(files[i], &n, &err);
			total += n;
		}
		shard_range(total, c->shard_k, c->shard_n, &S->lo, &S->hi);
	}
	for (int i = 0; i < nf && st == WHISKER_OK && rc < 0; i++)
		st = batch_file(c, L, B, ctx, S, files[i], i == 0, &rc, &err);
	if (rc < 0) {
		if (st == WHISKER_OK && c->warn_mode != CLI_WARN_FULL)
			tally_print(c, &S->t, B->what ? B->what : "row");
		if (st == WHISKER_OK)
			cli_layout_shadows(c, L);
		rc = cli_finish(c, st, &err);
	}
	for (size_t col = 0; S->hdr && col < S->ncols; col++)
		free(S->hdr[col]);
	free(S->hdr);
	free(S);
	return rc;
}
