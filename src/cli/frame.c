/* frame.c - options of every whisker program from tables: the getopt
 * table, the parser, --help, and the nearest valid option for a typo. */
#include "frame.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The options every program has. */
static const cli_opt common_opts[] = {
	{ "output", CLI_OPT_OUTPUT, CLI_ARG_REQ, "FILE", NULL,
	  "write FILE atomically (default: standard output)", "Output" },
	{ "format", CLI_OPT_FORMAT, CLI_ARG_REQ, "FMT", NULL,
	  "csv (default), tsv, or json (one object per line)", NULL },
	{ "precision", CLI_OPT_PRECISION, CLI_ARG_REQ, "N", NULL,
	  "N significant digits (default: shortest round trip)", NULL },
	{ "columns", CLI_OPT_COLUMNS, CLI_ARG_REQ, "LIST", NULL,
	  "write only these output columns, in this order (comma-separated)", NULL },
	{ "units", CLI_OPT_UNITS, CLI_ARG_NONE, NULL, NULL,
	  "put units in the header: fn[Hz] (our readers read them back)", NULL },
	{ "strict", CLI_OPT_STRICT, CLI_ARG_NONE, NULL, NULL,
	  "warnings are fatal (exit 1)", NULL },
	{ "warnings", CLI_OPT_WARNINGS, CLI_ARG_REQ, "MODE", NULL,
	  "summary (default: each code once per run), full (every row's)\n"
	  "or none; standard error only, the warnings column stays", NULL },
	{ "skip-bad-rows", CLI_OPT_SKIP, CLI_ARG_NONE, NULL, NULL,
	  "skip rows with empty or non-numeric cells, and count them", NULL },
	{ "help", CLI_OPT_HELP, CLI_ARG_NONE, NULL, NULL, "this help", NULL },
	{ "version", CLI_OPT_VERSION, CLI_ARG_NONE, NULL, NULL, "the version", NULL },
	{ NULL, 0, 0, NULL, NULL, NULL, NULL }
};

static const cli_opt sweep_opts[] = {
	{ "sweep", CLI_OPT_SWEEP, CLI_ARG_REQ, "NAME=START:STOP:COUNT", NULL,
	  "COUNT values from START to STOP (units allowed; NAME=log:START:STOP:COUNT\n"
	  "for log spacing); several sweeps: their Cartesian product, the last fastest",
	  "Sweeps and sharding" },
	{ "shard", CLI_OPT_SHARD, CLI_ARG_REQ, "K/N", NULL,
	  "only the K-th of N contiguous parts of the rows; the header comes with\n"
	  "part 1 only, so the N outputs concatenated equal the unsharded output", NULL },
	{ "jobs", CLI_OPT_JOBS, CLI_ARG_REQ, "N", NULL,
	  "compute a sweep in N threads (same output for any N)", NULL },
	{ NULL, 0, 0, NULL, NULL, NULL, NULL }
};

static const cli_opt design_opts[] = {
	{ "preset", CLI_OPT_PRESET, CLI_ARG_REQ, "NAME", NULL, "", NULL },
	{ "medium", CLI_OPT_MEDIUM, CLI_ARG_REQ, "M", NULL, "", NULL },
	{ NULL, 0, 0, NULL, NULL, NULL, NULL }
};

/* short option letter of a common key */
static int short_of(int key)
{
	return key == CLI_OPT_OUTPUT ? 'o' : key == CLI_OPT_HELP ? 'h' :
	       key == CLI_OPT_VERSION ? 'V' : 0;
}

whisker_status cli_bad(cli *c, const char *fmt, ...)
{
	va_list ap;
	whisker_error_clear(&c->err);
	va_start(ap, fmt);
	vsnprintf(c->err.msg, sizeof c->err.msg, fmt, ap);
	va_end(ap);
	return WHISKER_EUSAGE;
}

