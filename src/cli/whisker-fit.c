/* whisker-fit - identify the follicle from lab logs (whisker(7),
 * SCALE FIT, RING-DOWN FIT, MODULE FIT): `scale` (k1 from torque vs angle), `impulse`
 * (sigma, fd, zeta, B, K_dyn / J_eff from a ring-down), `module` (both),
 * `n` (boundary constant across modules).  Thin front end: columns are
 * read with whisker_csv_*, the fits are libwhisker's. */
#include "frame.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <sysexits.h>
#include <unistd.h>

enum { OPT_ARM = CLI_OPT_PROG, OPT_FROM, OPT_TO, OPT_STIFF, OPT_UJ, OPT_UK, OPT_NODRIFT,
       OPT_NOINT, OPT_SIGNAL, OPT_ANGLE, OPT_SCALEF, OPT_IMPULSEF, OPT_PLOT };

static const cli_opt prog_opts[] = {
	{ "arm", OPT_ARM, CLI_ARG_REQ, "LENGTH", "m", "moment arm of the scale reading (default 0.17; a log's arm column instead)", "Fit options" },
	{ "from", OPT_FROM, CLI_ARG_REQ, "TIME", "s", "start of the ring-down window (default: the free\n"
	  "decay from the detected release, after the last contact;\n"
	  "one inside a hold or before a kick is refused)", NULL },
	{ "to", OPT_TO, CLI_ARG_REQ, "TIME", "s", "end of the ring-down window (default: the end)", NULL },
	{ "stiffness", OPT_STIFF, CLI_ARG_REQ, "K", "N m/rad", "static stiffness for J_eff = K/(wd^2+sigma^2)", NULL },
	{ "u-stiffness", OPT_UK, CLI_ARG_REQ, "U", "N m/rad", "standard uncertainty of --stiffness (or P% of it)", NULL },
	{ "u-inertia", OPT_UJ, CLI_ARG_REQ, "U", "kg m2", "standard uncertainty of --inertia (or P% of J)", NULL },
	{ "no-drift", OPT_NODRIFT, CLI_ARG_NONE, NULL, NULL, "do not fit a linear drift", NULL },
	{ "no-intercept", OPT_NOINT, CLI_ARG_NONE, NULL, NULL, "scale: fit T = K theta through the origin (default T = K theta + T0); refused when T0 is significant", NULL },
	{ "signal", OPT_SIGNAL, CLI_ARG_REQ, "COL", NULL, "ring-down signal column (default theta, x or v)", NULL },
	{ "angle-column", OPT_ANGLE, CLI_ARG_REQ, "COL", NULL, "scale angle column (default angle)", NULL },
	{ "scale", OPT_SCALEF, CLI_ARG_REQ, "FILE", NULL, "the scale log of `module'", NULL },
	{ "impulse", OPT_IMPULSEF, CLI_ARG_REQ, "FILE", NULL, "the ring-down log of `module'", NULL },
	{ "plot", OPT_PLOT, CLI_ARG_REQ, "FILE", NULL, "draw data, fit and residuals with gnuplot into FILE\n"
	  "(.png or .svg; scale, impulse or module, one input)", NULL },
	{ NULL, 0, 0, NULL, NULL, NULL, NULL }
};

typedef struct {
	cli c;
	const char *cmd;
	double arm, from, to, K, uK, uJ;
	int arm_given;
	double uK_rel, uJ_rel;   /* --u-stiffness P%, --u-inertia P%: fractions (NAN: absolute) */
	int drift, intercept;
	const char *signal, *angle_col, *scale_file, *impulse_file, *plot;
	char **files;
	int nfiles;
} options;

/* A positive (or, with zero_ok, non-negative) normal number. */
static whisker_status positive(cli *c, const char *name, const char *arg, const char *unit,
                               double *out, int zero_ok)
{
	whisker_status st = cli_value(c, name, arg, unit, out);
	if (st)
		return st;
	if (zero_ok ? !(*out == 0 || isnormal(*out)) || *out < 0 : !(isnormal(*out) && *out > 0))
		return cli_bad(c, "--%s: must be %s, got %s", name, zero_ok ? "non-negative" : "positive", arg);
	return WHISKER_OK;
}

/* A value ending in % (relative to the quantity it is the uncertainty of). */
static int relative(const char *arg)
{
	size_t len = strlen(arg);
	while (len && arg[len - 1] == ' ')
		len--;
	return len && arg[len - 1] == '%';
}

