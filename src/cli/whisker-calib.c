/* whisker-calib - flex-sensor and tow-tank calibration (whisker(7),
 * CALIBRATION, eq 2, 12, 21): `bench` (C of v = v0 + C l theta), `tow` (a
 * of v = v0 + a U|U|, the calibration record), `apply` (a voltage stream
 * to theta and U) and `report` (the datasheet figures).  Thin front end on
 * the program frame; every number comes from libwhisker. */
#include "frame.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

enum { OPT_ANGLE = CLI_OPT_PROG, OPT_VOLT, OPT_SPEEDC, OPT_TIMEC, OPT_BENCH, OPT_CALF, OPT_WINDOW,
       OPT_ACCEL, OPT_MINDUR, OPT_TRIM, OPT_UNWEIGHTED, OPT_NOISE, OPT_NOISEF, OPT_THRESH,
       OPT_LOWPASS, OPT_ORDER, OPT_CAUSAL, OPT_RATE, OPT_LINEBUF, OPT_AT, OPT_COVER, OPT_PLOT };

static const cli_opt prog_opts[] = {
	{ "angle-column", OPT_ANGLE, CLI_ARG_REQ, "COL", NULL, "bench angle column (default angle)", "Columns" },
	{ "voltage-column", OPT_VOLT, CLI_ARG_REQ, "COL", NULL, "voltage column (default v or voltage)", NULL },
	{ "speed-column", OPT_SPEEDC, CLI_ARG_REQ, "COL", NULL, "tow speed column (default U, speed or velocity)", NULL },
	{ "time-column", OPT_TIMEC, CLI_ARG_REQ, "COL", NULL, "time column (default t or time)", NULL },
	{ "bench", OPT_BENCH, CLI_ARG_REQ, "FILE", NULL, "tow: fit this bench log too (C for theta and cd_eff;\nor --calibration-file, or --calibration)", "Tow options" },
	{ "calibration-file", OPT_CALF, CLI_ARG_REQ, "CAL", NULL, "tow: take C from this calibration record", NULL },
	{ "window", OPT_WINDOW, CLI_ARG_REQ, "TIME", "s", "raw record: slope window of the steady-run rule (0.5)", NULL },
	{ "accel-max", OPT_ACCEL, CLI_ARG_REQ, "A", "m/s2", "raw record: largest |dU/dt| of a steady run (0.02)", NULL },
	{ "min-duration", OPT_MINDUR, CLI_ARG_REQ, "TIME", "s", "raw record: shortest steady run (2)", NULL },
	{ "trim", OPT_TRIM, CLI_ARG_REQ, "F", "1", "raw record: fraction dropped at each end of a run (0.2)", NULL },
	{ "unweighted", OPT_UNWEIGHTED, CLI_ARG_NONE, NULL, NULL, "no repeatability weights", NULL },
	{ "plot", OPT_PLOT, CLI_ARG_REQ, "FILE", NULL, "bench, tow: draw data, fit and residuals into FILE (.png, .svg)", NULL },
	{ "noise", OPT_NOISE, CLI_ARG_REQ, "V", "V", "reading noise SD of one sample (or --noise-file; default:\nthe record's noise, else its s_tow)", "Apply and report options" },
	{ "noise-file", OPT_NOISEF, CLI_ARG_REQ, "FILE", NULL, "the noise SD of this still-water record (t, v)", NULL },
	{ "coverage", OPT_COVER, CLI_ARG_REQ, "K", "1", "report: resolution = K x noise when no --resolution (2)", NULL },
	{ "threshold", OPT_THRESH, CLI_ARG_REQ, "SPEED", "m/s", "apply: flag |U| below SPEED (or --resolution: sqrt(dv/a))", NULL },
	{ "lowpass", OPT_LOWPASS, CLI_ARG_REQ, "FC", "Hz", "apply: Butterworth low-pass at FC (zero-phase on files)", NULL },
	{ "lowpass-order", OPT_ORDER, CLI_ARG_REQ, "N", NULL, "apply: order of the low-pass (2)", NULL },
	{ "causal", OPT_CAUSAL, CLI_ARG_NONE, NULL, NULL, "apply: causal low-pass on files too (always on standard input)", NULL },
	{ "sample-rate", OPT_RATE, CLI_ARG_REQ, "FS", "Hz", "apply: sampling rate (default from the time column)", NULL },
	{ "line-buffered", OPT_LINEBUF, CLI_ARG_NONE, NULL, NULL, "apply: flush every output row (live pipes)", NULL },
	{ "at", OPT_AT, CLI_ARG_REQ, "U,...", "m/s", "report: speeds of the per-speed rows (default: the tow range)", NULL },
	{ NULL, 0, 0, NULL, NULL, NULL, NULL }
};

typedef struct {
	cli c;
	const char *cmd, *angle_col, *volt_col, *speed_col, *time_col, *bench, *calf, *noisef, *plot;
	whisker_split_opts split;
	int weighted, order, causal, linebuf;
	double noise, thresh, lowpass, rate, cover, at[64];
	int nat;
	unsigned given;      /* the program options given (bit key - CLI_OPT_PROG) */
	/* apply: samples whose angle passes max-angle (W04) */
	double th_max, th_seen;
	unsigned long long n_over, n_all;
	/* readings outside the calibration (whisker_calib_outside) */
	const whisker_calibration *cal;
	unsigned long long n_beyond, n_below;
	double U_below, U_beyond; /* the U farthest outside, m/s */
} options;