whisker_status cli_value(cli *c, const char *name, const char *arg,
                         const char *si_unit, double *out)
{
	whisker_error e;
	if (whisker_parse_quantity(arg, si_unit, out, &e) != WHISKER_OK)
		return cli_bad(c, "--%s: %s", name, e.msg);
	whisker_warn_option(&c->optwarn, name, *out);
	return WHISKER_OK;
}

whisker_status cli_count(cli *c, const char *name, const char *arg,
                         unsigned long long lo, unsigned long long hi,
                         unsigned long long *out)
{
	char *end;
	unsigned long long v;
	double d;

	errno = 0;
	if (*arg >= '0' && *arg <= '9') {
		v = strtoull(arg, &end, 10);
		if (!*end && !errno && v >= lo && v <= hi) {
			*out = v;
			return WHISKER_OK;
		}
		/* an exact whole number in e-notation: 1e6, 2.5e3 */
		if (!errno && whisker_parse_double(arg, &d) == 0 && d == floor(d) &&
		    d >= (double)lo && d <= (double)hi && d < 9007199254740992.0) {
			*out = (unsigned long long)d;
			return WHISKER_OK;
		}
	}
	if (hi == ~0ULL)
		return cli_bad(c, "--%s: \"%s\": expected a whole number of at least %llu", name, arg, lo);
	return cli_bad(c, "--%s: \"%s\": expected a whole number from %llu to %llu", name, arg, lo, hi);
}

/* ------------------------------------------------------------------ */
/* --help                                                              */

static void help_row(FILE *f, const cli_opt *o)
{
	char lhs[96];
	int s = short_of(o->key);
	const char *h = o->help, *nl;
	int first = 1;

	snprintf(lhs, sizeof lhs, "%s%s%s%s%s%s", s ? "-" : "", s ? (char[2]){ (char)s, 0 } : "",
	         s ? ", " : "    ", "--", o->name, "");
	if (o->metavar) {
		size_t n = strlen(lhs);
		snprintf(lhs + n, sizeof lhs - n, o->arg == CLI_ARG_OPT ? "[=%s]" : " %s", o->metavar);
	}
	if (strlen(lhs) > 25) {
		fprintf(f, "  %s\n", lhs);
		lhs[0] = '\0';
	}
	do {
		nl = strchr(h, '\n');
		int len = nl ? (int)(nl - h) : (int)strlen(h);
		fprintf(f, "  %-26s %.*s", first ? lhs : "", len, h);
		if (!nl && o->unit) /* after the text, not inside a wrapped line */
			fprintf(f, " [%s]", o->unit);
		fputc('\n', f);
		first = 0;
		h = nl ? nl + 1 : NULL;
	} while (h);
}

static void help_table(FILE *f, const cli_opt *t)
{
	for (; t->name; t++) {
		if (t->group)
			fprintf(f, "\n%s:\n", t->group);
		if (t->help)
			help_row(f, t);
	}
}

/* A design parameter that does nothing in program p. */
static int param_off(const cli_program *p, size_t id)
{
	return id < 64 && ((p->param_off >> id) & 1);
}

/* The usage error for such a parameter given as an option or swept. */
static whisker_status param_off_bad(cli *c, const cli_program *p, size_t id)
{
	const char *note = p->param_notes ? p->param_notes[id] : NULL;
	return cli_bad(c, "--%s does nothing in %s%s%s", whisker_param_get(id)->name, p->name,
	               note ? ": " : "", note ? note : "");
}

/* The design parameters: --preset, --medium and the vocabulary, with
 * their units and defaults. */