static whisker_status option(cli *c, void *ctx, int key, const char *arg)
{
	options *o = ctx;
	switch (key) {
	case OPT_ARM: o->arm_given = 1; return positive(c, "arm", arg, "m", &o->arm, 0);
	case OPT_FROM: return cli_value(c, "from", arg, "s", &o->from);
	case OPT_TO: return cli_value(c, "to", arg, "s", &o->to);
	case OPT_STIFF: return positive(c, "stiffness", arg, "N m/rad", &o->K, 0);
	case OPT_UK:
		o->uK = o->uK_rel = NAN;
		return relative(arg) ? positive(c, "u-stiffness", arg, "1", &o->uK_rel, 1)
		                     : positive(c, "u-stiffness", arg, "N m/rad", &o->uK, 1);
	case OPT_UJ:
		o->uJ = o->uJ_rel = NAN;
		return relative(arg) ? positive(c, "u-inertia", arg, "1", &o->uJ_rel, 1)
		                     : positive(c, "u-inertia", arg, "kg m2", &o->uJ, 1);
	case OPT_NODRIFT: o->drift = 0; return WHISKER_OK;
	case OPT_NOINT: o->intercept = 0; return WHISKER_OK;
	case OPT_SIGNAL: o->signal = arg; return WHISKER_OK;
	case OPT_ANGLE: o->angle_col = arg; return WHISKER_OK;
	case OPT_SCALEF: o->scale_file = arg; return WHISKER_OK;
	case OPT_IMPULSEF: o->impulse_file = arg; return WHISKER_OK;
	case OPT_PLOT: o->plot = arg; return cli_plot_check(c, arg);
	}
	return cli_bad(c, "unhandled option");
}

static void help_tail(FILE *f)
{
	size_t n;
	const whisker_column *t;
	fprintf(f, "Output columns of scale (after file):\n");
	t = whisker_scale_columns(&n);
	cli_help_columns(f, t, n);
	fprintf(f, "Output columns of impulse (after file):\n");
	t = whisker_rd_columns(&n);
	cli_help_columns(f, t, n);
	fprintf(f, "Output columns of module:\n");
	t = whisker_module_columns(&n);
	cli_help_columns(f, t, n);
	fprintf(f, "Output columns of n: module, n_k, u_n_k, n_b, u_n_b, kv_ratio, warnings\n");
}

static const char *const subcommands[] = { "scale", "impulse", "module", "n", NULL };

static const cli_program program = {
	.name = "whisker-fit",
	.usage = "Usage: whisker-fit scale   [OPTIONS] [FILE...]   stiffness from scale logs\n"
	         "       whisker-fit impulse [OPTIONS] [FILE...]   damping, frequency, inertia from ring-downs\n"
	         "       whisker-fit module  --scale S.csv --impulse I.csv [OPTIONS]   both, one module\n"
	         "       whisker-fit n       [OPTIONS] [FILE...]   boundary constant n across modules\n"
	         "FILE is a CSV log; none or - reads standard input.\n",
	.opts = prog_opts,
	.flags = CLI_DESIGN | CLI_SUBCMD,
	.subcommands = subcommands,
	.option = option,
	.help_tail = help_tail,
	.exit_status = "69 gnuplot (--plot) not found, 70 gnuplot failed",
	.see_also = "whisker-fit(1)",
	/* a ring-down in air has no added mass: J (so B, b1, K_dyn) depends on
	 * the fluid, which the fit cannot tell; W12 says when it is assumed */
	.medium_help = "fluid of the ring-down: water or air (no added mass);\n"
	               "not given: J assumes water, with W12 (give it, or --inertia)",
};

static int parse_options(int argc, char **argv, options *o)
{
	cli *c = &o->c;
	whisker_status st = WHISKER_OK;
	int rc;

	o->arm = 0.17; o->from = o->to = o->K = o->uK = o->uJ = o->uK_rel = o->uJ_rel = NAN;
	o->drift = 1; o->intercept = 1;
	if ((rc = cli_parse(c, &program, o, argc, argv)) >= 0)
		return rc;
	o->cmd = c->subcmd;
	o->files = c->files;
	o->nfiles = c->nfiles;
	if (o->plot && !strcmp(o->cmd, "n"))
		st = cli_bad(c, "--plot works with scale, impulse and module, not n");
	else if (o->plot && o->nfiles > 1)
		st = cli_bad(c, "--plot draws one input: give one FILE");
	else if (!strcmp(o->cmd, "module") && (!o->scale_file || !o->impulse_file || o->nfiles))
		st = cli_bad(c, "module needs --scale FILE and --impulse FILE and no other FILE");
	else if (!strcmp(o->cmd, "module") && !strcmp(o->scale_file, "-") && !strcmp(o->impulse_file, "-"))
		st = cli_bad(c, "--scale - and --impulse -: standard input holds one log; give the other as a file");
	else if (!(o->arm > 0))
		st = cli_bad(c, "--arm must be positive");
	else if (!strcmp(o->cmd, "module") && (isfinite(o->K) || isfinite(o->uK) || isfinite(o->uK_rel)))
		st = cli_bad(c, "--stiffness and --u-stiffness do nothing in module: K is the scale log's (they apply to impulse)");
	else if (isfinite(o->uK_rel) && !isfinite(o->K))
		st = cli_bad(c, "--u-stiffness %g%%: a relative uncertainty needs --stiffness", 100 * o->uK_rel);
	else if (isfinite(o->uK) && !isfinite(o->K))
		st = cli_bad(c, "--u-stiffness is the uncertainty of --stiffness, which is not given (it would be ignored)");
	return st ? cli_usage_fail(c, &c->err) : -1;
}

