/* whisker-sim - simulate the forced follicle oscillator of eq 1 (whisker(7),
 * SIMULATION): step, impulse, pulse, sine, chirp, recorded force or
 * flow; optional relative-velocity drag, contact and shedding lift; the
 * frequency response; a check against the closed forms.  Thin front end:
 * the frame parses and writes, libwhisker (whisker_simulate) computes. */
#include "frame.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <time.h>
#include <unistd.h>

#define ROW_LIMIT 1e8   /* rows written without --force */
#define RATE_LIMIT 1e8  /* Hz */

enum {
	OPT_STEP = CLI_OPT_PROG, OPT_IMPULSE, OPT_PULSE, OPT_SINE, OPT_CHIRP, OPT_FREC, OPT_FLOW,
	OPT_TH0, OPT_OM0, OPT_DUR, OPT_RATE, OPT_EVERY, OPT_STATS, OPT_RTOL, OPT_ATOL, OPT_METHOD,
	OPT_FIXED, OPT_MAXSTEP, OPT_RELDRAG, OPT_CONTACT, OPT_KC, OPT_ZC, OPT_LIFT, OPT_FR, OPT_PEAK,
	OPT_CHECK, OPT_CHECKTOL, OPT_DESIGN, OPT_FORCE, OPT_TCOL, OPT_VCOL
};

static const cli_opt prog_opts[] = {
	{ "step", OPT_STEP, CLI_ARG_REQ, "F0", "N", "force step F0 at t = 0", "Forcing (one of)" },
	{ "impulse", OPT_IMPULSE, CLI_ARG_REQ, "P", "N m s", "angular impulse: initial omega = P/J", NULL },
	{ "pulse", OPT_PULSE, CLI_ARG_REQ, "F0:WIDTH[:START]", NULL, "rectangular force pulse (N, s, s; START default 0)", NULL },
	{ "sine", OPT_SINE, CLI_ARG_REQ, "F0:FREQ", NULL, "F0 sin(2 pi FREQ t) from rest (N, Hz)", NULL },
	{ "chirp", OPT_CHIRP, CLI_ARG_REQ, "F0:FSTART:FSTOP[:log]", NULL, "swept sine over the duration (N, Hz, Hz)", NULL },
	{ "force-record", OPT_FREC, CLI_ARG_REQ, "FILE", NULL, "columns t and F (N; M = z_cp F) or M (N m)", NULL },
	{ "flow", OPT_FLOW, CLI_ARG_REQ, "FILE", NULL, "columns t and U (m/s): drag 0.5 rho cd A U|U| at z_cp", NULL },
	{ "time-column", OPT_TCOL, CLI_ARG_REQ, "COL", NULL, "record time column (name or 1-based index)", NULL },
	{ "value-column", OPT_VCOL, CLI_ARG_REQ, "COL", NULL, "record value column: a force (N), or U for --flow", NULL },
	{ "theta0", OPT_TH0, CLI_ARG_REQ, "X", "rad", "initial angle (default 0)", "Run" },
	{ "omega0", OPT_OM0, CLI_ARG_REQ, "X", "rad/s", "initial angular velocity (default 0)", NULL },
	{ "duration", OPT_DUR, CLI_ARG_REQ, "T", "s", "default: the record's span, else 10 settling times 80 J/B", NULL },
	{ "rate", OPT_RATE, CLI_ARG_REQ, "R", NULL, "output rate, Hz (default: the record's own times,\nelse 20 samples per period of fd)", NULL },
	{ "every-step", OPT_EVERY, CLI_ARG_NONE, NULL, NULL, "a row at each CVODE step instead", NULL },
	{ "force", OPT_FORCE, CLI_ARG_NONE, NULL, NULL, "write more than 1e8 rows", NULL },
	{ "method", OPT_METHOD, CLI_ARG_REQ, "M", NULL, "adams (default), bdf or exact (matrix exponential,\nlinear model)", "Solver" },
	{ "rtol", OPT_RTOL, CLI_ARG_REQ, "X", NULL, "relative tolerance (default 1e-11)", NULL },
	{ "atol", OPT_ATOL, CLI_ARG_REQ, "X", NULL, "absolute tolerance on theta, rad (default 0.1 rtol\ntimes the static response)", NULL },
	{ "fixed-point", OPT_FIXED, CLI_ARG_NONE, NULL, NULL, "adams: fixed-point iteration instead of Newton", NULL },
	{ "max-step", OPT_MAXSTEP, CLI_ARG_REQ, "H", "s", "largest step (default 1/(20 max(fn, f)); 0: none)", NULL },
	{ "stats", OPT_STATS, CLI_ARG_NONE, NULL, NULL, "solver statistics on standard error", NULL },
	{ "relative-drag", OPT_RELDRAG, CLI_ARG_NONE, NULL, NULL, "strip-theory drag of the relative velocity U - z omega", "Optional physics (off by default)" },
	{ "contact", OPT_CONTACT, CLI_ARG_NONE, NULL, NULL, "follicle-wall contact at --max-angle", NULL },
	{ "contact-stiffness", OPT_KC, CLI_ARG_REQ, "K", "N m/rad", "wall stiffness (default 1e6 K)", NULL },
	{ "contact-damping", OPT_ZC, CLI_ARG_REQ, "Z", NULL, "wall damping ratio (default 1)", NULL },
	{ "lift", OPT_LIFT, CLI_ARG_REQ, "CL", NULL, "shedding lift coefficient at f_s = St U/d (flow)", NULL },
	{ "freq-response", OPT_FR, CLI_ARG_REQ, "F0:F1:N[:lin]", NULL, "steady response at N log-spaced frequencies (Hz);\n"
	  "amplitude --force-amplitude (default 1 N)", "Frequency response and checks" },
	{ "peak", OPT_PEAK, CLI_ARG_REQ, "F0:F1", NULL, "one row: the amplitude peak in the band (Hz)", NULL },
	{ "check", OPT_CHECK, CLI_ARG_NONE, NULL, NULL, "compare with the closed form; exit 1 above the tolerance", NULL },
	{ "check-tolerance", OPT_CHECKTOL, CLI_ARG_REQ, "X", NULL, "relative to max |theta| (default 1e-6)", NULL },
	{ "design", OPT_DESIGN, CLI_ARG_REQ, "FILE", NULL, "one run per design row, read as whisker-design reads\n"
	  "a batch (length[mm], modulus, k1, preset, ...); K (or K_dyn), B,\n"
	  "J or J_eff of a whisker-fit or whisker-design output override", NULL },
	{ NULL, 0, 0, NULL, NULL, NULL, NULL }
};

