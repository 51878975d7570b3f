/* test_csv.c - the streamed CSV reader: header and unit splitting, comments,
 * CRLF, BOM, quoted fields, column choice, strict numbers, and every file in
 * tests/bad/ (listed in tests/bad/README) failing with its message. */
#include "whisker.h"
#include "tap.h"

#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const char *top(void)
{
	const char *t = getenv("WHISKER_TOP");
	return t && *t ? t : ".";
}

static char tmpdir[] = "/tmp/test_csv.XXXXXX";

/* Write n bytes to a fresh file in tmpdir; returns its path (static). */
static const char *put(const char *name, const char *data, size_t n)
{
	static char path[4][512];
	static int k;
	char *p = path[k++ % 4];
	FILE *f;

	snprintf(p, 512, "%s/%s", tmpdir, name);
	f = fopen(p, "wb");
	if (!f || fwrite(data, 1, n, f) != n || fclose(f) != 0) {
		printf("Bail out! cannot write %s\n", p);
		exit(1);
	}
	return p;
}
#define PUTS(name, text) put(name, text, sizeof(text) - 1)

static void fmt(const whisker_error *e, char *buf, size_t size)
{
	whisker_error_format(e, buf, size);
}

/* Status st and formatted message containing sub. */
static int is_err(whisker_status got, whisker_status st,
                  const whisker_error *e, const char *sub, const char *what)
{
	char m[1200];
	int c;

	fmt(e, m, sizeof m);
	c = got == st && strstr(m, sub) != NULL;
	ok(c, "%s: %s", what, m);
	if (!c)
		printf("# want status %d and '%s', got status %d\n", st, sub, got);
	return c;
}

static whisker_csv *open_ok(const char *path, const char *what)
{
	whisker_csv *c = NULL;
	whisker_error e;
	whisker_status st = whisker_csv_open(&c, path, &e);
	char m[1200];

	fmt(&e, m, sizeof m);
	ok(st == WHISKER_OK, "open %s%s%s", what, st ? ": " : "", st ? m : "");
	return c;
}

static double num(whisker_csv *c, size_t col)
{
	double v = NAN;
	whisker_error e;

	if (whisker_csv_number(c, col, &v, &e) != WHISKER_OK)
		return NAN;
	return v;
}

static void test_bom_crlf(void)
{
	char path[600];
	whisker_csv *c;
	whisker_error e;
	int got;

	snprintf(path, sizeof path, "%s/tests/data/bom-crlf-good.csv", top());
	c = open_ok(path, "bom-crlf-good.csv");
	if (!c)
		return;
	ok(whisker_csv_ncols(c) == 3, "3 columns");
	ok(strcmp(whisker_csv_colname(c, 0), "t") == 0 &&
	   strcmp(whisker_csv_colunit(c, 0), "s") == 0 &&
	   strcmp(whisker_csv_colraw(c, 0), "t [s]") == 0,
	   "\"t [s]\" -> t, s (BOM stripped, spaces trimmed)");
	ok(strcmp(whisker_csv_colname(c, 1), "theta") == 0 &&
	   strcmp(whisker_csv_colunit(c, 1), "deg") == 0,
	   "\"theta (deg)\" quoted -> theta, deg");
	ok(strcmp(whisker_csv_colname(c, 2), "v") == 0 &&
	   strcmp(whisker_csv_colunit(c, 2), "mV") == 0, "v[mV] -> v, mV");
	ok(whisker_csv_set_unit(c, 0, "s", &e) == WHISKER_OK &&
	   whisker_csv_set_unit(c, 1, "rad", &e) == WHISKER_OK &&
	   whisker_csv_set_unit(c, 2, "V", &e) == WHISKER_OK, "units set");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 5, "first row at line 5 (line %ld)",
	   whisker_csv_line(c));
	is_rel(num(c, 2), 1.0, 1e-15, "1000 mV");
	ok(strcmp(whisker_csv_field(c, 1), "0") == 0 &&
	   whisker_csv_field_len(c, 1) == 1, "field \" 0 \" trimmed");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 6, "second row at line 6");
	is_rel(num(c, 1), M_PI / 2, 1e-15, "\"90\" deg");
	is_rel(num(c, 2), 2.0, 1e-15, "\" 2000 \" mV");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 8, "blank line skipped: third row at line 8");
	is_rel(num(c, 1), -M_PI, 1e-15, "-180 deg");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && !got, "end of input");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && !got,
	   "end of input again");
	whisker_csv_close(c);
}

