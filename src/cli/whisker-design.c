/* whisker-design - predict a whisker sensor design's behaviour (whisker(7),
 * EQUATIONS, WARNINGS), invert the model for a target (DESIGN INVERSIONS), rank
 * membrane materials, and do all of it over CSV batches and sweeps.  The
 * frame (frame.h) does options, output columns, sweeps, batches, shards,
 * threads and warnings; this file says what one design row is. */
#include "frame.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

#define MAX_PARAMS WHISKER_MAX_PARAMS
#define MAX_OUT 64
#define MAX_TARGETS 20

typedef struct {
	cli c;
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
	double u_rel[MAX_PARAMS]; /* --u-NAME P%: the fraction (NAN: absolute) */
	int has_u;
	int skip_u, u_known;   /* no u_ column selected: only check u       */
	unsigned long long mc, seed;
	/* materials */
	int materials;
	const char *materials_path;
	unsigned long long top;
	/* what a row is made from (sweeps and batches) */
	whisker_design base;
	size_t pred_idx[MAX_OUT], npred; /* prediction columns written */
	const whisker_column *pcols;
	const cli_layout *L;
	/* sweeps: the parameters swept (bit id) and the bounds that involve
	 * them; checked: the rest of the design passed its check once */
	uint64_t sw_dom, sw_rel;
	int checked, plaus_fixed;  /* plaus_fixed: an unswept given value is implausible */
	/* batch: the columns of the input */
	whisker_design_map map;
	long target_col, value2_col;
	int b_target, b_unc;
	whisker_target b_tgt;    /* kind and options; value from column */
} options;

enum {
	OPT_SOLVE = CLI_OPT_PROG, OPT_DAMPING, OPT_ROOT, OPT_MATERIALS, OPT_TOP, OPT_MC, OPT_SEED,
	OPT_TARGET = CLI_OPT_PROG + 20,  /* + target index */
	OPT_U = CLI_OPT_PROG + 40        /* + vocabulary id */
};

static const cli_opt fixed_opts[] = {
	{ "solve", OPT_SOLVE, CLI_ARG_REQ, "P", NULL, "modulus (default), length or thickness", NULL },
	{ "damping", OPT_DAMPING, CLI_ARG_REQ, "M", NULL,
	  "auto (default), fixed (B kept) or kelvin-voigt\n(b1 = tau k1, tau = viscosity/modulus; a length solve\nsets b1 = tau k1 first)", NULL },
	{ "root", OPT_ROOT, CLI_ARG_REQ, "R", NULL, "low (default, zeta < 1/2) or high", NULL },
	{ "materials", OPT_MATERIALS, CLI_ARG_OPT, "FILE", NULL,
	  "rank the membrane materials of FILE (default: the shipped\ndata/materials.csv) for the target",
	  "Materials" },
	{ "top", OPT_TOP, CLI_ARG_REQ, "N", NULL, "only the N best", NULL },
	{ "mc", OPT_MC, CLI_ARG_REQ, "N", NULL, "u_ columns from N Monte Carlo samples instead", NULL },
	{ "seed", OPT_SEED, CLI_ARG_REQ, "S", NULL, "Monte Carlo seed (default 1)", NULL },
};

/* The program's options: one per target, the fixed ones, one --u-NAME per
 * design parameter. */
static const cli_opt *prog_options(void)
{
	static cli_opt opts[160];
	static char unames[MAX_PARAMS][48];
	size_t n = 0;

	for (size_t i = 0; i < whisker_target_count() && i < MAX_TARGETS; i++) {
		const whisker_target_info *t = whisker_target_get(i);
		opts[n++] = (cli_opt){ t->name, OPT_TARGET + (int)i, CLI_ARG_REQ, "X", t->si_unit, t->help,
		                       i ? NULL : "Inverse design (whisker(7), DESIGN INVERSIONS)" };
	}
	for (size_t i = 0; i < sizeof fixed_opts / sizeof fixed_opts[0]; i++) {
		if (fixed_opts[i].key == OPT_MC)
			opts[n++] = (cli_opt){ "u-NAME", 0, CLI_ARG_DOC, "X", NULL,
			                       "standard uncertainty of parameter NAME (same unit, or P%\n"
			                       "of NAME's value wherever it comes from: 10%); adds u_\n"
			                       "columns by first-order (GUM) propagation", "Uncertainty" };
		opts[n++] = fixed_opts[i];
	}
	for (size_t id = 0; id < whisker_param_count() && id < MAX_PARAMS; id++) {
		snprintf(unames[id], sizeof unames[id], "u-%s", whisker_param_get(id)->name);
		opts[n++] = (cli_opt){ unames[id], OPT_U + (int)id, CLI_ARG_REQ, "X", NULL, NULL, NULL };
	}
	opts[n] = (cli_opt){ NULL, 0, 0, NULL, NULL, NULL, NULL };
	return opts;
}