typedef struct {
	cli c;
	whisker_forcing f;
	whisker_sim_opts so;
	int nforce, stats, check, force, fr_lin, peak;
	double check_tol, fr[3], pk[2];
	const char *rec_path, *tcol, *vcol, *design;
	whisker_design dsg;
	whisker_sim_model m;
	whisker_log log;
	/* batch: the design columns (whisker_design_map), then K, B, J_eff, J */
	whisker_design_map map;
	long bc[4];
	long nc;                 /* an n column: checked, not used (whisker-design(1)) */
	cli_layout *L;
	/* run state */
	whisker_writer *w;
	struct timespec t_start;
	int tty, progress_shown;
	double maxerr, maxth, maxabs, t_end;
	size_t line;
	whisker_warnings last;  /* of the last batch row run, with texts */
	long last_line;
} options;

/* "A:B[:C]" into n values with units */
static whisker_status parts(cli *c, const char *name, const char *arg, const char *const *units,
                            int nmin, int nmax, double *v, const char **tail)
{
	char buf[256];
	char *p = buf, *q;
	int k = 0;
	if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf)
		return cli_bad(c, "--%s: value too long", name);
	*tail = NULL;
	for (; p; p = q, k++) {
		if ((q = strchr(p, ':')))
			*q++ = 0;
		if (k == nmax) {
			*tail = arg + (p - buf);
			if (q)
				return cli_bad(c, "--%s: \"%s\": too many fields", name, arg);
			break;
		}
		if (cli_value(c, name, p, units[k], &v[k]))
			return WHISKER_EUSAGE;
	}
	if (k < nmin)
		return cli_bad(c, "--%s: \"%s\": expected %d or more fields separated by ':'", name, arg, nmin);
	return WHISKER_OK;
}

static whisker_status set_forcing(options *o, whisker_force_kind k)
{
	if (o->nforce++)
		return cli_bad(&o->c, "give one forcing (--step, --impulse, --pulse, --sine, --chirp, --force-record or --flow)");
	o->f.kind = k;
	return WHISKER_OK;
}

/* numeric options: rule 0 any, 1 > 0, 2 >= 0, 3 in (0, 1), 4 rate */
static const char *const rules[] = { "a number", "a positive number", "a number >= 0",
                                     "a number between 0 and 1", "above 0 and at most 1e8 Hz" };
#define N(k, name, unit, field, rule) { k, name, unit, offsetof(options, field), rule }
static const struct { int key; const char *name, *unit; size_t off; int rule; } nums[] = {
	N(OPT_TH0, "theta0", "rad", so.theta0, 0), N(OPT_OM0, "omega0", "rad/s", so.omega0, 0),
	N(OPT_DUR, "duration", "s", so.duration, 1), N(OPT_RATE, "rate", "Hz", so.rate, 4),
	N(OPT_RTOL, "rtol", "1", so.rtol, 3), N(OPT_ATOL, "atol", "rad", so.atol, 1),
	N(OPT_MAXSTEP, "max-step", "s", so.max_step, 2), N(OPT_KC, "contact-stiffness", "N m/rad", so.contact_stiffness, 1),
	N(OPT_ZC, "contact-damping", "1", so.contact_damping, 2), N(OPT_LIFT, "lift", "1", so.lift, 0),
	N(OPT_CHECKTOL, "check-tolerance", "1", check_tol, 1),
};
#undef N

/* forcings with values: fields, their units and the names of those that
 * must be positive, checked here so that the message names the option
 * (the library checks them again for its other callers) */
