/* test_log.c - the lab-log reader: columns by name, alias and index in SI
 * with their file lines, optional and text columns, "one of" groups,
 * --skip-bad-rows, the time-axis checks, error placement, and the stream
 * (values against the generator's known numbers, flat memory on a record
 * far larger than the reader's buffers). */
#include "whisker.h"
#include "tap.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

static char tmpdir[] = "/tmp/test_log.XXXXXX";

static const char *put(const char *name, const char *text)
{
	static char path[4][512];
	static int k;
	char *p = path[k++ % 4];
	FILE *f;

	snprintf(p, 512, "%s/%s", tmpdir, name);
	f = fopen(p, "wb");
	if (!f || fputs(text, f) < 0 || fclose(f) != 0) {
		printf("Bail out! cannot write %s\n", p);
		exit(1);
	}
	return p;
}

static int is_err(whisker_status got, whisker_status st, const whisker_error *e,
                  const char *sub, const char *what)
{
	char m[1200];
	int c;

	whisker_error_format(e, m, sizeof m);
	c = got == st && strstr(m, sub) != NULL;
	ok(c, "%s: %s", what, m);
	if (!c)
		printf("# want status %d and '%s', got status %d\n", st, sub, got);
	return c;
}

static const char *const t_alias[] = { "time", NULL };
static const char *const v_alias[] = { "voltage", NULL };

/* spec: t (time, s), U (m/s), v (voltage, V, optional), note (text, optional) */
static whisker_log_col spec[4];
static void base_spec(void)
{
	memset(spec, 0, sizeof spec);
	spec[0].name = "t"; spec[0].aliases = t_alias; spec[0].si_unit = "s"; spec[0].required = 1;
	spec[1].name = "U"; spec[1].si_unit = "m/s"; spec[1].required = 1;
	spec[2].name = "v"; spec[2].aliases = v_alias; spec[2].si_unit = "V";
	spec[3].name = "note"; spec[3].flags = WHISKER_LOG_TEXT;
}

static whisker_status rd(const char *text, size_t nspec, const whisker_log_opts *o,
                         whisker_log *lg, whisker_error *e)
{
	whisker_error_clear(e);
	return whisker_log_read(put("x.csv", text), spec, nspec, o, lg, e);
}