static whisker_status positive(cli *c, const char *name, const char *arg, const char *unit, double *x)
{
	whisker_status st = cli_value(c, name, arg, unit, x);
	return st ? st : (*x > 0 ? WHISKER_OK : cli_bad(c, "--%s must be positive, not %s", name, arg));
}

static whisker_status option(cli *c, void *ctx, int key, const char *arg)
{
	options *o = ctx;
	unsigned long long k;
	whisker_status st;
	if (key >= CLI_OPT_PROG && key - CLI_OPT_PROG < 32)
		o->given |= 1u << (key - CLI_OPT_PROG);
	switch (key) {
	case OPT_ANGLE: o->angle_col = arg; return WHISKER_OK;
	case OPT_VOLT: o->volt_col = arg; return WHISKER_OK;
	case OPT_SPEEDC: o->speed_col = arg; return WHISKER_OK;
	case OPT_TIMEC: o->time_col = arg; return WHISKER_OK;
	case OPT_BENCH: o->bench = arg; return WHISKER_OK;
	case OPT_CALF: o->calf = arg; return WHISKER_OK;
	case OPT_WINDOW: return positive(c, "window", arg, "s", &o->split.window);
	case OPT_ACCEL: return positive(c, "accel-max", arg, "m/s2", &o->split.accel_max);
	case OPT_MINDUR: return positive(c, "min-duration", arg, "s", &o->split.min_duration);
	case OPT_TRIM:
		st = cli_value(c, "trim", arg, "1", &o->split.trim);
		return st ? st : (o->split.trim >= 0 && o->split.trim < 0.5) ? WHISKER_OK
		       : cli_bad(c, "--trim must lie in [0, 0.5), not %s", arg);
	case OPT_UNWEIGHTED: o->weighted = 0; return WHISKER_OK;
	case OPT_PLOT: o->plot = arg; return cli_plot_check(c, arg);
	case OPT_NOISE:
		st = cli_value(c, "noise", arg, "V", &o->noise);
		return st ? st : o->noise >= 0 ? WHISKER_OK : cli_bad(c, "--noise must not be negative");
	case OPT_NOISEF: o->noisef = arg; return WHISKER_OK;
	case OPT_COVER: return positive(c, "coverage", arg, "1", &o->cover);
	case OPT_THRESH: return positive(c, "threshold", arg, "m/s", &o->thresh);
	case OPT_LOWPASS: return positive(c, "lowpass", arg, "Hz", &o->lowpass);
	case OPT_ORDER:
		st = cli_count(c, "lowpass-order", arg, 1, WHISKER_LP_MAXORDER, &k);
		o->order = (int)k;
		return st;
	case OPT_CAUSAL: o->causal = 1; return WHISKER_OK;
	case OPT_RATE: return positive(c, "sample-rate", arg, "Hz", &o->rate);
	case OPT_LINEBUF: o->linebuf = 1; return WHISKER_OK;
	case OPT_AT: {
		char buf[1024], *save = NULL;
		snprintf(buf, sizeof buf, "%s", arg);
		o->nat = 0;
		for (char *p = strtok_r(buf, ",", &save); p; p = strtok_r(NULL, ",", &save)) {
			if (o->nat == 64)
				return cli_bad(c, "--at takes at most 64 speeds");
			if ((st = cli_value(c, "at", p, "m/s", &o->at[o->nat++])))
				return st;
		}
		return o->nat ? WHISKER_OK : cli_bad(c, "--at needs a speed");
	}
	}
	return cli_bad(c, "unhandled option");
}

static void help_tail(FILE *f)
{
	size_t n, nb, na, ns, nr;
	const whisker_column *b = whisker_calib_bench_columns(&nb), *t = whisker_calib_columns(&n),
	      *a = whisker_apply_columns(&na), *sp = whisker_report_speed_columns(&ns), *r = whisker_report_columns(&nr);
	fprintf(f, "Output columns of bench (after file):\n");
	cli_help_columns(f, b, nb);
	fprintf(f, "Output columns of tow, the calibration record (after file; bench's, then):\n");
	cli_help_columns(f, t + nb - 1, n - nb);
	fprintf(f, "Output columns of apply (after file, with several FILEs):\n");
	cli_help_columns(f, a, na);
	fprintf(f, "Output columns of report (one row per speed):\n");
	cli_help_columns(f, sp, ns);
	cli_help_columns(f, r, nr);
}

static const char *const subcommands[] = { "bench", "tow", "apply", "report", NULL };

static const cli_program program = {
	.name = "whisker-calib",
	.usage = "Usage: whisker-calib bench  [OPTIONS] [FILE...]    C from angle-voltage sweeps\n"
	         "       whisker-calib tow    [OPTIONS] [FILE...]    a from tow runs: the calibration record\n"
	         "       whisker-calib apply  [OPTIONS] CAL [FILE...]  voltage stream to theta and U\n"
	         "       whisker-calib report [OPTIONS] CAL          sensitivity, threshold, range\n"
	         "FILE is a CSV log, CAL a calibration record (tow -o); none or - reads standard input.\n",
	.opts = prog_opts,
	.flags = CLI_DESIGN | CLI_SUBCMD,
	.subcommands = subcommands,
	.option = option,
	.help_tail = help_tail,
	.exit_status = "69 gnuplot (--plot) not found, 70 gnuplot failed",
	.see_also = "whisker-fit(1), whisker-design(1), whisker(7)",
};