static const struct {
	int key; whisker_force_kind kind; const char *name, *units[3]; int nmin, nmax; const char *pos[3];
} forcings[] = {
	{ OPT_STEP, WHISKER_FORCE_STEP, "step", { "N" }, 1, 1, { NULL } },
	{ OPT_IMPULSE, WHISKER_FORCE_IMPULSE, "impulse", { "N m s" }, 1, 1, { NULL } },
	{ OPT_PULSE, WHISKER_FORCE_PULSE, "pulse", { "N", "s", "s" }, 2, 3, { NULL, "width" } },
	{ OPT_SINE, WHISKER_FORCE_SINE, "sine", { "N", "Hz" }, 2, 2, { NULL, "frequency" } },
	{ OPT_CHIRP, WHISKER_FORCE_CHIRP, "chirp", { "N", "Hz", "Hz" }, 3, 3, { NULL, "start frequency", "stop frequency" } },
};

static whisker_status option(cli *c, void *ctx, int key, const char *arg)
{
	static const char *const u_fr[] = { "Hz", "Hz", "1" };
	options *o = ctx;
	whisker_status st = WHISKER_OK;
	double v[3] = { NAN, NAN, NAN };
	const char *tail;

	for (size_t i = 0; i < sizeof forcings / sizeof forcings[0]; i++) {
		if (forcings[i].key != key)
			continue;
		if ((st = set_forcing(o, forcings[i].kind)) ||
		    (st = parts(c, forcings[i].name, arg, forcings[i].units, forcings[i].nmin, forcings[i].nmax, v, &tail)))
			return st;
		if (tail && (key != OPT_CHIRP || (strcasecmp(tail, "log") && strcasecmp(tail, "lin"))))
			return cli_bad(c, "--%s: \"%s\": unexpected field \"%s\"", forcings[i].name, arg, tail);
		for (int k = 0; k < 3; k++)
			if (forcings[i].pos[k] && !isnan(v[k]) && !(v[k] > 0))
				return cli_bad(c, "--%s: \"%s\": the %s must be positive", forcings[i].name, arg,
				               forcings[i].pos[k]);
		o->f.F0 = o->f.P = v[0];
		o->f.width = v[1];
		o->f.start = key == OPT_PULSE && isnan(v[2]) ? 0 : v[2];
		o->f.f0 = v[1];
		o->f.f1 = v[2];
		o->f.chirp_log = tail && !strcasecmp(tail, "log");
		return WHISKER_OK;
	}
	switch (key) {
	case OPT_FREC:
	case OPT_FLOW:
		if ((st = set_forcing(o, key == OPT_FLOW ? WHISKER_FORCE_FLOW_REC : WHISKER_FORCE_FORCE_REC)))
			return st;
		o->rec_path = arg;
		return WHISKER_OK;
	case OPT_TCOL: o->tcol = arg; return WHISKER_OK;
	case OPT_VCOL: o->vcol = arg; return WHISKER_OK;
	case OPT_EVERY: o->so.every_step = 1; return WHISKER_OK;
	case OPT_FORCE: o->force = 1; return WHISKER_OK;
	case OPT_STATS: o->stats = 1; return WHISKER_OK;
	case OPT_FIXED: o->so.fixed_point = 1; return WHISKER_OK;
	case OPT_RELDRAG: o->so.rel_drag = 1; return WHISKER_OK;
	case OPT_CONTACT: o->so.contact = 1; return WHISKER_OK;
	case OPT_METHOD:
		if (!strcmp(arg, "adams")) o->so.method = WHISKER_SIM_ADAMS;
		else if (!strcmp(arg, "bdf")) o->so.method = WHISKER_SIM_BDF;
		else if (!strcmp(arg, "exact")) o->so.method = WHISKER_SIM_EXACT;
		else return cli_bad(c, "--method: \"%s\": expected adams, bdf or exact", arg);
		return WHISKER_OK;
	case OPT_FR:
		if ((st = parts(c, "freq-response", arg, u_fr, 3, 3, o->fr, &tail)))
			return st;
		if (tail && strcasecmp(tail, "lin") && strcasecmp(tail, "log"))
			return cli_bad(c, "--freq-response: \"%s\": the fourth field is log or lin", tail);
		o->fr_lin = tail && !strcasecmp(tail, "lin");
		if (!(o->fr[0] > 0 && o->fr[1] > o->fr[0]) || !(o->fr[2] >= 1 && o->fr[2] <= 1e7 && o->fr[2] == floor(o->fr[2])))
			return cli_bad(c, "--freq-response: expected 0 < F0 < F1 and a count N from 1 to 1e7");
		return WHISKER_OK;
	case OPT_PEAK:
		if ((st = parts(c, "peak", arg, u_fr, 2, 2, o->pk, &tail)))
			return st;
		o->peak = 1;
		return o->pk[0] > 0 && o->pk[1] > o->pk[0] && !tail ? WHISKER_OK : cli_bad(c, "--peak: expected 0 < F0 < F1");
	case OPT_CHECK: o->check = 1; return WHISKER_OK;
	case OPT_DESIGN: o->design = arg; return WHISKER_OK;
	}
	/* plain numbers: value with a unit, then its range */
	for (size_t i = 0; i < sizeof nums / sizeof nums[0]; i++) {
		double *x = (double *)((char *)o + nums[i].off);
		if (nums[i].key != key)
			continue;
		if ((st = cli_value(c, nums[i].name, arg, nums[i].unit, x)))
			return st;
		if ((nums[i].rule == 1 && !(*x > 0)) || (nums[i].rule == 2 && !(*x >= 0)) ||
		    (nums[i].rule == 3 && !(*x > 0 && *x < 1)) || (nums[i].rule == 4 && !(*x > 0 && *x <= RATE_LIMIT)))
			return cli_bad(c, "--%s: %g: expected %s", nums[i].name, *x, rules[nums[i].rule]);
		return WHISKER_OK;
	}
	return cli_bad(c, "unhandled option");
}