/* ------------------------------------------------------------------ */
/* Reading columns                                                     */
/* ------------------------------------------------------------------ */

/* A log as the library read it, its two used columns and the phase of
 * each row. */
typedef struct {
	whisker_log log;
	double *v[2];
	int *ph;
	size_t n;
	const char *path;  /* the log's path, for messages and plot titles */
} cols;

static void cols_free(cols *k)
{
	whisker_log_free(&k->log);
	free(k->ph);
	memset(k, 0, sizeof *k);
}

/* Read one log with --skip-bad-rows; its skipped rows join the count. */
static whisker_status read_log(options *o, const char *path, const whisker_log_col *spec,
                               size_t nspec, const whisker_log_group *g, size_t ng, cols *k,
                               whisker_error *err)
{
	whisker_log_opts lo;
	whisker_log_defaults(&lo);
	lo.skip_bad_rows = o->c.skip_bad;
	lo.groups = g;
	lo.ngroups = ng;
	whisker_status st = whisker_log_read(path, spec, nspec, &lo, &k->log, err);
	if (!st) {
		k->n = k->log.n;
		k->path = k->log.path;
		cli_skipped(&o->c, k->log.path, k->log.skipped, k->log.skipped_line);
	}
	return st;
}

static const char *const t_alias[] = { "time", NULL };
static const char *const load_alias[] = { "mass", "weight", NULL };
static const char *const x_alias[] = { "displacement", NULL };
static const char *const theta_alias[] = { "angle", NULL }, *const angle_alias[] = { "theta", NULL };
static const char *const v_alias[] = { "voltage", NULL };

/* Ring-down: t and the signal (--signal, else one of theta, x, v). */
static whisker_status read_impulse(options *o, const char *path, cols *k, whisker_error *err)
{
	static const whisker_log_group sig = {
		"signal", 1, "no signal column: expected theta, x or v (or --signal)",
		"two signal columns (\"%s\" and \"%s\"): choose one with --signal"
	};
	whisker_log_col c[4] = {
		/* sanity bounds (SI): a cell beyond is a slip of a digit or unit */
		{ .name = "t", .aliases = t_alias, .si_unit = "s", .required = 1, .max_abs = 1e9 },
		{ .name = "theta", .aliases = theta_alias, .si_unit = "rad", .group = 1, .max_abs = 1e3 },
		{ .name = "x", .aliases = x_alias, .si_unit = "m", .group = 1, .max_abs = 1e2 },
		{ .name = "v", .aliases = v_alias, .si_unit = "V", .group = 1, .max_abs = 1e6 },
	};
	if (o->signal) /* any unit: the fit does not depend on it */
		c[1] = (whisker_log_col){ .name = "signal", .override = o->signal, .required = 1, .max_abs = 1e30 };
	whisker_status st = read_log(o, path, c, o->signal ? 2 : 4, &sig, o->signal ? 0 : 1, k, err);
	if (!st) {
		k->v[0] = k->log.col[0];
		for (size_t j = 1; j < k->log.ncols; j++)
			if (k->log.col[j])
				k->v[1] = k->log.col[j];
	}
	return st;
}

/* A scale log's phase cell. */
static whisker_status phase_cell(const char *f, double *v, whisker_error *err)
{
	if (!strcasecmp(f, "load") || !strcasecmp(f, "loading"))
		*v = WHISKER_PHASE_LOAD;
	else if (!strcasecmp(f, "unload") || !strcasecmp(f, "unloading"))
		*v = WHISKER_PHASE_UNLOAD;
	else
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "expected load or unload: \"%s\"", f);
	return WHISKER_OK;
}

