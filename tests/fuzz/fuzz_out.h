/* fuzz_out.h - shared by the harnesses: fuzz_temp_input and fuzz_put
 * write a fuzzed input to a file for the code under test, and (for the
 * harnesses that run a program end to end) fuzz_check_csv checks that
 * its CSV output after exit 0 holds no non-finite number (the writers
 * print an empty cell for one).  Every unquoted field but the
 * first of a row (a file or module name, which may be any text) is
 * checked against the spellings of nan and inf. */
#ifndef WHISKER_FUZZ_OUT_H
#define WHISKER_FUZZ_OUT_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* the n bytes at p into a new temporary file made from the template
 * path ("/tmp/whisker-fuzz-XXXXXX"); 0, or -1 with no file left */
static inline int fuzz_temp_input(char *path, const uint8_t *p, size_t n)
{
	int fd = mkstemp(path);

	if (fd < 0)
		return -1;
	if (write(fd, p, n) != (ssize_t)n) {
		close(fd);
		unlink(path);
		return -1;
	}
	return close(fd) ? (unlink(path), -1) : 0;
}

/* the n bytes at p into dir/name, its path into path; 0 or -1 */
static inline int fuzz_put(const char *dir, const char *name, const uint8_t *p, size_t n,
                    char *path, size_t size)
{
	FILE *f;
	snprintf(path, size, "%s/%s", dir, name);
	if (!(f = fopen(path, "wb")))
		return -1;
	if (n && fwrite(p, 1, n, f) != n) {
		fclose(f);
		return -1;
	}
	return fclose(f) ? -1 : 0;
}

static inline int fuzz_nonfinite_text(const char *s, size_t n)
{
	static const char *const bad[] = { "nan", "-nan", "+nan", "inf", "-inf", "+inf",
	                                   "infinity", "-infinity", "+infinity" };
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
		if (strlen(bad[i]) == n && !strncasecmp(s, bad[i], n))
			return 1;
	return 0;
}

/* abort() when the CSV file at path (or a missing one) shows nan or inf */
static inline void fuzz_check_csv(const char *path)
{
	static char buf[1 << 20];
	FILE *f = fopen(path, "rb");
	size_t n, i = 0, col = 0;
	if (!f)
		abort(); /* exit 0 wrote its output */
	n = fread(buf, 1, sizeof buf, f);
	fclose(f);
	while (i < n) {
		size_t start = i;
		if (buf[i] == '"') { /* quoted: text */
			for (i++; i < n && !(buf[i] == '"' && (i + 1 >= n || buf[i + 1] != '"')); i++)
				if (buf[i] == '"')
					i++;
			i++;
		} else {
			while (i < n && buf[i] != ',' && buf[i] != '\n')
				i++;
			if (col > 0 && fuzz_nonfinite_text(buf + start, i - start))
				abort(); /* a non-finite number printed */
		}
		col = i < n && buf[i] == '\n' ? 0 : col + 1;
		i++;
	}
}

/* The end of an end-to-end run of a program's main path: abort() on an
 * exit status whisker(7) does not document (70 is an internal error),
 * when a successful run's output shows nan or inf (check_csv), or when a
 * failed run left its output file behind. */
static inline void fuzz_check_run(int rc, const char *out, int check_csv)
{
	if (rc != 0 && rc != 1 && rc != 64 && rc != 65 && rc != 66 && rc != 74)
		abort();
	if (rc == 0 && check_csv)
		fuzz_check_csv(out);
	else if (rc != 0 && access(out, F_OK) == 0)
		abort();
}

#endif