static void help_tail(FILE *f)
{
	size_t n;
	const whisker_column *t = whisker_sim_columns(&n);
	fprintf(f, "Output columns of a simulation (U with --flow, contact with --contact):\n");
	fprintf(f, "  %-12s with --design: line of the design row in its file\n", "line");
	cli_help_columns(f, t, n);
	t = whisker_freq_columns(&n);
	fprintf(f, "Output columns of --freq-response and --peak:\n");
	cli_help_columns(f, t, n);
}

/* What the design parameters that do not drive the model do here (found
 * by running every forcing with and without each: whisker-sim(1), Design
 * parameters); the electronics and ts_eps ones do nothing. */
static const char *const param_notes[WHISKER_NPARAM] = {
	[WHISKER_P_WHISKER_MODULUS] = "here: the shaft-bending warnings only (W01, W02, W11)",
	[WHISKER_P_KINEMATIC_VISCOSITY] = "here: the Reynolds-number warning at --speed only (W05)",
	[WHISKER_P_STROUHAL] = "here: the shedding frequency of --lift only",
	[WHISKER_P_MAX_ANGLE] = "here: the wall of --contact and the W04 check",
	[WHISKER_P_SHAFT_COEFFICIENT] = "here: the rigid-shaft warning only (W01)",
	[WHISKER_P_SPEED] = "here: warnings only (W05, W06, W14); a flow is --flow FILE",
	[WHISKER_P_SPEED_MIN] = "here: warnings only (W05, W14)",
	[WHISKER_P_SPEED_MAX] = "here: the range warning at --speed only (W05)",
	[WHISKER_P_FREQUENCY] = "here: warnings only (W11); the forcing is --sine F0:FREQ",
	[WHISKER_P_FORCE_AMPLITUDE] = "here: the amplitude of --freq-response and --peak only",
	[WHISKER_P_RESOLUTION] = "it gives whisker-design's umin",
	[WHISKER_P_SATURATION_VOLTAGE] = "it caps whisker-design's umax",
	[WHISKER_P_SETTLING_FRACTION] = "it sets whisker-design's ts_eps",
};

static const cli_program program = {
	.name = "whisker-sim",
	.usage = "Usage: whisker-sim [OPTIONS] FORCING        simulate one design\n"
	         "       whisker-sim --design FILE [OPTIONS] FORCING   one run per design row\n"
	         "       whisker-sim --freq-response F0:F1:N [OPTIONS]  frequency response\n"
	         "Integrates J theta'' + B theta' + K theta = M(t), v = C l theta (whisker(7))\n"
	         "with SUNDIALS CVODE or the exact discretisation; rows of t, F, M, theta,\n"
	         "omega, v are streamed to standard output.\n",
	.opts = prog_opts,
	.flags = CLI_DESIGN | CLI_SWEEP,
	.option = option,
	.help_tail = help_tail,
	.exit_status = "1 also: CVODE could not finish, or --check above the tolerance",
	.see_also = "whisker-sim(1), whisker(7)",
	.param_notes = param_notes,
	.param_off = (1ull << WHISKER_P_RESOLUTION) | (1ull << WHISKER_P_SATURATION_VOLTAGE) |
	             (1ull << WHISKER_P_SETTLING_FRACTION),
};

/* ------------------------------------------------------------------ */
/* Records                                                             */

static int is_record_kind(whisker_force_kind k)
{
	return k == WHISKER_FORCE_FORCE_REC || k == WHISKER_FORCE_MOMENT_REC || k == WHISKER_FORCE_FLOW_REC;
}