static void test_quoted(void)
{
	char path[600];
	whisker_csv *c;
	whisker_error e;
	int got;
	long col;

	snprintf(path, sizeof path, "%s/tests/data/quoted-good.csv", top());
	c = open_ok(path, "quoted-good.csv");
	if (!c)
		return;
	ok(whisker_csv_ncols(c) == 4 &&
	   strcmp(whisker_csv_colname(c, 1), "note, with comma") == 0,
	   "quoted header cell with a comma");
	ok(whisker_csv_find(c, "u", NULL, 1, &col, &e) == WHISKER_OK && col == 2 &&
	   whisker_csv_set_unit(c, 2, "m/s", &e) == WHISKER_OK,
	   "U (cm/s) found as \"u\"");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 2 &&
	   strcmp(whisker_csv_field(c, 1), "two\nline note") == 0,
	   "row 1 at line 2 with a newline in a quoted field");
	is_rel(num(c, 2), 0.5, 1e-15, "50 cm/s");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 4 &&
	   strcmp(whisker_csv_field(c, 1), "say \"hi\"") == 0,
	   "row 2 at line 4, doubled quotes");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 6 &&
	   strcmp(whisker_csv_field(c, 1), "a\n\nb") == 0,
	   "comment skipped; row 3 at line 6 keeps a blank line inside quotes");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 9, "row 4 at line 9 (no final newline)");
	is_rel(num(c, 3), 1.6, 0, "last cell");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && !got, "end");
	whisker_csv_close(c);
}

static void test_find(void)
{
	static const char *const t_al[] = { "time", NULL };
	static const char *const load_al[] = { "mass", "weight", NULL };
	whisker_csv *c;
	whisker_error e;
	long col;
	whisker_status st;

	c = open_ok(PUTS("find.csv", "Time (ms),Voltage [V],x,x,\n1,2,3,4,\n"),
	            "find.csv");
	if (!c)
		return;
	ok(whisker_csv_find(c, "t", t_al, 1, &col, &e) == WHISKER_OK && col == 0,
	   "\"t\" finds Time by alias");
	ok(whisker_csv_find(c, "VOLTAGE", NULL, 1, &col, &e) == WHISKER_OK &&
	   col == 1, "case-insensitive name");
	ok(whisker_csv_find(c, "voltage [mV]", NULL, 1, &col, &e) == WHISKER_OK &&
	   col == 1, "a spec with a unit is matched by name");
	ok(whisker_csv_find(c, "2", NULL, 1, &col, &e) == WHISKER_OK && col == 1,
	   "1-based index");
	st = whisker_csv_find(c, "6", NULL, 1, &col, &e);
	is_err(st, WHISKER_EDATA, &e, "find.csv:1: column 6 out of range (the "
	       "file has 5 columns)", "index out of range");
	st = whisker_csv_find(c, "0", NULL, 1, &col, &e);
	ok(st == WHISKER_EDATA && col == -1, "index 0 rejected");
	st = whisker_csv_find(c, "load", load_al, 1, &col, &e);
	is_err(st, WHISKER_EDATA, &e, "find.csv:1: no column \"load\" (or "
	       "\"mass\", \"weight\")", "required and missing");
	ok(whisker_csv_find(c, "load", load_al, 0, &col, &e) == WHISKER_OK &&
	   col == -1, "optional and missing: -1");
	st = whisker_csv_find(c, "x", NULL, 1, &col, &e);
	is_err(st, WHISKER_EDATA, &e, "ambiguous column: \"x\" and \"x\" "
	       "(columns 3 and 4)", "duplicate names used");
	whisker_csv_close(c);

	c = open_ok(PUTS("amb.csv", "t,Time,v\n1,2,3\n"), "amb.csv");
	if (!c)
		return;
	st = whisker_csv_find(c, "t", t_al, 1, &col, &e);
	is_err(st, WHISKER_EDATA, &e, "amb.csv:1: ambiguous column: \"t\" and "
	       "\"Time\"", "name and alias both present");
	ok(whisker_csv_find(c, "t", NULL, 1, &col, &e) == WHISKER_OK && col == 0,
	   "without aliases (column named explicitly) t is t");
	whisker_csv_close(c);
}

