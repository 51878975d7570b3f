/* whisker-design - predict a whisker sensor design's behaviour (MODEL.md
 * sections 2, 4, 6, 7), invert the model for a target (section 5), rank
 * membrane materials, and do all of it over CSV batches and sweeps. */
#include "common.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#define MAX_SWEEPS 16
#define MAX_JOBS 64
#define MAX_PARAMS 64
#define MAX_OUT 64

/* --sweep NAME=[log:]START:STOP:COUNT over a parameter or a target value */
typedef struct {
	long id;          /* vocabulary id, or -1 for a target */
	long target;      /* target table index when id < 0    */
	int log;
	double a, b;
	unsigned long long count;
	const char *column;
} sweep;

typedef struct {
	cli c;
	char **files;
	int nfiles;
	sweep sw[MAX_SWEEPS];
	int nsweep;
	unsigned long long shard_k, shard_n; /* 0/0: no sharding */
	int jobs;
	/* inversion: a target given as options (rows and sweeps may set it) */
	int has_target;
	whisker_target target;
	int solve_given, damping_given, root_given;
	whisker_solve_for solve;
	whisker_damping_model damping;
	whisker_root root;
	double ref_speed;    /* --reference-speed (NAN: not given) */
	/* uncertainty */
	double u[MAX_PARAMS];
	int has_u;
	unsigned long long mc, seed;
	/* materials */
	int materials;
	const char *materials_path;
	unsigned long long top;
} options;

enum {
	OPT_SWEEP = CLI_OPT_PROG, OPT_SHARD, OPT_JOBS, OPT_SOLVE, OPT_DAMPING,
	OPT_ROOT, OPT_MATERIALS, OPT_TOP, OPT_MC, OPT_SEED,
	OPT_TARGET = CLI_OPT_PROG + 20,  /* + target index */
	OPT_U = CLI_OPT_PROG + 40        /* + vocabulary id */
};

static const struct option fixed_opts[] = {
	{ "sweep", required_argument, NULL, OPT_SWEEP },
	{ "shard", required_argument, NULL, OPT_SHARD },
	{ "jobs", required_argument, NULL, OPT_JOBS },
	{ "solve", required_argument, NULL, OPT_SOLVE },
	{ "damping", required_argument, NULL, OPT_DAMPING },
	{ "root", required_argument, NULL, OPT_ROOT },
	{ "materials", optional_argument, NULL, OPT_MATERIALS },
	{ "top", required_argument, NULL, OPT_TOP },
	{ "mc", required_argument, NULL, OPT_MC },
	{ "seed", required_argument, NULL, OPT_SEED },
};

/* The program's own options: the fixed ones, one per target, one --u-NAME
 * per design parameter. */
static const struct option *prog_options(void)
{
	static struct option opts[160];
	static char unames[MAX_PARAMS][48];
	size_t n = 0;

	for (size_t i = 0; i < sizeof fixed_opts / sizeof fixed_opts[0]; i++)
		opts[n++] = fixed_opts[i];
	for (size_t i = 0; i < whisker_target_count() && i < 20; i++)
		opts[n++] = (struct option){ whisker_target_get(i)->name, required_argument, NULL, OPT_TARGET + (int)i };
	for (size_t id = 0; id < whisker_param_count() && id < MAX_PARAMS; id++) {
		snprintf(unames[id], sizeof unames[id], "u-%s", whisker_param_get(id)->name);
		opts[n++] = (struct option){ unames[id], required_argument, NULL, OPT_U + (int)id };
	}
	opts[n] = (struct option){ 0, 0, 0, 0 };
	return opts;
}

static int parse_count(const char *s, unsigned long long *out)
{
	char *end;
	unsigned long long v;
	if (*s < '0' || *s > '9')
		return -1;
	errno = 0;
	v = strtoull(s, &end, 10);
	if (*end || errno || v == 0)
		return -1;
	*out = v;
	return 0;
}

static void parse_sweep(options *o, const char *arg)
{
	cli *c = &o->c;
	char buf[512], *eq, *f[4];
	int nf = 0;
	const char *unit;
	sweep *sw;

	if (o->nsweep == MAX_SWEEPS)
		cli_usage(c, "--sweep: at most %d sweeps", MAX_SWEEPS);
	if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf || !(eq = strchr(buf, '=')))
		cli_usage(c, "--sweep: \"%s\": expected NAME=START:STOP:COUNT or NAME=log:START:STOP:COUNT", arg);
	*eq = '\0';
	sw = &o->sw[o->nsweep];
	sw->id = whisker_param_lookup(buf);
	sw->target = -1;
	if (sw->id >= 0) {
		sw->column = whisker_param_get((size_t)sw->id)->column;
		unit = whisker_param_get((size_t)sw->id)->si_unit;
	} else if ((sw->target = whisker_target_lookup(buf)) >= 0 &&
	           whisker_target_get((size_t)sw->target)->kind != WHISKER_TARGET_RANGE) {
		sw->column = whisker_target_get((size_t)sw->target)->column;
		unit = whisker_target_get((size_t)sw->target)->si_unit;
	} else {
		cli_usage(c, "--sweep: unknown parameter \"%s\"", buf);
	}
	for (int i = 0; i < o->nsweep; i++)
		if (!strcmp(o->sw[i].column, sw->column))
			cli_usage(c, "--sweep: %s is swept twice", buf);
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
		cli_usage(c, "--sweep: \"%s\": expected NAME=START:STOP:COUNT or NAME=log:START:STOP:COUNT", arg);
	sw->a = cli_quantity(c, "sweep", f[sw->log], unit);
	sw->b = cli_quantity(c, "sweep", f[sw->log + 1], unit);
	if (parse_count(f[sw->log + 2], &sw->count))
		cli_usage(c, "--sweep: %s: COUNT \"%s\" is not a positive whole number", buf, f[sw->log + 2]);
	if (sw->log && !(sw->a > 0 && sw->b > 0))
		cli_usage(c, "--sweep: %s: a log sweep needs positive START and STOP", buf);
	o->nsweep++;
}

static void parse_shard(options *o, const char *arg)
{
	char buf[64], *slash;
	if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf || !(slash = strchr(buf, '/')))
		cli_usage(&o->c, "--shard: \"%s\": expected K/N, e.g. 3/8", arg);
	*slash = '\0';
	if (parse_count(buf, &o->shard_k) || parse_count(slash + 1, &o->shard_n) ||
	    o->shard_k > o->shard_n)
		cli_usage(&o->c, "--shard: \"%s\": expected K/N with 1 <= K <= N", arg);
}