static whisker_status read_record(options *o, whisker_error *err)
{
	static const char *const t_alias[] = { "time", NULL }, *const u_alias[] = { "speed", "velocity", NULL },
	                         *const f_alias[] = { "force", NULL }, *const m_alias[] = { "moment", "torque", NULL };
	static const whisker_log_group g = { "force", 1, "no force column: expected F (N) or M (N m)",
	                                     "two force columns (\"%s\" and \"%s\"): keep one" };
	int flow = o->f.kind == WHISKER_FORCE_FLOW_REC;
	whisker_log_col cols[3] = {
		/* sanity bounds: no lab record holds more (a slip of a digit or unit) */
		{ .name = "t", .aliases = t_alias, .si_unit = "s", .required = 1, .override = o->tcol, .max_abs = 1e9 },
		{ .name = flow ? "U" : "F", .aliases = flow ? u_alias : f_alias, .si_unit = flow ? "m/s" : "N",
		  .required = flow || o->vcol, .override = o->vcol, .group = flow || o->vcol ? 0 : 1,
		  .max_abs = flow ? 1e3 : 1e6 },
		{ .name = "M", .aliases = m_alias, .si_unit = "N m", .group = 1, .max_abs = 1e6 },
	};
	whisker_log_opts lo;
	whisker_status st;

	whisker_log_defaults(&lo);
	lo.skip_bad_rows = o->c.skip_bad;
	lo.time = 0;
	lo.time_check = WHISKER_LOG_TIME_INCREASING;
	lo.groups = &g;
	lo.ngroups = flow || o->vcol ? 0 : 1;
	if ((st = whisker_log_read(o->rec_path, cols, flow || o->vcol ? 2 : 3, &lo, &o->log, err)))
		return st;
	cli_skipped(&o->c, o->log.path, o->log.skipped, o->log.skipped_line);
	if (o->log.n < 2)
		return whisker_fail(err, WHISKER_EDATA, o->log.path, 0, NULL, "a record needs at least 2 samples");
	o->f.t = o->log.col[0];
	o->f.n = o->log.n;
	o->f.x = o->log.col[1];
	if (!o->f.x) {
		o->f.x = o->log.col[2];
		o->f.kind = WHISKER_FORCE_MOMENT_REC;
	}
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* One run: a sink per sample                                          */

static double elapsed(const struct timespec *t0)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)(t.tv_sec - t0->tv_sec) + 1e-9 * (double)(t.tv_nsec - t0->tv_nsec);
}

static whisker_status sink(void *ctx, const whisker_sim_sample *s, whisker_error *err)
{
	options *o = ctx;
	const void *recs[CLI_SLOT_MAX] = { NULL, s, &o->line };
	cli_layout_write(o->L, o->w, recs);
	o->maxabs = fmax(o->maxabs, fabs(s->theta));
	if (o->check) {
		double th, om;
		whisker_status st = whisker_sim_closed_form(&o->m, &o->f, 0, o->so.theta0, o->so.omega0, s->t, &th, &om, err);
		if (st)
			return st;
		o->maxerr = fmax(o->maxerr, fabs(th - s->theta));
		o->maxth = fmax(o->maxth, fabs(th));
	}
	/* a progress line on a terminal for runs longer than 2 s */
	if (o->tty && (++o->progress_shown & 0xffff) == 0 && elapsed(&o->t_start) > 2) {
		fprintf(stderr, "\r%s: t = %.6g s of %.6g s", o->c.prog, s->t, o->t_end);
		o->progress_shown |= 1 << 30;
	}
	return whisker_writer_endrow(o->w, err);
}

/* One run into w; wo gets W04 when the simulated angle leaves the
 * linear range or passes max-angle (not with --contact: the wall is the
 * model of saturation there). */
static whisker_status run_one(options *o, whisker_writer *w, whisker_warnings *wo,
                              whisker_error *err)
{
	whisker_sim_stats ss;
	whisker_status st;

	o->w = w;
	o->maxerr = o->maxth = o->maxabs = 0;
	o->progress_shown = 0;
	clock_gettime(CLOCK_MONOTONIC, &o->t_start);
	st = whisker_simulate(&o->m, &o->f, &o->so, sink, o, &ss, err);
	if (o->progress_shown & (1 << 30))
		fprintf(stderr, "\r\033[K");
	if (o->stats && (st == WHISKER_OK || st == WHISKER_ENOSOLUTION))
		fprintf(stderr, "%s: stats: method %s, rtol %g, atol %g rad, t %g to %g s (reached %g), steps %ld, "
		        "rhs evaluations %ld, jacobian evaluations %ld, error-test failures %ld, convergence failures %ld, "
		        "nonlinear iterations %ld, stops %ld, re-initialisations %ld, contact events %ld, rows %zu\n",
		        o->c.prog, o->so.method == WHISKER_SIM_BDF ? "bdf" : o->so.method == WHISKER_SIM_EXACT ? "exact" : "adams",
		        ss.rtol, ss.atol, ss.t0, ss.t_end, ss.t_reached, ss.steps, ss.rhs_evals, ss.jac_evals,
		        ss.err_test_fails, ss.conv_fails, ss.nonlin_iters, ss.stops, ss.reinits, ss.roots, ss.samples);
	if (st == WHISKER_OK && o->check) {
		double rel = o->maxth > 0 ? o->maxerr / o->maxth : o->maxerr;
		fprintf(stderr, "%s: check: max abs error %.3g rad, max rel error %.3g (of max |theta| %.6g rad), tolerance %g\n",
		        o->c.prog, o->maxerr, rel, o->maxth, o->check_tol);
		if (!(rel <= o->check_tol))
			st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                  "check failed: relative error %.3g above the tolerance %g", rel, o->check_tol);
	}
	if (st == WHISKER_OK && !o->so.contact)
		whisker_warn_angle(wo, "simulated max |theta|", o->maxabs, "", o->m.theta_max);
	return st;
}

/* ------------------------------------------------------------------ */
/* --design FILE: one run per row                                      */

/* K (or, without it, K_dyn), B and J_eff or J of a whisker-fit or
 * whisker-design output replace the lumped values of the row's design
 * (columns our programs write) */
static const char *const bnames[4] = { "K", "B", "J_eff", "J" };
static const char *const bunits[4] = { "N m/rad", "N m s/rad", "kg m2", "kg m2" };