static whisker_status option(cli *c, void *ctx, int key, const char *arg)
{
	options *o = ctx;
	whisker_status st;

	switch (key) {
	case OPT_SOLVE:
		o->solve_given = 1;
		return whisker_solve_parse(arg, &o->solve) ?
		       cli_bad(c, "--solve: \"%s\": expected modulus, length or thickness", arg) : WHISKER_OK;
	case OPT_DAMPING:
		o->damping_given = 1;
		return whisker_damping_parse(arg, &o->damping) ?
		       cli_bad(c, "--damping: \"%s\": expected auto, fixed or kelvin-voigt", arg) : WHISKER_OK;
	case OPT_ROOT:
		o->root_given = 1;
		return whisker_root_parse(arg, &o->root) ?
		       cli_bad(c, "--root: \"%s\": expected low or high", arg) : WHISKER_OK;
	case OPT_MATERIALS:
		o->materials = 1;
		if (arg && !*arg)
			return cli_bad(c, "--materials=FILE: empty file name");
		o->materials_path = arg;
		return WHISKER_OK;
	case OPT_TOP:
		return cli_count(c, "top", arg, 1, ~0ULL, &o->top) ?
		       cli_bad(c, "--top: \"%s\": expected a positive whole number", arg) : WHISKER_OK;
	case OPT_MC:
		return cli_count(c, "mc", arg, 2, 100000000, &o->mc) ?
		       cli_bad(c, "--mc: \"%s\": expected a number of samples from 2 to 1e8", arg) : WHISKER_OK;
	case OPT_SEED:
		return cli_count(c, "seed", arg, 0, ~0ULL, &o->seed) ?
		       cli_bad(c, "--seed: \"%s\": expected a whole number", arg) : WHISKER_OK;
	}
	if (key >= OPT_U && key < OPT_U + MAX_PARAMS) {
		size_t id = (size_t)(key - OPT_U);
		const whisker_param_info *p = whisker_param_get(id);
		char uname[64];
		snprintf(uname, sizeof uname, "u-%s", p->name);
		size_t len = strlen(arg);
		while (len && arg[len - 1] == ' ')
			len--;
		o->u_rel[id] = NAN;
		if (len && arg[len - 1] == '%') {
			/* relative: P % of the value, wherever it comes from */
			if ((st = cli_value(c, uname, arg, "1", &o->u_rel[id])))
				return st;
			if (!(o->u_rel[id] >= 0))
				return cli_bad(c, "--u-%s: an uncertainty must not be negative", p->name);
			o->u[id] = 0;
			o->has_u = 1;
			return WHISKER_OK;
		}
		if ((st = cli_value(c, uname, arg, p->si_unit, &o->u[id])))
			return st;
		if (!(o->u[id] >= 0))
			return cli_bad(c, "--u-%s: an uncertainty must not be negative", p->name);
		o->has_u = 1;
		return WHISKER_OK;
	}
	/* --target-NAME VALUE (target-range takes UMIN:UMAX) */
	const whisker_target_info *ti = whisker_target_get((size_t)(key - OPT_TARGET));
	if (ti->is_value2)
		return cli_value(c, ti->name, arg, ti->si_unit, &o->ref_speed);
	if (o->has_target)
		return cli_bad(c, "--%s: only one target at a time", ti->name);
	o->has_target = 1;
	whisker_target_init(&o->target, ti->kind, NAN, WHISKER_SOLVE_MODULUS);
	if (ti->kind != WHISKER_TARGET_RANGE)
		return cli_value(c, ti->name, arg, ti->si_unit, &o->target.value);
	char buf[256], *colon;
	if (snprintf(buf, sizeof buf, "%s", arg) >= (int)sizeof buf || !(colon = strchr(buf, ':')))
		return cli_bad(c, "--%s: \"%s\": expected UMIN:UMAX, e.g. 0.05:2", ti->name, arg);
	*colon = '\0';
	if ((st = cli_value(c, ti->name, buf, ti->si_unit, &o->target.value)))
		return st;
	return cli_value(c, ti->name, colon + 1, ti->si_unit, &o->target.value2);
}

/* --sweep over a target's value */
static long sweep_name(void *ctx, const char *name, const char **unit, const char **column)
{
	long t = whisker_target_lookup(name);
	if (t < 0 || whisker_target_get((size_t)t)->kind == WHISKER_TARGET_RANGE)
		return -1;
	*unit = whisker_target_get((size_t)t)->si_unit;
	*column = whisker_target_get((size_t)t)->column;
	return t;
}

static whisker_column mat_cols[16];
#define NMATCOLS (sizeof mat_cols / sizeof mat_cols[0])