/* Scale log: angle (rad), torque (N m) from load/force/torque; phase;
 * the moment arm from its arm column (m) when it has one, else --arm. */
static whisker_status read_scale(options *o, const char *path, cols *k, int *has_phase,
                                 whisker_error *err)
{
	static const whisker_log_group rdg = {
		"reading", 1, "no column \"load\" (nor \"force\" or \"torque\")",
		"several reading columns (load, force, torque): keep one"
	};
	const whisker_log_col c[6] = {
		/* sanity bounds (SI): a cell beyond is a slip of a digit or unit */
		{ .name = "angle", .aliases = angle_alias, .override = o->angle_col, .si_unit = "rad", .required = 1, .max_abs = 1e3 },
		{ .name = "load", .aliases = load_alias, .si_unit = "kg", .group = 1, .max_abs = 1e6 },
		{ .name = "force", .si_unit = "N", .group = 1, .max_abs = 1e7 },
		{ .name = "torque", .si_unit = "N m", .group = 1, .max_abs = 1e6 },
		{ .name = "phase", .flags = WHISKER_LOG_TEXT, .parse = phase_cell },
		{ .name = "arm", .si_unit = "m", .max_abs = 1e3 },
	};
	static const whisker_scale_kind kinds[] = { WHISKER_SCALE_LOAD, WHISKER_SCALE_FORCE,
	                                            WHISKER_SCALE_TORQUE };
	whisker_status st = read_log(o, path, c, 6, &rdg, 1, k, err);
	if (st)
		return st;
	const double *arm = k->log.col[5];
	if (arm && o->arm_given)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "%s has an arm column and --arm is given: keep one (the column gives each row's moment arm)",
		                    path);
	for (size_t i = 0; arm && i < k->n; i++)
		if (!(arm[i] > 0))
			return whisker_log_locate(&k->log, whisker_fail(err, WHISKER_EDATA, NULL, (long)i + 1, k->log.header[5],
			                                               "the moment arm must be positive, got %g m", arm[i]), err);
	*has_phase = k->log.column[4] >= 0;
	k->ph = calloc(k->n ? k->n : 1, sizeof *k->ph);
	if (!k->ph)
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	k->v[0] = k->log.col[0];
	for (int j = 1; j <= 3; j++) {
		double *r = k->log.col[j];
		if (!r)
			continue;
		for (size_t i = 0; i < k->n; i++)
			r[i] = whisker_scale_torque(kinds[j - 1], r[i], arm ? arm[i] : o->arm);
		k->v[1] = r;
	}
	for (size_t i = 0; *has_phase && i < k->n; i++)
		k->ph[i] = (int)k->log.col[4][i];
	return st;
}

/* ------------------------------------------------------------------ */
/* --plot: gnuplot, started with fork + execvp, script on its stdin    */
/* ------------------------------------------------------------------ */

/* At most this many points of a record go into a plot (evenly strided). */
#define PLOT_MAXPTS 20000

static void plot_scale(FILE *f, const cols *k, const whisker_scale_fit *s, int intercept)
{
	double K = s->K, T0 = intercept ? s->T0 : 0;
	size_t q = k->n > PLOT_MAXPTS ? (k->n + PLOT_MAXPTS - 1) / PLOT_MAXPTS : 1;
	fputs("$sdata << EOD\n", f);
	for (size_t i = 0; i < k->n; i += q) {
		double th = k->v[0][i], T = k->v[1][i];
		gp_num(f, th); fputc(' ', f); gp_num(f, T); fputc(' ', f);
		gp_num(f, T - (K * th + T0)); fputc(' ', f);
		fprintf(f, "%d\n", k->ph[i] == WHISKER_PHASE_UNLOAD ? 2 : 1);
	}
	fputs("EOD\n$sfit << EOD\n", f);
	gp_num(f, s->angle_min); fputc(' ', f); gp_num(f, K * s->angle_min + T0); fputc('\n', f);
	gp_num(f, s->angle_max); fputc(' ', f); gp_num(f, K * s->angle_max + T0); fputs("\nEOD\n", f);
}

static void plot_scale_cmds(FILE *f, const whisker_scale_fit *s)
{
	char b[WHISKER_NUMBUF];
	whisker_format_double(s->K, 6, b);
	fputs("set xlabel 'angle (rad)'\nset ylabel 'torque (N m)'\nset key top left\n"
	      "plot $sdata using 1:2:4 with points pt 7 ps 0.7 lc variable title 'scale log (loading, unloading)', \\\n"
	      "     $sfit using 1:2 with lines lw 2 lc rgb '#d62728' title ", f);
	fprintf(f, "'fit: K = %s N m/rad'\n", b);
	fputs("set ylabel 'residual (N m)'\nunset key\n"
	      "plot $sdata using 1:3:4 with points pt 7 ps 0.7 lc variable, 0 with lines lc rgb 'gray'\n", f);
}