static whisker_status batch_header(void *ctx, whisker_csv *csv, int first, cli_layout *L, whisker_error *err)
{
	options *o = ctx;
	int any = 0;
	whisker_status st;

	/* the design columns as whisker-design reads them: units in headers,
	 * u_ and preset columns, misspelled names refused */
	if ((st = whisker_design_map_header(&o->map, csv, err)))
		return st;
	any = o->map.known > 0;
	for (int i = 0; i < 4; i++) {
		/* exact name; the last such column (a sweep repeats its input) */
		o->bc[i] = -1;
		for (size_t j = 0; j < whisker_csv_ncols(csv); j++)
			if (!strcmp(whisker_csv_colname(csv, j), bnames[i]))
				o->bc[i] = (long)j;
		if (o->bc[i] >= 0) {
			any = 1;
			if ((st = whisker_csv_set_unit(csv, (size_t)o->bc[i], bunits[i], err)))
				return st;
		}
	}
	/* a whisker-fit impulse row has K_dyn = J (wd^2 + sigma^2), not K:
	 * with its B and J it rings as fitted (the options' K did not) */
	for (size_t j = 0; o->bc[0] < 0 && j < whisker_csv_ncols(csv); j++)
		if (!strcmp(whisker_csv_colname(csv, j), "K_dyn")) {
			o->bc[0] = (long)j;
			if ((st = whisker_csv_set_unit(csv, j, bunits[0], err)))
				return st;
		}
	o->nc = -1;
	for (size_t j = 0; j < whisker_csv_ncols(csv); j++)
		if (!strcmp(whisker_csv_colname(csv, j), "n"))
			o->nc = (long)j;
	if (!any)
		return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), 1, NULL,
		                    "no design column: expected design parameters (k1, b1, inertia, length, preset, ...) or K, B, J_eff, J");
	return WHISKER_OK;
}

/* A row's preset: the preset, then the options. */
static whisker_status preset_base(void *ctx, const char *preset, whisker_design *d,
                                  whisker_error *err)
{
	options *o = ctx;
	whisker_design_defaults(d);
	return cli_apply_design(&o->c, d, preset, err);
}

static whisker_status batch_row(void *ctx, whisker_csv *csv, whisker_writer *w, whisker_warnings *wo,
                                whisker_error *err)
{
	options *o = ctx;
	whisker_design d;
	double v[4];
	whisker_status st;

	whisker_warnings full;
	int notext = wo->notext;

	/* the texts of a row's warnings: those of its run (not run twice) */
	if (!w) {
		if (o->last_line != whisker_csv_line(csv))
			return whisker_fail(err, WHISKER_EINTERNAL, NULL, 0, NULL, "no run for this row");
		*wo = o->last;
		wo->notext = notext;
		return WHISKER_OK;
	}
	memset(&full, 0, sizeof full);
	wo->mask = wo->severe = 0;
	if ((st = whisker_design_map_row(&o->map, csv, &d, NULL, err)))
		return st;
	for (int i = 0; i < 4; i++) {
		v[i] = NAN;
		if (o->bc[i] >= 0 && whisker_csv_field_len(csv, (size_t)o->bc[i]) > 0 &&
		    (st = whisker_csv_number(csv, (size_t)o->bc[i], &v[i], err)))
			return st;
	}
	whisker_warn_plausible(&d, &full);
	/* the model-validity warnings of the row's design (its n, k1, b1),
	 * not those of the options' */
	{
		whisker_prediction p;
		if ((st = whisker_predict(&d, &p, err)))
			return st;
		whisker_warnings_merge(&full, &p.warn);
		/* n = 1.2 in a design file means the boundary constant: a row
		 * whose design has another n is refused, as by whisker-design */
		double n_in;
		if (o->nc >= 0 && whisker_csv_field_len(csv, (size_t)o->nc) > 0 && isfinite(p.n)) {
			if ((st = whisker_csv_number(csv, (size_t)o->nc, &n_in, err)))
				return st;
			if (!(fabs(n_in - p.n) <= 5e-3 * fmax(fabs(n_in), fabs(p.n))))
				return whisker_fail(err, WHISKER_EDATA, whisker_csv_path(csv), whisker_csv_line(csv), "n",
				                    "%.10g differs from the row's design n = %.10g: an n column is read "
				                    "only as a check; use %s to set n, or drop the column",
				                    n_in, p.n, whisker_design_input_meaning("n"));
		}
	}
	if ((st = whisker_sim_model_design(&d, &o->m, err)))
		return st;
	if (isfinite(v[0])) o->m.K = v[0];
	if (isfinite(v[1])) o->m.B = v[1];
	for (int i = 2; i < 4; i++)
		if (isfinite(v[i])) {
			o->m.J = v[i];
			break;
		}
	o->line = (size_t)whisker_csv_line(csv);
	st = run_one(o, w, &full, err);
	o->last = full;
	o->last_line = whisker_csv_line(csv);
	wo->mask = full.mask;
	wo->severe = full.severe;
	return st;
}

/* ------------------------------------------------------------------ */
/* --freq-response: a sweep row per frequency (and design point)       */

typedef struct { double v[CLI_MAX_SWEEPS]; } sweep_rec;

