/* common.c - the behaviour every whisker program shares (SPEC.md
 * "Conventions"), written once. */
#include "common.h"
#include "cleanup.h"

#include <errno.h>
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

static const struct option common_opts[] = {
	{ "output", required_argument, NULL, 'o' },
	{ "format", required_argument, NULL, CLI_OPT_FORMAT },
	{ "precision", required_argument, NULL, CLI_OPT_PRECISION },
	{ "strict", no_argument, NULL, CLI_OPT_STRICT },
	{ "skip-bad-rows", no_argument, NULL, CLI_OPT_SKIP },
	{ "help", no_argument, NULL, CLI_OPT_HELP },
	{ "version", no_argument, NULL, CLI_OPT_VERSION },
};
#define NCOMMON (sizeof common_opts / sizeof common_opts[0])

static const struct option design_opts[] = {
	{ "preset", required_argument, NULL, CLI_OPT_PRESET },
	{ "medium", required_argument, NULL, CLI_OPT_MEDIUM },
};

const struct option *cli_options(const struct option *prog, int with_params)
{
	static struct option all[256];
	size_t n = 0;

	for (size_t i = 0; i < NCOMMON; i++)
		all[n++] = common_opts[i];
	for (; prog && prog->name && n < 200; prog++)
		all[n++] = *prog;
	if (with_params) {
		all[n++] = design_opts[0];
		all[n++] = design_opts[1];
		for (size_t id = 0; id < whisker_param_count() && n < 255; id++) {
			const whisker_param_info *p = whisker_param_get(id);
			all[n++] = (struct option){ p->name, required_argument, NULL, CLI_OPT_PARAM + (int)id };
		}
	}
	all[n] = (struct option){ 0, 0, 0, 0 };
	return all;
}

void cli_usage(const cli *c, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "%s: ", c->prog);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, " (try '%s --help')\n", c->prog);
	exit(whisker_exit_code(WHISKER_EUSAGE));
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

double cli_quantity(const cli *c, const char *optname, const char *arg,
                    const char *si_unit)
{
	double v;
	whisker_error err;

	if (whisker_parse_quantity(arg, si_unit, &v, &err) != WHISKER_OK)
		cli_usage(c, "--%s: %s", optname, err.msg);
	return v;
}

static int parse_int(const char *s, long lo, long hi, long *out)
{
	char *end;
	long v;
	if (!*s)
		return -1;
	v = strtol(s, &end, 10);
	if (*end || v < lo || v > hi)
		return -1;
	*out = v;
	return 0;
}