static void help_tail(FILE *f)
{
	size_t n;
	const whisker_column *t = whisker_prediction_columns(&n);
	fputs("Output columns:\n", f);
	fprintf(f, "  %-12s with a target: ok, or why there is no solution\n", "status");
	fprintf(f, "  %-12s with a target: the parameter solved for\n", "solved");
	fprintf(f, "  %-12s with a target: its value (SI)\n", "solved_value");
	fprintf(f, "  %-12s with a target: the other root (SI)\n", "alt_value");
	fprintf(f, "  %-12s with a target: the existence bound (SI)\n", "limit");
	cli_help_columns(f, t, n);
	fprintf(f, "  %-12s with --u-NAME: the standard uncertainty of each column\n", "u_...");
	fprintf(f, "  %-12s warning codes W01..W16, \":severe\" where it applies\n", "warnings");
	fputs("Output columns of --materials:\n", f);
	cli_help_columns(f, mat_cols, NMATCOLS);
}

static cli_program program = {
	.name = "whisker-design",
	.usage = "Usage: whisker-design [OPTIONS] [FILE...]\n"
	         "Predict K, B, J, fn, fd, fr, zeta, sigma, ts, k*, f_bend, a, umin, umax and\n"
	         "the model-validity warnings of a whisker sensor design, or solve for the\n"
	         "modulus, length or membrane thickness that meets a target.  With no FILE,\n"
	         "one design from the options; each FILE (- for standard input) is a CSV of\n"
	         "design rows whose columns name parameters (length, modulus, ..., preset,\n"
	         "medium, target_fr, u_modulus; units in headers such as length[mm]); every\n"
	         "row comes back with the computed columns appended.  A column named like a\n"
	         "computed one is only checked: n, J, K or B differing from it is refused\n"
	         "(set n by boundary_constant, J by inertia, K and B by k1 and b1).\n",
	.flags = CLI_DESIGN | CLI_SWEEP,
	.option = option,
	.sweep_name = sweep_name,
	.help_tail = help_tail,
	.see_also = "whisker-design(1) and whisker(7)",
};

static int check_options(options *o)
{
	cli *c = &o->c;
	whisker_status st = WHISKER_OK;

	if (o->has_target) {
		o->target.value2 = o->target.kind == WHISKER_TARGET_SENS ? o->ref_speed : o->target.value2;
		if (o->target.kind == WHISKER_TARGET_SENS && !isfinite(o->ref_speed))
			st = cli_bad(c, "--target-sensitivity needs --reference-speed");
	} else if (isfinite(o->ref_speed)) {
		st = cli_bad(c, "--reference-speed goes with --target-sensitivity");
	}
	for (int i = 0; !st && i < c->nsweep; i++)
		if (c->sw[i].id >= CLI_SWEEP_OWN && (!o->has_target ||
		    whisker_target_get((size_t)(c->sw[i].id - CLI_SWEEP_OWN))->kind != o->target.kind))
			st = cli_bad(c, "--sweep %s needs the same target given as an option (it sets its value)",
			             c->sw[i].column);
	if (!st && (o->solve_given || o->damping_given || o->root_given) && !o->has_target && !c->nfiles)
		st = cli_bad(c, "--solve, --damping and --root go with a target (--target-fr, ...)");
	o->target.solve = o->solve;
	o->target.damping = o->damping;
	o->target.root = o->root;
	if (!st && o->materials && !o->has_target)
		st = cli_bad(c, "--materials ranks for a target: give --target-fr (or -fn, -fd, -sensitivity, -umax)");
	if (!st && o->materials && (c->nsweep || c->nfiles || c->shard_n))
		st = cli_bad(c, "--materials takes its rows from the materials file: no FILE, --sweep or --shard");
	if (!st && o->top && !o->materials)
		st = cli_bad(c, "--top goes with --materials");
	if (!st && o->mc && !o->has_u)
		st = cli_bad(c, "--mc needs at least one --u-NAME uncertainty");
	if (!st && c->nsweep && c->nfiles)
		st = cli_bad(c, "--sweep makes the designs itself: give no FILE with it");
	if (!st && c->shard_n && !c->nsweep && !c->nfiles)
		st = cli_bad(c, "--shard splits a sweep or a batch FILE; there is only one design");
	if (!st && c->jobs > 1 && !c->nsweep)
		st = cli_bad(c, "--jobs applies to --sweep");
	return st ? cli_usage_fail(c, &c->err) : -1;
}

/* ------------------------------------------------------------------ */
/* One design: solve (with a target), predict, propagate uncertainty   */

typedef struct {
	whisker_prediction p;
	int ok;                 /* p holds a prediction                  */
	char status[400];       /* "ok" or why there is no solution      */
	const char *solved;     /* parameter name solved for             */
	double value, alt_value, limit;
	double u_out[MAX_OUT];  /* by prediction column                  */
	double sweep[CLI_MAX_SWEEPS];
} result;

enum { SLOT_RES = 1, SLOT_PRED = 2 };

/* A target with no solution is a row status (exit 1 for one design);
 * any other failure is returned.  text: warning messages too. */