/* --target-NAME VALUE (target-range takes UMIN:UMAX) */
static void parse_target(options *o, size_t i, const char *arg)
{
	const whisker_target_info *ti = whisker_target_get(i);
	cli *c = &o->c;

	if (ti->is_value2) {
		o->ref_speed = cli_quantity(c, ti->name, arg, ti->si_unit);
		return;
	}
	if (o->has_target)
		cli_usage(c, "--%s: only one target at a time", ti->name);
	o->has_target = 1;
	whisker_target_init(&o->target, ti->kind, NAN, WHISKER_SOLVE_MODULUS);
	if (ti->kind == WHISKER_TARGET_RANGE) {
		char buf[256], *colon;
		if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf || !(colon = strchr(buf, ':')))
			cli_usage(c, "--%s: \"%s\": expected UMIN:UMAX, e.g. 0.05:2", ti->name, arg);
		*colon = '\0';
		o->target.value = cli_quantity(c, ti->name, buf, ti->si_unit);
		o->target.value2 = cli_quantity(c, ti->name, colon + 1, ti->si_unit);
	} else {
		o->target.value = cli_quantity(c, ti->name, arg, ti->si_unit);
	}
}

static void help(void)
{
	printf("Usage: whisker-design [OPTIONS] [FILE...]\n"
	       "Predict K, B, J, fn, fd, fr, zeta, sigma, ts, k*, f_bend, a, umin, umax and\n"
	       "the model-validity warnings of a whisker sensor design, or solve for the\n"
	       "modulus, length or membrane thickness that meets a target.  With no FILE,\n"
	       "one design from the options; each FILE (- for standard input) is a CSV of\n"
	       "design rows whose columns name parameters (length, modulus, ..., preset,\n"
	       "medium, target_fr, u_modulus; units in headers such as length[mm]); every\n"
	       "row comes back with the computed columns appended.\n\n");
	cli_help_params(stdout);
	printf("\nInverse design (MODEL.md section 5):\n");
	for (size_t i = 0; i < whisker_target_count(); i++) {
		const whisker_target_info *t = whisker_target_get(i);
		char opt[64];
		snprintf(opt, sizeof opt, "--%s X", t->name);
		printf("      %-26s %s [%s]\n", opt, t->help, t->si_unit);
	}
	printf("      --solve P                  modulus (default), length or thickness\n"
	       "      --damping M                auto (default), fixed (B kept) or kelvin-voigt\n"
	       "                                 (b1 = tau k1, tau = viscosity/modulus)\n"
	       "      --root R                   low (default, zeta < 1/2) or high\n"
	       "\nMaterials:\n"
	       "      --materials[=FILE]         rank the membrane materials of FILE (default:\n"
	       "                                 the shipped data/materials.csv) for the target\n"
	       "      --top N                    only the N best\n"
	       "\nUncertainty:\n"
	       "      --u-NAME X                 standard uncertainty of parameter NAME (same\n"
	       "                                 unit); adds u_ columns by first-order (GUM)\n"
	       "                                 propagation\n"
	       "      --mc N                     u_ columns from N Monte Carlo samples instead\n"
	       "      --seed S                   Monte Carlo seed (default 1)\n"
	       "\nSweeps and sharding:\n"
	       "      --sweep NAME=START:STOP:COUNT      COUNT values from START to STOP (units allowed;\n"
	       "                                 NAME a parameter or a target)\n"
	       "      --sweep NAME=log:START:STOP:COUNT  the same, logarithmically spaced\n"
	       "                                 several sweeps: their Cartesian product, the last fastest\n"
	       "      --shard K/N                only the K-th of N contiguous parts of the rows; the\n"
	       "                                 header comes with part 1 only, so the N outputs\n"
	       "                                 concatenated equal the unsharded output\n"
	       "      --jobs N                   compute a sweep in N threads (same output for any N)\n\n");
	cli_help_common(stdout);
	printf("\nOutput columns:\n");
	printf("  %-12s with a target: ok, or why there is no solution\n", "status");
	printf("  %-12s with a target: the parameter solved for, its value, the other root, the bound\n",
	       "solved...");
	for (size_t i = 0; i < whisker_output_count(); i++) {
		const whisker_output_info *out = whisker_output_get(i);
		printf("  %-12s %s [%s]\n", out->name, out->help, out->unit);
	}
	printf("  %-12s warning codes W01..W15, \":severe\" where it applies\n", "warnings");
	printf("\nExit status: 0 ok, 1 no solution or a warning under --strict, 64 usage,\n"
	       "65 bad data, 66 cannot open input, 73 cannot create output, 74 I/O error.\n"
	       "See whisker-design(1) and whisker(7).\n");
}

