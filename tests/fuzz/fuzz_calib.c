/* fuzz_calib.c - libFuzzer harness for whisker-calib's inputs.  Byte 0
 * chooses the path, the rest is split at the first form feed (\f) into
 * input A and input B:
 *   0 a calibration record (CSV, TSV or JSON lines, A) through
 *     whisker_calibration_read, and a record it accepts through the
 *     inverse of whisker-calib apply: an accepted record has a or C; an
 *     inverse it accepts has a finite, non-zero slope and maps its own v0
 *     to U = 0;
 *   1 bench: the bench log A (--preset EF10);
 *   2 tow: the tow log A, steady runs or a raw record (with --bench B when
 *     B is given, --preset EF10);
 *   3 apply: calibration record A, voltage stream B (streamed row by row;
 *     with --lowpass, zero phase on the whole record unless --causal);
 *   4 report: calibration record A (with --noise-file B when given).
 * Paths 1-4 run the program itself (its source is included, main
 * renamed); the bits above choose --skip-bad-rows, --lowpass 50Hz,
 * --causal and --format json.  A status, never a crash, a hang or a leak;
 * the exit code is a documented one (never 70, an internal error); after
 * exit 0 the CSV output holds no nan or inf, after any other exit there
 * is no output file.  --plot is not offered (it starts gnuplot).
 * Build and run: make fuzz (clang, -fsanitize=fuzzer). */
#define main whisker_calib_main
#include "../../src/cli/whisker-calib.c"
#undef main

#include "fuzz_out.h"

#include <errno.h>
#include <stdint.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[64];

static void record(const char *path)
{
	whisker_calibration cal;
	whisker_inverse inv;
	whisker_error err;

	if (whisker_calibration_read(path, &cal, &err) != WHISKER_OK)
		return;
	if (isnan(cal.a) && isnan(cal.C))
		abort(); /* documented: neither a nor C is EDATA */
	if (whisker_calibration_inverse(&cal, NAN, NAN, &inv, &err) == WHISKER_OK) {
		double theta, U, uU;
		if (!isfinite(inv.a) || inv.a == 0 || !isfinite(inv.v0))
			abort(); /* an inverse it cannot use */
		whisker_calib_invert(&inv, inv.v0, &theta, &U, &uU);
		if (U != 0)
			abort(); /* v = v0 is no flow */
		whisker_calib_invert(&inv, inv.v0 + 1.0, &theta, &U, &uU);
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const char *const cmds[] = { "bench", "tow", "apply", "report" };
	char a[128], b[128], out[128], opt[160];
	char *argv[24];
	const uint8_t *ff;
	unsigned sel, path;
	size_t na, nb;
	int argc = 0, rc;
	options o;

	if (!dir[0]) {
		snprintf(dir, sizeof dir, "/tmp/whisker-fuzz-calib-%ld", (long)getpid());
		if (mkdir(dir, 0700) && errno != EEXIST)
			abort();
	}
	if (size < 1)
		return 0;
	sel = data[0];
	path = (sel & 7) % 5;
	data++, size--;
	ff = memchr(data, '\f', size);
	na = ff ? (size_t)(ff - data) : size;
	nb = ff ? size - na - 1 : 0;
	if (fuzz_put(dir, "a.csv", data, na, a, sizeof a) ||
	    fuzz_put(dir, "b.csv", ff ? ff + 1 : data, nb, b, sizeof b))
		return 0;
	if (path == 0) {
		record(a);
		return 0;
	}
	snprintf(out, sizeof out, "%s/out", dir);
	unlink(out);
	argv[argc++] = "whisker-calib";
	argv[argc++] = (char *)cmds[path - 1];
	if (path <= 2)
		argv[argc++] = "--preset=EF10";
	if (sel & 8)
		argv[argc++] = "--skip-bad-rows";
	if (path == 3 && (sel & 16))
		argv[argc++] = "--lowpass=50Hz";
	if (path == 3 && (sel & 32))
		argv[argc++] = "--causal";
	if (sel & 64)
		argv[argc++] = "--format=json";
	argv[argc++] = "-o";
	argv[argc++] = out;
	if (path == 2 && ff) {
		snprintf(opt, sizeof opt, "--bench=%s", b);
		argv[argc++] = opt;
	} else if (path == 4 && ff) {
		snprintf(opt, sizeof opt, "--noise-file=%s", b);
		argv[argc++] = opt;
	}
	argv[argc++] = a;
	if (path == 3)
		argv[argc++] = b;
	argv[argc] = NULL;

	memset(&o, 0, sizeof o);
	if ((rc = parse_options(argc, argv, &o)) >= 0)
		abort(); /* the options above are valid */
	if (!strcmp(o.cmd, "bench") || !strcmp(o.cmd, "tow"))
		rc = run_fits(&o, !strcmp(o.cmd, "tow"));
	else if (!strcmp(o.cmd, "apply"))
		rc = run_apply(&o);
	else
		rc = run_report(&o);
	fuzz_check_run(rc, out, !(sel & 64));
	return 0;
}