static whisker_status evaluate(const options *o, const whisker_design *d,
                               const whisker_target *t, const double *u_in,
                               const double *u_rel, int text, result *r,
                               whisker_error *err)
{
	double ua[MAX_PARAMS];
	const double *u = u_in;
	whisker_design solved;
	const whisker_design *use = d;
	whisker_warnings sol_warn;
	whisker_status st;
	size_t np;

	r->ok = 0;
	r->solved = NULL;
	r->value = r->alt_value = r->limit = NAN;
	/* not computed (no u_ column selected, no uncertainty given): NAN */
	for (size_t i = 0; i < MAX_OUT; i++)
		r->u_out[i] = NAN;
	snprintf(r->status, sizeof r->status, "ok");
	if (t) {
		whisker_solution sol;
		r->solved = whisker_solve_name(t->solve);
		st = whisker_solve(d, t, &sol, err);
		r->limit = sol.limit;
		if (st == WHISKER_ENOSOLUTION) {
			/* every prediction and uncertainty column is empty */
			const whisker_column *pc = whisker_prediction_columns(&np);
			snprintf(r->status, sizeof r->status, "%.399s", err->msg);
			for (size_t i = 0; i < np; i++)
				*(double *)((char *)&r->p + pc[i].offset) = NAN;
			for (size_t i = 0; i < MAX_OUT; i++)
				r->u_out[i] = NAN;
			r->p.warn.mask = r->p.warn.severe = 0;
			r->p.warn.notext = !text;
			whisker_warn(&r->p.warn, WHISKER_W13, 0, "%.199s", err->msg);
			whisker_warn_plausible(d, &r->p.warn);
			return WHISKER_OK;
		}
		if (st != WHISKER_OK)
			return st;
		sol_warn = sol.warn;
		r->value = sol.value;
		r->alt_value = sol.has_alt ? sol.alt_value : NAN;
		solved = sol.design;
		use = &solved;
	}
	if (text)
		st = whisker_predict(use, &r->p, err);
	else if (!t && o->checked)
		st = whisker_predict_codes_checked(use, &r->p, err);
	else
		st = whisker_predict_codes(use, &r->p, err);
	if (st != WHISKER_OK)
		return st;
	/* the design's own warnings (W03 on the non-monotone branch), and the
	 * given values that look like a unit slip (the input, not the solved) */
	if (t)
		whisker_warnings_merge(&r->p.warn, &sol_warn);
	if (!text && !t && o->checked)
		/* codes: the swept values, the others known from the base */
		whisker_warn_plausible_codes(d, o->plaus_fixed ? ~UINT64_C(0) : o->sw_dom, &r->p.warn);
	else
		whisker_warn_plausible(d, &r->p.warn);
	r->ok = 1;
	if (u && u_rel) {
		/* --u-NAME P%: of the value the design has (the solved one) */
		memcpy(ua, u_in, sizeof ua);
		if ((st = whisker_uncertainty_relative(use, u_rel, ua, err)))
			return st;
		u = ua;
	}
	if (u) {
		size_t cnt[MAX_OUT], rej;
		double mean[MAX_OUT];
		if (o->skip_u)
			st = whisker_uncertainty_check(use, u, err);
		else if (o->mc) {
			st = whisker_monte_carlo(use, u, (size_t)o->mc, o->seed, mean, r->u_out, cnt, &rej, err);
			/* draws with no valid design (a negative modulus, a length
			 * below zero) are left out: beyond 1 % of them the rest is a
			 * truncated distribution, not the normal inputs asked for */
			if (!st && rej * 100 > (size_t)o->mc)
				st = whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
				                  "--mc: %zu of %zu draws (%.3g %%) give no valid design (a negative modulus or length?): the uncertainties are too large for normal inputs (keep those of positive parameters below about 30 %%)",
				                  rej, (size_t)o->mc, 100.0 * (double)rej / (double)o->mc);
		}
		else
			st = whisker_gum(use, u, 0, NULL, r->u_out, NULL, err);
	}
	return st;
}

/* The columns of a result: status and solution (with a target), the
 * predictions (speed and frequency ones when given), u_ columns, warnings. */