/* The subcommands each program option acts in (B bench, T tow, A apply,
 * R report): one given to another is an error, not ignored. */
enum { SC_B = 1, SC_T = 2, SC_A = 4, SC_R = 8 };
static const struct { int key; unsigned in; } opt_scope[] = {
	{ OPT_ANGLE, SC_B }, { OPT_VOLT, SC_B | SC_T | SC_A | SC_R }, { OPT_SPEEDC, SC_T },
	{ OPT_TIMEC, SC_T | SC_A }, { OPT_BENCH, SC_T }, { OPT_CALF, SC_T }, { OPT_WINDOW, SC_T },
	{ OPT_ACCEL, SC_T }, { OPT_MINDUR, SC_T }, { OPT_TRIM, SC_T }, { OPT_UNWEIGHTED, SC_T },
	{ OPT_PLOT, SC_B | SC_T }, { OPT_NOISE, SC_A | SC_R }, { OPT_NOISEF, SC_A | SC_R },
	{ OPT_COVER, SC_R }, { OPT_THRESH, SC_A }, { OPT_LOWPASS, SC_A }, { OPT_ORDER, SC_A },
	{ OPT_CAUSAL, SC_A }, { OPT_RATE, SC_A }, { OPT_LINEBUF, SC_A }, { OPT_AT, SC_R },
};

/* The options a subcommand's SYNOPSIS shows as alternatives (a | b):
 * each is a source of the same number, so two given together are an
 * error, not one of them silently dropped.  Names of the program's own
 * options or of design parameters (--calibration, --resolution).  In
 * report, --resolution sets the threshold and the noise sets u_U: not
 * alternatives there. */
static const struct { unsigned in; const char *a, *b; } opt_excl[] = {
	{ SC_T, "bench", "calibration-file" }, { SC_T, "bench", "calibration" },
	{ SC_T, "calibration-file", "calibration" }, { SC_A, "threshold", "resolution" },
	{ SC_A | SC_R, "noise", "noise-file" },
};

static int given(const options *o, const char *name)
{
	for (size_t j = 0; prog_opts[j].name; j++)
		if (!strcmp(prog_opts[j].name, name))
			return !!(o->given & (1u << (prog_opts[j].key - CLI_OPT_PROG)));
	return cli_given(&o->c, name);
}

static whisker_status check_scope(options *o)
{
	const char *const *names = subcommands; /* in the order of SC_* */
	unsigned sc = 0;
	for (unsigned i = 0; i < 4; i++)
		if (!strcmp(o->cmd, names[i]))
			sc = 1u << i;
	for (size_t k = 0; k < sizeof opt_excl / sizeof opt_excl[0]; k++)
		if ((opt_excl[k].in & sc) && given(o, opt_excl[k].a) && given(o, opt_excl[k].b))
			return cli_bad(&o->c, "--%s and --%s are alternatives: give one",
			               opt_excl[k].a, opt_excl[k].b);
	for (size_t k = 0; k < sizeof opt_scope / sizeof opt_scope[0]; k++) {
		int key = opt_scope[k].key;
		if (!(o->given & (1u << (key - CLI_OPT_PROG))) || (opt_scope[k].in & sc))
			continue;
		char in[40] = "";
		for (unsigned i = 0; i < 4; i++)
			if (opt_scope[k].in & (1u << i))
				snprintf(in + strlen(in), sizeof in - strlen(in), "%s%s", in[0] ? ", " : "", names[i]);
		const char *name = "?";
		for (size_t j = 0; prog_opts[j].name; j++)
			if (prog_opts[j].key == key)
				name = prog_opts[j].name;
		return cli_bad(&o->c, "--%s does nothing in %s (it applies to %s)", name, o->cmd, in);
	}
	return WHISKER_OK;
}

static int parse_options(int argc, char **argv, options *o)
{
	cli *c = &o->c;
	whisker_status st = WHISKER_OK;
	int rc;
	whisker_split_defaults(&o->split);
	o->weighted = 1;
	o->order = 2;
	o->noise = o->thresh = o->lowpass = o->rate = NAN;
	o->cover = 2;
	if ((rc = cli_parse(c, &program, o, argc, argv)) >= 0)
		return rc;
	o->cmd = c->subcmd;
	int cal = !strcmp(o->cmd, "apply") || !strcmp(o->cmd, "report");
	if (o->plot && cal)
		st = cli_bad(c, "--plot draws bench and tow fits, not %s", o->cmd);
	else if (o->plot && c->nfiles > 1)
		st = cli_bad(c, "--plot draws one input: give one FILE");
	else if (cal && c->nfiles < 1)
		st = cli_bad(c, "%s needs a calibration record CAL (whisker-calib tow -o CAL)", o->cmd);
	else if (!cal && (o->noisef || isfinite(o->noise)))
		st = cli_bad(c, "--noise and --noise-file go with apply and report (bench and tow measure the noise)");
	else if (!strcmp(o->cmd, "report") && c->nfiles > 1)
		st = cli_bad(c, "report reads one calibration record; give --noise-file for a still-water record");
	else if ((!strcmp(o->cmd, "bench") || (!strcmp(o->cmd, "tow") && (o->bench || cli_given(c, "calibration")))) &&
	         !c->preset && !cli_given(c, "follicle-length"))
		st = cli_bad(c, "%s needs the follicle length l of C = slope/l: --follicle-length or --preset",
		             strcmp(o->cmd, "bench") ? "a calibration constant C" : "bench");
	else if (!strcmp(o->cmd, "report") && o->noise == 0)
		st = cli_bad(c, "--noise must be positive in report (the resolution is --coverage times it), not 0");
	else
		st = check_scope(o);
	if (!st && isfinite(o->lowpass) && isfinite(o->rate)) {
		/* the filter from the options alone: its error is theirs, not a
		 * file line's */
		whisker_lowpass lp;
		whisker_error e;
		if (whisker_lowpass_design(&lp, o->order, o->lowpass, o->rate, &e))
			st = cli_bad(c, "--lowpass with --sample-rate: %s", e.msg);
	}
	return st ? cli_usage_fail(c, &c->err) : -1;
}