static void parse_options(int argc, char **argv, options *o)
{
	const struct option *opts = cli_options(prog_options(), 1);
	cli *c = &o->c;
	int opt;

	cli_init(c, "whisker-design");
	o->ref_speed = NAN;
	o->seed = 1;
	for (size_t i = 0; i < MAX_PARAMS; i++)
		o->u[i] = 0;
	opterr = 0;
	while ((opt = getopt_long(argc, argv, ":o:", opts, NULL)) != -1) {
		unsigned long long v;

		if (opt == CLI_OPT_HELP) {
			help();
			exit(cli_exit_stdout(c));
		}
		if (opt == '?')
			cli_usage(c, "unknown option %s", argv[optind - 1]);
		if (opt == ':')
			cli_usage(c, "option %s needs a value", argv[optind - 1]);
		switch (opt) {
		case OPT_SWEEP: parse_sweep(o, optarg); continue;
		case OPT_SHARD: parse_shard(o, optarg); continue;
		case OPT_JOBS:
			if (parse_count(optarg, &v) || v > MAX_JOBS)
				cli_usage(c, "--jobs: \"%s\": expected a whole number from 1 to %d", optarg, MAX_JOBS);
			o->jobs = (int)v;
			continue;
		case OPT_SOLVE:
			if (whisker_solve_parse(optarg, &o->solve))
				cli_usage(c, "--solve: \"%s\": expected modulus, length or thickness", optarg);
			o->solve_given = 1;
			continue;
		case OPT_DAMPING:
			if (whisker_damping_parse(optarg, &o->damping))
				cli_usage(c, "--damping: \"%s\": expected auto, fixed or kelvin-voigt", optarg);
			o->damping_given = 1;
			continue;
		case OPT_ROOT:
			if (whisker_root_parse(optarg, &o->root))
				cli_usage(c, "--root: \"%s\": expected low or high", optarg);
			o->root_given = 1;
			continue;
		case OPT_MATERIALS:
			o->materials = 1;
			if (optarg && !*optarg)
				cli_usage(c, "--materials=FILE: empty file name");
			o->materials_path = optarg;
			continue;
		case OPT_TOP:
			if (parse_count(optarg, &o->top))
				cli_usage(c, "--top: \"%s\": expected a positive whole number", optarg);
			continue;
		case OPT_MC:
			if (parse_count(optarg, &o->mc) || o->mc < 2 || o->mc > 100000000)
				cli_usage(c, "--mc: \"%s\": expected a number of samples from 2 to 1e8", optarg);
			continue;
		case OPT_SEED:
			if (parse_count(optarg, &o->seed) && strcmp(optarg, "0"))
				cli_usage(c, "--seed: \"%s\": expected a whole number", optarg);
			if (!strcmp(optarg, "0"))
				o->seed = 0;
			continue;
		default:
			break;
		}
		if (opt >= OPT_TARGET && opt < OPT_TARGET + 20) {
			parse_target(o, (size_t)(opt - OPT_TARGET), optarg);
			continue;
		}
		if (opt >= OPT_U && opt < OPT_U + MAX_PARAMS) {
			size_t id = (size_t)(opt - OPT_U);
			const whisker_param_info *p = whisker_param_get(id);
			double u = cli_quantity(c, p->name + 0, optarg, p->si_unit);
			if (!(u >= 0))
				cli_usage(c, "--u-%s: an uncertainty must not be negative", p->name);
			o->u[id] = u;
			o->has_u = 1;
			continue;
		}
		if (!cli_option(c, opt, optarg))
			cli_usage(c, "unhandled option %s", argv[optind - 1]);
	}
	o->files = argv + optind;
	o->nfiles = argc - optind;
	if (o->has_target) {
		o->target.value2 = o->target.kind == WHISKER_TARGET_SENS ? o->ref_speed : o->target.value2;
		if (o->target.kind == WHISKER_TARGET_SENS && !isfinite(o->ref_speed))
			cli_usage(c, "--target-sensitivity needs --reference-speed");
	} else if (isfinite(o->ref_speed)) {
		cli_usage(c, "--reference-speed goes with --target-sensitivity");
	}
	for (int i = 0; i < o->nsweep; i++)
		if (o->sw[i].id < 0 && (!o->has_target ||
		    whisker_target_get((size_t)o->sw[i].target)->kind != o->target.kind))
			cli_usage(c, "--sweep %s needs the same target given as an option (it sets its value)",
			          o->sw[i].column);
	if ((o->solve_given || o->damping_given || o->root_given) && !o->has_target && !o->nfiles)
		cli_usage(c, "--solve, --damping and --root go with a target (--target-fr, ...)");
	o->target.solve = o->solve;
	o->target.damping = o->damping;
	o->target.root = o->root;
	if (o->materials && !o->has_target)
		cli_usage(c, "--materials ranks for a target: give --target-fr (or -fn, -fd, -sensitivity, -umax)");
	if (o->materials && (o->nsweep || o->nfiles || o->shard_n))
		cli_usage(c, "--materials takes its rows from the materials file: no FILE, --sweep or --shard");
	if (o->top && !o->materials)
		cli_usage(c, "--top goes with --materials");
	if (o->mc && !o->has_u)
		cli_usage(c, "--mc needs at least one --u-NAME uncertainty");
	if (o->nsweep && o->nfiles)
		cli_usage(c, "--sweep makes the designs itself: give no FILE with it");
	if (o->shard_n && !o->nsweep && !o->nfiles)
		cli_usage(c, "--shard splits a sweep or a batch FILE; there is only one design");
	if (o->jobs > 1 && !o->nsweep)
		cli_usage(c, "--jobs applies to --sweep");
	for (int i = 0; o->shard_n && i < o->nfiles; i++)
		if (!strcmp(o->files[i], "-"))
			cli_usage(c, "--shard needs files it can read twice (to count rows), not standard input");
	c->hide_header = o->shard_n && o->shard_k > 1;
}

static int option_given(const cli *c, const char *name)
{
	long id = whisker_param_lookup(name);
	for (size_t k = 0; k < c->nset; k++)
		if ((long)c->set_id[k] == id)
			return 1;
	return 0;
}

/* ------------------------------------------------------------------ */
/* One design: solve (with a target), predict, propagate uncertainty   */

typedef struct {
	whisker_prediction p;
	int ok;                 /* p holds a prediction                  */
	char status[400];       /* "ok" or why there is no solution      */
	const char *solved;     /* parameter name solved for             */
	double value, alt_value, limit;
	double u_out[MAX_OUT];  /* by output column                      */
} result;

/* The column layout, fixed before the first row. */
typedef struct {
	int target;             /* status and solution columns           */
	int unc;                /* u_ columns                            */
	size_t idx[MAX_OUT], nidx;
	char uname[MAX_OUT][40];
} layout;

static size_t pick_outputs(int have_speed, int have_freq, size_t *idx)
{
	size_t n = 0;
	for (size_t i = 0; i < whisker_output_count() && n < MAX_OUT; i++) {
		int need = whisker_output_get(i)->needs;
		if (need == 0 || (need == 1 && have_speed) || (need == 2 && have_freq))
			idx[n++] = i;
	}
	return n;
}

static void layout_init(layout *L, int target, int unc, int have_speed, int have_freq)
{
	memset(L, 0, sizeof *L);
	L->target = target;
	L->unc = unc;
	L->nidx = pick_outputs(have_speed, have_freq, L->idx);
	for (size_t k = 0; k < L->nidx; k++)
		snprintf(L->uname[k], sizeof L->uname[k], "u_%s", whisker_output_get(L->idx[k])->name);
}

static size_t layout_names(const layout *L, const char **names, size_t n)
{
	if (L->target) {
		names[n++] = "status";
		names[n++] = "solved";
		names[n++] = "solved_value";
		names[n++] = "alt_value";
		names[n++] = "limit";
	}
	for (size_t k = 0; k < L->nidx; k++)
		names[n++] = whisker_output_get(L->idx[k])->name;
	for (size_t k = 0; L->unc && k < L->nidx; k++)
		names[n++] = L->uname[k];
	names[n++] = "warnings";
	return n;
}

static void num_or_null(whisker_writer *w, double v)
{
	if (isfinite(v))
		whisker_writer_num(w, v);
	else
		whisker_writer_null(w);
}

static void write_result(whisker_writer *w, const layout *L, const result *r)
{
	char codes[256];

	if (L->target) {
		whisker_writer_str(w, r->status);
		whisker_writer_str(w, r->solved ? r->solved : "");
		num_or_null(w, r->ok ? r->value : NAN);
		num_or_null(w, r->ok ? r->alt_value : NAN);
		num_or_null(w, r->limit);
	}
	{
		double v[2 * MAX_OUT];
		size_t n = 0;
		for (size_t k = 0; k < L->nidx; k++)
			v[n++] = r->ok ? whisker_output_value(&r->p, L->idx[k]) : NAN;
		for (size_t k = 0; L->unc && k < L->nidx; k++)
			v[n++] = r->ok ? r->u_out[L->idx[k]] : NAN;
		whisker_writer_nums(w, v, n);
	}
	whisker_warnings_codes(&r->p.warn, codes, sizeof codes);
	whisker_writer_str(w, codes);
}

