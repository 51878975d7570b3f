/* fuzz_fit.c - libFuzzer harness for whisker-fit end to end: the program's
 * own option parsing, log readers, fits and writer (the program's source
 * is included, its main renamed), run on fuzzed logs.  The first byte
 * chooses the subcommand (impulse, scale, module, n) and flags (--preset
 * EF10, --medium water, --no-drift, --no-intercept, --skip-bad-rows,
 * --format json, --strict); the rest is split at the first form feed (\f) into log
 * A and log B: scale, impulse and n read A (n also B when present),
 * module reads --scale A --impulse B.  A status, never a crash, a hang or
 * a leak; the exit code is one of the documented ones (never 70, an
 * internal error); after exit 0 the CSV output holds no nan or inf, after
 * any other exit there is no output file.  --plot is not offered (it
 * starts gnuplot).
 * Build and run: make fuzz (clang, -fsanitize=fuzzer). */
#define main whisker_fit_main
#include "../../src/cli/whisker-fit.c"
#undef main

#include "fuzz_out.h"

#include <stdint.h>

static char dir[64];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char *const cmds[] = { "impulse", "scale", "module", "n" };
	char a[128], b[128], out[128], sa[160], ia[160];
	char *argv[24];
	const uint8_t *ff;
	size_t na, nb;
	unsigned sel;
	int argc = 0, rc, has_b;
	options o;

	if (!dir[0]) {
		snprintf(dir, sizeof dir, "/tmp/whisker-fuzz-fit-%ld", (long)getpid());
		if (mkdir(dir, 0700) && errno != EEXIST)
			abort();
	}
	if (size < 1)
		return 0;
	sel = data[0];
	data++, size--;
	ff = memchr(data, '\f', size);
	na = ff ? (size_t)(ff - data) : size;
	has_b = ff != NULL;
	nb = ff ? size - na - 1 : 0;
	if (fuzz_put(dir, "a.csv", data, na, a, sizeof a) ||
	    fuzz_put(dir, "b.csv", ff ? ff + 1 : data, nb, b, sizeof b))
		return 0;
	snprintf(out, sizeof out, "%s/out", dir);
	unlink(out);
	argv[argc++] = "whisker-fit";
	argv[argc++] = (char *)cmds[sel & 3];
	if (sel & 4)
		argv[argc++] = "--preset=EF10";
	if (sel & 8)
		argv[argc++] = "--medium=water";
	if (sel & 16)
		argv[argc++] = (sel & 3) == 1 ? "--no-intercept" : "--no-drift";
	if (sel & 32)
		argv[argc++] = "--skip-bad-rows";
	if (sel & 64)
		argv[argc++] = "--format=json";
	if (sel & 128)
		argv[argc++] = "--strict";
	argv[argc++] = "-o";
	argv[argc++] = out;
	if ((sel & 3) == 2) {
		snprintf(sa, sizeof sa, "--scale=%s", a);
		snprintf(ia, sizeof ia, "--impulse=%s", b);
		argv[argc++] = sa;
		argv[argc++] = ia;
	} else {
		argv[argc++] = a;
		if ((sel & 3) == 3 && has_b)
			argv[argc++] = b;
	}
	argv[argc] = NULL;

	memset(&o, 0, sizeof o);
	if ((rc = parse_options(argc, argv, &o)) >= 0)
		abort(); /* the options above are valid */
	if (!strcmp(o.cmd, "scale") || !strcmp(o.cmd, "impulse"))
		rc = run_files(&o, !strcmp(o.cmd, "scale"));
	else if (!strcmp(o.cmd, "module"))
		rc = run_module(&o);
	else
		rc = run_n(&o);
	fuzz_check_run(rc, out, !(sel & 64));
	return 0;
}
