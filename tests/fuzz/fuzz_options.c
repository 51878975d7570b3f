/* fuzz_options.c - libFuzzer harness for the option paths of the programs:
 * each line of the input is one option, its first byte choosing the name
 * (--sweep, --shard, --jobs, --precision, --columns, --format, --warnings,
 * --preset, --medium or a design parameter) and the rest its value, parsed
 * by the programs' frame (cli_parse).  Every line is also a quantity of
 * every dimension (whisker_parse_quantity, including s against Hz).  A
 * status, never a crash, a hang or a leak; what the parser accepts is in
 * its documented domain.  Options that write files are not offered.
 * Build and run: make fuzz (clang, -fsanitize=fuzzer). */
#include "whisker.h"
#include "frame.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXARGS 24

static const char *const common[] = {
	"sweep", "sweep", "sweep", "shard", "jobs", "precision", "columns", "format",
	"warnings", "preset", "medium",
};
static const char *const dims[] = {
	"m", "Pa", "Hz", "s", "rad", "1", "kg", "N", "N m", "V", "V/m", "m/s",
	"kg m2", "kg/m3", "m2/s", "Pa s", "N m/rad", "N m s/rad", "N/m", "N s/m", "V s/m",
};

static const cli_opt no_opts[] = { { NULL, 0, 0, NULL, NULL, NULL, NULL } };
static const cli_program prog = {
	.name = "whisker-fuzz", .usage = "Usage: whisker-fuzz\n", .opts = no_opts,
	.flags = CLI_DESIGN | CLI_SWEEP,
};

static void quantities(const char *s)
{
	whisker_error err;
	double v, hz, sec;
	int ok_hz, ok_s;

	for (size_t i = 0; i < sizeof dims / sizeof dims[0]; i++)
		if (whisker_parse_quantity(s, dims[i], &v, &err) == WHISKER_OK && !isfinite(v))
			abort(); /* an accepted quantity is a finite number */
	ok_hz = whisker_parse_quantity(s, "Hz", &hz, &err) == WHISKER_OK;
	ok_s = whisker_parse_quantity(s, "s", &sec, &err) == WHISKER_OK;
	/* s and Hz are not interchangeable: only a plain number is both,
	 * with one value */
	if (ok_hz && ok_s && memcmp(&hz, &sec, sizeof hz) != 0)
		abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	char *buf = malloc(size + 1), *argv[MAXARGS + 2], *args[MAXARGS];
	size_t np = whisker_param_count(), nc = sizeof common / sizeof common[0];
	int argc = 1, na = 0;
	cli c;

	if (!buf)
		return 0;
	memcpy(buf, data, size);
	buf[size] = '\0';
	argv[0] = (char *)prog.name;
	for (char *line = buf, *nl; line && na < MAXARGS; line = nl) {
		const char *name;
		size_t len;
		unsigned k;
		if ((nl = strchr(line, '\n')))
			*nl++ = '\0';
		if (!*line)
			continue;
		k = (unsigned char)line[0] % (nc + np);
		name = k < nc ? common[k] : whisker_param_get(k - nc)->name;
		quantities(line + 1);
		len = strlen(name) + strlen(line + 1) + 4;
		if (!(args[na] = malloc(len)))
			break;
		snprintf(args[na], len, "--%s=%s", name, line + 1);
		argv[argc++] = args[na++];
	}
	argv[argc] = NULL;
	if (cli_parse(&c, &prog, NULL, argc, argv) == -1) {
		/* accepted: within the documented domains */
		unsigned long long rows = 1;
		for (int i = 0; i < c.nsweep; i++) {
			if (c.sw[i].count < 1 || !isfinite(c.sw[i].a) || !isfinite(c.sw[i].b))
				abort();
			if (c.sw[i].log && !(c.sw[i].a > 0 && c.sw[i].b > 0))
				abort();
			rows = rows > ~0ULL / c.sw[i].count ? ~0ULL : rows * c.sw[i].count;
		}
		(void)rows;
		if (c.shard_n && !(c.shard_k >= 1 && c.shard_k <= c.shard_n))
			abort();
		if (c.jobs && !(c.jobs >= 1 && c.jobs <= CLI_MAX_JOBS))
			abort();
		if (c.precision < 0 || c.precision > 17)
			abort();
		for (size_t k = 0; k < c.nset; k++) {
			whisker_error e;
			if (!isfinite(c.set_val[k]) || whisker_param_check(c.set_id[k], c.set_val[k], &e) != WHISKER_OK)
				abort();
		}
	}
	for (int i = 0; i < na; i++)
		free(args[i]);
	free(buf);
	return 0;
}