static whisker_status layout_result(options *o, cli_layout *L, int target, int unc,
                                    int have_speed, int have_freq)
{
	size_t n;
	whisker_status st = WHISKER_OK;

	o->pcols = whisker_prediction_columns(&n);
	o->npred = 0;
	for (size_t i = 0; i < n && o->npred < MAX_OUT; i++) {
		int need = whisker_output_get(i)->needs;
		if (need == 0 || (need == 1 && have_speed) || (need == 2 && have_freq))
			o->pred_idx[o->npred++] = i;
	}
	if (target) {
		static const whisker_column tcols[] = {
			{ "status", NULL, "ok, or why there is no solution", WHISKER_COL_TEXT, offsetof(result, status), 0, NULL },
			{ "solved", NULL, "the parameter solved for", WHISKER_COL_STRP, offsetof(result, solved), 0, NULL },
			{ "solved_value", NULL, "its value (SI)", WHISKER_COL_NUM, offsetof(result, value), 0, NULL },
			{ "alt_value", NULL, "the other root, where there is one", WHISKER_COL_NUM, offsetof(result, alt_value), 0, NULL },
			{ "limit", NULL, "the existence bound met or missed", WHISKER_COL_NUM, offsetof(result, limit), 0, NULL },
		};
		st = cli_layout_add(L, tcols, 5, SLOT_RES);
	}
	for (size_t k = 0; !st && k < o->npred; k++) {
		/* k1 or b1 swept: that column says it (an input column of the
		 * same name gives way to the computed one: cli_layout_hide_inputs) */
		const char *name = o->pcols[o->pred_idx[k]].name;
		long id = whisker_param_lookup(name);
		int dup = 0;
		for (size_t j = 0; id >= 0 && j < L->n && !dup; j++)
			dup = L->cols[j].slot != CLI_SLOT_INPUT &&
			      !strcmp(L->cols[j].col.name ? L->cols[j].col.name : L->cols[j].name, name);
		if (!dup)
			st = cli_layout_add(L, &o->pcols[o->pred_idx[k]], 1, SLOT_PRED);
	}
	for (size_t k = 0; !st && unc && k < o->npred; k++) {
		char name[64];
		const whisker_column *pc = &o->pcols[o->pred_idx[k]];
		snprintf(name, sizeof name, "u_%s", pc->name);
		st = cli_layout_add1(L, name, pc->unit, "standard uncertainty", WHISKER_COL_NUM,
		                     offsetof(result, u_out) + o->pred_idx[k] * sizeof(double), SLOT_RES);
	}
	if (!st)
		st = cli_layout_add1(L, "warnings", NULL, "warning codes", WHISKER_COL_WARN,
		                     offsetof(whisker_prediction, warn), SLOT_PRED);
	return st;
}

/* Whether --columns selected a u_ column: without one, a row's
 * uncertainty is checked, not propagated (GUM costs a prediction per
 * parameter and Monte Carlo one per sample). */
static int selects_u(const cli_layout *L)
{
	size_t lo = offsetof(result, u_out), hi = lo + sizeof(((result *)0)->u_out);

	for (size_t k = 0; k < L->nsel; k++) {
		const cli_outcol *oc = &L->cols[L->sel[k]];
		if (oc->slot == SLOT_RES && oc->col.offset >= lo && oc->col.offset < hi)
			return 1;
	}
	return 0;
}

/* Write r (and the batch row or sweep values it came from) as one row. */
static whisker_status write_row(const cli_layout *L, whisker_writer *w, const result *r,
                                const whisker_csv *csv, whisker_error *err)
{
	const void *recs[CLI_SLOT_MAX] = { csv, r, &r->p };
	cli_layout_write(L, w, recs);
	return whisker_writer_endrow(w, err);
}

/* Warnings of a result for the row engine: codes, or texts on request. */
static void row_warnings(const result *r, whisker_warnings *wo)
{
	int notext = wo->notext;
	if (notext) {
		/* codes only: not the 3 kB of texts */
		wo->mask = r->p.warn.mask;
		wo->severe = r->p.warn.severe;
		return;
	}
	*wo = r->p.warn;
	wo->notext = notext;
}

static int single(options *o, cli_layout *L)
{
	cli *c = &o->c;
	whisker_design d;
	result r;
	whisker_error err;
	whisker_status st;
	int rc;

	whisker_design_defaults(&d);
	st = layout_result(o, L, o->has_target, o->has_u, cli_given(c, "speed"), cli_given(c, "frequency"));
	if (st == WHISKER_OK && (st = cli_layout_select(c, L, &err)) == WHISKER_EUSAGE)
		return cli_usage_fail(c, &err);
	if (st == WHISKER_OK)
		st = cli_apply_design(c, &d, NULL, &err);
	if (st == WHISKER_OK)
		st = evaluate(o, &d, o->has_target ? &o->target : NULL, o->has_u ? o->u : NULL, o->u_rel, 1, &r, &err);
	if (st != WHISKER_OK)
		return cli_fail(c, st, &err);
	if (!r.ok) {
		whisker_fail(&err, WHISKER_ENOSOLUTION, NULL, 0, NULL, "no solution: %s", r.status);
		return cli_fail(c, WHISKER_ENOSOLUTION, &err);
	}
	if ((rc = cli_check_warnings(c, &r.p.warn, NULL)))
		return rc;
	st = cli_layout_open(c, L, &err);
	if (st == WHISKER_OK)
		st = write_row(L, c->w, &r, NULL, &err);
	return cli_finish(c, st, &err);
}

/* ------------------------------------------------------------------ */
/* Sweeps: one design per row of the Cartesian product                 */