/* ------------------------------------------------------------------ */
/* Logs                                                                */
/* ------------------------------------------------------------------ */

static const char *const t_alias[] = { "time", NULL }, *const angle_alias[] = { "theta", NULL };
static const char *const v_alias[] = { "voltage", NULL };
static const char *const u_alias[] = { "speed", "velocity", NULL };

static whisker_status read_log(options *o, const char *path, const whisker_log_col *spec, size_t n,
                               long time, whisker_log *log, whisker_error *err)
{
	whisker_log_opts lo;
	whisker_log_defaults(&lo);
	lo.skip_bad_rows = o->c.skip_bad;
	lo.time = time;
	lo.time_check = WHISKER_LOG_TIME_INCREASING;
	whisker_status st = whisker_log_read(path, spec, n, &lo, log, err);
	if (!st)
		cli_skipped(&o->c, log->path, log->skipped, log->skipped_line);
	return st;
}

/* ids of a text column (NULL when absent) */
static whisker_status text_ids(const whisker_log *log, size_t j, long **ids, whisker_error *err)
{
	*ids = NULL;
	if (!log->text[j])
		return WHISKER_OK;
	if (!(*ids = malloc((log->n ? log->n : 1) * sizeof **ids)))
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	whisker_calib_text_ids((const char *const *)log->text[j], log->n, *ids);
	return WHISKER_OK;
}

typedef struct { whisker_log log; whisker_bench_fit fit; int *ph; } bench_data;

static void bench_free(bench_data *b)
{
	whisker_log_free(&b->log);
	free(b->ph);
}

static whisker_status fit_bench_file(options *o, const char *path, double ell, bench_data *b,
                                     whisker_error *err)
{
	const whisker_log_col c[4] = {
		{ .name = "angle", .aliases = angle_alias, .override = o->angle_col, .si_unit = "rad", .required = 1, .max_abs = 1e3 },
		{ .name = "v", .aliases = v_alias, .override = o->volt_col, .si_unit = "V", .required = 1, .max_abs = 1e6 },
		{ .name = "phase", .flags = WHISKER_LOG_TEXT, .parse = whisker_phase_cell },
		{ .name = "sweep", .flags = WHISKER_LOG_TEXT },
	};
	whisker_bench_opts bo;
	long *sw = NULL;
	whisker_status st = read_log(o, path, c, 4, -1, &b->log, err);
	whisker_bench_defaults(&bo);
	bo.ell = ell;
	if (!st && b->log.column[2] >= 0 && !(b->ph = malloc(b->log.n * sizeof *b->ph)))
		st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	for (size_t i = 0; !st && b->ph && i < b->log.n; i++)
		b->ph[i] = (int)b->log.col[2][i];
	if (!st)
		st = text_ids(&b->log, 3, &sw, err);
	if (!st)
		st = whisker_log_locate(&b->log, whisker_fit_bench(b->log.col[0], b->log.col[1], b->ph, sw,
		                        b->log.n, &bo, &b->fit, err), err);
	if (!st) /* W16: a log in mV read as volts */
		whisker_warn_log_voltage(&b->fit.warn, b->log.header[1], b->log.col[1], b->log.n,
		                         (int)((b->log.unit_given >> 1) & 1));
	free(sw);
	return st;
}

typedef struct {
	whisker_log log;
	whisker_tow_fit fit;
	whisker_tow_run *runs;
	double *U, *v, *res, noise;
	size_t n;
} tow_data;

/* A tow log: one row per steady run (U, v, run), or a raw record with t,
 * split into steady runs first. */