static void plot_rd(FILE *f, const cols *k, const whisker_rd_fit *r)
{
	size_t q = k->n > PLOT_MAXPTS ? (k->n + PLOT_MAXPTS - 1) / PLOT_MAXPTS : 1;
	fputs("$rdata << EOD\n", f);
	for (size_t i = 0; i < k->n; i += q) {
		gp_num(f, k->v[0][i]); fputc(' ', f); gp_num(f, k->v[1][i]); fputc('\n', f);
	}
	fputs("EOD\n$rfit << EOD\n", f);
	size_t m = r->i1 - r->i0;
	q = m > PLOT_MAXPTS ? (m + PLOT_MAXPTS - 1) / PLOT_MAXPTS : 1;
	for (size_t i = r->i0; i < r->i1 && i < k->n; i += q) {
		double t = k->v[0][i], mv = whisker_rd_eval(r, t);
		gp_num(f, t); fputc(' ', f); gp_num(f, mv); fputc(' ', f);
		gp_num(f, k->v[1][i] - mv); fputc('\n', f);
	}
	fputs("EOD\n", f);
}

static void plot_rd_cmds(FILE *f, const whisker_rd_fit *r)
{
	char b1[WHISKER_NUMBUF], b2[WHISKER_NUMBUF], b3[WHISKER_NUMBUF];
	whisker_format_double(r->sigma, 5, b1);
	whisker_format_double(r->fd, 6, b2);
	whisker_format_double(r->zeta, 4, b3);
	if (isfinite(r->t_release)) {
		/* where the free decay was found to start */
		fputs("set arrow 1 from ", f);
		gp_num(f, r->t_release);
		fputs(", graph 0 to ", f);
		gp_num(f, r->t_release);
		fputs(", graph 1 nohead dt 2 lw 1.5 lc rgb '#1f77b4'\nset label 1 'release' at ", f);
		gp_num(f, r->t_release);
		fputs(", graph 0.95 offset 0.5,0 tc rgb '#1f77b4'\n", f);
	}
	fputs("set xlabel 't (s)'\nset ylabel 'signal'\nset key top right\n"
	      "plot $rdata using 1:2 with lines lc rgb 'gray40' title 'ring-down', \\\n"
	      "     $rfit using 1:2 with lines lw 1.5 lc rgb '#d62728' title ", f);
	if (r->model == WHISKER_RD_OSCILLATING)
		fprintf(f, "'fit: sigma = %s 1/s, fd = %s Hz, zeta = %s'\n", b1, b2, b3);
	else
		fprintf(f, "'exponential fit: sigma = %s 1/s'\n", b1);
	fputs("unset arrow 1\nunset label 1\nset ylabel 'residual'\nunset key\n"
	      "plot $rfit using 1:3 with lines lc rgb 'gray40', 0 with lines lc rgb 'black'\n", f);
}

/* Draw the scale fit (s, ks), the ring-down fit (r, kr) or both into
 * --plot; returns 0 or the exit code (message printed, output discarded). */
static int make_plot(options *o, const char *title, const cols *ks, const whisker_scale_fit *s,
                     const cols *kr, const whisker_rd_fit *r)
{
	cli_plot P;
	whisker_error err;
	int two = s && r;
	whisker_status st = cli_plot_begin(&P, o->plot, two ? 1200 : 900, two ? 800 : 720, &err);

	if (st)
		return cli_fail(&o->c, st, &err);
	if (s)
		plot_scale(P.f, ks, s, o->intercept);
	if (r)
		plot_rd(P.f, kr, r);
	fprintf(P.f, "set multiplot layout 2,%d columnsfirst title ", two ? 2 : 1);
	gp_str(P.f, title);
	fputc('\n', P.f);
	if (s)
		plot_scale_cmds(P.f, s);
	if (r)
		plot_rd_cmds(P.f, r);
	st = cli_plot_end(&P, &err);
	return st ? cli_fail(&o->c, st, &err) : 0;
}

/* ------------------------------------------------------------------ */
/* Subcommands                                                         */
/* ------------------------------------------------------------------ */

static whisker_status design(options *o, whisker_design *d, whisker_error *err)
{
	whisker_status st;
	whisker_design_defaults(d);
	if ((st = cli_apply_design(&o->c, d, NULL, err)))
		return st;
	return whisker_design_check(d, err);
}