static void help_params(const cli_program *p, FILE *f)
{
	whisker_design d;
	char num[WHISKER_NUMBUF], help[300];
	static const cli_opt pm[] = {
		{ "preset", 0, CLI_ARG_REQ, "NAME", NULL,
		  "EF10, EF30, MM30 (Table I as printed) or EF10-milli,\n"
		  "EF30-milli, MM30-milli (k1, b1 in milli units)", NULL },
		{ "medium", 0, CLI_ARG_REQ, "M", NULL, "water (default) or air (no added mass)", NULL },
	};

	cli_opt med = pm[1];

	if (p->medium_help)
		med.help = p->medium_help;
	whisker_design_defaults(&d);
	fputs("\nDesign parameters (a number in SI, or with a unit: 170mm, 3psi, 12Hz, 15deg):\n", f);
	help_row(f, &pm[0]);
	help_row(f, &med);
	for (size_t id = 0; id < whisker_param_count(); id++) {
		const whisker_param_info *pi = whisker_param_get(id);
		double v = whisker_param_value(&d, id);
		const char *note = p->param_notes ? p->param_notes[id] : NULL;
		cli_opt o = { pi->name, 0, CLI_ARG_REQ, "X", NULL, help, NULL };
		if (param_off(p, id))
			continue;
		/* the note on a line of its own, the unit ending the text */
		if (isfinite(v)) {
			whisker_format_double(v, 0, num);
			snprintf(help, sizeof help, "%s%s%s [%s] (default %s)", pi->help, note ? "\n" : "",
			         note ? note : "", pi->si_unit, num);
		} else {
			snprintf(help, sizeof help, "%s%s%s [%s]", pi->help, note ? "\n" : "",
			         note ? note : "", pi->si_unit);
		}
		help_row(f, &o);
	}
}

void cli_help(const cli_program *p, FILE *f)
{
	fputs(p->usage, f);
	if (p->flags & CLI_DESIGN)
		help_params(p, f);
	if (p->opts)
		help_table(f, p->opts);
	if (p->flags & CLI_SWEEP)
		help_table(f, sweep_opts);
	help_table(f, common_opts);
	if (p->help_tail) {
		fputc('\n', f);
		p->help_tail(f);
	}
	fprintf(f, "\nExit status: 0 ok, 1 no solution or a warning under --strict, 64 usage,\n"
	        "65 bad data, 66 cannot open input, 73 cannot create output, 74 I/O error%s%s.\n"
	        "See %s.\n", p->exit_status ? ",\n" : "", p->exit_status ? p->exit_status : "",
	        p->see_also);
}

/* ------------------------------------------------------------------ */
/* The getopt table                                                    */

#define MAX_OPTS 320

static size_t add_table(struct option *all, size_t n, const cli_opt *t)
{
	for (; t && t->name && n < MAX_OPTS - 1; t++)
		if (t->arg != CLI_ARG_DOC)
			all[n++] = (struct option){ t->name, t->arg == CLI_ARG_NONE ? no_argument :
		                            t->arg == CLI_ARG_OPT ? optional_argument : required_argument,
		                            NULL, t->key };
	return n;
}

static size_t build_options(const cli_program *p, struct option *all)
{
	size_t n = add_table(all, 0, common_opts);
	if (p->flags & CLI_SWEEP)
		n = add_table(all, n, sweep_opts);
	n = add_table(all, n, p->opts);
	if (p->flags & CLI_DESIGN) {
		n = add_table(all, n, design_opts);
		for (size_t id = 0; id < whisker_param_count() && n < MAX_OPTS - 1; id++)
			all[n++] = (struct option){ whisker_param_get(id)->name, required_argument, NULL,
			                            CLI_OPT_PARAM + (int)id };
	}
	all[n] = (struct option){ 0, 0, 0, 0 };
	return n;
}

/* Edit distance of two short strings (names of options, subcommands), an
 * adjacent transposition counting one ("lenght" -> "length": 1). */
static size_t distance(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b), d[3][64];
	if (la >= 63 || lb >= 63)
		return 99;
	for (size_t j = 0; j <= lb; j++)
		d[0][j] = j;
	for (size_t i = 1; i <= la; i++) {
		size_t *r = d[i % 3], *p = d[(i - 1) % 3], *pp = d[(i + 1) % 3];
		r[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			size_t best = p[j - 1] + (a[i - 1] != b[j - 1]);
			if (p[j] + 1 < best)
				best = p[j] + 1;
			if (r[j - 1] + 1 < best)
				best = r[j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] &&
			    pp[j - 2] + 1 < best)
				best = pp[j - 2] + 1;
			r[j] = best;
		}
	}
	return d[la % 3][lb];
}