static whisker_status fit_tow_file(options *o, const char *path, tow_data *d, whisker_error *err)
{
	const whisker_log_col c[4] = {
		{ .name = "U", .aliases = u_alias, .override = o->speed_col, .si_unit = "m/s", .required = 1, .max_abs = 1e3 },
		{ .name = "v", .aliases = v_alias, .override = o->volt_col, .si_unit = "V", .required = 1, .max_abs = 1e6 },
		{ .name = "run", .flags = WHISKER_LOG_TEXT },
		{ .name = "t", .aliases = t_alias, .override = o->time_col, .si_unit = "s", .required = !!o->time_col, .max_abs = 1e9 },
	};
	whisker_tow_opts to;
	long *ids = NULL;
	whisker_status st = read_log(o, path, c, 4, 3, &d->log, err);
	whisker_tow_defaults(&to);
	to.weighted = o->weighted;
	d->noise = NAN;
	if (st)
		return st;
	d->U = d->log.col[0];
	d->v = d->log.col[1];
	d->n = d->log.n;
	/* W16: a log in mV read as volts (on the samples, before runs
	 * replace them) */
	whisker_warnings vw;
	memset(&vw, 0, sizeof vw);
	whisker_warn_log_voltage(&vw, d->log.header[1], d->v, d->n, (int)((d->log.unit_given >> 1) & 1));
	if (d->log.column[3] >= 0) {
		st = whisker_fit_tow_raw(d->log.col[3], d->U, d->v, d->n, &o->split, &to, &d->fit, &d->runs,
		                         &d->n, &d->res, &d->noise, err);
		for (size_t i = 0; !st && i < d->n; i++) { /* the runs replace the samples */
			d->U[i] = d->runs[i].U;
			d->v[i] = d->runs[i].v;
		}
	} else if (!(st = text_ids(&d->log, 2, &ids, err))) {
		st = (d->res = malloc((d->n + 1) * sizeof *d->res)) ? whisker_fit_tow(d->U, d->v, ids, d->n, &to, &d->fit, d->res, err)
		     : whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	}
	free(ids);
	if (!st)
		whisker_warnings_merge(&d->fit.warn, &vw);
	return whisker_log_locate(&d->log, st, err);
}

static void tow_free(tow_data *d)
{
	free(d->runs);
	free(d->res);
	whisker_log_free(&d->log);
}

/* ------------------------------------------------------------------ */
/* --plot                                                              */
/* ------------------------------------------------------------------ */

static int plot(options *o, const char *title, const bench_data *b, const tow_data *t, double a_pred)
{
	cli_plot P;
	whisker_error err;
	whisker_status st = cli_plot_begin(&P, o->plot, 900, 720, &err);
	if (st)
		return cli_fail(&o->c, st, &err);
	FILE *f = P.f;
	size_t n = b ? b->log.n : t->n;
	double lo = b ? b->fit.angle_min : t->fit.U_lo, hi = b ? b->fit.angle_max : t->fit.U_hi;
	fputs("$d << EOD\n", f);
	for (size_t i = 0; i < n; i++) {
		double x = b ? b->log.col[0][i] : t->U[i], y = b ? b->log.col[1][i] : t->v[i];
		double r = b ? y - b->fit.v0 - b->fit.slope * x : t->res[i];
		gp_num(f, x); fputc(' ', f); gp_num(f, y); fputc(' ', f); gp_num(f, r);
		fprintf(f, " %d\n", b && b->ph && b->ph[i] == WHISKER_PHASE_UNLOAD ? 2 : 1);
	}
	fputs("EOD\n$m << EOD\n", f);
	for (int i = 0; i <= 200; i++) {
		double x = lo + (hi - lo) * i / 200.0, q = t ? x * fabs(x) : 0;
		gp_num(f, x); fputc(' ', f);
		gp_num(f, b ? b->fit.v0 + b->fit.slope * x : t->fit.v0 + t->fit.a * q); fputc(' ', f);
		gp_num(f, t ? t->fit.v0 + a_pred * q : NAN); fputc('\n', f);
	}
	fputs("EOD\nset multiplot layout 2,1 title ", f);
	gp_str(f, title);
	char s1[WHISKER_NUMBUF], s2[WHISKER_NUMBUF];
	whisker_format_double(b ? b->fit.C : t->fit.a, 6, s1);
	whisker_format_double(b ? b->fit.v0 : t->fit.v0, 6, s2);
	fprintf(f, "\nset xlabel '%s'\nset ylabel 'v (V)'\nset key top left\n", b ? "angle (rad)" : "U (m/s)");
	fprintf(f, "plot $d using 1:2:4 with points pt 7 ps 0.7 lc variable title '%s', "
	        "$m using 1:2 with lines lw 2 lc rgb '#d62728' title 'fit: %s = %s %s, v0 = %s V'",
	        b ? "bench (loading, unloading)" : "tow runs", b ? "C" : "a", s1, b ? "V/m" : "V s2/m2", s2);
	if (t && isfinite(a_pred))
		fputs(", $m using 1:3 with lines dt 2 lw 2 lc rgb '#1f77b4' title 'eq 2 prediction'", f);
	fputs("\nset ylabel 'residual (V)'\nunset key\n"
	      "plot $d using 1:3:4 with points pt 7 ps 0.7 lc variable, 0 with lines lc rgb 'gray'\n", f);
	st = cli_plot_end(&P, &err);
	return st ? cli_fail(&o->c, st, &err) : 0;
}

/* ------------------------------------------------------------------ */
/* bench and tow: one row per file                                     */
/* ------------------------------------------------------------------ */

enum { SLOT_FILE = 1, SLOT_REC = 2, SLOT_SPEED = 3 };
typedef struct { const char *file; } file_rec;
static const whisker_column file_col = { "file", NULL, "the input file", WHISKER_COL_STRP, 0, 0, NULL };

/* Up to two tables (t1 may be NULL), then open the output. */
static whisker_status open_layout(options *o, cli_layout *L, const whisker_column *t1, size_t n1, int s1,
                                  const whisker_column *t2, size_t n2, int s2, whisker_error *err)
{
	if ((t1 && cli_layout_add(L, t1, n1, s1)) || cli_layout_add(L, t2, n2, s2))
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	return cli_layout_open(&o->c, L, err);
}