static whisker_status sweep_row(void *ctx, uint64_t row, whisker_writer *w,
                                whisker_warnings *wo, whisker_error *err)
{
	const options *o = ctx;
	const cli *c = &o->c;
	whisker_design d = o->base;
	whisker_target t = o->target;
	result r;
	whisker_status st;

	cli_sweep_point(c, row, r.sweep);
	for (int i = 0; i < c->nsweep; i++) {
		long id = c->sw[i].id;
		if (id < CLI_SWEEP_OWN)
			whisker_param_set(&d, (size_t)id, r.sweep[i], WHISKER_SRC_ROW);
		else if (whisker_target_get((size_t)(id - CLI_SWEEP_OWN))->is_value2)
			t.value2 = r.sweep[i];
		else
			t.value = r.sweep[i];
	}
	/* the swept values and the bounds they meet: the rest was checked */
	if (o->checked && (st = whisker_design_check_some(&d, o->sw_dom, o->sw_rel, err)) != WHISKER_OK)
		return st;
	st = evaluate(o, &d, o->has_target ? &t : NULL, w && o->has_u ? o->u : NULL, o->u_rel, !w, &r, err);
	if (st != WHISKER_OK)
		return st;
	row_warnings(&r, wo);
	return w ? write_row(o->L, w, &r, NULL, err) : WHISKER_OK;
}

static int run_sweep(options *o, cli_layout *L)
{
	cli *c = &o->c;
	whisker_error err;
	whisker_status st;
	int have_speed = cli_given(c, "speed"), have_freq = cli_given(c, "frequency");

	whisker_design_defaults(&o->base);
	if ((st = cli_apply_design(c, &o->base, NULL, &err)))
		return cli_fail(c, st, &err);
	for (int i = 0; i < c->nsweep; i++) {
		have_speed |= !strcmp(c->sw[i].column, "speed");
		have_freq |= !strcmp(c->sw[i].column, "frequency");
	}
	if ((st = cli_layout_add_sweeps(L, c, SLOT_RES, offsetof(result, sweep))) ||
	    (st = layout_result(o, L, o->has_target, o->has_u, have_speed, have_freq)))
		return cli_fail(c, st, NULL);
	if ((st = cli_layout_select(c, L, &err)) == WHISKER_EUSAGE)
		return cli_usage_fail(c, &err);
	if (st != WHISKER_OK)
		return cli_fail(c, st, &err);
	o->skip_u = !selects_u(L);
	o->L = L;
	/* without a target, a row changes only the swept parameters: the
	 * others are checked here, once (a failure: every row checks all) */
	o->sw_dom = 0;
	for (int i = 0; i < c->nsweep; i++)
		if (c->sw[i].id < CLI_SWEEP_OWN)
			o->sw_dom |= UINT64_C(1) << c->sw[i].id;
	o->sw_rel = whisker_design_bounds_of(o->sw_dom);
	o->checked = !o->has_target &&
	             whisker_design_check_some(&o->base, ~o->sw_dom, ~o->sw_rel, &err) == WHISKER_OK;
	o->plaus_fixed = whisker_plausible_some(&o->base, ~o->sw_dom);
	return cli_run_sweep(c, L, sweep_row, o, "sweep row");
}

/* ------------------------------------------------------------------ */
/* Batch: one result per input row                                     */

static long header_line(const whisker_csv *csv)
{
	long l = whisker_csv_line(csv);
	return l > 0 ? l : 1;
}

static whisker_status batch_header(void *ctx, whisker_csv *csv, int first, cli_layout *L,
                                   whisker_error *err)
{
	options *o = ctx;
	size_t nc = whisker_csv_ncols(csv), known;
	const char *path = whisker_csv_path(csv);
	whisker_status st = whisker_design_map_header(&o->map, csv, err);

	if (st)
		return st;
	known = o->map.known;
	o->target_col = o->value2_col = -1;
	for (size_t col = 0; col < nc; col++) {
		long ti = whisker_target_lookup(whisker_csv_colname(csv, col));
		const whisker_target_info *t = ti >= 0 ? whisker_target_get((size_t)ti) : NULL;
		if (!t)
			continue;
		if (t->kind == WHISKER_TARGET_RANGE)
			return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), whisker_csv_colname(csv, col),
			                    "a speed-range target is an option only (--target-range UMIN:UMAX)");
		if (t->is_value2) {
			o->value2_col = (long)col;
		} else {
			if (o->target_col >= 0 || (o->has_target && o->target.kind != t->kind))
				return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), whisker_csv_colname(csv, col),
				                    "only one target at a time");
			o->target_col = (long)col;
			whisker_target_init(&o->b_tgt, t->kind, NAN, o->solve);
			o->b_tgt.damping = o->damping;
			o->b_tgt.root = o->root;
		}
		if ((st = whisker_csv_set_unit(csv, col, t->si_unit, err)))
			return st;
		known++;
	}
	if (!known)
		return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), NULL,
		                    "no design parameter columns (expected names such as length, modulus, k1, preset; see --help)");
	if (o->target_col < 0 && o->has_target)
		o->b_tgt = o->target;
	o->b_target = o->target_col >= 0 || o->has_target;
	o->b_unc = o->map.has_u || o->has_u;
	if (o->b_target && o->b_tgt.kind == WHISKER_TARGET_SENS && o->value2_col < 0 &&
	    !isfinite(o->ref_speed))
		return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), NULL,
		                    "target_sensitivity needs a reference_speed column or --reference-speed");
	if (o->value2_col >= 0 && !(o->b_target && o->b_tgt.kind == WHISKER_TARGET_SENS))
		return whisker_fail(err, WHISKER_EDATA, path, header_line(csv), "reference_speed",
		                    "reference_speed goes with target_sensitivity");
	if (o->target_col >= 0 && o->b_tgt.kind == WHISKER_TARGET_SENS && o->value2_col < 0)
		o->b_tgt.value2 = o->ref_speed;
	if (!first)
		return WHISKER_OK;
	o->L = L;
	return layout_result(o, L, o->b_target, o->b_unc,
	                     o->map.param_col[whisker_param_lookup("speed")] >= 0 || cli_given(&o->c, "speed"),
	                     o->map.param_col[whisker_param_lookup("frequency")] >= 0 || cli_given(&o->c, "frequency"));
}