/* A fit's output row: the file, then the result's table. */
enum { SLOT_FILE = 1, SLOT_FIT = 2 };

typedef struct {
	const char *file;
} file_rec;

static whisker_status open_fit_output(options *o, cli_layout *L, const whisker_column *t,
                                      size_t n, int with_file, whisker_error *err)
{
	static const whisker_column fcol = { "file", NULL, "the input file", WHISKER_COL_STRP, 0, 0, NULL };
	whisker_status st = with_file ? cli_layout_add(L, &fcol, 1, SLOT_FILE) : WHISKER_OK;
	if (!st)
		st = cli_layout_add(L, t, n, SLOT_FIT);
	return st ? whisker_fail(err, st, NULL, 0, NULL, "out of memory") : cli_layout_open(&o->c, L, err);
}

static whisker_status write_fit(options *o, const cli_layout *L, const char *file, const void *fit,
                                whisker_error *err)
{
	file_rec fr = { file };
	const void *recs[CLI_SLOT_MAX] = { NULL, &fr, fit };
	cli_layout_write(L, o->c.w, recs);
	return whisker_writer_endrow(o->c.w, err);
}

static void scale_opts(const whisker_design *d, const options *o, whisker_scale_opts *so)
{
	whisker_scale_defaults(so);
	so->intercept = o->intercept;
	so->k2ell2 = d->sens.k2 * d->geom.ell * d->geom.ell;
	so->E1 = d->memb.E1;
	so->D = d->geom.D;
	so->h = d->geom.h;
}

/* Read and fit one scale log; k keeps the data (caller frees). */
static whisker_status fit_scale_file(options *o, const whisker_design *d, const char *path,
                                     cols *k, whisker_scale_fit *s, whisker_error *err)
{
	int has_phase = 0;
	whisker_scale_opts so;
	whisker_status st = read_scale(o, path, k, &has_phase, err);
	scale_opts(d, o, &so);
	if (!st) {
		st = whisker_fit_scale(k->v[0], k->v[1], has_phase ? k->ph : NULL, k->n, &so, s, err);
		st = whisker_log_locate(&k->log, st, err);
	}
	/* degrees or mrad read as radians (W16), or a log past the linear
	 * range or max-angle (W04): K is then not the small-angle stiffness */
	if (!st)
		whisker_warn_log_angle(&s->warn, k->log.header[0], k->v[0], k->n,
		                       (int)(k->log.unit_given & 1), "in the scale log", d->sens.theta_max);
	return st;
}

static void rd_opts(options *o, const whisker_design *d, whisker_rd_opts *ro)
{
	whisker_rd_defaults(ro);
	ro->t_from = o->from;
	ro->t_to = o->to;
	ro->drift = o->drift;
	ro->settle = d->settle;
	ro->b2ell2 = d->sens.b2 * d->geom.ell * d->geom.ell;
	ro->K = o->K;
	/* P % of the stiffness and of J, wherever J came from */
	ro->u_K = isfinite(o->uK_rel) ? o->uK_rel * fabs(o->K) : o->uK;
	if (cli_given(&o->c, "inertia")) {
		ro->J = d->J;
	} else {
		ro->J = whisker_inertia_geometry(d);
		/* geometry from a preset or options counts as given; W12 otherwise */
		ro->J_from_geometry = !o->c.preset && !cli_given(&o->c, "whisker-diameter") &&
		                      !cli_given(&o->c, "length");
	}
	ro->u_J = isfinite(o->uJ_rel) ? o->uJ_rel * fabs(ro->J) : o->uJ;
	ro->medium_known = o->c.medium >= 0 || cli_given(&o->c, "inertia");
}

/* Read and fit one ring-down; k keeps the data (caller frees). */
static whisker_status fit_rd_file(options *o, const whisker_rd_opts *ro, const char *path,
                                  cols *k, whisker_rd_fit *r, whisker_error *err)
{
	whisker_status st = read_impulse(o, path, k, err);
	if (!st) {
		st = whisker_fit_ringdown(k->v[0], k->v[1], k->n, ro, r, err);
		/* the search for the free decay got lost (several contacts at
		 * a poor SNR, a long record): the user can set it by hand */
		if (st == WHISKER_ENOSOLUTION && err && !isfinite(ro->t_from) &&
		    strstr(err->msg, "did not converge")) {
			size_t l = strlen(err->msg);
			snprintf(err->msg + l, sizeof err->msg - l,
			         "; --from T (at the release) and --to T set the free decay by hand");
		}
		st = whisker_log_locate(&k->log, st, err);
	}
	return st;
}