static int run_fits(options *o, int tow)
{
	whisker_design d;
	whisker_error err;
	whisker_calibration base;
	bench_data bd = { 0 };
	cli_layout L;
	size_t n;
	const char *stdin_only[] = { "-" };
	char **files = o->c.nfiles ? o->c.files : (char **)stdin_only;
	int nf = o->c.nfiles ? o->c.nfiles : 1, rc = 0;
	int module = o->c.preset || cli_given(&o->c, "k1") || cli_given(&o->c, "modulus");

	whisker_design_defaults(&d);
	whisker_calibration_init(&base);
	whisker_error_clear(&err);
	whisker_status st = cli_apply_design(&o->c, &d, NULL, &err);
	if (!st && (rc = cli_check_given(&o->c, &d)))
		return rc;
	/* C for theta and cd_eff: --bench, --calibration-file, or --calibration */
	if (!st && tow && o->bench) {
		if (!(st = fit_bench_file(o, o->bench, d.geom.ell, &bd, &err)))
			whisker_calibration_from_bench(&base, &bd.fit, d.geom.ell);
	} else if (!st && tow && o->calf) {
		whisker_calibration cf;
		if (!(st = whisker_calibration_read(o->calf, &cf, &err)) && !isfinite(cf.C))
			st = whisker_fail(&err, WHISKER_EDATA, o->calf, 0, "C", "no calibration constant C in the record");
		if (!st)
			whisker_calibration_copy_bench(&base, &cf);
		if (!st && isfinite(cf.follicle_length)) /* C l, the bench's slope, for cd_eff */
			d.geom.ell = cf.follicle_length;
	} else if (!st && tow && cli_given(&o->c, "calibration")) {
		base.C = d.sens.C;
		base.follicle_length = d.geom.ell;
	}
	/* a bench's falling voltage (a sensor wired the other way round) gives
	 * C < 0: that is the record's, not an option's, and tow's theta and
	 * cd_eff take C > 0 */
	if (!st && tow && (o->bench || o->calf) && !(base.C > 0))
		st = whisker_fail(&err, WHISKER_EDATA, o->bench ? o->bench : o->calf, 0, "C",
		                  "the %s gives C = %.6g V/m (the voltage falls as the angle grows: a sensor wired the other way round); tow takes C > 0: swap the bridge's leads, or negate v in the bench and tow logs",
		                  o->bench ? "bench" : "calibration record", base.C);
	bench_free(&bd);
	cli_layout_init(&L);
	const whisker_column *t = tow ? whisker_calib_columns(&n) : whisker_calib_bench_columns(&n);
	if (!st)
		st = open_layout(o, &L, &file_col, 1, SLOT_FILE, t, n, SLOT_REC, &err);
	for (int i = 0; i < nf && !st && !rc; i++) {
		whisker_calibration cal = base;
		bench_data b = { 0 };
		tow_data td = { 0 };
		whisker_cd_eff cd = { .a_pred = NAN };
		if (!tow) {
			if (!(st = fit_bench_file(o, files[i], d.geom.ell, &b, &err)))
				whisker_calibration_from_bench(&cal, &b.fit, d.geom.ell);
		} else if (!(st = fit_tow_file(o, files[i], &td, &err))) {
			whisker_calibration_from_tow(&cal, &td.fit);
			if (td.runs)
				whisker_calibration_from_split(&cal, &o->split, td.noise);
			if (module && isfinite(cal.C) &&
			    !(st = whisker_tow_cd_eff(&d, cal.a, cal.u_a, cal.C, cal.u_C, &cd, &err)))
				whisker_calibration_from_cd(&cal, &cd);
		}
		const char *where = tow ? td.log.path : b.log.path;
		if (!st)
			rc = cli_check_warnings(&o->c, &cal.warn, where);
		if (!st && !rc && o->plot)
			rc = plot(o, where, tow ? NULL : &b, tow ? &td : NULL, cd.a_pred);
		if (!st && !rc) {
			file_rec fr = { files[i] };
			const void *recs[CLI_SLOT_MAX] = { NULL, &fr, &cal };
			cli_layout_write(&L, o->c.w, recs);
			st = whisker_writer_endrow(o->c.w, &err);
		}
		bench_free(&b);
		tow_free(&td);
	}
	if (!rc)
		rc = cli_finish(&o->c, st, &err);
	cli_layout_free(&L);
	return rc;
}

/* ------------------------------------------------------------------ */
/* apply: t, v -> t, v, theta, U, u_U, streamed                        */
/* ------------------------------------------------------------------ */

static whisker_status emit(options *o, const cli_layout *L, const char *file, const whisker_inverse *inv,
                           whisker_apply_row *r, double vf, whisker_error *err)
{
	file_rec fr = { file };
	const void *recs[CLI_SLOT_MAX] = { NULL, &fr, r };
	r->v_filtered = vf;
	r->below = whisker_calib_invert(inv, r->has_filter ? vf : r->v, &r->theta, &r->U, &r->u_U);
	o->n_all++;
	switch (whisker_calib_outside(o->cal, inv, r->has_filter ? vf : r->v, r->U)) {
	case WHISKER_CALIB_BELOW_V0:
		o->n_below++;
		if (!(fabs(o->U_below) >= fabs(r->U)))
			o->U_below = r->U;
		break;
	case WHISKER_CALIB_BEYOND:
		o->n_beyond++;
		if (!(fabs(o->U_beyond) >= fabs(r->U)))
			o->U_beyond = r->U;
		break;
	default:
		break;
	}
	if (fabs(r->theta) > o->th_max) {
		o->n_over++;
		o->th_seen = fmax(o->th_seen, fabs(r->theta));
	}
	cli_layout_write(L, o->c.w, recs);
	whisker_status st = whisker_writer_endrow(o->c.w, err);
	return (!st && o->linebuf) ? whisker_writer_flush(o->c.w, err) : st;
}