static void test_units_in_header(void)
{
	whisker_csv *c;
	whisker_error e;
	int got;
	whisker_status st;

	c = open_ok(PUTS("scale.csv", "angle (deg),load[g],note[-]\n90,500,x\n"),
	            "scale.csv");
	if (!c)
		return;
	ok(whisker_csv_colunit(c, 2)[0] == '\0', "[-] means no unit");
	ok(whisker_csv_set_unit(c, 0, "rad", &e) == WHISKER_OK &&
	   whisker_csv_set_unit(c, 1, "kg", &e) == WHISKER_OK, "units set");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got, "row");
	is_rel(num(c, 0), M_PI / 2, 1e-15, "angle (deg) 90 -> rad");
	is_rel(num(c, 1), 0.5, 1e-15, "load[g] 500 -> kg");
	st = whisker_csv_set_unit(c, 1, "N", &e);
	is_err(st, WHISKER_EDATA, &e, "scale.csv:1: column \"load\": expected a "
	       "force (N), got a mass (g)", "wrong dimension names the column");
	whisker_csv_close(c);
}

static void test_numbers(void)
{
	whisker_csv *c;
	whisker_error e;
	int got;
	double v;
	whisker_status st;
	char longcell[200], data[400];

	memset(longcell, 'x', 100);
	longcell[100] = '\0';
	snprintf(data, sizeof data, "v,load\n1,\"12,5g\"\n ,nan\nInf,1e999\n"
	         "0x1A,%s\n1.5,2\n", longcell);
	c = open_ok(put("num.csv", data, strlen(data)), "num.csv");
	if (!c)
		return;
	whisker_csv_next(c, &got, &e);
	st = whisker_csv_number(c, 1, &v, &e);
	is_err(st, WHISKER_EDATA, &e,
	       "num.csv:2: column \"load\": not a number: \"12,5g\"", "12,5g");
	ok(strcmp(e.column, "load") == 0 && e.line == 2 &&
	   strstr(e.file, "num.csv") != NULL, "error record has file, line, column");
	whisker_csv_next(c, &got, &e);
	st = whisker_csv_number(c, 0, &v, &e);
	is_err(st, WHISKER_EDATA, &e, "num.csv:3: column \"v\": empty cell",
	       "empty cell");
	st = whisker_csv_number(c, 1, &v, &e);
	is_err(st, WHISKER_EDATA, &e, "column \"load\": not a number: \"nan\"",
	       "nan");
	whisker_csv_next(c, &got, &e);
	st = whisker_csv_number(c, 0, &v, &e);
	is_err(st, WHISKER_EDATA, &e, "not a number: \"Inf\"", "Inf");
	st = whisker_csv_number(c, 1, &v, &e);
	is_err(st, WHISKER_EDATA, &e, "num.csv:4: column \"load\": number out of range: "
	       "\"1e999\"", "overflow: out of range, as for an option");
	whisker_csv_next(c, &got, &e);
	st = whisker_csv_number(c, 0, &v, &e);
	is_err(st, WHISKER_EDATA, &e, "not a number: \"0x1A\"", "hex");
	st = whisker_csv_number(c, 1, &v, &e);
	is_err(st, WHISKER_EDATA, &e, "not a number: \"xxxxxxxxxxxxxxxxxxxxxxxxx"
	       "xxxxxxxxxxxxxxx...\"", "long cell clipped to 40 bytes");
	whisker_csv_next(c, &got, &e);
	ok(whisker_csv_number(c, 0, &v, &e) == WHISKER_OK && v == 1.5,
	   "good number after bad ones");
	whisker_csv_close(c);
}