/* The nearest of names to s, or NULL when nothing is near: a suggestion
 * is a typo of it, so the distance must be small against the length of
 * what was typed (at most 1 edit up to 4 characters, 2 up to 8, 3 above)
 * and leave at least half of the shorter name in common ("--zz" is not
 * a typo of "--mc"). */
const char *cli_nearest(const char *s, const char *const *names, size_t n)
{
	const char *best = NULL;
	size_t bd = 99, bl = 0, ls = strlen(s);
	for (size_t i = 0; i < n; i++) {
		size_t d = distance(s, names[i]);
		if (ls >= 3 && !strncmp(names[i], s, ls))
			d = d < 1 ? d : 1; /* a prefix is near */
		if (d < bd) {
			bd = d;
			best = names[i];
			bl = strlen(names[i]);
		}
	}
	size_t lim = ls <= 4 ? 1 : ls <= 8 ? 2 : 3, shorter = ls < bl ? ls : bl;
	return best && bd <= lim && 2 * bd <= shorter ? best : NULL;
}

static int unknown_option(cli *c, const struct option *all, size_t n, const char *text)
{
	char name[64];
	const char *names[MAX_OPTS], *near;
	const char *s = text;

	while (*s == '-')
		s++;
	snprintf(name, sizeof name, "%.*s", (int)strcspn(s, "="), s);
	for (size_t i = 0; i < n; i++)
		names[i] = all[i].name;
	/* "--lenght", or "-length" (one dash: getopt saw -l) */
	near = (text[1] == '-' && text[2]) || strlen(name) > 2 ?
	       cli_nearest(name, names, n) : NULL;
	/* several options start so: getopt calls the abbreviation ambiguous */
	if (text[0] == '-' && text[1] == '-' && *name) {
		char list[512] = "";
		int k = 0;
		for (size_t i = 0; i < n; i++)
			if (!strncmp(names[i], name, strlen(name))) {
				size_t len = strlen(list);
				snprintf(list + len, sizeof list - len, "%s--%s", k++ ? ", " : "", names[i]);
			}
		if (k > 1) {
			cli_bad(c, "option --%s is ambiguous: %s", name, list);
			return cli_usage_fail(c, &c->err);
		}
	}
	if (near)
		cli_bad(c, "unknown option %s; did you mean --%s?", text, near);
	else
		cli_bad(c, "unknown option %s", text);
	return cli_usage_fail(c, &c->err);
}

/* ------------------------------------------------------------------ */
/* Common options                                                      */

/* The sweepable name nearest to a --sweep typo: a design parameter, or a
 * name of the program's own (a target of whisker-design), or NULL. */
static const char *sweep_nearest(const cli_program *p, void *ctx, const char *name)
{
	const char *names[2 * WHISKER_NPARAM + 64];
	size_t n = 0;
	for (size_t i = 0; i < whisker_param_count() && n + 2 <= 2 * WHISKER_NPARAM; i++) {
		names[n++] = whisker_param_get(i)->name;
		names[n++] = whisker_param_get(i)->column;
	}
	for (size_t i = 0; p->sweep_name && i < whisker_target_count() && n < sizeof names / sizeof names[0]; i++) {
		const char *unit, *column, *t = whisker_target_get(i)->name;
		if (p->sweep_name(ctx, t, &unit, &column) >= 0)
			names[n++] = t;
	}
	return cli_nearest(name, names, n);
}