/* A target with no solution is a row status (exit 1 for one design);
 * any other failure is returned. */
static whisker_status evaluate(const options *o, const whisker_design *d,
                               const whisker_target *t, const double *u,
                               int text, result *r, whisker_error *err)
{
	whisker_design solved;
	const whisker_design *use = d;
	whisker_status st;

	r->ok = 0;
	r->solved = NULL;
	r->value = r->alt_value = r->limit = NAN;
	snprintf(r->status, sizeof r->status, "ok");
	if (t) {
		whisker_solution sol;
		r->solved = whisker_solve_name(t->solve);
		st = whisker_solve(d, t, &sol, err);
		r->limit = sol.limit;
		if (st == WHISKER_ENOSOLUTION) {
			snprintf(r->status, sizeof r->status, "%.399s", err->msg);
			memset(&r->p, 0, offsetof(whisker_prediction, warn));
			r->p.warn.mask = r->p.warn.severe = 0;
			r->p.warn.notext = 1;
			whisker_warn(&r->p.warn, WHISKER_W13, 0, "%s", err->msg);
			return WHISKER_OK;
		}
		if (st != WHISKER_OK)
			return st;
		r->value = sol.value;
		r->alt_value = sol.has_alt ? sol.alt_value : NAN;
		solved = sol.design;
		use = &solved;
	}
	st = text ? whisker_predict(use, &r->p, err) : whisker_predict_codes(use, &r->p, err);
	if (st != WHISKER_OK)
		return st;
	r->ok = 1;
	if (u) {
		size_t cnt[MAX_OUT], rej;
		double mean[MAX_OUT];
		if (o->mc)
			st = whisker_monte_carlo(use, u, (size_t)o->mc, o->seed, mean, r->u_out, cnt, &rej, err);
		else
			st = whisker_gum(use, u, 0, NULL, r->u_out, NULL, err);
		if (st != WHISKER_OK)
			return st;
	}
	return WHISKER_OK;
}

static int strict_fail(cli *c, const whisker_warnings *w, const char *where)
{
	whisker_error err;
	int code = 1, more = -1;

	while (!(w->mask & (1u << code)))
		code++;
	for (int k = 1; k < WHISKER_NWARN; k++)
		more += (w->mask >> k) & 1;
	whisker_fail(&err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
	             "%s%s--strict: warning W%02d: %s%s", where ? where : "",
	             where ? ": " : "", code, w->text[code],
	             more > 0 ? " (and more warnings)" : "");
	return cli_fail(c, WHISKER_ENOSOLUTION, &err);
}

static int single(options *o)
{
	cli *c = &o->c;
	whisker_design d;
	result r;
	whisker_error err;
	whisker_status st;
	layout L;
	const char *names[3 * MAX_OUT];
	size_t n;

	whisker_design_defaults(&d);
	st = cli_apply_design(c, &d, NULL, &err);
	if (st == WHISKER_OK)
		st = evaluate(o, &d, o->has_target ? &o->target : NULL, o->has_u ? o->u : NULL, 1, &r, &err);
	if (st != WHISKER_OK)
		return cli_fail(c, st, &err);
	if (!r.ok) {
		whisker_fail(&err, WHISKER_ENOSOLUTION, NULL, 0, NULL, "no solution: %s", r.status);
		return cli_fail(c, WHISKER_ENOSOLUTION, &err);
	}
	if (c->strict && r.p.warn.mask)
		return strict_fail(c, &r.p.warn, NULL);
	cli_warnings(c, &r.p.warn, NULL);
	layout_init(&L, o->has_target, o->has_u, option_given(c, "speed"), option_given(c, "frequency"));
	n = layout_names(&L, names, 0);
	st = cli_open_output(c, n, names, &err);
	if (st == WHISKER_OK) {
		write_result(c->w, &L, &r);
		st = whisker_writer_endrow(c->w, &err);
	}
	return cli_finish(c, st, &err);
}

/* ------------------------------------------------------------------ */
/* Warning counts over many rows: one summary line per code            */

typedef struct {
	long rows[WHISKER_NWARN];
	char where[WHISKER_NWARN][300];
	char text[WHISKER_NWARN][200];
} warn_tally;

static void tally_summary(const cli *c, const warn_tally *t, const char *what)
{
	for (int code = 1; code < WHISKER_NWARN; code++) {
		if (!t->rows[code])
			continue;
		fprintf(stderr, "%s: %s%swarning: W%02d in %ld %s%s (first: %s)\n", c->prog,
		        t->where[code], t->where[code][0] ? ": " : "", code, t->rows[code], what,
		        t->rows[code] == 1 ? "" : "s", t->text[code]);
	}
}

/* ------------------------------------------------------------------ */
/* Batch: one result per input row                                     */

typedef struct {
	whisker_design base;     /* defaults + preset + options, made once */
	whisker_design row_base; /* the same for the last row preset seen  */
	char row_preset[64];
	long param_col[MAX_PARAMS];
	long u_col[MAX_PARAMS];
	long target_col;         /* the target's column (value)            */
	long value2_col;         /* reference_speed column                 */
	long preset_col, medium_col;
	int has_target, has_u;
	whisker_target target;   /* kind and options; value from column    */
	layout L;
	size_t ncols;
	char **hdr;              /* raw header of the first file */
	unsigned long long row, lo, hi; /* global row index and shard range */
	warn_tally tally;
} batch;

static long header_line(const whisker_csv *csv)
{
	long l = whisker_csv_line(csv);
	return l > 0 ? l : 1;
}

