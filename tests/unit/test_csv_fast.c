/* test_csv_fast.c - the CSV reader's two paths give the same cells.
 *
 * Plain lines are split in the block (fast path), quoted and odd ones go
 * through libcsv.  Random files mix both, with blanks and tabs around
 * cells, empty cells, commas and doubled quotes inside quotes, CRLF, blank
 * and comment lines, a last line without a newline, and lines across the
 * reader's 256 KiB blocks.  The reference is the generator's own list of
 * cells (trimmed as documented), not either path. */
#include "whisker.h"
#include "tap.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static uint64_t rs = UINT64_C(0x853c49e6748fea9b);

static uint64_t rnd(void)
{
	uint64_t z = (rs += UINT64_C(0x9e3779b97f4a7c15));
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

#define NCOL 4
#define MAXROWS 60000

typedef struct {
	char cell[NCOL][40];
	long line;
} row;

static row *want;

/* A random cell's content (no leading or trailing blank). */
static void content(char *c, int quoted)
{
	static const char plain[] = "0123456789.-eE+abcxyz";
	static const char inq[] = "0123456789, \"ab";
	int n = (int)(rnd() % 12), k = 0;

	for (int i = 0; i < n; i++) {
		char ch = quoted ? inq[rnd() % (sizeof inq - 1)] : plain[rnd() % (sizeof plain - 1)];
		if ((i == 0 || i == n - 1) && ch == ' ')
			ch = 'q';
		c[k++] = ch;
	}
	c[k] = '\0';
}

static void blanks(FILE *f)
{
	static const char *const b[] = { "", "", "", " ", "\t", "  \t" };
	fputs(b[rnd() % 6], f);
}

/* Write a file; returns the number of data rows. */
static long write_file(const char *path, long nrows, int last_nl, int crlf_all)
{
	FILE *f = fopen(path, "wb");
	long line = 1, r;

	if (!f)
		return -1;
	fputs("a,b,c,d\n", f);
	line++;
	for (r = 0; r < nrows; r++) {
		int crlf = crlf_all || (rnd() % 8 == 0);
		if (rnd() % 50 == 0) {
			fputs(rnd() & 1 ? "# a comment, with \"quotes\"\n" : "  \t\n", f);
			line++;
		}
		want[r].line = line;
		for (int j = 0; j < NCOL; j++) {
			int q = rnd() % 6 == 0;
			content(want[r].cell[j], q);
			if (j)
				fputc(',', f);
			blanks(f);
			if (q) {
				fputc('"', f);
				for (const char *p = want[r].cell[j]; *p; p++) {
					if (*p == '"')
						fputc('"', f);
					fputc(*p, f);
				}
				fputc('"', f);
			} else {
				fputs(want[r].cell[j], f);
			}
			blanks(f);
		}
		if (r + 1 < nrows || last_nl)
			fputs(crlf ? "\r\n" : "\n", f);
		line++;
	}
	fclose(f);
	return nrows;
}

static void compare(const char *path, long nrows, const char *what)
{
	whisker_csv *c;
	whisker_error e;
	long r = 0, bad = 0;
	int got;
	whisker_status st = whisker_csv_open(&c, path, &e);

	if (st) {
		ok(0, "%s: open: %s", what, e.msg);
		return;
	}
	while ((st = whisker_csv_next(c, &got, &e)) == WHISKER_OK && got) {
		int same = r < nrows && whisker_csv_nfields(c) == NCOL &&
		           whisker_csv_line(c) == want[r].line;
		for (int j = 0; same && j < NCOL; j++)
			same = !strcmp(whisker_csv_field(c, (size_t)j), want[r].cell[j]) &&
			       whisker_csv_field_len(c, (size_t)j) == strlen(want[r].cell[j]);
		if (!same && bad++ < 3)
			printf("# row %ld (line %ld, want %ld): \"%s\",\"%s\",\"%s\",\"%s\"\n", r,
			       whisker_csv_line(c), r < nrows ? want[r].line : -1,
			       whisker_csv_field(c, 0), whisker_csv_field(c, 1),
			       whisker_csv_field(c, 2), whisker_csv_field(c, 3));
		r++;
	}
	ok(st == WHISKER_OK && r == nrows && bad == 0, "%s: %ld rows, cells and lines as "
	   "written (%ld differ, status %d)", what, r, bad, st);
	whisker_csv_close(c);
}

int main(void)
{
	char dir[] = "/tmp/test_csv_fast.XXXXXX", path[600];

	want = malloc(MAXROWS * sizeof *want);
	if (!want || !mkdtemp(dir)) {
		printf("Bail out! setup\n");
		return 1;
	}
	snprintf(path, sizeof path, "%s/f.csv", dir);
	/* ~40 bytes a row: 60000 rows span ten blocks */
	compare(path, write_file(path, MAXROWS, 1, 0), "mixed rows, LF and some CRLF");
	compare(path, write_file(path, MAXROWS, 0, 0), "the last line without a newline");
	compare(path, write_file(path, 20000, 1, 1), "CRLF throughout");
	compare(path, write_file(path, 1, 0, 0), "one row, no newline");
	for (int k = 0; k < 20; k++) {
		char what[64];
		long n = 1 + (long)(rnd() % 3000);
		snprintf(what, sizeof what, "random file %d (%ld rows)", k + 1, n);
		compare(path, write_file(path, n, (int)(rnd() & 1), 0), what);
	}
	unlink(path);
	rmdir(dir);
	free(want);
	return tap_done();
}