static whisker_status parse_sweep(cli *c, const cli_program *p, void *ctx, const char *arg)
{
	char buf[512], *eq, *f[4];
	int nf = 0;
	const char *unit = NULL;
	cli_sweep *sw;
	whisker_status st;

	if (c->nsweep == CLI_MAX_SWEEPS)
		return cli_bad(c, "--sweep: at most %d sweeps", CLI_MAX_SWEEPS);
	if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf || !(eq = strchr(buf, '=')))
		return cli_bad(c, "--sweep: \"%s\": expected NAME=START:STOP:COUNT or NAME=log:START:STOP:COUNT", arg);
	*eq = '\0';
	sw = &c->sw[c->nsweep];
	sw->id = whisker_param_lookup(buf);
	if (sw->id >= 0 && param_off(p, (size_t)sw->id))
		return param_off_bad(c, p, (size_t)sw->id);
	if (sw->id >= 0) {
		sw->column = whisker_param_get((size_t)sw->id)->column;
		unit = whisker_param_get((size_t)sw->id)->si_unit;
	} else {
		long own = p->sweep_name ? p->sweep_name(ctx, buf, &unit, &sw->column) : -1;
		if (own < 0) {
			const char *near = sweep_nearest(p, ctx, buf);
			if (near)
				return cli_bad(c, "--sweep: unknown parameter \"%s\"; did you mean --sweep %s=%s?",
				               buf, near, eq + 1);
			return cli_bad(c, "--sweep: unknown parameter \"%s\"", buf);
		}
		sw->id = CLI_SWEEP_OWN + own;
	}
	for (int i = 0; i < c->nsweep; i++)
		if (!strcmp(c->sw[i].column, sw->column))
			return cli_bad(c, "--sweep: %s is swept twice", buf);
	for (char *t = eq + 1; nf < 4; nf++) {
		f[nf] = t;
		t = strchr(t, ':');
		if (!t) {
			nf++;
			break;
		}
		*t++ = '\0';
	}
	sw->log = nf == 4 && !strcmp(f[0], "log");
	if (nf != 3 + sw->log)
		return cli_bad(c, "--sweep: \"%s\": expected NAME=START:STOP:COUNT or NAME=log:START:STOP:COUNT", arg);
	{
		char nm[sizeof buf + 8];
		snprintf(nm, sizeof nm, "sweep %s", buf);
		if ((st = cli_value(c, nm, f[sw->log], unit, &sw->a)) ||
		    (st = cli_value(c, nm, f[sw->log + 1], unit, &sw->b)))
			return st;
	}
	if (cli_count(c, "sweep", f[sw->log + 2], 1, ~0ULL, &sw->count))
		return cli_bad(c, "--sweep: %s: COUNT \"%s\" is not a positive whole number", buf, f[sw->log + 2]);
	if (sw->log && !(sw->a > 0 && sw->b > 0))
		return cli_bad(c, "--sweep: %s: a log sweep needs positive START and STOP", buf);
	/* the range lies between its ends: both in the domain, all in it */
	if (sw->id < CLI_SWEEP_OWN) {
		whisker_error e;
		if (whisker_param_check((size_t)sw->id, sw->a, &e) != WHISKER_OK ||
		    whisker_param_check((size_t)sw->id, sw->b, &e) != WHISKER_OK)
			return cli_bad(c, "--sweep %s: %s", buf, e.msg);
	}
	c->nsweep++;
	return WHISKER_OK;
}

static whisker_status parse_shard(cli *c, const char *arg)
{
	char buf[64], *slash;
	if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf || !(slash = strchr(buf, '/')))
		return cli_bad(c, "--shard: \"%s\": expected K/N, e.g. 3/8", arg);
	*slash = '\0';
	if (cli_count(c, "shard", buf, 1, ~0ULL, &c->shard_k) ||
	    cli_count(c, "shard", slash + 1, 1, ~0ULL, &c->shard_n) || c->shard_k > c->shard_n)
		return cli_bad(c, "--shard: \"%s\": expected K/N with 1 <= K <= N", arg);
	return WHISKER_OK;
}