static whisker_status map_columns(options *o, whisker_csv *csv, batch *b,
                                  whisker_error *err)
{
	size_t nc = whisker_csv_ncols(csv);
	int known = 0;
	const char *path = whisker_csv_path(csv);

	b->preset_col = b->medium_col = b->target_col = b->value2_col = -1;
	for (size_t id = 0; id < MAX_PARAMS; id++)
		b->param_col[id] = b->u_col[id] = -1;
	for (size_t col = 0; col < nc; col++) {
		const char *name = whisker_csv_colname(csv, col);
		long id = whisker_param_lookup(name), ti;
		whisker_status st;

		if (id >= 0 && id < MAX_PARAMS) {
			if (b->param_col[id] >= 0)
				return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), NULL,
				                    "two columns for parameter %s: \"%s\" and \"%s\"",
				                    whisker_param_get((size_t)id)->column,
				                    whisker_csv_colraw(csv, (size_t)b->param_col[id]),
				                    whisker_csv_colraw(csv, col));
			st = whisker_csv_set_unit(csv, col, whisker_param_get((size_t)id)->si_unit, err);
			if (st != WHISKER_OK)
				return st;
			b->param_col[id] = (long)col;
			known++;
		} else if (!strncasecmp(name, "u_", 2) && (id = whisker_param_lookup(name + 2)) >= 0 &&
		           id < MAX_PARAMS) {
			st = whisker_csv_set_unit(csv, col, whisker_param_get((size_t)id)->si_unit, err);
			if (st != WHISKER_OK)
				return st;
			b->u_col[id] = (long)col;
			b->has_u = 1;
		} else if ((ti = whisker_target_lookup(name)) >= 0) {
			const whisker_target_info *t = whisker_target_get((size_t)ti);
			if (t->kind == WHISKER_TARGET_RANGE)
				return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), name,
				                    "a speed-range target is an option only (--target-range UMIN:UMAX)");
			if (t->is_value2) {
				b->value2_col = (long)col;
			} else {
				if (b->target_col >= 0 || (o->has_target && o->target.kind != t->kind))
					return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), name,
					                    "only one target at a time");
				b->target_col = (long)col;
				whisker_target_init(&b->target, t->kind, NAN, o->solve);
				b->target.damping = o->damping;
				b->target.root = o->root;
			}
			st = whisker_csv_set_unit(csv, col, t->si_unit, err);
			if (st != WHISKER_OK)
				return st;
			known++;
		} else if (!strcasecmp(name, "preset")) {
			b->preset_col = (long)col;
			known++;
		} else if (!strcasecmp(name, "medium")) {
			b->medium_col = (long)col;
			known++;
		}
	}
	if (!known)
		return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), NULL,
		                    "no design parameter columns (expected names such as length, modulus, k1, preset; see --help)");
	if (b->target_col < 0 && o->has_target)
		b->target = o->target;
	b->has_target = b->target_col >= 0 || o->has_target;
	b->has_u |= o->has_u;
	if (b->has_target && b->target.kind == WHISKER_TARGET_SENS && b->value2_col < 0 &&
	    !isfinite(o->ref_speed))
		return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), NULL,
		                    "target_sensitivity needs a reference_speed column or --reference-speed");
	if (b->value2_col >= 0 && !(b->has_target && b->target.kind == WHISKER_TARGET_SENS))
		return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), "reference_speed",
		                    "reference_speed goes with target_sensitivity");
	if (b->target_col >= 0 && b->target.kind == WHISKER_TARGET_SENS && b->value2_col < 0)
		b->target.value2 = o->ref_speed;
	return WHISKER_OK;
}

static whisker_status row_design(options *o, whisker_csv *csv, batch *b,
                                 whisker_design *d, whisker_target *t,
                                 double *u, whisker_error *err)
{
	cli *c = &o->c;
	const char *preset = NULL;
	whisker_status st;

	if (b->preset_col >= 0)
		preset = whisker_csv_field(csv, (size_t)b->preset_col);
	if (!preset || !*preset) {
		*d = b->base;
	} else if (!strcmp(preset, b->row_preset)) {
		*d = b->row_base;
	} else {
		whisker_design_defaults(d);
		st = cli_apply_design(c, d, preset, err);
		if (st != WHISKER_OK) {
			char msg[sizeof err->msg];
			snprintf(msg, sizeof msg, "%s", err->msg);
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
			                    "preset", "%s", msg);
		}
		snprintf(b->row_preset, sizeof b->row_preset, "%s", preset);
		b->row_base = *d;
	}
	if (b->medium_col >= 0) {
		const char *m = whisker_csv_field(csv, (size_t)b->medium_col);
		if (!strcasecmp(m, "water"))
			whisker_medium_apply(d, WHISKER_WATER, WHISKER_SRC_ROW);
		else if (!strcasecmp(m, "air"))
			whisker_medium_apply(d, WHISKER_AIR, WHISKER_SRC_ROW);
		else if (*m)
			return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
			                    "medium", "expected water or air: \"%s\"", m);
	}
	for (size_t id = 0; id < MAX_PARAMS && id < whisker_param_count(); id++) {
		double v;
		if (b->param_col[id] >= 0) {
			st = whisker_csv_number(csv, (size_t)b->param_col[id], &v, err);
			if (st != WHISKER_OK)
				return st;
			whisker_param_set(d, id, v, WHISKER_SRC_ROW);
		}
		u[id] = o->u[id];
		if (b->u_col[id] >= 0) {
			st = whisker_csv_number(csv, (size_t)b->u_col[id], &u[id], err);
			if (st != WHISKER_OK)
				return st;
			if (u[id] < 0)
				return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv),
				                    whisker_csv_colraw(csv, (size_t)b->u_col[id]),
				                    "an uncertainty must not be negative");
		}
	}
	*t = b->target;
	if (b->target_col >= 0) {
		st = whisker_csv_number(csv, (size_t)b->target_col, &t->value, err);
		if (st != WHISKER_OK)
			return st;
	}
	if (b->value2_col >= 0) {
		st = whisker_csv_number(csv, (size_t)b->value2_col, &t->value2, err);
		if (st != WHISKER_OK)
			return st;
	}
	return WHISKER_OK;
}

/* Copy of a message, so that err can be refilled from it. */
static whisker_status fail_at(whisker_error *err, whisker_status st,
                              const whisker_csv *csv, const char *prefix)
{
	char msg[sizeof err->msg];
	snprintf(msg, sizeof msg, "%s%s", prefix, err->msg);
	return whisker_fail(err, st, whisker_csv_path(csv), whisker_csv_line(csv), NULL, "%s", msg);
}

static void tally_row(warn_tally *t, const options *o, const whisker_design *d,
                      const whisker_target *tg, const result *r, const char *where)
{
	result full;
	int have = 0;
	whisker_error e;

	for (int code = 1; code < WHISKER_NWARN; code++) {
		if (!((r->p.warn.mask >> code) & 1))
			continue;
		if (!t->rows[code]++) {
			/* the first row of a code: make its message now */
			if (!have)
				have = evaluate(o, d, tg, NULL, 1, &full, &e) == WHISKER_OK;
			snprintf(t->where[code], sizeof t->where[code], "%s", where);
			if (code == WHISKER_W13)
				snprintf(t->text[code], sizeof t->text[code], "%.199s", r->status);
			else
				snprintf(t->text[code], sizeof t->text[code], "%s", have ? full.p.warn.text[code] : "");
		}
	}
}