/* The design, target and uncertainties of the current input row. */
static whisker_status row_design(options *o, whisker_csv *csv, whisker_design *d,
                                 whisker_target *t, double *u, whisker_error *err)
{
	whisker_status st = whisker_design_map_row(&o->map, csv, d, u, err);

	*t = o->b_tgt;
	if (!st && o->target_col >= 0)
		st = whisker_csv_number(csv, (size_t)o->target_col, &t->value, err);
	if (!st && o->value2_col >= 0)
		st = whisker_csv_number(csv, (size_t)o->value2_col, &t->value2, err);
	return st;
}

/* A row's preset: the preset, then the options. */
static whisker_status preset_base(void *ctx, const char *preset, whisker_design *d,
                                  whisker_error *err)
{
	options *o = ctx;
	whisker_design_defaults(d);
	return cli_apply_design(&o->c, d, preset, err);
}

static whisker_status batch_row(void *ctx, whisker_csv *csv, whisker_writer *w,
                                whisker_warnings *wo, whisker_error *err)
{
	options *o = ctx;
	whisker_design d;
	whisker_target t;
	double u[MAX_PARAMS];
	result r;
	whisker_status st = row_design(o, csv, &d, &t, u, err);

	if (w && !o->u_known) {
		/* the output is open: the selection is made */
		o->skip_u = !selects_u(o->L);
		o->u_known = 1;
	}
	if (st == WHISKER_OK) {
		/* a row's u_NAME cell (absolute, or "P%") wins over --u-NAME P% */
		double rel[MAX_PARAMS];
		for (size_t id = 0; id < MAX_PARAMS; id++)
			rel[id] = o->map.u_col[id] >= 0 ? o->map.u_rel[id] : o->u_rel[id];
		st = evaluate(o, &d, o->b_target ? &t : NULL, w && o->b_unc ? u : NULL, rel, !w, &r, err);
	}
	if (st != WHISKER_OK)
		return st;
	row_warnings(&r, wo);
	return w ? write_row(o->L, w, &r, csv, err) : WHISKER_OK;
}

static int run_batch(options *o, cli_layout *L)
{
	static const cli_batch B = { batch_header, batch_row, 1, "row" };
	whisker_error err;
	whisker_status st;

	whisker_design_defaults(&o->base);
	if ((st = cli_apply_design(&o->c, &o->base, NULL, &err)))
		return cli_fail(&o->c, st, &err);
	o->map.base = o->base;
	o->map.u_base = o->u;
	o->map.preset_base = preset_base;
	o->map.ctx = o;
	return cli_run_batch(&o->c, L, &B, o);
}

/* ------------------------------------------------------------------ */
/* Materials: rank the library for the target                          */

/* One ranked (or unranked) material as written: a record for the column
 * table, so that --columns and --units work as for every output. */
typedef struct {
	double rank;             /* 1.. (NAN: not ranked)                 */
	const char *material, *modulus_kind, *damping, *note;
	double modulus, viscosity, value, distance, K, fn, fr, zeta, kstar, umax;
	whisker_warnings warn;
} mat_rec;

#define MC(name, unit, help, f) { name, unit, help, WHISKER_COL_NUM, offsetof(mat_rec, f), 0, NULL }
#define MS(name, help, f) { name, NULL, help, WHISKER_COL_STRP, offsetof(mat_rec, f), 0, NULL }
static whisker_column mat_cols[] = {
	MC("rank", "1", "rank by |distance| (empty: not ranked)", rank),
	MS("material", "material name", material),
	MC("modulus", "Pa", "Young's modulus E1 used", modulus),
	MS("modulus_kind", "how the modulus was obtained", modulus_kind),
	MC("viscosity", "Pa s", "Kelvin-Voigt viscosity mu1", viscosity),
	MS("damping", "material (its mu1) or base b1", damping),
	MC("value", NULL, "the predicted target quantity (its unit)", value),
	MC("distance", "1", "(value - target)/target", distance),
	MC("K", "N m/rad", "total rotational stiffness", K),
	MC("fn", "Hz", "undamped natural frequency", fn),
	MC("fr", "Hz", "amplitude-peak frequency", fr),
	MC("zeta", "1", "damping ratio", zeta),
	MC("kstar", "1", "shaft-to-base stiffness ratio k*", kstar),
	MC("umax", "m/s", "speed at max-angle (or saturation voltage)", umax),
	{ "warnings", NULL, "warning codes", WHISKER_COL_WARN, offsetof(mat_rec, warn), 0, NULL },
	MS("note", "why not ranked, or what was assumed", note),
};
#undef MC
#undef MS