/* scale and impulse: one row per file */
static int run_files(options *o, int scale)
{
	whisker_design d;
	whisker_error err;
	whisker_rd_opts ro;
	whisker_status st = design(o, &d, &err);
	const char *stdin_only[] = { "-" };
	char **files = o->nfiles ? o->files : (char **)stdin_only;
	int nf = o->nfiles ? o->nfiles : 1, rc = 0;
	cli_layout L;
	size_t n;

	if (st)
		return cli_fail(&o->c, st, &err);
	if ((rc = cli_check_given(&o->c, &d)))
		return rc;
	if (scale && !cli_given(&o->c, "modulus") && !o->c.preset)
		d.memb.E1 = NAN;
	rd_opts(o, &d, &ro);
	cli_layout_init(&L);
	const whisker_column *t = scale ? whisker_scale_columns(&n) : whisker_rd_columns(&n);
	st = open_fit_output(o, &L, t, n, 1, &err);
	for (int i = 0; i < nf && !st && !rc; i++) {
		whisker_scale_fit s;
		whisker_rd_fit r;
		cols k = { 0 };
		whisker_error_clear(&err);
		st = scale ? fit_scale_file(o, &d, files[i], &k, &s, &err) :
		     fit_rd_file(o, &ro, files[i], &k, &r, &err);
		if (!st)
			rc = cli_check_warnings(&o->c, scale ? &s.warn : &r.warn, k.path);
		if (!st && !rc && o->plot)
			rc = scale ? make_plot(o, k.path, &k, &s, NULL, NULL) : make_plot(o, k.path, NULL, NULL, &k, &r);
		cols_free(&k);
		if (!st && !rc)
			st = write_fit(o, &L, files[i], scale ? (const void *)&s : (const void *)&r, &err);
	}
	if (!rc)
		rc = cli_finish(&o->c, st, &err);
	cli_layout_free(&L);
	return rc;
}

static int run_module(options *o)
{
	whisker_design d;
	whisker_error err;
	whisker_rd_opts ro;
	whisker_scale_fit s;
	whisker_rd_fit r;
	whisker_module_fit m;
	cols ks = { 0 }, kr = { 0 };
	cli_layout L;
	int rc = 0;
	size_t n;
	whisker_status st = design(o, &d, &err);
	if (st)
		return cli_fail(&o->c, st, &err);
	if ((rc = cli_check_given(&o->c, &d)))
		return rc;
	if (!cli_given(&o->c, "modulus") && !o->c.preset)
		d.memb.E1 = NAN;
	whisker_error_clear(&err);
	cli_layout_init(&L);
	st = fit_scale_file(o, &d, o->scale_file, &ks, &s, &err);
	if (!st) {
		rd_opts(o, &d, &ro);
		ro.K = s.K;
		ro.u_K = s.u_K;
		st = fit_rd_file(o, &ro, o->impulse_file, &kr, &r, &err);
	}
	if (!st) {
		st = whisker_fit_module(&s, &r, ro.J, isfinite(ro.u_J) ? ro.u_J : 0, ro.b2ell2, &m, &err);
		st = whisker_log_locate(&kr.log, st, &err);
	}
	if (st) {
		rc = cli_fail(&o->c, st, &err);
		goto out;
	}
	/* the module's warnings, then those of the two fits it does not repeat */
	for (int c = 1; c < WHISKER_NWARN; c++) {
		const whisker_warnings *src[2] = { &s.warn, &r.warn };
		for (int j = 0; j < 2; j++)
			if ((src[j]->mask & (1u << c)) && !(m.warn.mask & (1u << c)))
				whisker_warn(&m.warn, c, (src[j]->severe >> c) & 1, "%s: %s",
				             j ? "impulse" : "scale", src[j]->text[c]);
	}
	if ((rc = cli_check_warnings(&o->c, &m.warn, "module")))
		goto out;
	if (o->plot) {
		char title[600];
		snprintf(title, sizeof title, "%s + %s", ks.path, kr.path);
		if ((rc = make_plot(o, title, &ks, &s, &kr, &r)))
			goto out;
	}
	const whisker_column *t = whisker_module_columns(&n);
	st = open_fit_output(o, &L, t, n, 0, &err);
	if (!st)
		st = write_fit(o, &L, NULL, &m, &err);
	rc = cli_finish(&o->c, st, &err);
out:
	cli_layout_free(&L);
	cols_free(&ks);
	cols_free(&kr);
	return rc;
}