static whisker_status apply_file(options *o, const cli_layout *L, const char *path, const whisker_inverse *inv,
                                 whisker_error *err)
{
	const whisker_log_col c[2] = {
		{ .name = "t", .aliases = t_alias, .override = o->time_col, .si_unit = "s", .required = !!o->time_col, .max_abs = 1e9 },
		{ .name = "v", .aliases = v_alias, .override = o->volt_col, .si_unit = "V", .required = 1, .max_abs = 1e6 },
	};
	int lp = isfinite(o->lowpass);
	whisker_apply_row r = { .has_flag = isfinite(inv->U_min), .has_filter = lp };
	whisker_status st;
	double fs = o->rate, x[2];
	if (lp && !o->causal && strcmp(path, "-")) {
		/* zero phase on a file: the whole record (memory grows with it) */
		whisker_log log;
		double *y = NULL;
		if ((st = read_log(o, path, c, 2, 0, &log, err)))
			return st;
		st = (y = malloc((log.n + 1) * sizeof *y)) ? whisker_log_locate(&log, whisker_lowpass_record(o->order,
		     o->lowpass, fs, log.col[0], log.col[1], y, log.n, err), err)
		     : whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		for (size_t i = 0; !st && i < log.n; i++) {
			r.t = log.col[0] ? log.col[0][i] : NAN;
			r.v = log.col[1][i];
			st = emit(o, L, log.path, inv, &r, y[i], err);
		}
		free(y);
		whisker_log_free(&log);
		return st;
	}
	whisker_log_opts lo;
	whisker_log_stream *s;
	whisker_lowpass_stream S;
	whisker_log_defaults(&lo);
	lo.skip_bad_rows = o->c.skip_bad;
	lo.time = 0;
	lo.time_check = WHISKER_LOG_TIME_INCREASING;
	if ((st = whisker_log_open(&s, path, c, 2, &lo, err)))
		return st;
	const whisker_log *li = whisker_log_info(s);
	if (lp && li->column[0] < 0 && !isfinite(fs))
		st = whisker_fail(err, WHISKER_EDATA, li->path, li->header_line, NULL,
		                  "the low-pass needs a time column or --sample-rate");
	else if (lp)
		st = whisker_lowpass_stream_init(&S, o->order, o->lowpass, fs, err);
	for (int got; !st && !(st = whisker_log_next(s, &got, x, err)) && got;) {
		double vf = NAN;
		r.t = x[0];
		r.v = x[1];
		if (lp && (st = whisker_lowpass_feed(&S, x[0], x[1], &vf, err))) {
			snprintf(err->file, sizeof err->file, "%s", li->path);
			err->line = whisker_log_line(s);
			break;
		}
		st = emit(o, L, li->path, inv, &r, vf, err);
	}
	cli_skipped(&o->c, li->path, li->skipped, li->skipped_line);
	whisker_log_close(s);
	return st;
}

/* --noise-file: the noise SD of a still-water record (column v), and its
 * standard uncertainty (u may be NULL) */
static whisker_status noise_file(options *o, double *noise, double *u, whisker_error *err)
{
	const whisker_log_col c[1] = {
		{ .name = "v", .aliases = v_alias, .override = o->volt_col, .si_unit = "V", .required = 1, .max_abs = 1e6 } };
	whisker_log log;
	whisker_status st = read_log(o, o->noisef, c, 1, -1, &log, err);
	if (!st)
		st = whisker_log_locate(&log, whisker_noise_sd(log.col[0], log.n, NULL, noise, err), err);
	if (!st && u)
		*u = whisker_noise_sd_u(*noise, log.n);
	whisker_log_free(&log);
	return st;
}

static whisker_status read_cal(options *o, whisker_design *d, whisker_calibration *cal, whisker_error *err)
{
	whisker_design_defaults(d);
	whisker_error_clear(err);
	whisker_status st = cli_apply_design(&o->c, d, NULL, err);
	return st ? st : whisker_calibration_read(o->c.files[0], cal, err);
}