static int run_materials(options *o, cli_layout *L)
{
	cli *c = &o->c;
	whisker_design base;
	whisker_material *mats = NULL;
	whisker_rank_row *rows = NULL;
	size_t nmat = 0, nranked = 0;
	whisker_error err;
	whisker_status st;
	char pathbuf[4096];
	const char *path = o->materials_path ? o->materials_path :
	                   whisker_materials_locate(pathbuf, sizeof pathbuf);
	const whisker_target_info *ti = NULL;

	for (size_t i = 0; i < whisker_target_count(); i++)
		if (whisker_target_get(i)->kind == o->target.kind && !whisker_target_get(i)->is_value2)
			ti = whisker_target_get(i);
	/* value is in the target's unit (Hz for fr, V s/m, m/s) */
	for (size_t k = 0; k < NMATCOLS; k++)
		if (!strcmp(mat_cols[k].name, "value"))
			mat_cols[k].unit = ti ? ti->si_unit : NULL;
	whisker_design_defaults(&base);
	st = cli_apply_design(c, &base, NULL, &err);
	if (st == WHISKER_OK && cli_check_given(c, &base))
		return 1;
	if (st == WHISKER_OK && (st = cli_layout_add(L, mat_cols, NMATCOLS, 1)) != WHISKER_OK)
		whisker_fail(&err, st, NULL, 0, NULL, "out of memory");
	if (st == WHISKER_OK && (st = cli_layout_select(c, L, &err)) == WHISKER_EUSAGE)
		return cli_usage_fail(c, &err);
	if (st == WHISKER_OK)
		st = whisker_materials_read(path, &mats, &nmat, &err);
	if (st == WHISKER_OK && !(rows = calloc(nmat ? nmat : 1, sizeof *rows)))
		st = whisker_fail(&err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	if (st == WHISKER_OK)
		st = whisker_materials_rank(&base, &o->target, mats, nmat, rows, &nranked, &err);
	if (st == WHISKER_OK)
		st = cli_layout_open(c, L, &err);
	for (size_t i = 0; st == WHISKER_OK && i < nmat; i++) {
		const whisker_rank_row *r = &rows[i];
		int ranked = r->status == WHISKER_RANK_OK;
		mat_rec m;
		const void *recs[CLI_SLOT_MAX] = { NULL, &m };

		if (o->top && (!ranked || i >= o->top))
			continue; /* --top N: the N best, without the unranked ones */
		memset(&m, 0, sizeof m);
		m.rank = ranked ? (double)(i + 1) : NAN;
		m.material = r->mat->name;
		m.modulus = r->mat->E1;
		m.modulus_kind = r->mat->modulus_kind;
		m.viscosity = r->mat->mu1;
		m.damping = !ranked ? "" : r->damping_from_base ? "base b1" : "material";
		m.value = ranked ? r->value : NAN;
		m.distance = ranked ? r->distance : NAN;
		m.K = ranked ? r->pred.K : NAN;
		m.fn = ranked ? r->pred.fn : NAN;
		m.fr = ranked && r->pred.has_fr ? r->pred.fr : NAN;
		m.zeta = ranked ? r->pred.zeta : NAN;
		m.kstar = ranked ? r->pred.kstar : NAN;
		m.umax = ranked ? r->pred.umax : NAN;
		if (ranked)
			m.warn = r->pred.warn;
		m.note = r->note;
		cli_layout_write(L, c->w, recs);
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

static void program_opts_init(void)
{
	program.opts = prog_options();
}

int main(int argc, char **argv)
{
	static options o;
	cli_layout L;
	int rc;

	o.ref_speed = NAN;
	o.seed = 1;
	for (size_t id = 0; id < MAX_PARAMS; id++)
		o.u_rel[id] = NAN;
	program_opts_init();
	if ((rc = cli_parse(&o.c, &program, &o, argc, argv)) >= 0 || (rc = check_options(&o)) >= 0)
		return rc;
	cli_layout_init(&L);
	if (o.materials)
		rc = run_materials(&o, &L);
	else if (o.c.nsweep)
		rc = run_sweep(&o, &L);
	else
		rc = o.c.nfiles ? run_batch(&o, &L) : single(&o, &L);
	cli_layout_free(&L);
	return rc;
}