static void basics(void)
{
	whisker_log lg;
	whisker_error e;
	whisker_status st;

	base_spec();
	st = rd("# flow record\nTime [ms],U (mm/s),Voltage[mV],note\n"
	        "0,10,1500,a\n1,20,-2,\"b, c\"\n\n2,30.5,3,d\n", 4, NULL, &lg, &e);
	ok(st == WHISKER_OK, "a flow record reads");
	if (st)
		return;
	ok(lg.n == 3 && lg.ncols == 4, "3 samples of 4 specs (n = %zu)", lg.n);
	ok(lg.col[0][0] == 0 && lg.col[0][1] == 0.001 && lg.col[0][2] == 0.002,
	   "Time [ms] found by its alias and converted to s");
	ok(lg.col[1][2] == 30.5e-3, "U (mm/s) in m/s: %.17g", lg.col[1][2]);
	ok(lg.col[2][0] == 1.5 && lg.col[2][1] == -0.002, "Voltage[mV] in V");
	ok(lg.col[3] == NULL && lg.text[3] && !strcmp(lg.text[3][1], "b, c") &&
	   !strcmp(lg.text[3][2], "d"), "text column kept as text (quoted comma)");
	ok(lg.line[0] == 3 && lg.line[1] == 4 && lg.line[2] == 6, "file lines 3, 4, 6 (blank line 5)");
	ok(lg.header_line == 2, "header on line 2 (after a comment)");
	ok(lg.column[0] == 0 && lg.column[2] == 2 && !strcmp(lg.header[0], "Time") &&
	   !strcmp(lg.header[2], "Voltage"), "file columns and header names");
	ok(lg.skipped == 0 && strstr(lg.path, "x.csv") != NULL, "path, nothing skipped");
	/* a library error about sample 2, and one about the record */
	whisker_fail(&e, WHISKER_EDATA, NULL, 2, NULL, "sample two");
	is_err(whisker_log_locate(&lg, WHISKER_EDATA, &e), WHISKER_EDATA, &e,
	       "x.csv:4: sample two", "locate: sample 2 is on line 4");
	whisker_fail(&e, WHISKER_ENOSOLUTION, NULL, 0, NULL, "whole record");
	is_err(whisker_log_locate(&lg, WHISKER_ENOSOLUTION, &e), WHISKER_ENOSOLUTION, &e,
	       "x.csv:2: whole record", "locate: the record is placed at its header");
	whisker_fail(&e, WHISKER_EDATA, "other.csv", 7, NULL, "placed");
	whisker_log_locate(&lg, WHISKER_EDATA, &e);
	ok(!strcmp(e.file, "other.csv") && e.line == 7, "locate leaves a placed error alone");
	whisker_log_free(&lg);
	ok(lg.n == 0 && lg.col == NULL, "free zeroes the log");

	/* optional column absent, spec order independent of file order */
	st = rd("U,t\n1,0\n2,1\n", 4, NULL, &lg, &e);
	ok(st == WHISKER_OK && lg.n == 2 && lg.column[2] == -1 && lg.col[2] == NULL &&
	   lg.text[3] == NULL && lg.col[0][1] == 1 && lg.col[1][1] == 2,
	   "absent optional columns; columns by name in any order");
	whisker_log_free(&lg);

	/* overrides: a 1-based index and a name, replacing name and aliases */
	spec[1].override = "3";
	st = rd("t,U,speed\n0,1,7\n", 2, NULL, &lg, &e);
	ok(st == WHISKER_OK && lg.col[1][0] == 7, "override by index 3");
	whisker_log_free(&lg);
	spec[1].override = "speed [mm/s]";
	st = rd("t,U,speed [mm/s]\n0,1,7\n", 2, NULL, &lg, &e);
	ok(st == WHISKER_OK && lg.col[1][0] == 7e-3, "override by name, header unit converted");
	whisker_log_free(&lg);
	spec[1].override = "flow";
	is_err(rd("t,U\n0,1\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e, "x.csv:1: no column \"flow\"",
	       "override naming no column");
	spec[1].override = "5";
	is_err(rd("t,U\n0,1\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e, "column 5 out of range",
	       "override index out of range");
	base_spec();

	/* empty optional cells as NAN */
	spec[2].flags = WHISKER_LOG_EMPTY_NAN;
	st = rd("t,U,v\n0,1,\n1,2,5\n", 3, NULL, &lg, &e);
	ok(st == WHISKER_OK && isnan(lg.col[2][0]) && lg.col[2][1] == 5,
	   "WHISKER_LOG_EMPTY_NAN: an empty cell is NAN");
	whisker_log_free(&lg);
	is_err(rd("t,U,v\n0,,1\n", 3, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:2: column \"U\": empty cell", "without the flag an empty cell fails");
	base_spec();
}

static void bad_input(void)
{
	whisker_log lg;
	whisker_error e;
	whisker_log_opts o;

	base_spec();
	is_err(rd("t,speed\n0,1\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: no column \"U\"", "missing column");
	is_err(rd("x,U\n0,1\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: no column \"t\" (or \"time\")", "missing column with its alias");
	is_err(rd("t,U,Time\n0,1,0\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: ambiguous column: \"t\" and \"Time\"", "ambiguous: name and alias");
	is_err(rd("t[m],U\n0,1\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: column \"t\": expected a time (s), got a length (m)", "wrong unit dimension");
	is_err(rd("t,U[bogus]\n0,1\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "column \"U\": unknown unit \"bogus\"", "unknown unit");
	is_err(rd("", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: empty input (no header line)", "empty file");
	is_err(rd("# only\n# comments\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "empty input (no header line)", "comments only");
	is_err(rd("t,U\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: no data rows", "header only");
	is_err(rd("# c\nt,U\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:2: no data rows", "header only, on line 2");
	whisker_log_defaults(&o);
	o.allow_empty = 1;
	ok(rd("t,U\n", 2, &o, &lg, &e) == WHISKER_OK && lg.n == 0, "header only with allow_empty");
	whisker_log_free(&lg);
	is_err(rd("t,U\n0,nan\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:2: column \"U\": not a number: \"nan\"", "NaN");
	is_err(rd("t,U\n0,1\n1,inf\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:3: column \"U\": not a number: \"inf\"", "inf");
	is_err(rd("t,U\n0,1e999\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:2: column \"U\"", "overflow");
	is_err(rd("t,U\n0,1\n1,2,3\n", 2, NULL, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:3: expected 2 fields, found 3", "ragged row");
	is_err(whisker_log_read(put("x.csv", "t,U\n0,1\n"), spec, 2, NULL, &lg, &e), WHISKER_OK,
	       &e, "", "(control) a good file");
	whisker_log_free(&lg);
	whisker_error_clear(&e);
	is_err(whisker_log_read("/nonexistent/x.csv", spec, 2, NULL, &lg, &e), WHISKER_ENOINPUT,
	       &e, "cannot open /nonexistent/x.csv", "missing file");

	/* --skip-bad-rows: bad cells skip and count; ragged rows still fail */
	whisker_log_defaults(&o);
	o.skip_bad_rows = 1;
	ok(rd("t,U\n0,1\n1,nan\n2,\n3,4\n", 2, &o, &lg, &e) == WHISKER_OK && lg.n == 2 &&
	   lg.skipped == 2 && lg.line[1] == 5 && lg.col[1][1] == 4,
	   "skip_bad_rows: 2 rows skipped, lines kept (n = %zu, skipped %zu)", lg.n, lg.skipped);
	whisker_log_free(&lg);
	is_err(rd("t,U\n0,1\n1,2,3\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:3: expected 2 fields", "skip_bad_rows does not skip a ragged row");
	is_err(rd("t,U\n0,x\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:1: no data rows", "every row skipped: no data rows");
	o.skip_bad_rows = 0;

	/* time axis */
	o.time = 0;
	o.time_check = WHISKER_LOG_TIME_INCREASING;
	ok(rd("t[ms],U\n0,1\n1,1\n2.5,1\n", 2, &o, &lg, &e) == WHISKER_OK && lg.n == 3,
	   "increasing time passes");
	whisker_log_free(&lg);
	is_err(rd("t[ms],U\n0,1\n2,1\n1,1\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:4: column \"t\": time goes backwards: 0.001 s after 0.002 s on line 3",
	       "time not increasing");
	is_err(rd("t,U\n0,1\n0.5,1\n\n0.5,1\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:5: column \"t\": duplicate time 0.5 s (also on line 3)",
	       "duplicate timestamp");
	o.time_check = WHISKER_LOG_TIME_NONDECREASING;
	ok(rd("t,U\n0,1\n0.5,1\n0.5,1\n", 2, &o, &lg, &e) == WHISKER_OK && lg.n == 3,
	   "non-decreasing: a repeated timestamp passes");
	whisker_log_free(&lg);
	is_err(rd("t,U\n0,1\n0.5,1\n0.4,1\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:4: column \"t\": time goes backwards", "non-decreasing: backwards fails");
	is_err(rd("time,U\n0,1\nNaN,1\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:3: column \"time\": not a number: \"NaN\"", "NaN time");
	/* a skipped row is not a time sample; the time fault is not skipped */
	o.skip_bad_rows = 1;
	o.time_check = WHISKER_LOG_TIME_INCREASING;
	ok(rd("t,U\n0,1\n5,x\n1,1\n", 2, &o, &lg, &e) == WHISKER_OK && lg.n == 2 && lg.skipped == 1,
	   "a skipped row's time does not count");
	whisker_log_free(&lg);
	is_err(rd("t,U\n0,1\n1,1\n1,1\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:4: column \"t\": duplicate time", "skip_bad_rows does not skip a time fault");
	/* empty time cell even with EMPTY_NAN */
	spec[0].flags = WHISKER_LOG_EMPTY_NAN;
	o.skip_bad_rows = 0;
	is_err(rd("t,U\n0,1\n,1\n", 2, &o, &lg, &e), WHISKER_EDATA, &e,
	       "x.csv:3: column \"t\": empty cell", "the time column is never NAN");
	base_spec();
	/* a text time column cannot be checked */
	o.time = 3;
	is_err(rd("t,U,note\n0,1,a\n", 4, &o, &lg, &e), WHISKER_EINTERNAL, &e,
	       "not a numeric spec", "time on a text spec is a caller's bug");
}

/* ---- groups and parsed text -------------------------------------------- */

static whisker_status phase(const char *cell, double *v, whisker_error *err)
{
	if (!strcasecmp(cell, "load"))
		*v = 1;
	else if (!strcasecmp(cell, "unload"))
		*v = -1;
	else
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "expected load or unload: \"%s\"", cell);
	return WHISKER_OK;
}

static void groups(void)
{
	whisker_log lg;
	whisker_error e;
	whisker_log_opts o;
	whisker_log_group g[2] = { { "signal", 1, NULL, NULL }, { "reading", 0, NULL, NULL } };
	whisker_log_col c[6];
	const char *p;

	memset(c, 0, sizeof c);
	c[0].name = "t"; c[0].si_unit = "s"; c[0].required = 1;
	c[1].name = "theta"; c[1].si_unit = "rad"; c[1].group = 1;
	c[2].name = "x"; c[2].si_unit = "m"; c[2].group = 1;
	c[3].name = "v"; c[3].si_unit = "V"; c[3].group = 1; c[3].aliases = v_alias;
	c[4].name = "phase"; c[4].flags = WHISKER_LOG_TEXT; c[4].parse = phase;
	c[5].name = "load"; c[5].si_unit = "kg"; c[5].group = 2;
	whisker_log_defaults(&o);
	o.groups = g;
	o.ngroups = 2;

	p = put("g.csv", "t,x [mm],phase\n0,1,load\n1,2,UNLOAD\n");
	ok(whisker_log_read(p, c, 6, &o, &lg, &e) == WHISKER_OK && lg.column[2] == 1 &&
	   lg.col[1] == NULL && lg.col[2][1] == 2e-3 && lg.col[4][0] == 1 && lg.col[4][1] == -1 &&
	   !strcmp(lg.text[4][1], "UNLOAD"), "one signal of the group (x, in m); phase parsed");
	whisker_log_free(&lg);
	p = put("g.csv", "t,theta,Voltage\n0,1,2\n");
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EDATA, &e,
	       "g.csv:1: two signal columns (\"theta\" and \"Voltage\"): keep one", "two of a group");
	p = put("g.csv", "t,y\n0,1\n");
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EDATA, &e,
	       "g.csv:1: no signal column: expected theta, x or v", "none of a required group");
	g[0].many = "two signal columns (\"%s\" and \"%s\"): choose one";
	g[0].none = "no signal column: give one";
	p = put("g.csv", "t,theta,x\n0,1,2\n");
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EDATA, &e,
	       "g.csv:1: two signal columns (\"theta\" and \"x\"): choose one", "the caller's message");
	p = put("g.csv", "t\n0\n");
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EDATA, &e,
	       "g.csv:1: no signal column: give one", "the caller's none message");
	/* the optional group may be absent; parse errors are placed and skippable */
	p = put("g.csv", "t,v,phase\n0,1,load\n1,2,up\n2,3,\n");
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EDATA, &e,
	       "g.csv:3: column \"phase\": expected load or unload: \"up\"", "a parse error placed");
	o.skip_bad_rows = 1;
	ok(whisker_log_read(p, c, 6, &o, &lg, &e) == WHISKER_OK && lg.n == 1 && lg.skipped == 2,
	   "parse errors and empty text cells skip (skipped %zu)", lg.skipped);
	whisker_log_free(&lg);
	o.skip_bad_rows = 0;
	p = put("g.csv", "t,v,phase\n0,1,\n");
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EDATA, &e,
	       "g.csv:2: column \"phase\": empty cell", "empty parsed cell");
	c[5].group = 3;
	is_err(whisker_log_read(p, c, 6, &o, &lg, &e), WHISKER_EINTERNAL, &e,
	       "no group 3", "a group index beyond opts.groups");
}

/* ---- streaming --------------------------------------------------------- */

static long maxrss_kb(void)
{
	struct rusage ru;
	getrusage(RUSAGE_SELF, &ru);
	return ru.ru_maxrss;
}

/* The value of row i: exact in binary, so sums are exact too. */
#define ROWS 2000000L
static void writer(int fd)
{
	FILE *f = fdopen(fd, "w");
	long i;

	fputs("# voltage stream\ntime [ms],voltage [mV],note\n", f);
	for (i = 0; i < ROWS; i++)
		fprintf(f, "%ld,%.2f,r%ld\n", i, (double)(i % 1000 - 500) + 0.25, i % 10);
	fclose(f);
	_exit(0);
}

static void streaming(void)
{
	whisker_log_stream *s;
	whisker_error e;
	whisker_log_opts o;
	whisker_log_col c[3];
	double v[3], sum = 0, want = 0;
	long n = 0, rss0, rss1, badline = 0;
	int fds[2], got = 0;
	char path[64];
	pid_t pid;
	whisker_status st;

	memset(c, 0, sizeof c);
	c[0].name = "t"; c[0].aliases = t_alias; c[0].si_unit = "s"; c[0].required = 1;
	c[1].name = "v"; c[1].aliases = v_alias; c[1].si_unit = "V"; c[1].required = 1;
	c[2].name = "note"; c[2].flags = WHISKER_LOG_TEXT;
	whisker_log_defaults(&o);
	o.time = 0;
	o.time_check = WHISKER_LOG_TIME_INCREASING;

	/* a small one first: values, text, lines, info */
	st = whisker_log_open(&s, put("s.csv", "t,v,note\n0,1,a\n1,2,b\n"), c, 3, &o, &e);
	ok(st == WHISKER_OK, "stream opens");
	if (st)
		return;
	ok(whisker_log_info(s)->header_line == 1 && whisker_log_info(s)->column[2] == 2,
	   "stream info: header line and columns");
	st = whisker_log_next(s, &got, v, &e);
	ok(!st && got && v[0] == 0 && v[1] == 1 && isnan(v[2]) && !strcmp(whisker_log_text(s, 2), "a") &&
	   whisker_log_line(s) == 2, "first row: values, text, line 2");
	st = whisker_log_next(s, &got, v, &e);
	ok(!st && got && v[0] == 1 && whisker_log_line(s) == 3, "second row");
	st = whisker_log_next(s, &got, v, &e);
	ok(!st && !got && whisker_log_info(s)->n == 2, "end after 2 rows");
	st = whisker_log_next(s, &got, v, &e);
	ok(!st && !got, "next after the end stays at the end");
	whisker_log_close(s);
	st = whisker_log_open(&s, put("s.csv", "t,v\n"), c, 2, &o, &e);
	ok(st == WHISKER_OK, "header-only stream opens");
	if (!st) {
		is_err(whisker_log_next(s, &got, v, &e), WHISKER_EDATA, &e, "s.csv:1: no data rows",
		       "header-only stream: no data rows at the end");
		whisker_log_close(s);
	}
	st = whisker_log_open(&s, put("s.csv", "t,v\n0,1\n0,2\n"), c, 2, &o, &e);
	if (!st) {
		whisker_log_next(s, &got, v, &e);
		is_err(whisker_log_next(s, &got, v, &e), WHISKER_EDATA, &e,
		       "s.csv:3: column \"t\": duplicate time 0 s (also on line 2)",
		       "stream: duplicate timestamp");
		whisker_log_close(s);
	}
	whisker_error_clear(&e);
	is_err(whisker_log_open(&s, put("s.csv", "t,theta\n0,1\n"), c, 2, &o, &e), WHISKER_EDATA,
	       &e, "s.csv:1: no column \"v\" (or \"voltage\")", "stream: missing column at open");

	/* a long record through a pipe: memory stays flat */
	if (pipe(fds) != 0) {
		ok(0, "pipe");
		return;
	}
	pid = fork();
	if (pid == 0) {
		close(fds[0]);
		writer(fds[1]);
	}
	close(fds[1]);
	snprintf(path, sizeof path, "/dev/fd/%d", fds[0]);
	rss0 = maxrss_kb();
	st = whisker_log_open(&s, path, c, 3, &o, &e);
	ok(st == WHISKER_OK, "stream on a pipe opens");
	while (!st) {
		st = whisker_log_next(s, &got, v, &e);
		if (st || !got)
			break;
		if (v[0] != n * 1e-3 || v[1] != ((double)(n % 1000 - 500) + 0.25) * 1e-3 ||
		    whisker_log_line(s) != n + 3 || whisker_log_text(s, 2)[1] != '0' + n % 10) {
			if (!badline)
				badline = whisker_log_line(s);
		}
		sum += v[1];
		n++;
	}
	whisker_log_close(s);
	close(fds[0]);
	waitpid(pid, NULL, 0);
	rss1 = maxrss_kb();
	for (long i = 0; i < ROWS; i++)
		want += ((double)(i % 1000 - 500) + 0.25) * 1e-3;
	ok(st == WHISKER_OK && n == ROWS, "%ld rows streamed (status %d)", n, st);
	ok(badline == 0, "every row's time, voltage, text and line as written (first bad line %ld)",
	   badline);
	ok(sum == want, "sum of the voltages as computed from the generator");
	ok(rss1 - rss0 < 4096, "flat memory: max RSS grew %ld kB (from %ld kB) over %ld rows "
	   "(~40 MB of text)", rss1 - rss0, rss0, ROWS);
	{
		/* control: the measure sees 16 MB kept */
		size_t big = 16u << 20;
		char *volatile q = malloc(big);
		if (q) {
			for (size_t i = 0; i < big; i += 4096)
				q[i] = 1;
			ok(maxrss_kb() - rss1 > 12000 && q[big / 2 & ~(size_t)4095] == 1,
			   "control: 16 MB held shows in max RSS (+%ld kB)", maxrss_kb() - rss1);
			free(q);
		}
	}
}

int main(void)
{
	if (!mkdtemp(tmpdir)) {
		printf("Bail out! mkdtemp\n");
		return 1;
	}
	basics();
	bad_input();
	groups();
	streaming();
	{
		char cmd[600];
		snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
		if (system(cmd) != 0)
			printf("# could not remove %s\n", tmpdir);
	}
	return tap_done();
}