static void test_rows(void)
{
	whisker_csv *c;
	whisker_error e;
	int got;
	whisker_status st;

	/* A ragged row is an error, but the next row can still be read. */
	c = open_ok(PUTS("rag.csv", "a,b\n1,2\n3\n4,5\n"), "rag.csv");
	if (!c)
		return;
	whisker_csv_next(c, &got, &e);
	st = whisker_csv_next(c, &got, &e);
	is_err(st, WHISKER_EDATA, &e, "rag.csv:3: expected 2 fields, found 1",
	       "ragged row");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 4 && num(c, 1) == 5,
	   "row after a ragged one is read");
	whisker_csv_close(c);

	/* Classic Mac line ends. */
	c = open_ok(PUTS("cr.csv", "a,b\r1,2\r\r3,4\r"), "cr.csv");
	if (!c)
		return;
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 2 && num(c, 1) == 2, "CR-only: row at line 2");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
	   whisker_csv_line(c) == 4 && num(c, 0) == 3, "CR-only: row at line 4");
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && !got, "CR-only: end");
	whisker_csv_close(c);

	/* Empty header cells (spreadsheet trailing commas) are fine. */
	c = open_ok(PUTS("trail.csv", "t,,v,\n1,,2,\n"), "trail.csv");
	if (!c)
		return;
	ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got && num(c, 2) == 2,
	   "trailing comma columns");
	whisker_csv_close(c);
}

/* Many rows across block boundaries: every line number and value right. */
static void test_blocks(void)
{
	size_t cap = 4u << 20, n = 0;
	char *data = malloc(cap);
	long i, line = 1, bad = 0, rows = 0;
	whisker_csv *c;
	whisker_error e;
	int got;
	long *want = malloc(60000 * sizeof *want);

	n += (size_t)sprintf(data + n, "\xEF\xBB\xBFi,\"twice i\",note\r\n");
	line++;
	for (i = 0; i < 60000; i++) {
		if (i % 97 == 0) {
			n += (size_t)sprintf(data + n, "# comment %ld\r\n\r\n", i);
			line += 2;
		}
		want[i] = line;
		if (i % 101 == 0) {
			n += (size_t)sprintf(data + n, "%ld,\"%ld\",\"a\nb\"\r\n", i, 2 * i);
			line += 2;
		} else {
			n += (size_t)sprintf(data + n, "%ld , %ld ,x\r\n", i, 2 * i);
			line++;
		}
	}
	c = open_ok(put("blocks.csv", data, n), "blocks.csv (4 MB limit, ~1 MB)");
	free(data);
	if (!c) {
		free(want);
		return;
	}
	while (whisker_csv_next(c, &got, &e) == WHISKER_OK && got) {
		if (rows < 60000 && (whisker_csv_line(c) != want[rows] ||
		                     num(c, 0) != rows || num(c, 1) != 2 * rows)) {
			if (bad++ < 3)
				printf("# row %ld: line %ld want %ld\n", rows,
				       whisker_csv_line(c), want[rows]);
		}
		rows++;
	}
	ok(rows == 60000 && bad == 0, "60000 rows over several blocks, lines "
	   "and values right (%ld rows, %ld wrong)", rows, bad);
	whisker_csv_close(c);
	free(want);
}