static whisker_status batch_file(options *o, batch *b, const char *path, int first,
                                 whisker_error *err)
{
	cli *c = &o->c;
	whisker_csv *csv;
	whisker_status st = whisker_csv_open(&csv, path, err);
	long rows = 0;

	if (st != WHISKER_OK)
		return st;
	st = map_columns(o, csv, b, err);
	if (st == WHISKER_OK && first) {
		const char *names[300];
		size_t nc = whisker_csv_ncols(csv), n = 0;
		if (nc + 3 * MAX_OUT > sizeof names / sizeof names[0]) {
			st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), 1, NULL, "too many columns (%zu)", nc);
			goto out;
		}
		b->ncols = nc;
		b->hdr = calloc(nc, sizeof *b->hdr);
		for (size_t col = 0; b->hdr && col < nc; col++) {
			b->hdr[col] = strdup(whisker_csv_colraw(csv, col));
			names[n++] = b->hdr[col];
		}
		layout_init(&b->L, b->has_target, b->has_u,
		            b->param_col[whisker_param_lookup("speed")] >= 0 || option_given(c, "speed"),
		            b->param_col[whisker_param_lookup("frequency")] >= 0 || option_given(c, "frequency"));
		n = layout_names(&b->L, names, n);
		st = cli_open_output(c, n, names, err);
	} else if (st == WHISKER_OK) {
		int same = whisker_csv_ncols(csv) == b->ncols;
		for (size_t col = 0; same && col < b->ncols; col++)
			same = !strcmp(b->hdr[col], whisker_csv_colraw(csv, col));
		if (!same)
			st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv), NULL,
			                  "columns differ from those of the first file");
	}
	while (st == WHISKER_OK) {
		whisker_design d;
		whisker_target t;
		double u[MAX_PARAMS];
		result r;
		int got;

		st = whisker_csv_next(csv, &got, err);
		if (st != WHISKER_OK || !got)
			break;
		rows++;
		if (b->row++ < b->lo || b->row > b->hi)
			continue; /* another shard's row */
		st = row_design(o, csv, b, &d, &t, u, err);
		if (st == WHISKER_OK)
			st = evaluate(o, &d, b->has_target ? &t : NULL, b->has_u ? u : NULL, 0, &r, err);
		if (st != WHISKER_OK) {
			/* a bad value in a row is a data error at that row */
			if (st == WHISKER_EUSAGE)
				st = fail_at(err, WHISKER_EDATA, csv, "");
			if (st == WHISKER_EDATA && c->skip_bad) {
				c->skipped++;
				st = WHISKER_OK;
				continue;
			}
			break;
		}
		if (r.p.warn.mask) {
			char where[300];
			snprintf(where, sizeof where, "%s:%ld", whisker_csv_path(csv), whisker_csv_line(csv));
			if (c->strict) {
				result full;
				if (r.ok)
					evaluate(o, &d, b->has_target ? &t : NULL, NULL, 1, &full, err);
				else
					full = r;
				if (!r.ok)
					snprintf(full.p.warn.text[WHISKER_W13], sizeof full.p.warn.text[0], "%.199s", r.status);
				whisker_csv_close(csv);
				exit(strict_fail(c, &full.p.warn, where));
			}
			tally_row(&b->tally, o, &d, b->has_target ? &t : NULL, &r, where);
		}
		for (size_t col = 0; col < b->ncols; col++)
			whisker_writer_raw(c->w, whisker_csv_field(csv, col), whisker_csv_field_len(csv, col));
		write_result(c->w, &b->L, &r);
		st = whisker_writer_endrow(c->w, err);
	}
	if (st == WHISKER_OK && rows == 0)
		st = whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), header_line(csv),
		                  NULL, "no data rows");
out:
	whisker_csv_close(csv);
	return st;
}

/* Data rows of a file (a first pass, for --shard). */
static whisker_status count_rows(const char *path, unsigned long long *n,
                                 whisker_error *err)
{
	whisker_csv *csv;
	whisker_status st = whisker_csv_open(&csv, path, err);
	int got = 1;

	*n = 0;
	while (st == WHISKER_OK) {
		st = whisker_csv_next(csv, &got, err);
		if (st != WHISKER_OK || !got)
			break;
		++*n;
	}
	if (csv)
		whisker_csv_close(csv);
	return st;
}

/* Rows [lo, hi) of shard k of n: contiguous, so the parts concatenate. */
static void shard_range(unsigned long long total, unsigned long long k,
                        unsigned long long n, unsigned long long *lo,
                        unsigned long long *hi)
{
	if (!n) {
		*lo = 0;
		*hi = total;
		return;
	}
	*lo = (unsigned long long)((unsigned __int128)total * (k - 1) / n);
	*hi = (unsigned long long)((unsigned __int128)total * k / n);
}