static int run_apply(options *o)
{
	whisker_design d;
	whisker_calibration cal;
	whisker_inverse inv;
	whisker_error err;
	cli_layout L;
	size_t n;
	char *stdin_only[] = { "-" };
	char **files = o->c.nfiles > 1 ? o->c.files + 1 : stdin_only;
	int nf = o->c.nfiles > 1 ? o->c.nfiles - 1 : 1;

	cli_layout_init(&L);
	whisker_status st = read_cal(o, &d, &cal, &err);
	double umin = o->thresh;
	if (!st && cli_check_given(&o->c, &d))
		return 1;
	if (!st && !isfinite(umin) && cli_given(&o->c, "resolution"))
		whisker_speed_limits(cal.a, cal.v0, NAN, NAN, NAN, NAN, d.sens.dv, &umin, NULL);
	double noise = o->noise;
	if (!st && o->noisef && !isfinite(noise))
		st = noise_file(o, &noise, NULL, &err);
	if (!st)
		st = whisker_calibration_inverse(&cal, noise, umin, &inv, &err);
	if (!st && !(inv.noise > 0) && !isfinite(noise) && o->c.warn_mode != CLI_WARN_NONE)
		fprintf(stderr, "%s: %s: u_U is the fit's only: the record holds no reading noise "
		        "(give --noise or --noise-file)\n", o->c.prog, o->c.files[0]);
	const whisker_column *t = whisker_apply_columns(&n);
	if (!st)
		st = open_layout(o, &L, nf > 1 ? &file_col : NULL, 1, SLOT_FILE, t, n, SLOT_REC, &err);
	o->th_max = d.sens.theta_max;
	o->cal = &cal;
	o->U_below = o->U_beyond = NAN;
	for (int i = 0; i < nf && !st; i++)
		st = apply_file(o, &L, files[i], &inv, &err);
	int rc = 0;
	if (!st && o->n_over) {
		/* the readings past max-angle: saturated, U read from them is wrong */
		whisker_warnings w;
		char ctx[96];
		memset(&w, 0, sizeof w);
		snprintf(ctx, sizeof ctx, "(%llu of %llu samples past it)", o->n_over, o->n_all);
		whisker_warn_angle(&w, "read max |theta|", o->th_seen, ctx, o->th_max);
		rc = cli_check_warnings(&o->c, &w, NULL);
	}
	if (!st && !rc && (o->n_below || o->n_beyond)) {
		whisker_warnings w;
		memset(&w, 0, sizeof w);
		whisker_warn_calib_outside(&w, &cal, inv.v0, o->n_all, o->n_below, o->U_below,
		                           o->n_beyond, o->U_beyond);
		rc = cli_check_warnings(&o->c, &w, NULL);
	}
	if (!rc)
		rc = cli_finish(&o->c, st, &err);
	cli_layout_free(&L);
	return rc;
}

/* ------------------------------------------------------------------ */
/* report                                                              */
/* ------------------------------------------------------------------ */

static int run_report(options *o)
{
	whisker_design d;
	whisker_calibration cal;
	whisker_report_opts ro;
	whisker_report r;
	whisker_error err;
	cli_layout L;
	size_t n;

	cli_layout_init(&L);
	whisker_status st = read_cal(o, &d, &cal, &err);
	if (!st && cli_check_given(&o->c, &d))
		return 1;
	whisker_report_defaults(&ro);
	ro.k_noise = o->cover;
	ro.noise = o->noise;
	ro.theta_max = d.sens.theta_max;
	ro.v_sat = d.sens.v_sat;
	ro.dv = d.sens.dv;
	if (!st && o->noisef && !isfinite(o->noise))
		st = noise_file(o, &ro.noise, &ro.u_noise, &err);
	if (!st)
		st = whisker_calib_report(&cal, &ro, &r, &err);
	/* the speeds: --at, else the ends of the tow range */
	double dflt[2] = { cal.speed_lo, cal.speed_hi }, one = 1, *sp = o->nat ? o->at : dflt;
	int ns = o->nat ? o->nat : isfinite(dflt[0]) && isfinite(dflt[1]) ? 2 : 1;
	if (ns == 1 && !o->nat)
		sp = &one;
	size_t m;
	const whisker_column *t = whisker_report_speed_columns(&n), *t2 = whisker_report_columns(&m);
	int rc = 0;
	if (!st) {
		/* a speed whose deflection passes max-angle: the sensor saturates */
		whisker_warnings w;
		memset(&w, 0, sizeof w);
		for (int i = 0; i < ns; i++) {
			whisker_report_speed rs;
			whisker_warnings w1;
			char ctx[64];
			memset(&w1, 0, sizeof w1);
			whisker_calib_report_at(&r, sp[i], &rs);
			snprintf(ctx, sizeof ctx, "at U = %g m/s", sp[i]);
			whisker_warn_angle(&w1, "theta", rs.theta, ctx, d.sens.theta_max);
			whisker_warnings_merge(&w, &w1);
		}
		rc = cli_check_warnings(&o->c, &w, NULL);
	}
	if (!st && !rc)
		st = open_layout(o, &L, t, n, SLOT_SPEED, t2, m, SLOT_REC, &err);
	for (int i = 0; i < ns && !st && !rc; i++) {
		whisker_report_speed rs;
		whisker_calib_report_at(&r, sp[i], &rs);
		const void *recs[CLI_SLOT_MAX] = { NULL, NULL, &r, &rs };
		cli_layout_write(&L, o->c.w, recs);
		st = whisker_writer_endrow(o->c.w, &err);
	}
	if (!rc)
		rc = cli_finish(&o->c, st, &err);
	cli_layout_free(&L);
	return rc;
}

int main(int argc, char **argv)
{
	static options o;
	int rc;

	if ((rc = parse_options(argc, argv, &o)) >= 0)
		return rc;
	if (!strcmp(o.cmd, "bench") || !strcmp(o.cmd, "tow"))
		return run_fits(&o, !strcmp(o.cmd, "tow"));
	if (!strcmp(o.cmd, "apply"))
		return run_apply(&o);
	return run_report(&o);
}