static void test_open_errors(void)
{
	whisker_csv *c = NULL;
	whisker_error e;
	whisker_status st;
	int fd, saved, got;

	st = whisker_csv_open(&c, "/nonexistent/x.csv", &e);
	is_err(st, WHISKER_ENOINPUT, &e, "cannot open /nonexistent/x.csv: No such "
	       "file or directory", "missing file");
	ok(c == NULL, "no reader on failure");
	st = whisker_csv_open(&c, tmpdir, &e);
	is_err(st, WHISKER_ENOINPUT, &e, "Is a directory", "directory");

	/* Standard input is named <stdin>. */
	fd = open(PUTS("in.csv", "a\n1\nx\n"), O_RDONLY);
	saved = dup(0);
	dup2(fd, 0);
	close(fd);
	c = open_ok("-", "standard input");
	if (c) {
		ok(strcmp(whisker_csv_path(c), "<stdin>") == 0, "path <stdin>");
		whisker_csv_next(c, &got, &e);
		whisker_csv_next(c, &got, &e);
		st = whisker_csv_number(c, 0, &(double){0}, &e);
		is_err(st, WHISKER_EDATA, &e, "<stdin>:3: column \"a\": not a number: "
		       "\"x\"", "stdin in messages");
		whisker_csv_close(c);
	}
	dup2(saved, 0);
	close(saved);

	/* An open quote that never closes in a big file stops at the limit. */
	{
		size_t n = 3u << 20, k;
		char *d = malloc(n);
		memcpy(d, "a,b\n1,2\n3,\"", 11);
		for (k = 11; k < n; k++)
			d[k] = (k % 50) ? '5' : '\n';
		c = open_ok(put("openquote.csv", d, n), "openquote.csv");
		free(d);
		if (c) {
			whisker_csv_next(c, &got, &e);
			st = whisker_csv_next(c, &got, &e);
			is_err(st, WHISKER_EDATA, &e, "openquote.csv:3: unterminated "
			       "quoted field (row longer than 1048576 bytes)",
			       "open quote in a 3 MB file");
			st = whisker_csv_next(c, &got, &e);
			ok(st == WHISKER_EDATA && !got, "the error sticks");
			whisker_csv_close(c);
		}
	}
}

/* Input trickling in one byte at a time through a pipe: a BOM, a CR and a
 * CRLF split over reads. */
static void test_trickle(void)
{
	static const char data[] = "\xEF\xBB\xBF" "a,b\r\n1,\"x\r\ny\"\r\n# c\r\n"
	                           "2,3\r4,5\r";
	int fds[2], saved, got;
	pid_t pid;
	whisker_csv *c;
	whisker_error e;

	if (pipe(fds) != 0)
		return;
	fflush(stdout);
	pid = fork();
	if (pid == 0) {
		size_t i;
		close(fds[0]);
		for (i = 0; i + 1 < sizeof data; i++) {
			if (write(fds[1], data + i, 1) != 1)
				_exit(1);
			usleep(500);
		}
		_exit(0);
	}
	close(fds[1]);
	saved = dup(0);
	dup2(fds[0], 0);
	close(fds[0]);
	c = open_ok(NULL, "a pipe fed byte by byte");
	if (c) {
		ok(strcmp(whisker_csv_colname(c, 0), "a") == 0, "BOM split over reads");
		ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
		   whisker_csv_line(c) == 2 &&
		   strcmp(whisker_csv_field(c, 1), "x\r\ny") == 0,
		   "CRLF inside quotes kept, row at line 2");
		ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
		   whisker_csv_line(c) == 5 && num(c, 1) == 3, "row at line 5");
		ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && got &&
		   whisker_csv_line(c) == 6 && num(c, 1) == 5,
		   "lone CR ends a line, row at line 6");
		ok(whisker_csv_next(c, &got, &e) == WHISKER_OK && !got, "end");
		whisker_csv_close(c);
	}
	dup2(saved, 0);
	close(saved);
	waitpid(pid, NULL, 0);
}