int cli_option(cli *c, int opt, const char *arg)
{
	long v;

	switch (opt) {
	case 'o':
		if (!*arg)
			cli_usage(c, "-o needs a file name");
		c->out_path = strcmp(arg, "-") ? arg : NULL;
		return 1;
	case CLI_OPT_FORMAT:
		if (!strcmp(arg, "csv"))
			c->format = WHISKER_FMT_CSV;
		else if (!strcmp(arg, "tsv"))
			c->format = WHISKER_FMT_TSV;
		else if (!strcmp(arg, "json"))
			c->format = WHISKER_FMT_JSON;
		else
			cli_usage(c, "--format: \"%s\": expected csv, tsv or json", arg);
		return 1;
	case CLI_OPT_PRECISION:
		if (parse_int(arg, 1, 17, &v))
			cli_usage(c, "--precision: \"%s\": expected a whole number of significant digits from 1 to 17", arg);
		c->precision = (int)v;
		return 1;
	case CLI_OPT_STRICT:
		c->strict = 1;
		return 1;
	case CLI_OPT_SKIP:
		c->skip_bad = 1;
		return 1;
	case CLI_OPT_VERSION:
		cli_version(c);
		exit(cli_exit_stdout(c));
	case CLI_OPT_PRESET: {
		whisker_design tmp;
		whisker_error err;
		whisker_design_defaults(&tmp);
		if (whisker_preset_apply(&tmp, arg, &err) != WHISKER_OK)
			cli_usage(c, "--preset: %s", err.msg);
		c->preset = arg;
		return 1;
	}
	case CLI_OPT_MEDIUM:
		if (!strcasecmp(arg, "water"))
			c->medium = WHISKER_WATER;
		else if (!strcasecmp(arg, "air"))
			c->medium = WHISKER_AIR;
		else
			cli_usage(c, "--medium: \"%s\": expected water or air", arg);
		return 1;
	default:
		break;
	}
	if (opt >= CLI_OPT_PARAM && (size_t)(opt - CLI_OPT_PARAM) < whisker_param_count()) {
		size_t id = (size_t)(opt - CLI_OPT_PARAM);
		const whisker_param_info *p = whisker_param_get(id);
		double val = cli_quantity(c, p->name, arg, p->si_unit);
		size_t k;
		for (k = 0; k < c->nset && c->set_id[k] != id; k++)
			;
		if (k == c->nset) {
			if (c->nset == sizeof c->set_id / sizeof c->set_id[0])
				cli_usage(c, "too many parameter options");
			c->nset++;
		}
		c->set_id[k] = id;
		c->set_val[k] = val;
		return 1;
	}
	return 0;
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

void cli_help_common(FILE *f)
{
	fputs("Output:\n"
	      "  -o, --output FILE      write FILE atomically (default: standard output)\n"
	      "      --format FMT       csv (default), tsv, or json (one object per line)\n"
	      "      --precision N      N significant digits (default: shortest round trip)\n"
	      "      --strict           warnings are fatal (exit 1)\n"
	      "      --skip-bad-rows    skip rows with empty or non-numeric cells, and count them\n"
	      "      --help, --version\n", f);
}

void cli_help_params(FILE *f)
{
	whisker_design d;
	char num[WHISKER_NUMBUF];

	whisker_design_defaults(&d);
	fputs("Design parameters (a number in SI, or with a unit: 170mm, 3psi, 12Hz, 15deg):\n"
	      "      --preset NAME      EF10, EF30, MM30 (Table I as printed) or EF10-milli,\n"
	      "                         EF30-milli, MM30-milli (k1, b1 in milli units)\n"
	      "      --medium M         water (default) or air (no added mass)\n", f);
	for (size_t id = 0; id < whisker_param_count(); id++) {
		const whisker_param_info *p = whisker_param_get(id);
		double v = whisker_param_value(&d, id);
		char opt[64];
		snprintf(opt, sizeof opt, "--%s X", p->name);
		fprintf(f, "      %-26s %s [%s]", opt, p->help, p->si_unit);
		if (isfinite(v)) {
			whisker_format_double(v, 0, num);
			fprintf(f, " (default %s)", num);
		}
		fputc('\n', f);
	}
}

void cli_version(const cli *c)
{
	printf("%s (whisker toolkit) %s\n", c->prog, WHISKER_VERSION);
}

int cli_exit_stdout(const cli *c)
{
	errno = 0;
	if (fflush(stdout) == 0 && !ferror(stdout))
		return 0;
	fprintf(stderr, "%s: write error on standard output: %s\n", c->prog,
	        strerror(errno ? errno : EIO));
	return whisker_exit_code(WHISKER_EIO);
}

int cli_fail(cli *c, whisker_status st, const whisker_error *err)
{
	char buf[1200];

	if (c->w) {
		whisker_writer_close(c->w, 0, NULL);
		c->w = NULL;
	}
	if (err) {
		whisker_error_format(err, buf, sizeof buf);
		fprintf(stderr, "%s: %s\n", c->prog, buf);
	} else {
		fprintf(stderr, "%s: %s\n", c->prog, whisker_strerror(st));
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
	if (c->skipped)
		cli_errorf(c, "skipped %ld bad row%s", c->skipped, c->skipped == 1 ? "" : "s");
	whisker_units_free();
	return 0;
}