static whisker_status common_option(cli *c, const cli_program *p, void *ctx, int opt,
                                    const char *arg)
{
	unsigned long long v;
	whisker_error e;
	whisker_status st;

	switch (opt) {
	case CLI_OPT_OUTPUT:
		if (!*arg)
			return cli_bad(c, "-o needs a file name");
		c->out_path = strcmp(arg, "-") ? arg : NULL;
		return WHISKER_OK;
	case CLI_OPT_FORMAT:
		if (!strcmp(arg, "csv"))
			c->format = WHISKER_FMT_CSV;
		else if (!strcmp(arg, "tsv"))
			c->format = WHISKER_FMT_TSV;
		else if (!strcmp(arg, "json"))
			c->format = WHISKER_FMT_JSON;
		else
			return cli_bad(c, "--format: \"%s\": expected csv, tsv or json", arg);
		return WHISKER_OK;
	case CLI_OPT_PRECISION:
		if (cli_count(c, "precision", arg, 1, 17, &v))
			return cli_bad(c, "--precision: \"%s\": expected a whole number of significant digits from 1 to 17", arg);
		c->precision = (int)v;
		return WHISKER_OK;
	case CLI_OPT_COLUMNS:
		if (!*arg)
			return cli_bad(c, "--columns: empty list");
		c->columns = arg;
		return WHISKER_OK;
	case CLI_OPT_UNITS:
		c->units = 1;
		return WHISKER_OK;
	case CLI_OPT_WARNINGS:
		if (!strcmp(arg, "summary"))
			c->warn_mode = CLI_WARN_SUMMARY;
		else if (!strcmp(arg, "full"))
			c->warn_mode = CLI_WARN_FULL;
		else if (!strcmp(arg, "none"))
			c->warn_mode = CLI_WARN_NONE;
		else
			return cli_bad(c, "--warnings: \"%s\": expected full, summary or none", arg);
		return WHISKER_OK;
	case CLI_OPT_STRICT:
		c->strict = 1;
		return WHISKER_OK;
	case CLI_OPT_SKIP:
		c->skip_bad = 1;
		return WHISKER_OK;
	case CLI_OPT_SWEEP:
		return parse_sweep(c, p, ctx, arg);
	case CLI_OPT_SHARD:
		return parse_shard(c, arg);
	case CLI_OPT_JOBS:
		if (cli_count(c, "jobs", arg, 1, CLI_MAX_JOBS, &v))
			return WHISKER_EUSAGE;
		c->jobs = (int)v;
		return WHISKER_OK;
	case CLI_OPT_PRESET: {
		whisker_design tmp;
		whisker_design_defaults(&tmp);
		if (whisker_preset_apply(&tmp, arg, &e) != WHISKER_OK)
			return cli_bad(c, "--preset: %s", e.msg);
		c->preset = arg;
		return WHISKER_OK;
	}
	case CLI_OPT_MEDIUM:
		if (!strcasecmp(arg, "water"))
			c->medium = WHISKER_WATER;
		else if (!strcasecmp(arg, "air"))
			c->medium = WHISKER_AIR;
		else
			return cli_bad(c, "--medium: \"%s\": expected water or air", arg);
		return WHISKER_OK;
	default:
		break;
	}
	if (opt >= CLI_OPT_PARAM && (size_t)(opt - CLI_OPT_PARAM) < whisker_param_count()) {
		size_t id = (size_t)(opt - CLI_OPT_PARAM), k;
		const whisker_param_info *pi = whisker_param_get(id);
		double val;
		if (param_off(p, id))
			return param_off_bad(c, p, id);
		if ((st = cli_value(c, pi->name, arg, pi->si_unit, &val)))
			return st;
		if (whisker_param_check(id, val, &e) != WHISKER_OK)
			return cli_bad(c, "--%s: %s", pi->name, e.msg);
		for (k = 0; k < c->nset && c->set_id[k] != id; k++)
			;
		if (k == c->nset) {
			if (c->nset == sizeof c->set_id / sizeof c->set_id[0])
				return cli_bad(c, "too many parameter options");
			c->nset++;
		}
		c->set_id[k] = id;
		c->set_val[k] = val;
		return WHISKER_OK;
	}
	return p->option ? p->option(c, ctx, opt, arg) : cli_bad(c, "unhandled option");
}

/* Standard output after --help or --version: 0, or 74 when it failed. */
static int stdout_status(const cli *c)
{
	if (fflush(stdout) == 0 && !ferror(stdout))
		return 0;
	cli_errorf(c, "standard output: %s", strerror(errno ? errno : EIO));
	return whisker_exit_code(WHISKER_EIO);
}