/* n: rows of (module), modulus, k1[, u_k1], viscosity, b1[, u_b1],
 * optional membrane_diameter, membrane_thickness (else the options). */
static int run_n(options *o)
{
	whisker_design d;
	whisker_error err;
	whisker_status st = design(o, &d, &err);
	const char *stdin_only[] = { "-" };
	char **files = o->nfiles ? o->files : (char **)stdin_only;
	int nf = o->nfiles ? o->nfiles : 1;
	whisker_n_table t = { 0 };
	int rc;
	if (st)
		return cli_fail(&o->c, st, &err);
	if ((rc = cli_check_given(&o->c, &d)))
		return rc;
	for (int i = 0; i < nf && !st; i++) {
		size_t before = t.skipped;
		st = whisker_n_table_read(&t, files[i], d.geom.D, d.geom.h, o->c.skip_bad, &err);
		cli_skipped(&o->c, strcmp(files[i], "-") ? files[i] : "<stdin>", t.skipped - before, t.skipped_line);
	}
	size_t m = t.m;
	double *nk = NULL, *nb = NULL, *kv = NULL;
	whisker_n_fit f;
	if (!st) {
		nk = calloc(m + 1, sizeof *nk); nb = calloc(m + 1, sizeof *nb); kv = calloc(m + 1, sizeof *kv);
		if (!nk || !nb || !kv) {
			st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		} else {
			f.n_k = nk; f.n_b = nb; f.kv_ratio = kv;
			st = whisker_n_table_locate(&t, whisker_fit_n(t.rows, m, &f, &err), &err);
		}
	}
	rc = 0;
	if (!st && (rc = cli_check_warnings(&o->c, &f.warn, "n")))
		goto out;
	/* one row per module, then the pooled one */
	typedef struct { const char *module; double n_k, u_n_k, n_b, u_n_b, kv; whisker_warnings w; } n_out;
	static const whisker_column ncols[] = {
		{ "module", NULL, "module name, or pooled", WHISKER_COL_STRP, offsetof(n_out, module), 0, NULL },
		{ "n_k", "1", "n from k1 and the modulus", WHISKER_COL_NUM, offsetof(n_out, n_k), 0, NULL },
		{ "u_n_k", "1", "standard uncertainty of n_k", WHISKER_COL_NUM, offsetof(n_out, u_n_k), 0, NULL },
		{ "n_b", "1", "n from b1 and the viscosity", WHISKER_COL_NUM, offsetof(n_out, n_b), 0, NULL },
		{ "u_n_b", "1", "standard uncertainty of n_b", WHISKER_COL_NUM, offsetof(n_out, u_n_b), 0, NULL },
		{ "kv_ratio", "1", "(b1/k1)/(viscosity/modulus)", WHISKER_COL_NUM, offsetof(n_out, kv), 0, NULL },
		{ "warnings", NULL, "warning codes", WHISKER_COL_WARN, offsetof(n_out, w), 0, NULL },
	};
	cli_layout L;
	cli_layout_init(&L);
	if (!st)
		st = cli_layout_add(&L, ncols, sizeof ncols / sizeof ncols[0], 1);
	if (!st)
		st = cli_layout_open(&o->c, &L, &err);
	for (size_t i = 0; !st && i <= m; i++) {
		n_out r = { "pooled", f.n_k_pooled, f.u_n_k, f.n_b_pooled, f.u_n_b, NAN, f.warn };
		const void *recs[CLI_SLOT_MAX] = { NULL, &r };
		if (i < m) {
			r = (n_out){ t.src[i].name, nk[i], NAN, nb[i], NAN, kv[i], { 0 } };
			r.w.notext = 1;
			/* this row's share of the pooled W08 */
			if (fabs(kv[i] - 1) > WHISKER_KV_TOL)
				whisker_warn(&r.w, WHISKER_W08, 0, "%s", "");
		}
		cli_layout_write(&L, o->c.w, recs);
		st = whisker_writer_endrow(o->c.w, &err);
	}
	rc = cli_finish(&o->c, st, &err);
	cli_layout_free(&L);
out:
	whisker_n_table_free(&t);
	free(nk); free(nb); free(kv);
	return rc;
}

int main(int argc, char **argv)
{
	static options o;
	int rc;

	if ((rc = parse_options(argc, argv, &o)) >= 0)
		return rc;
	if (!strcmp(o.cmd, "scale") || !strcmp(o.cmd, "impulse"))
		return run_files(&o, !strcmp(o.cmd, "scale"));
	if (!strcmp(o.cmd, "module"))
		return run_module(&o);
	return run_n(&o);
}
