/* common.c - the behaviour every whisker program shares (the
 * conventions of the programs' man pages), written once. */
#include "common.h"
#include "cleanup.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void cli_init(cli *c, const char *prog)
{
	memset(c, 0, sizeof *c);
	c->prog = prog;
	c->format = WHISKER_FMT_CSV;
	c->medium = -1;
	cli_cleanup_init();
}

int cli_given(const cli *c, const char *name)
{
	long id = whisker_param_lookup(name);
	for (size_t k = 0; k < c->nset; k++)
		if ((long)c->set_id[k] == id)
			return 1;
	return 0;
}

int cli_usage_fail(const cli *c, const whisker_error *err)
{
	char buf[1200];
	whisker_error_format(err, buf, sizeof buf);
	fprintf(stderr, "%s: %s (try '%s --help')\n", c->prog, buf, c->prog);
	return whisker_exit_code(WHISKER_EUSAGE);
}

void cli_errorf(const cli *c, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s: ", c->prog);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
}

whisker_status cli_apply_design(const cli *c, whisker_design *dsg,
                                const char *row_preset, whisker_error *err)
{
	const char *pre = row_preset && *row_preset ? row_preset : c->preset;

	if (pre) {
		whisker_status st = whisker_preset_apply(dsg, pre, err);
		if (st != WHISKER_OK)
			return st;
	}
	for (size_t k = 0; k < c->nset; k++)
		whisker_param_set(dsg, c->set_id[k], c->set_val[k], WHISKER_SRC_USER);
	if (c->medium >= 0)
		whisker_medium_apply(dsg, (whisker_medium)c->medium, WHISKER_SRC_USER);
	return WHISKER_OK;
}

void cli_version(const cli *c)
{
	printf("%s (whisker toolkit) %s\n", c->prog, WHISKER_VERSION);
}

int cli_fail(cli *c, whisker_status st, const whisker_error *err)
{
	char buf[1200], done[400] = "";
	const char *target;
	size_t rows = whisker_writer_rows_out(c->w, &target);

	/* rows a stream already carries stay there: say how many (a run
	 * with -o FILE leaves nothing) */
	if (rows)
		snprintf(done, sizeof done, "; %zu row%s already written to %s", rows,
		         rows == 1 ? " was" : "s were", target);
	if (c->w) {
		whisker_writer_close(c->w, 0, NULL);
		c->w = NULL;
	}
	if (err) {
		whisker_error_format(err, buf, sizeof buf);
		/* a message about a parameter given as an option: --NAME: ...;
		 * a usage error found by the library gets the usual hint */
		int usage = st == WHISKER_EUSAGE && !err->file[0] && !rows;
		fprintf(stderr, "%s: %s%s%s", c->prog, err->param && !err->file[0] ? "--" : "", buf, done);
		if (usage)
			fprintf(stderr, " (try '%s --help')", c->prog);
		fputc('\n', stderr);
	} else {
		fprintf(stderr, "%s: %s%s\n", c->prog, whisker_strerror(st), done);
	}
	return whisker_exit_code(st);
}

int cli_warnings(const cli *c, const whisker_warnings *w, const char *where)
{
	int n = 0;
	for (int code = 1; code < WHISKER_NWARN; code++) {
		if (!(w->mask & (1u << code)))
			continue;
		fprintf(stderr, "%s: %s%swarning: W%02d%s: %s\n", c->prog,
		        where ? where : "", where ? ": " : "", code,
		        (w->severe & (1u << code)) ? " (severe)" : "", w->text[code]);
		n++;
	}
	return n;
}

whisker_status cli_open_output(cli *c, size_t n, const char *const *names,
                               whisker_error *err)
{
	whisker_status st = whisker_writer_open(&c->w, c->out_path, c->format,
	                                        c->precision, err);
	if (st != WHISKER_OK) {
		c->w = NULL;
		return st;
	}
	if (c->hide_header)
		whisker_writer_hide_header(c->w);
	return whisker_writer_header(c->w, n, names, err);
}

void cli_skipped(cli *c, const char *path, size_t n, const long *lines)
{
	int f = c->nskip - 1;
	c->skipped += (long)n;
	if (!n)
		return;
	if (f < 0 || strcmp(c->skip[f].path, path)) {
		if (c->nskip == (int)(sizeof c->skip / sizeof c->skip[0]))
			return; /* counted; cli_finish says "in other files" */
		f = c->nskip++;
		memset(&c->skip[f], 0, sizeof c->skip[f]);
		snprintf(c->skip[f].path, sizeof c->skip[f].path, "%s", path);
	}
	for (size_t i = 0; i < n && c->skip[f].n + (long)i < WHISKER_LOG_SKIPPED_LINES; i++)
		c->skip[f].line[c->skip[f].n + i] = lines && i < WHISKER_LOG_SKIPPED_LINES ? lines[i] : 0;
	c->skip[f].n += (long)n;
}

int cli_finish(cli *c, whisker_status st, const whisker_error *err)
{
	whisker_error e2;

	if (st != WHISKER_OK)
		return cli_fail(c, st, err);
	if (c->w) {
		whisker_writer *w = c->w;
		c->w = NULL;
		st = whisker_writer_close(w, 1, &e2);
		if (st != WHISKER_OK)
			return cli_fail(c, st, &e2);
	}
	if (c->skipped) {
		/* "skipped 5 bad rows: a.csv lines 3, 8, 9 and 1 more; b.csv line 4" */
		char buf[1400];
		size_t n = 0;
		long named = 0;
#define ADD(...) do { if (n < sizeof buf) { int k_ = snprintf(buf + n, sizeof buf - n, __VA_ARGS__); if (k_ > 0) n += (size_t)k_; } } while (0)
		ADD("skipped %ld bad row%s", c->skipped, c->skipped == 1 ? "" : "s");
		for (int f = 0; f < c->nskip; f++) {
			long shown = c->skip[f].n < WHISKER_LOG_SKIPPED_LINES ? c->skip[f].n : WHISKER_LOG_SKIPPED_LINES;
			ADD("%s%s", f ? "; " : ": ", c->skip[f].path);
			for (long i = 0; i < shown && c->skip[f].line[i] > 0; i++)
				ADD("%s%ld", i ? ", " : shown > 1 ? " lines " : " line ", c->skip[f].line[i]);
			if (c->skip[f].n > shown)
				ADD(" and %ld more", c->skip[f].n - shown);
			named += c->skip[f].n;
		}
		if (named && c->skipped > named)
			ADD("; %ld in other files", c->skipped - named);
#undef ADD
		cli_errorf(c, "%s", buf);
	}
	whisker_units_free();
	return 0;
}