/* What a program reading a scale log does: angle in rad, load in kg. */
static whisker_status read_scale_log(const char *path, whisker_error *e)
{
	static const char *const load_al[] = { "mass", "weight", NULL };
	whisker_csv *c;
	whisker_status st;
	long ca, cl;
	int got;
	double v;
	long rows = 0;

	if ((st = whisker_csv_open(&c, path, e)) != WHISKER_OK)
		return st;
	if ((st = whisker_csv_find(c, "angle", NULL, 1, &ca, e)) ||
	    (st = whisker_csv_find(c, "load", load_al, 1, &cl, e)) ||
	    (st = whisker_csv_set_unit(c, (size_t)ca, "rad", e)) ||
	    (st = whisker_csv_set_unit(c, (size_t)cl, "kg", e)))
		goto out;
	while ((st = whisker_csv_next(c, &got, e)) == WHISKER_OK && got) {
		if ((st = whisker_csv_number(c, (size_t)ca, &v, e)) ||
		    (st = whisker_csv_number(c, (size_t)cl, &v, e)))
			goto out;
		rows++;
	}
	if (st == WHISKER_OK && rows == 0) /* the program's check */
		st = whisker_fail(e, WHISKER_EDATA, whisker_csv_path(c), 0, NULL,
		                  "no data rows");
out:
	whisker_csv_close(c);
	return st;
}

static void test_bad_dir(void)
{
	char readme[600], line[1024];
	FILE *f;
	int files = 0;

	snprintf(readme, sizeof readme, "%s/tests/bad/README", top());
	f = fopen(readme, "r");
	if (!ok(f != NULL, "tests/bad/README readable"))
		return;
	while (fgets(line, sizeof line, f)) {
		char *file, *stat, *sub, path[1200];
		whisker_error e;
		whisker_status st;
		size_t n = strlen(line);

		if (line[0] == '#' || line[0] == '\n')
			continue;
		if (n && line[n - 1] == '\n')
			line[--n] = '\0';
		file = strtok(line, "\t");
		stat = strtok(NULL, "\t");
		sub = strtok(NULL, "");
		if (!file || !stat || !sub) {
			ok(0, "README line well formed");
			continue;
		}
		snprintf(path, sizeof path, "%s/tests/bad/%s", top(), file);
		if (access(path, R_OK) != 0) {
			/* generated files: tests/bad/make-NAME.sh OUT */
			char gen[4096], base[256];
			snprintf(base, sizeof base, "%.*s", (int)(strlen(file) - 4), file);
			snprintf(path, sizeof path, "%s/%s", tmpdir, file);
			snprintf(gen, sizeof gen, "sh '%s/tests/bad/make-%s.sh' '%s'",
			         top(), base, path);
			if (system(gen) != 0) {
				ok(0, "%s: generate with make-%s.sh", file, base);
				continue;
			}
		}
		st = read_scale_log(path, &e);
		{
			char m[1200];
			fmt(&e, m, sizeof m);
			ok(st != WHISKER_OK && whisker_exit_code(st) == atoi(stat) &&
			   strstr(m, sub) != NULL && (e.line > 0 ||
			                              strcmp(sub, "no data rows") == 0),
			   "bad/%s: exit %d: %s", file, whisker_exit_code(st), m);
		}
		files++;
	}
	fclose(f);
	ok(files >= 14, "%d bad files checked", files);
}

int main(void)
{
	char cmd[600];

	if (!mkdtemp(tmpdir)) {
		printf("Bail out! mkdtemp\n");
		return 1;
	}
	test_bom_crlf();
	test_quoted();
	test_find();
	test_units_in_header();
	test_numbers();
	test_rows();
	test_blocks();
	test_open_errors();
	test_trickle();
	test_bad_dir();
	whisker_units_free();
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", tmpdir);
	return tap_done();
}