static int run_batch(options *o)
{
	cli *c = &o->c;
	batch *b = calloc(1, sizeof *b);
	whisker_error err;
	whisker_status st;
	int rc;

	if (!b)
		return cli_fail(c, WHISKER_ENOMEM, NULL);
	whisker_design_defaults(&b->base);
	st = cli_apply_design(c, &b->base, NULL, &err);
	b->lo = 0;
	b->hi = ~0ULL;
	if (st == WHISKER_OK && o->shard_n) {
		unsigned long long total = 0;
		for (int i = 0; i < o->nfiles && st == WHISKER_OK; i++) {
			unsigned long long nrows;
			st = count_rows(o->files[i], &nrows, &err);
			total += nrows;
		}
		shard_range(total, o->shard_k, o->shard_n, &b->lo, &b->hi);
	}
	for (int i = 0; i < o->nfiles && st == WHISKER_OK; i++)
		st = batch_file(o, b, o->files[i], i == 0, &err);
	if (st == WHISKER_OK)
		tally_summary(c, &b->tally, "row");
	rc = cli_finish(c, st, &err);
	for (size_t col = 0; b->hdr && col < b->ncols; col++)
		free(b->hdr[col]);
	free(b->hdr);
	free(b);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Sweeps: the Cartesian product of --sweep ranges, streamed           */

static double sweep_value(const sweep *sw, unsigned long long i)
{
	double t;
	if (sw->count == 1)
		return sw->a;
	if (i == sw->count - 1)
		return sw->b;
	t = (double)i / (double)(sw->count - 1);
	/* by index, not by accumulation: every shard computes the same values */
	return sw->log ? sw->a * pow(sw->b / sw->a, t) : sw->a + (sw->b - sw->a) * t;
}

typedef struct {
	const options *o;
	const whisker_design *base;
	const layout *L;
	whisker_writer *w;        /* where rows go                   */
	long warn_rows[WHISKER_NWARN];
	unsigned long long first_warn[WHISKER_NWARN];
	unsigned long long fail_row;
	int failed;               /* 1 error, 2 strict warning, 3 write error */
	whisker_error err;
	unsigned long long lo, hi; /* the block to do next            */
} sweep_part;

static void sweep_design(const options *o, const whisker_design *base,
                         unsigned long long r, whisker_design *d,
                         whisker_target *t, double *v)
{
	unsigned long long q = r;

	*d = *base;
	*t = o->target;
	/* the last sweep varies fastest */
	for (int i = o->nsweep - 1; i >= 0; i--) {
		v[i] = sweep_value(&o->sw[i], q % o->sw[i].count);
		q /= o->sw[i].count;
		if (o->sw[i].id >= 0)
			whisker_param_set(d, (size_t)o->sw[i].id, v[i], WHISKER_SRC_ROW);
		else if (whisker_target_get((size_t)o->sw[i].target)->is_value2)
			t->value2 = v[i];
		else
			t->value = v[i];
	}
}

static void sweep_rows(sweep_part *part)
{
	const options *o = part->o;

	for (unsigned long long r = part->lo; r < part->hi && !part->failed; r++) {
		whisker_design d;
		whisker_target t;
		result res;
		double v[MAX_SWEEPS];

		sweep_design(o, part->base, r, &d, &t, v);
		if (evaluate(o, &d, o->has_target ? &t : NULL, o->has_u ? o->u : NULL, 0, &res,
		             &part->err) != WHISKER_OK) {
			part->failed = 1;
			part->fail_row = r;
			break;
		}
		if (res.p.warn.mask) {
			if (o->c.strict) {
				part->failed = 2;
				part->fail_row = r;
				break;
			}
			for (int code = 1; code < WHISKER_NWARN; code++)
				if ((res.p.warn.mask >> code) & 1)
					if (!part->warn_rows[code]++)
						part->first_warn[code] = r;
		}
		whisker_writer_nums(part->w, v, (size_t)o->nsweep);
		write_result(part->w, part->L, &res);
		if (whisker_writer_endrow(part->w, &part->err) != WHISKER_OK) {
			part->failed = 3;
			part->fail_row = r;
			break;
		}
	}
}

static void *sweep_worker(void *arg)
{
	sweep_rows(arg);
	return NULL;
}

/* Rows per block and thread: big enough that a round's synchronisation is
 * noise, small enough that memory stays flat (a few MB per thread). */
#define SWEEP_BLOCK 8192ULL

static int run_sweep(options *o)
{
	cli *c = &o->c;
	whisker_design base, d;
	whisker_target t;
	layout L;
	sweep_part *parts;
	pthread_t tid[MAX_JOBS];
	int started[MAX_JOBS];
	whisker_error err;
	whisker_status st;
	unsigned long long total = 1, lo, hi;
	const char *names[3 * MAX_OUT + MAX_SWEEPS];
	size_t n = 0;
	int rc, jobs = o->jobs > 0 ? o->jobs : 1, have_speed, have_freq;
	int nparts, cur = 0, prev_used = 0;
	warn_tally tally;
	double v[MAX_SWEEPS];

	for (int i = 0; i < o->nsweep; i++) {
		if (total > (1ULL << 53) / o->sw[i].count)
			cli_usage(c, "--sweep: more than 2^53 designs");
		total *= o->sw[i].count;
	}
	shard_range(total, o->shard_k, o->shard_n, &lo, &hi);
	whisker_design_defaults(&base);
	st = cli_apply_design(c, &base, NULL, &err);
	if (st != WHISKER_OK)
		return cli_fail(c, st, &err);
	have_speed = option_given(c, "speed");
	have_freq = option_given(c, "frequency");
	for (int i = 0; i < o->nsweep; i++) {
		names[n++] = o->sw[i].column;
		have_speed |= !strcmp(o->sw[i].column, "speed");
		have_freq |= !strcmp(o->sw[i].column, "frequency");
	}
	layout_init(&L, o->has_target, o->has_u, have_speed, have_freq);
	n = layout_names(&L, names, n);
	st = cli_open_output(c, n, names, &err);
	/* two sets of parts: one being formatted, one being written */
	nparts = jobs > 1 ? 2 * jobs : 1;
	parts = calloc((size_t)nparts, sizeof *parts);
	if (!parts && st == WHISKER_OK)
		st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	for (int k = 0; k < nparts && st == WHISKER_OK; k++) {
		parts[k].o = o;
		parts[k].base = &base;
		parts[k].L = &L;
		if (jobs == 1)
			parts[k].w = c->w;
		else if ((st = whisker_writer_open_mem(&parts[k].w, c->format, c->precision, &err)) == WHISKER_OK)
			st = whisker_writer_header(parts[k].w, n, names, &err);
	}
	/* Rounds: thread k formats block k of a round into memory; while the
	 * workers do a round the main thread writes the previous one out, in
	 * row order, so the output is the same whatever the number of threads
	 * and the kernel's copying overlaps the formatting. */
	for (unsigned long long r0 = lo; st == WHISKER_OK && (r0 < hi || prev_used);) {
		sweep_part *P = parts + cur * jobs, *Q = parts + (1 - cur) * jobs, *bp = NULL;
		int used = 0;
		for (int k = 0; k < jobs && r0 < hi; k++, used++) {
			unsigned long long step = jobs == 1 ? hi - r0 : SWEEP_BLOCK;
			P[k].lo = r0;
			P[k].hi = hi - r0 < step ? hi : r0 + step;
			r0 = P[k].hi;
		}
		if (jobs == 1) {
			sweep_rows(&P[0]);
			if (P[0].failed)
				bp = &P[0];
		} else {
			for (int k = 0; k < used; k++)
				started[k] = pthread_create(&tid[k], NULL, sweep_worker, &P[k]) == 0;
			for (int k = 0; k < prev_used && !bp; k++) {
				size_t len;
				const char *buf;
				if (Q[k].failed) {
					bp = &Q[k];
					break;
				}
				buf = whisker_writer_mem(Q[k].w, &len);
				whisker_writer_bytes(c->w, buf, len);
				whisker_writer_mem_reset(Q[k].w);
			}
			for (int k = 0; k < used; k++) {
				if (started[k])
					pthread_join(tid[k], NULL);
				else
					sweep_rows(&P[k]); /* no thread: do it here */
			}
			prev_used = used;
			cur = 1 - cur;
		}
		if (!bp)
			continue;
		if (bp->failed == 2) {
			result full;
			sweep_design(o, &base, bp->fail_row, &d, &t, v);
			evaluate(o, &d, o->has_target ? &t : NULL, NULL, 1, &full, &err);
			if (!full.ok)
				snprintf(full.p.warn.text[WHISKER_W13], sizeof full.p.warn.text[0], "%.199s", full.status);
			for (int k = 0; jobs > 1 && k < nparts; k++)
				whisker_writer_close(parts[k].w, 0, NULL);
			free(parts);
			return strict_fail(c, &full.p.warn, NULL);
		}
		if (bp->failed == 3) {
			err = bp->err;
			st = WHISKER_EIO;
		} else {
			st = whisker_fail(&err, WHISKER_EUSAGE, NULL, 0, NULL, "sweep row %llu: %s",
			                  bp->fail_row + 1, bp->err.msg);
		}
	}
	/* merge the warning counts; the first row of each code gives the text */
	memset(&tally, 0, sizeof tally);
	for (int code = 1; st == WHISKER_OK && code < WHISKER_NWARN; code++) {
		unsigned long long first = 0;
		long rows = 0;
		result full;
		for (int k = 0; k < nparts; k++) {
			if (!parts[k].warn_rows[code])
				continue;
			if (!rows || parts[k].first_warn[code] < first)
				first = parts[k].first_warn[code];
			rows += parts[k].warn_rows[code];
		}
		if (!rows)
			continue;
		sweep_design(o, &base, first, &d, &t, v);
		evaluate(o, &d, o->has_target ? &t : NULL, NULL, 1, &full, &err);
		tally.rows[code] = rows;
		snprintf(tally.text[code], sizeof tally.text[code], "%.199s",
		         code == WHISKER_W13 ? full.status : full.p.warn.text[code]);
	}
	if (st == WHISKER_OK)
		tally_summary(c, &tally, "sweep row");
	for (int k = 0; parts && jobs > 1 && k < nparts; k++)
		if (parts[k].w)
			whisker_writer_close(parts[k].w, 0, NULL);
	free(parts);
	rc = cli_finish(c, st, &err);
	return rc;
}

/* ------------------------------------------------------------------ */
/* Materials: rank the library for the target                          */

/* The shipped library: $WHISKER_MATERIALS, the installed data directory,
 * or data/materials.csv beside a program run from the build tree. */
static const char *materials_file(const options *o, char *buf, size_t size)
{
	const char *def = whisker_materials_default_path();
	ssize_t n;

	if (o->materials_path)
		return o->materials_path;
	if (getenv("WHISKER_MATERIALS") || access(def, R_OK) == 0)
		return def;
	n = readlink("/proc/self/exe", buf, size - 32);
	if (n > 0) {
		char *slash;
		buf[n] = '\0';
		if ((slash = strrchr(buf, '/'))) {
			strcpy(slash, "/../../data/materials.csv");
			if (access(buf, R_OK) == 0)
				return buf;
		}
	}
	return def;
}

static int run_materials(options *o)
{
	cli *c = &o->c;
	whisker_design base;
	whisker_material *mats = NULL;
	whisker_rank_row *rows = NULL;
	size_t nmat = 0, nranked = 0;
	whisker_error err;
	whisker_status st;
	char pathbuf[4096];
	const char *path = materials_file(o, pathbuf, sizeof pathbuf);
	static const char *const names[] = {
		"rank", "material", "modulus", "modulus_kind", "viscosity", "damping",
		"value", "distance", "K", "fn", "fr", "zeta", "kstar", "umax", "warnings", "note"
	};
	const whisker_target_info *ti = NULL;

	for (size_t i = 0; i < whisker_target_count(); i++)
		if (whisker_target_get(i)->kind == o->target.kind && !whisker_target_get(i)->is_value2)
			ti = whisker_target_get(i);
	whisker_design_defaults(&base);
	st = cli_apply_design(c, &base, NULL, &err);
	if (st == WHISKER_OK)
		st = whisker_materials_read(path, &mats, &nmat, &err);
	if (st == WHISKER_OK && !(rows = calloc(nmat ? nmat : 1, sizeof *rows)))
		st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	if (st == WHISKER_OK)
		st = whisker_materials_rank(&base, &o->target, mats, nmat, rows, &nranked, &err);
	if (st == WHISKER_OK)
		st = cli_open_output(c, sizeof names / sizeof names[0], names, &err);
	for (size_t i = 0; st == WHISKER_OK && i < nmat; i++) {
		const whisker_rank_row *r = &rows[i];
		char codes[256];
		int ranked = r->status == WHISKER_RANK_OK;

		if (o->top && (!ranked || i >= o->top))
			continue; /* --top N: the N best, without the unranked ones */
		if (ranked)
			whisker_writer_num(c->w, (double)(i + 1));
		else
			whisker_writer_null(c->w);
		whisker_writer_str(c->w, r->mat->name);
		num_or_null(c->w, r->mat->E1);
		whisker_writer_str(c->w, r->mat->modulus_kind);
		num_or_null(c->w, r->mat->mu1);
		whisker_writer_str(c->w, !ranked ? "" : r->damping_from_base ? "base b1" : "material");
		num_or_null(c->w, ranked ? r->value : NAN);
		num_or_null(c->w, ranked ? r->distance : NAN);
		num_or_null(c->w, ranked ? r->pred.K : NAN);
		num_or_null(c->w, ranked ? r->pred.fn : NAN);
		num_or_null(c->w, ranked && r->pred.has_fr ? r->pred.fr : NAN);
		num_or_null(c->w, ranked ? r->pred.zeta : NAN);
		num_or_null(c->w, ranked ? r->pred.kstar : NAN);
		num_or_null(c->w, ranked ? r->pred.umax : NAN);
		if (ranked)
			whisker_warnings_codes(&r->pred.warn, codes, sizeof codes);
		else
			codes[0] = '\0';
		whisker_writer_str(c->w, codes);
		whisker_writer_str(c->w, r->note);
		st = whisker_writer_endrow(c->w, &err);
	}
	if (st == WHISKER_OK)
		fprintf(stderr, "%s: %zu of %zu materials ranked by %s (value column) against %s = %g\n",
		        c->prog, nranked, nmat, whisker_target_kind_name(o->target.kind),
		        ti ? ti->name : "target",
		        o->target.kind == WHISKER_TARGET_RANGE ? o->target.value2 : o->target.value);
	free(rows);
	whisker_materials_free(mats);
	return cli_finish(c, st, &err);
}

int main(int argc, char **argv)
{
	options o;

	memset(&o, 0, sizeof o);
	parse_options(argc, argv, &o);
	if (o.materials)
		return run_materials(&o);
	if (o.nsweep)
		return run_sweep(&o);
	return o.nfiles ? run_batch(&o) : single(&o);
}