static whisker_status freq_row(void *ctx, uint64_t r, whisker_writer *w, whisker_warnings *wo, whisker_error *err)
{
	const options *o = ctx;
	sweep_rec sv;
	whisker_sim_model m = o->m;
	whisker_freq_point pt;
	double f = NAN;
	int design = 0;
	whisker_design d = o->dsg;
	whisker_status st;

	wo->mask = wo->severe = 0;
	cli_sweep_point(&o->c, r, sv.v);
	for (int i = 0; i < o->c.nsweep; i++) {
		if (o->c.sw[i].id >= CLI_SWEEP_OWN)
			f = sv.v[i];
		else {
			whisker_param_set(&d, (size_t)o->c.sw[i].id, sv.v[i], WHISKER_SRC_USER);
			design = 1;
		}
	}
	if (design && (st = whisker_sim_model_design(&d, &m, err)))
		return st;
	if ((st = whisker_sim_steady(&m, &o->so, o->dsg.F0, f, &pt, err)))
		return st;
	/* the swept values that look like a unit slip; the steady amplitude
	 * against max-angle */
	if (design)
		whisker_warn_plausible(&d, wo);
	if (!o->so.contact) {
		char ctx2[64];
		snprintf(ctx2, sizeof ctx2, "at %g Hz", f);
		whisker_warn_angle(wo, "theta_amp", pt.theta_amp, ctx2, m.theta_max);
	}
	if (!w)
		return WHISKER_OK;
	const void *recs[CLI_SLOT_MAX] = { NULL, &pt, &sv };
	cli_layout_write(o->L, w, recs);
	return whisker_writer_endrow(w, err);
}

static int freq_response(options *o)
{
	cli *c = &o->c;
	cli_layout L;
	whisker_error err;
	whisker_status st = WHISKER_OK;
	whisker_freq_point pt;
	size_t n;
	const whisker_column *t = whisker_freq_columns(&n);
	const double *band = o->peak ? o->pk : o->fr;
	double pg;
	int rc;

	cli_layout_init(&L);
	o->L = &L;
	if (o->peak)
		st = cli_layout_add(&L, t, n, 1);
	else if (c->nsweep >= CLI_MAX_SWEEPS)
		st = whisker_fail(&err, WHISKER_EUSAGE, NULL, 0, NULL, "too many --sweep options with --freq-response");
	else {
		/* the frequencies are the last (fastest) sweep of the row engine */
		c->sw[c->nsweep++] = (cli_sweep){ CLI_SWEEP_OWN, !o->fr_lin, o->fr[0], o->fr[1], (unsigned long long)o->fr[2], "f", NULL };
		if (!(st = cli_layout_add_sweeps(&L, c, 2, offsetof(sweep_rec, v))))
			st = cli_layout_add(&L, t + 1, n - 1, 1);
	}
	/* a bad --columns is a usage error found before any work or note */
	if (!st)
		st = cli_layout_select(c, &L, &err);
	/* the peak of one design over the whole band (not per shard) */
	if (!st && (o->peak || (c->nsweep == 1 && !c->shard_n)) &&
	    !(st = whisker_sim_peak(&o->m, &o->so, o->dsg.F0, band[0], band[1], &pt, &pg, &err)))
		fprintf(stderr, "%s: peak: f = %.10g Hz, theta_amp = %.6g rad, v_amp = %.6g V, gain over DC = %.6g%s\n",
		        c->prog, pt.f, pt.theta_amp, pt.v_amp, pg, pt.simulated ? " (simulated)" : "");
	if (st)
		rc = cli_fail(c, st, &err);
	else if (o->peak) {
		const void *recs[CLI_SLOT_MAX] = { NULL, &pt };
		whisker_warnings wp;
		char ctx2[64];
		memset(&wp, 0, sizeof wp);
		snprintf(ctx2, sizeof ctx2, "at the peak, %g Hz", pt.f);
		if (!o->so.contact)
			whisker_warn_angle(&wp, "theta_amp", pt.theta_amp, ctx2, o->m.theta_max);
		if ((rc = cli_check_warnings(c, &wp, NULL)))
			st = WHISKER_ENOSOLUTION;
		else if (!(st = cli_layout_open(c, &L, &err))) {
			cli_layout_write(&L, c->w, recs);
			st = whisker_writer_endrow(c->w, &err);
		}
		if (!rc)
			rc = cli_finish(c, st, &err);
	} else
		rc = cli_run_sweep(c, &L, freq_row, o, "frequency row");
	cli_layout_free(&L);
	return rc;
}

/* ------------------------------------------------------------------ */