/* A separate argument that is an option (--name, -x), not a value: "-"
 * (standard input) and negative numbers (-0.1, -.5, -3mm, -inf, -nan:
 * the number parser names what is wrong with them) are values. */
static int looks_like_option(const char *a)
{
	if (a[0] == '-' && (strcasecmp(a + 1, "inf") == 0 || strcasecmp(a + 1, "infinity") == 0 ||
	                    strcasecmp(a + 1, "nan") == 0))
		return 0;
	return a[0] == '-' && ((a[1] == '-' && a[2]) || isalpha((unsigned char)a[1]));
}

int cli_parse(cli *c, const cli_program *p, void *ctx, int argc, char **argv)
{
	static struct option all[MAX_OPTS];
	size_t n = build_options(p, all);
	int opt;

	cli_init(c, p->name);
	c->def = p;
	opterr = 0;
	optind = 1;
	while ((opt = getopt_long(argc, argv, ":o:hV", all, NULL)) != -1) {
		whisker_status st;
		if (opt == 'h' || opt == CLI_OPT_HELP) {
			cli_help(p, stdout);
			return stdout_status(c);
		}
		if (opt == 'V' || opt == CLI_OPT_VERSION) {
			cli_version(c);
			return stdout_status(c);
		}
		if (opt == '?') {
			char one[3] = { '-', (char)optopt, 0 };
			const char *text = argv[optind - 1];
			if (optopt && optopt < 256 && isprint(optopt)) {
				/* a long name after one dash fails at its first letter:
				 * name the whole word, "-length", not "-l" */
				text = NULL;
				for (int i = optind; !text && i >= optind - 1 && i >= 1; i--)
					if (i < argc && argv[i][0] == '-' && argv[i][1] == optopt &&
					    argv[i][2] && argv[i][2] != '=')
						text = argv[i];
				if (!text)
					text = one;
			}
			return unknown_option(c, all, n, text);
		}
		if (opt == ':') {
			cli_bad(c, "option %s needs a value", argv[optind - 1]);
			return cli_usage_fail(c, &c->err);
		}
		if (optarg && optind >= 2 && optarg == argv[optind - 1] && looks_like_option(optarg)) {
			/* "--step --duration 1": the next word is an option, not
			 * the value (a negative number, -0.1, is a value) */
			cli_bad(c, "option %s needs a value (\"%s\" is an option)", argv[optind - 2], optarg);
			return cli_usage_fail(c, &c->err);
		}
		if (opt == 'o')
			opt = CLI_OPT_OUTPUT;
		st = common_option(c, p, ctx, opt, optarg);
		if (st != WHISKER_OK)
			return cli_usage_fail(c, &c->err);
	}
	if (p->flags & CLI_SUBCMD) {
		const char *const *s = p->subcommands;
		size_t ns = 0;
		char list[256] = "";
		for (; s[ns]; ns++) {
			size_t len = strlen(list);
			snprintf(list + len, sizeof list - len, "%s%s", ns ? (s[ns + 1] ? ", " : " or ") : "", s[ns]);
		}
		if (optind >= argc) {
			cli_bad(c, "missing subcommand: %s", list);
			return cli_usage_fail(c, &c->err);
		}
		c->subcmd = argv[optind++];
		for (s = p->subcommands; *s && strcmp(*s, c->subcmd); s++)
			;
		if (!*s) {
			const char *near = cli_nearest(c->subcmd, p->subcommands, ns);
			if (near)
				cli_bad(c, "unknown subcommand \"%s\"; did you mean %s?", c->subcmd, near);
			else
				cli_bad(c, "unknown subcommand \"%s\": expected %s", c->subcmd, list);
			return cli_usage_fail(c, &c->err);
		}
	}
	c->files = argv + optind;
	c->nfiles = argc - optind;
	c->hide_header = c->shard_n && c->shard_k > 1;
	return -1;
}