static int parse_options(int argc, char **argv, options *o)
{
	cli *c = &o->c;
	whisker_status st = WHISKER_OK;
	int rc, fr;

	if ((rc = cli_parse(c, &program, o, argc, argv)) >= 0)
		return rc;
	fr = o->fr[2] > 0 || o->peak;
	if (c->nfiles)
		st = cli_bad(c, "no FILE operand: give records with --force-record or --flow, designs with --design");
	else if (fr && (o->nforce || (o->fr[2] > 0 && o->peak) || o->design || o->check || o->so.every_step))
		st = cli_bad(c, "--freq-response or --peak force a sine themselves (amplitude --force-amplitude): "
		                "no other forcing, --design, --check or --every-step");
	else if ((c->nsweep || c->jobs > 1) && !(o->fr[2] > 0))
		st = cli_bad(c, "--sweep and --jobs work with --freq-response (a time series is one run)");
	else if (c->shard_n && !fr && !o->design)
		st = cli_bad(c, "--shard works with --freq-response and --design");
	else if (!fr && !o->nforce && o->so.theta0 == 0 && o->so.omega0 == 0)
		st = cli_bad(c, "nothing to simulate: give a forcing (--step, --impulse, --pulse, --sine, --chirp, --force-record, --flow), "
		                "an initial --theta0/--omega0, or --freq-response");
	else if (o->so.every_step && isfinite(o->so.rate))
		st = cli_bad(c, "--every-step and --rate exclude each other");
	else if ((o->tcol || o->vcol) && !is_record_kind(o->f.kind))
		st = cli_bad(c, "--time-column and --value-column go with --force-record or --flow");
	else if (o->check && (!whisker_sim_has_closed_form(&o->f) || whisker_sim_nonlinear(&o->so) || o->design))
		st = cli_bad(c, "--check needs one design, a forcing with a closed form (step, impulse, pulse, sine, or none) "
		                "and no optional physics");
	return st ? cli_usage_fail(c, &c->err) : -1;
}

int main(int argc, char **argv)
{
	static options o;
	cli *c = &o.c;
	whisker_error err;
	whisker_prediction p;
	whisker_status st;
	cli_layout L;
	whisker_sim_stats ss;
	size_t n, rows;
	const whisker_column *t = whisker_sim_columns(&n);
	int rc;

	whisker_sim_defaults(&o.so);
	whisker_forcing_init(&o.f, WHISKER_FORCE_NONE);
	o.check_tol = 1e-6;
	if ((rc = parse_options(argc, argv, &o)) >= 0)
		return rc;
	whisker_design_defaults(&o.dsg);
	if ((st = cli_apply_design(c, &o.dsg, NULL, &err)) || (st = whisker_predict(&o.dsg, &p, &err)) ||
	    (st = whisker_sim_model_design(&o.dsg, &o.m, &err)))
		return cli_fail(c, st, &err);
	whisker_warn_plausible(&o.dsg, &p.warn);
	whisker_warnings_merge(&p.warn, &c->optwarn);
	/* a bad record is the one message, not the last after the warnings */
	if (!(o.fr[2] > 0 || o.peak) && o.rec_path && (st = read_record(&o, &err)))
		return cli_fail(c, st, &err);
	/* W16: a time axis in ms read as seconds */
	if (!(o.fr[2] > 0 || o.peak) && o.rec_path)
		whisker_warn_record_time(&p.warn, o.f.t, o.f.n, p.fn, (int)(o.log.unit_given & 1));
	/* --design: each row's own warnings, tallied by the batch */
	if (!o.design && (rc = cli_check_warnings(c, &p.warn, NULL)))
		return rc;
	if (o.fr[2] > 0 || o.peak)
		return freq_response(&o);
	/* the run's checks and size before the first byte: no absurd runs */
	if ((st = whisker_sim_plan(&o.m, &o.f, &o.so, &rows, &ss, &err)))
		return cli_fail(c, is_record_kind(o.f.kind) && st == WHISKER_EDATA ? whisker_log_locate(&o.log, st, &err) : st, &err);
	if (!o.force && !o.design && (double)rows > ROW_LIMIT) {
		cli_bad(c, "this run would write %zu rows (more than %g): lower --rate or --duration, or give --force", rows, ROW_LIMIT);
		return cli_usage_fail(c, &c->err);
	}
	o.tty = isatty(2);
	o.t_end = ss.t_end;
	cli_layout_init(&L);
	o.L = &L;
	st = WHISKER_OK;
	if (o.design)
		st = cli_layout_add1(&L, "line", "1", "line of the design row in its file", WHISKER_COL_COUNT, 0, 2);
	if (!st)
		st = cli_layout_add(&L, t, 6, 1);
	if (!st && o.f.kind == WHISKER_FORCE_FLOW_REC)
		st = cli_layout_add(&L, t + 6, 1, 1);
	if (!st && o.so.contact)
		st = cli_layout_add(&L, t + 7, 1, 1);
	if (st) {
		rc = cli_fail(c, st, &err);
	} else if (o.design) {
		static const cli_batch B = { batch_header, batch_row, 0, "design row" };
		o.map.base = o.dsg;
		o.map.u_base = NULL;
		o.map.preset_base = preset_base;
		o.map.ctx = &o;
		o.last_line = -1;
		c->files = (char **)&o.design;
		c->nfiles = 1;
		rc = cli_run_batch(c, &L, &B, &o);
	} else {
		whisker_warnings wr;
		memset(&wr, 0, sizeof wr);
		if (!(st = cli_layout_open(c, &L, &err)))
			st = run_one(&o, c->w, &wr, &err);
		if (st || !(rc = cli_check_warnings(c, &wr, NULL)))
			rc = cli_finish(c, st, &err);
	}
	cli_layout_free(&L);
	whisker_log_free(&o.log);
	return rc;
}
