/* sim.c - the forced oscillator of eq 1, J theta'' + B theta' + K theta =
 * M(t), v = C l theta, integrated with SUNDIALS CVODE (Adams or BDF) or by
 * the exact discretisation of the linear system; closed forms of its
 * impulse, step, pulse and sine responses; the frequency response.
 * whisker(7): eq 1-4, 13 (drag, shedding) and SIMULATION, which
 * also holds the equations of the optional physics. */
#include "whisker.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------------ */
/* Model and forcing                                                   */

whisker_status whisker_sim_model_design(const whisker_design *dsg,
                                        whisker_sim_model *m,
                                        whisker_error *err)
{
	whisker_prediction p;
	whisker_status st = whisker_predict_codes(dsg, &p, err);

	if (st != WHISKER_OK)
		return st;
	memset(m, 0, sizeof *m);
	m->K = p.K;
	m->B = p.B;
	m->J = p.J;
	m->C = dsg->sens.C;
	m->ell = dsg->geom.ell;
	m->A = p.A;       /* projected area, whisker(7) eq 1 */
	m->z_cp = p.z_cp; /* centre of pressure (L/2 for a uniform shaft) */
	m->rho = dsg->fluid.rho;
	m->cd = dsg->fluid.cd;
	m->St = dsg->fluid.St;
	m->d = dsg->geom.d;
	m->d_tip = dsg->geom.d_tip;
	m->L = dsg->geom.L;
	m->L_wet = isfinite(dsg->geom.L_wet) && dsg->geom.L_wet < dsg->geom.L
	           ? dsg->geom.L_wet : dsg->geom.L;
	m->theta_max = dsg->sens.theta_max;
	return WHISKER_OK;
}

void whisker_forcing_init(whisker_forcing *f, whisker_force_kind kind)
{
	memset(f, 0, sizeof *f);
	f->kind = kind;
	f->start = NAN;
	f->width = NAN;
	f->f0 = f->f1 = NAN;
}

void whisker_sim_defaults(whisker_sim_opts *o)
{
	memset(o, 0, sizeof *o);
	o->method = WHISKER_SIM_ADAMS;
	o->rtol = WHISKER_SIM_RTOL;
	o->atol = NAN;
	o->t0 = NAN;
	o->duration = NAN;
	o->rate = NAN;
	o->max_step = NAN;
	o->max_steps = WHISKER_SIM_MAX_STEPS;
	o->contact_stiffness = NAN;
	o->contact_damping = NAN;
}

int whisker_sim_nonlinear(const whisker_sim_opts *o)
{
	return o && (o->rel_drag || o->contact || o->lift != 0);
}

static int is_record(whisker_force_kind k)
{
	return k == WHISKER_FORCE_FORCE_REC || k == WHISKER_FORCE_MOMENT_REC ||
	       k == WHISKER_FORCE_FLOW_REC;
}

static whisker_status check_model(const whisker_sim_model *m, whisker_error *err)
{
	if (!(m->J > 0) || !isfinite(m->J))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "inertia J must be positive and finite (got %g kg m^2)", m->J);
	if (!(m->K > 0) || !isfinite(m->K))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "stiffness K must be positive and finite (got %g N m/rad)", m->K);
	if (!(m->B >= 0) || !isfinite(m->B))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "damping B must not be negative (got %g N m s/rad)", m->B);
	if (!isfinite(m->C) || !isfinite(m->ell) || !isfinite(m->z_cp))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "calibration, follicle length and centre of pressure must be finite");
	return WHISKER_OK;
}

static whisker_status check_forcing(const whisker_forcing *f, double t0,
                                    whisker_error *err)
{
#define BAD(...) return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, __VA_ARGS__)
	switch (f->kind) {
	case WHISKER_FORCE_NONE:
		break;
	case WHISKER_FORCE_IMPULSE:
		if (!isfinite(f->P))
			BAD("impulse must be finite");
		break;
	case WHISKER_FORCE_PULSE:
		if (!(f->width > 0) || !isfinite(f->width))
			BAD("pulse width must be positive");
		/* fall through */
	case WHISKER_FORCE_STEP:
		if (!isfinite(f->F0))
			BAD("force amplitude must be finite");
		if (isfinite(f->start) && f->start < t0)
			BAD("forcing start %g s is before the start of the run %g s", f->start, t0);
		if (!isnan(f->start) && !isfinite(f->start))
			BAD("forcing start must be finite");
		break;
	case WHISKER_FORCE_CHIRP:
		if (!(f->f1 > 0) || !isfinite(f->f1))
			BAD("chirp stop frequency must be positive");
		/* fall through */
	case WHISKER_FORCE_SINE:
		if (!isfinite(f->F0))
			BAD("force amplitude must be finite");
		if (!(f->f0 > 0) || !isfinite(f->f0))
			BAD("forcing frequency must be positive");
		if (f->kind == WHISKER_FORCE_CHIRP && f->chirp_log && f->f0 == f->f1)
			BAD("a logarithmic chirp needs different start and stop frequencies");
		break;
	case WHISKER_FORCE_FORCE_REC:
	case WHISKER_FORCE_MOMENT_REC:
	case WHISKER_FORCE_FLOW_REC:
		if (!f->t || !f->x || f->n < 2)
			return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "a record needs at least 2 samples (got %zu)", f->n);
		for (size_t i = 0; i < f->n; i++) {
			if (!isfinite(f->t[i]) || !isfinite(f->x[i]))
				return whisker_fail(err, WHISKER_EDATA, NULL, (long)i + 1, NULL, "record sample %zu is not finite", i + 1);
			if (i > 0 && !(f->t[i] > f->t[i - 1]))
				return whisker_fail(err, WHISKER_EDATA, NULL, (long)i + 1, NULL,
				                    "record time %.17g s does not increase (previous %.17g s)", f->t[i], f->t[i - 1]);
		}
		break;
	default:
		BAD("unknown forcing kind %d", (int)f->kind);
	}
#undef BAD
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* The run: forcing on the current interval and the right-hand side    */

struct run {
	whisker_sim_model m;
	const whisker_forcing *f;
	const whisker_sim_opts *o;
	double t0, t_end;
	double Md;          /* A z_cp = int d(z) z dz: M = 0.5 rho cd U|U| Md */
	double qdrag;       /* 0.5 rho cd */
	long seg;           /* record segment: t[seg] <= t < t[seg+1]; -1 before */
	int on;             /* step or pulse active on this interval          */
	int max_step_given; /* the caller set max_step (for a failure's hint) */
	int neq;            /* 2, or 3 with the shedding phase                */
	double kc, cc;      /* contact stiffness and damping                  */
	double chirp_k;     /* chirp: (f1 - f0)/T, or ln(f1/f0)/T             */
	double wf;          /* sine angular frequency                         */
	/* Gauss-Legendre strip theory */
	double *work;
};

/* record value on segment seg (held before the first and after the last) */
static double rec_value(const struct run *r, double t)
{
	const whisker_forcing *f = r->f;
	long k = r->seg;
	if (k < 0)
		return f->x[0];
	if ((size_t)k >= f->n - 1)
		return f->x[f->n - 1];
	double s = (f->x[k + 1] - f->x[k]) / (f->t[k + 1] - f->t[k]);
	return f->x[k] + s * (t - f->t[k]);
}

static double chirp_phase(const struct run *r, double t)
{
	double tau = t - r->t0, f0 = r->f->f0;
	if (r->f->chirp_log)  /* f = f0 e^(k tau) */
		return 2 * M_PI * f0 * expm1(r->chirp_k * tau) / r->chirp_k;
	return 2 * M_PI * (f0 * tau + 0.5 * r->chirp_k * tau * tau);
}

/* The applied force F (N) and its moment (N m) at t, and the flow speed;
 * without the optional physics. */
static void forcing_at(const struct run *r, double t, double *F, double *M, double *U)
{
	const whisker_forcing *f = r->f;
	double z = r->m.z_cp;
	*U = NAN;
	*F = 0;
	switch (f->kind) {
	case WHISKER_FORCE_STEP:
	case WHISKER_FORCE_PULSE:
		*F = r->on ? f->F0 : 0;
		break;
	case WHISKER_FORCE_SINE:
		*F = f->F0 * sin(r->wf * (t - r->t0));
		break;
	case WHISKER_FORCE_CHIRP:
		*F = f->F0 * sin(chirp_phase(r, t));
		break;
	case WHISKER_FORCE_FORCE_REC:
		*F = rec_value(r, t);
		break;
	case WHISKER_FORCE_MOMENT_REC:
		*M = rec_value(r, t);
		*F = z != 0 ? *M / z : NAN;
		return;
	case WHISKER_FORCE_FLOW_REC:
		*U = rec_value(r, t);
		/* eq 2 with U|U|: F = 0.5 rho cd A U|U| at the centre of pressure */
		*F = r->qdrag * r->m.A * *U * fabs(*U);
		break;
	default:
		break;
	}
	*M = z * *F;
}

/* Strip theory (whisker(7), SIMULATION): f(z) = 0.5 rho cd d(z) w|w|, w = U - z
 * omega, over the wetted length; d(z) linear (eq 1).  The
 * integrand is a polynomial of degree <= 4 on each side of the point where
 * w changes sign, so 3-point Gauss-Legendre per piece is exact.  F = int f,
 * M = int f z, dM/domega = -rho cd int d |w| z^2. */
static void strip_drag(const struct run *r, double U, double om, double *F,
                       double *M, double *dM)
{
	static const double gx[3] = { -0.7745966692414834, 0, 0.7745966692414834 };
	static const double gw[3] = { 5.0 / 9, 8.0 / 9, 5.0 / 9 };
	const whisker_sim_model *m = &r->m;
	double Lw = m->L_wet, dl = isfinite(m->d_tip) ? m->d_tip - m->d : 0;
	double cut[3] = { 0, Lw, Lw };
	int np = 1;

	if (om != 0) {
		double zs = U / om;
		if (zs > 0 && zs < Lw) {
			cut[1] = zs;
			np = 2;
		}
	}
	*F = *M = *dM = 0;
	for (int p = 0; p < np; p++) {
		double a = cut[p], b = cut[p + 1], hw = (b - a) / 2, c = (a + b) / 2;
		for (int i = 0; i < 3; i++) {
			double z = c + hw * gx[i], w = U - z * om;
			double dz = m->d + dl * z / m->L, q = r->qdrag * dz * hw * gw[i];
			*F += q * w * fabs(w);
			*M += q * w * fabs(w) * z;
			*dM -= 2 * q * fabs(w) * z * z;
		}
	}
}

/* Full load: applied moment plus the optional physics.  dth, dom: its
 * derivatives for the Jacobian.  contact: set when pressing on the wall. */
static double load(const struct run *r, double t, const double *y, double *F,
                   double *U, double *dth, double *dom, int *contact)
{
	const whisker_sim_opts *o = r->o;
	double th = y[0], om = y[1], M;

	forcing_at(r, t, F, &M, U);
	*dth = *dom = 0;
	*contact = 0;
	if (o->rel_drag) {
		double u = isfinite(*U) ? *U : 0, Fd, Mdr, dMd;
		strip_drag(r, u, om, &Fd, &Mdr, &dMd);
		if (r->f->kind == WHISKER_FORCE_FLOW_REC) { /* replaces the rigid drag */
			*F = Fd;
			M = Mdr;
		} else {
			*F += Fd;
			M += Mdr;
		}
		*dom += dMd;
	}
	if (o->lift != 0 && isfinite(*U)) {
		/* cross-flow lift 0.5 rho C_L A U^2 sin(phi) at z_cp, phi' = 2 pi St |U|/d */
		double Fl = 0.5 * r->m.rho * o->lift * r->m.A * *U * *U * sin(y[2]);
		*F += Fl;
		M += r->m.z_cp * Fl;
	}
	if (o->contact) {
		/* follicle wall: penalty k_c (|theta| - theta_max) with damping
		 * c_c omega, pushing out only */
		double tm = r->m.theta_max, pen = 0, mc = 0;
		if (th > tm)
			pen = th - tm;
		else if (th < -tm)
			pen = th + tm;
		if (pen != 0) {
			mc = -(r->kc * pen + r->cc * om);
			if (mc * pen > 0) /* would pull into the wall */
				mc = 0;
			else {
				*dth -= r->kc;
				*dom -= r->cc;
			}
			*contact = 1;
		}
		M += mc;
	}
	return M;
}

static int rhs(sunrealtype t, N_Vector yv, N_Vector ydot, void *user)
{
	const struct run *r = user;
	const sunrealtype *y = N_VGetArrayPointer(yv);
	sunrealtype *yd = N_VGetArrayPointer(ydot);
	double F, U, a, b;
	int c;
	double M = load(r, t, y, &F, &U, &a, &b, &c);

	yd[0] = y[1];
	yd[1] = (M - r->m.B * y[1] - r->m.K * y[0]) / r->m.J;
	if (r->neq == 3)
		yd[2] = 2 * M_PI * r->m.St * (isfinite(U) ? fabs(U) : 0) / r->m.d;
	return 0;
}

static int jac(sunrealtype t, N_Vector yv, N_Vector fy, SUNMatrix Jm,
               void *user, N_Vector t1, N_Vector t2, N_Vector t3)
{
	const struct run *r = user;
	const sunrealtype *y = N_VGetArrayPointer(yv);
	double F, U, dth, dom;
	int c;

	SUNMatZero(Jm);
	load(r, t, y, &F, &U, &dth, &dom, &c);
	SM_ELEMENT_D(Jm, 0, 1) = 1;
	SM_ELEMENT_D(Jm, 1, 0) = (dth - r->m.K) / r->m.J;
	SM_ELEMENT_D(Jm, 1, 1) = (dom - r->m.B) / r->m.J;
	if (r->neq == 3 && r->o->lift != 0 && isfinite(U))
		SM_ELEMENT_D(Jm, 1, 2) = r->m.z_cp * 0.5 * r->m.rho * r->o->lift *
		                         r->m.A * U * U * cos(y[2]) / r->m.J;
	return 0;
}

/* contact events: theta = +-theta_max */
static int gfun(sunrealtype t, N_Vector yv, sunrealtype *g, void *user)
{
	const struct run *r = user;
	const sunrealtype *y = N_VGetArrayPointer(yv);
	g[0] = y[0] - r->m.theta_max;
	g[1] = y[0] + r->m.theta_max;
	return 0;
}

/* ------------------------------------------------------------------ */
/* Intervals: knots where the forcing has a kink or a jump             */

/* The next knot after t (strictly), or t_end.  *jump: the forcing jumps
 * there (re-initialise), else it only has a kink (stop). */
static double next_knot(const struct run *r, double t, int *jump)
{
	const whisker_forcing *f = r->f;
	double k = r->t_end;
	*jump = 0;
	if (f->kind == WHISKER_FORCE_STEP || f->kind == WHISKER_FORCE_PULSE) {
		double a = isfinite(f->start) ? f->start : r->t0;
		double e[2] = { a, f->kind == WHISKER_FORCE_PULSE ? a + f->width : INFINITY };
		for (int i = 0; i < 2; i++)
			if (e[i] > t && e[i] < k) {
				k = e[i];
				*jump = 1;
			}
	} else if (is_record(f->kind)) {
		long s = r->seg;
		if (s + 1 < (long)f->n && f->t[s + 1] < k)
			k = f->t[s + 1];
		/* flow: U|U| has a kink where U changes sign inside a segment */
		if (f->kind == WHISKER_FORCE_FLOW_REC && s >= 0 && s + 1 < (long)f->n) {
			double u0 = f->x[s], u1 = f->x[s + 1];
			if ((u0 < 0 && u1 > 0) || (u0 > 0 && u1 < 0)) {
				double tz = f->t[s] + (f->t[s + 1] - f->t[s]) * (u0 / (u0 - u1));
				if (tz > t && tz < k)
					k = tz;
			}
		}
	}
	return k;
}

/* Set the interval state for [a, b): record segment and step/pulse flag. */
static void enter_interval(struct run *r, double a)
{
	const whisker_forcing *f = r->f;
	if (is_record(f->kind)) {
		while (r->seg + 1 < (long)f->n && f->t[r->seg + 1] <= a)
			r->seg++;
	} else if (f->kind == WHISKER_FORCE_STEP || f->kind == WHISKER_FORCE_PULSE) {
		double s = isfinite(f->start) ? f->start : r->t0;
		r->on = a >= s && (f->kind == WHISKER_FORCE_STEP || a < s + f->width);
	}
}

/* ------------------------------------------------------------------ */
/* Output times                                                        */

/* An output time this close after a knot is taken at the knot (the two
 * differ by rounding only): CVODE cannot step 1 ulp. */
static double snap(const struct run *r, double b)
{
	return 1e-12 * fmax(fabs(b), r->t_end - r->t0);
}

typedef struct {
	int mode;        /* 0 rate, 1 record times, 2 every step */
	double dt;
	size_t i, n;     /* next index, count */
	size_t nreg;     /* samples on the clock; one more (n = nreg + 1) is
	                  * the end of the run when the clock misses it */
} outclock;

static double out_time(const struct run *r, const outclock *c, size_t i)
{
	if (i >= c->nreg)
		return r->t_end;
	if (c->mode == 1)
		return r->f->t[i];
	return i + 1 == c->n && c->mode == 0 && fabs(r->t0 + (double)i * c->dt - r->t_end) < 1e-9 * c->dt
	       ? r->t_end : r->t0 + (double)i * c->dt;
}

static whisker_status emit(struct run *r, whisker_sim_sink sink, void *ctx,
                           double t, const double *y, whisker_sim_stats *st,
                           whisker_error *err)
{
	whisker_sim_sample s;
	double a, b;
	int on = r->on;
	const whisker_forcing *f = r->f;
	if (f->kind == WHISKER_FORCE_STEP || f->kind == WHISKER_FORCE_PULSE) {
		/* a sample on an edge shows the forcing that starts there */
		double s0 = isfinite(f->start) ? f->start : r->t0;
		r->on = t >= s0 && (f->kind == WHISKER_FORCE_STEP || t < s0 + f->width);
	}
	s.t = t;
	s.theta = y[0];
	s.omega = y[1];
	s.M = load(r, t, y, &s.F, &s.U, &a, &b, &s.contact);
	if (!r->o->contact)
		s.contact = 0;
	s.v = r->m.C * r->m.ell * y[0];
	r->on = on;
	st->samples++;
	return sink ? sink(ctx, &s, err) : WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* CVODE                                                               */

struct cv {
	char msg[256];       /* CVODE's last error message */
	SUNContext ctx;
	N_Vector y, atol;
	void *mem;
	SUNMatrix A;
	SUNLinearSolver LS;
	SUNNonlinearSolver NLS;
	int has_ls;
};

/* the library never prints: keep CVODE's message for the error record */
static void cv_errh(int code, const char *module, const char *function,
                    char *msg, void *data)
{
	struct cv *c = data;
	snprintf(c->msg, sizeof c->msg, "%s", msg ? msg : "");
}

static whisker_status cv_fail(whisker_error *err, const struct cv *c, const struct run *r,
                              const char *call, int flag, double t)
{
	char *name = CVodeGetReturnFlagName(flag);
	size_t n = strlen(c->msg);
	/* CVODE's messages end in ".\n\n" or similar */
	char m[256];
	snprintf(m, sizeof m, "%s", c->msg);
	while (n > 0 && (m[n - 1] == '\n' || m[n - 1] == ' ' || m[n - 1] == '.'))
		m[--n] = 0;
	/* what to try, after what CVODE says: a record's time unit only when
	 * there is a record, the caller's max step when one was set */
	char hint[256] = "", step[64] = "";
	int rec = is_record(r->f->kind);
	if (r->max_step_given && r->o->max_step > 0)
		snprintf(step, sizeof step, ", a larger --max-step (%g s given)", r->o->max_step);
	if (flag == CV_TOO_MUCH_WORK)
		snprintf(hint, sizeof hint, "; the run needs more steps than allowed: %sa shorter --duration%s "
		         "or --method bdf may help", rec ? "is the record's time column in ms (write t[ms] "
		         "in its header)? " : "", step);
	else if (flag == CV_CONV_FAILURE || flag == CV_ERR_FAILURE)
		snprintf(hint, sizeof hint, "; the forcing jumps or the solution runs away: %s"
		         "try a smaller --max-step or --method bdf", rec ? "check the record's values "
		         "and their units, or " : "");
	whisker_status st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
	                                 "CVODE %s failed at t = %.9g s: %s%s%.120s%s", call, t,
	                                 name ? name : "unknown flag", n ? ": " : "", m, hint);
	free(name);
	return st;
}

/* counters are reset by CVodeReInit: fold them into the totals first */
static void cv_collect(struct cv *c, whisker_sim_stats *st)
{
	long v;
	if (CVodeGetNumSteps(c->mem, &v) == CV_SUCCESS) st->steps += v;
	if (CVodeGetNumRhsEvals(c->mem, &v) == CV_SUCCESS) st->rhs_evals += v;
	if (CVodeGetNumErrTestFails(c->mem, &v) == CV_SUCCESS) st->err_test_fails += v;
	if (CVodeGetNumNonlinSolvConvFails(c->mem, &v) == CV_SUCCESS) st->conv_fails += v;
	if (CVodeGetNumNonlinSolvIters(c->mem, &v) == CV_SUCCESS) st->nonlin_iters += v;
	if (c->has_ls && CVodeGetNumJacEvals(c->mem, &v) == CV_SUCCESS) st->jac_evals += v;
	if (c->has_ls && CVodeGetNumLinRhsEvals(c->mem, &v) == CV_SUCCESS) st->rhs_evals += v;
	{
		sunrealtype h;
		if (CVodeGetLastStep(c->mem, &h) == CV_SUCCESS && h > 0)
			st->h_last = h;
	}
}

static void cv_free(struct cv *c)
{
	if (c->mem)
		CVodeFree(&c->mem);
	if (c->NLS)
		SUNNonlinSolFree(c->NLS);
	if (c->LS)
		SUNLinSolFree(c->LS);
	if (c->A)
		SUNMatDestroy(c->A);
	if (c->y)
		N_VDestroy(c->y);
	if (c->atol)
		N_VDestroy(c->atol);
	if (c->ctx)
		SUNContext_Free(&c->ctx);
}

#define CK(call, what) do { int fl_ = (call); if (fl_ < 0) { st = cv_fail(err, &c, r, what, fl_, tcur); goto done; } } while (0)

static whisker_status run_cvode(struct run *r, const double *y0, double atol,
                                const outclock *oc0, whisker_sim_sink sink,
                                void *ctx, whisker_sim_stats *stats,
                                whisker_error *err)
{
	const whisker_sim_opts *o = r->o;
	struct cv c;
	whisker_status st = WHISKER_OK;
	outclock oc = *oc0;
	double tcur = r->t0, wn = sqrt(r->m.K / r->m.J);
	sunrealtype *y;

	memset(&c, 0, sizeof c);
	if (SUNContext_Create(NULL, &c.ctx) != 0)
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "SUNDIALS context: out of memory");
	c.y = N_VNew_Serial(r->neq, c.ctx);
	c.atol = N_VNew_Serial(r->neq, c.ctx);
	if (!c.y || !c.atol) {
		st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "CVODE vectors: out of memory");
		goto done;
	}
	y = N_VGetArrayPointer(c.y);
	for (int i = 0; i < r->neq; i++)
		y[i] = y0[i];
	N_VGetArrayPointer(c.atol)[0] = atol;
	N_VGetArrayPointer(c.atol)[1] = atol * wn;
	if (r->neq == 3)
		N_VGetArrayPointer(c.atol)[2] = 1e-3 * o->rtol; /* shedding phase, rad */
	c.mem = CVodeCreate(o->method == WHISKER_SIM_BDF ? CV_BDF : CV_ADAMS, c.ctx);
	if (!c.mem) {
		st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "CVodeCreate failed");
		goto done;
	}
	CK(CVodeSetErrHandlerFn(c.mem, cv_errh, &c), "CVodeSetErrHandlerFn");
	CK(CVodeInit(c.mem, rhs, r->t0, c.y), "CVodeInit");
	CK(CVodeSetUserData(c.mem, r), "CVodeSetUserData");
	CK(CVodeSVtolerances(c.mem, o->rtol, c.atol), "CVodeSVtolerances");
	if (o->method == WHISKER_SIM_BDF || !o->fixed_point) {
		c.A = SUNDenseMatrix(r->neq, r->neq, c.ctx);
		c.LS = c.A ? SUNLinSol_Dense(c.y, c.A, c.ctx) : NULL;
		if (!c.LS) {
			st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "dense linear solver: out of memory");
			goto done;
		}
		c.has_ls = 1;
		CK(CVodeSetLinearSolver(c.mem, c.LS, c.A), "CVodeSetLinearSolver");
		CK(CVodeSetJacFn(c.mem, jac), "CVodeSetJacFn");
	} else {
		c.NLS = SUNNonlinSol_FixedPoint(c.y, 0, c.ctx);
		if (!c.NLS) {
			st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "fixed-point solver: out of memory");
			goto done;
		}
		CK(CVodeSetNonlinearSolver(c.mem, c.NLS), "CVodeSetNonlinearSolver");
	}
	CK(CVodeSetMaxNumSteps(c.mem, o->max_steps > 0 ? o->max_steps : WHISKER_SIM_MAX_STEPS), "CVodeSetMaxNumSteps");
	if (r->o->max_step > 0)
		CK(CVodeSetMaxStep(c.mem, r->o->max_step), "CVodeSetMaxStep");
	if (o->contact)
		CK(CVodeRootInit(c.mem, 2, gfun), "CVodeRootInit");

	/* the first sample */
	enter_interval(r, r->t0);
	if (oc.mode == 2 || (oc.i < oc.n && out_time(r, &oc, oc.i) <= r->t0)) {
		if ((st = emit(r, sink, ctx, r->t0, y, stats, err)) != WHISKER_OK)
			goto done;
		if (oc.mode != 2)
			oc.i++;
	}
	while (tcur < r->t_end) {
		int jump;
		double b = next_knot(r, tcur, &jump);
		sunrealtype tret;
		int fl;

		CK(CVodeSetStopTime(c.mem, b), "CVodeSetStopTime");
		stats->stops++;
		for (;;) {
			double tout = b;
			int normal = 0;
			if (oc.mode != 2 && oc.i < oc.n) {
				double to = out_time(r, &oc, oc.i);
				if (to <= b + snap(r, b)) {
					tout = fmin(to, b);
					normal = 1;
				}
			}
			fl = CVode(c.mem, tout, c.y, &tret, oc.mode == 2 ? CV_ONE_STEP : CV_NORMAL);
			if (fl < 0) {
				sunrealtype tt;
				tcur = CVodeGetCurrentTime(c.mem, &tt) == CV_SUCCESS ? tt : tcur;
				st = cv_fail(err, &c, r, "CVode", fl, tcur);
				goto done;
			}
			tcur = tret;
			if (fl == CV_ROOT_RETURN) {
				/* the contact law has a kink here: restart */
				stats->roots++;
				if (oc.mode == 2 && (st = emit(r, sink, ctx, tret, y, stats, err)) != WHISKER_OK)
					goto done;
				cv_collect(&c, stats);
				CK(CVodeReInit(c.mem, tret, c.y), "CVodeReInit");
				stats->reinits++;
				CK(CVodeSetStopTime(c.mem, b), "CVodeSetStopTime");
				continue;
			}
			if (oc.mode == 2) {
				if ((st = emit(r, sink, ctx, tret, y, stats, err)) != WHISKER_OK)
					goto done;
				if (fl == CV_TSTOP_RETURN || tret >= b)
					break;
				continue;
			}
			if (normal && tret >= tout) {
				if ((st = emit(r, sink, ctx, out_time(r, &oc, oc.i), y, stats, err)) != WHISKER_OK)
					goto done;
				oc.i++;
			}
			if (tret >= b)
				break;
		}
		tcur = b;
		enter_interval(r, b);
		if (jump && b < r->t_end) {
			cv_collect(&c, stats);
			CK(CVodeReInit(c.mem, b, c.y), "CVodeReInit");
			stats->reinits++;
		}
	}
	stats->t_reached = tcur;
done:
	if (st != WHISKER_OK)
		stats->t_reached = tcur;
	if (c.mem)
		cv_collect(&c, stats);
	cv_free(&c);
	return st;
}
#undef CK

/* ------------------------------------------------------------------ */
/* Exact discretisation (linear model)                                 */

#define XN 5

/* e^X for an n x n matrix (n <= XN): scaling and squaring with the (6,6)
 * Pade approximant (error below 1e-16 for ||X/2^s||_1 <= 1/2). */
static void expm(int n, const double X[XN][XN], double E[XN][XN])
{
	static const double c[7] = { 1.0, 0.5, 5.0 / 44, 1.0 / 66, 1.0 / 792, 1.0 / 15840, 1.0 / 665280 };
	double A[XN][XN], P[XN][XN], N[XN][XN], D[XN][XN], T[XN][XN];
	double nrm = 0;
	int s = 0;

	for (int j = 0; j < n; j++) {
		double cs = 0;
		for (int i = 0; i < n; i++)
			cs += fabs(X[i][j]);
		nrm = fmax(nrm, cs);
	}
	if (nrm > 0.5)
		s = (int)ceil(log2(nrm / 0.5));
	double sc = ldexp(1.0, -s);
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			A[i][j] = X[i][j] * sc;
			P[i][j] = N[i][j] = D[i][j] = (i == j);
		}
	for (int k = 1; k <= 6; k++) {
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				double v = 0;
				for (int l = 0; l < n; l++)
					v += P[i][l] * A[l][j];
				T[i][j] = v;
			}
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				P[i][j] = T[i][j];
				N[i][j] += c[k] * P[i][j];
				D[i][j] += (k & 1 ? -c[k] : c[k]) * P[i][j];
			}
	}
	/* solve D E = N by Gaussian elimination with partial pivoting */
	for (int k = 0; k < n; k++) {
		int p = k;
		for (int i = k + 1; i < n; i++)
			if (fabs(D[i][k]) > fabs(D[p][k]))
				p = i;
		if (p != k)
			for (int j = 0; j < n; j++) {
				double t = D[k][j]; D[k][j] = D[p][j]; D[p][j] = t;
				t = N[k][j]; N[k][j] = N[p][j]; N[p][j] = t;
			}
		for (int i = k + 1; i < n; i++) {
			double f = D[i][k] / D[k][k];
			for (int j = k; j < n; j++)
				D[i][j] -= f * D[k][j];
			for (int j = 0; j < n; j++)
				N[i][j] -= f * N[k][j];
		}
	}
	for (int k = n - 1; k >= 0; k--)
		for (int j = 0; j < n; j++) {
			double v = N[k][j];
			for (int l = k + 1; l < n; l++)
				v -= D[k][l] * E[l][j];
			E[k][j] = v / D[k][k];
		}
	while (s-- > 0) {
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				double v = 0;
				for (int l = 0; l < n; l++)
					v += E[i][l] * E[l][j];
				T[i][j] = v;
			}
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++)
				E[i][j] = T[i][j];
	}
}

/* The propagator of the augmented system over h, cached for the last h.
 * Polynomial forcing: z = (theta, omega, u0, u1, u2), u0' = u1, u1' = u2,
 * M = u0 (so M(tau) = u0 + u1 tau + u2 tau^2/2).  Sine forcing: z =
 * (theta, omega, sin, cos) with the rotation of frequency wf and M =
 * z_cp F0 sin. */
struct prop {
	int n;
	double X[XN][XN];   /* generator */
	double h, E[XN][XN];
	long nexp;
};

static void prop_init(struct prop *p, const struct run *r, int sine)
{
	const whisker_sim_model *m = &r->m;
	memset(p, 0, sizeof *p);
	p->h = -1;
	p->X[0][1] = 1;
	p->X[1][0] = -m->K / m->J;
	p->X[1][1] = -m->B / m->J;
	if (sine) {
		p->n = 4;
		p->X[1][2] = m->z_cp * r->f->F0 / m->J;
		p->X[2][3] = r->wf;
		p->X[3][2] = -r->wf;
	} else {
		p->n = 5;
		p->X[1][2] = 1 / m->J;
		p->X[2][3] = 1;
		p->X[3][4] = 1;
	}
}

static const double (*prop_get(struct prop *p, double h))[XN]
{
	if (h != p->h) {
		double Xh[XN][XN];
		for (int i = 0; i < p->n; i++)
			for (int j = 0; j < p->n; j++)
				Xh[i][j] = p->X[i][j] * h;
		expm(p->n, (const double (*)[XN])Xh, p->E);
		p->h = h;
		p->nexp++;
	}
	return (const double (*)[XN])p->E;
}

/* Polynomial coefficients of M(t) = a0 + a1 (t - tc) + a2 (t - tc)^2 on the
 * current interval, expanded at tc. */
static void poly_at(const struct run *r, double tc, double h, double a[3])
{
	const whisker_forcing *f = r->f;
	a[0] = a[1] = a[2] = 0;
	if (f->kind == WHISKER_FORCE_STEP || f->kind == WHISKER_FORCE_PULSE) {
		a[0] = r->on ? r->m.z_cp * f->F0 : 0;
	} else if (is_record(f->kind)) {
		long k = r->seg;
		double x0, s = 0;
		if (k < 0)
			x0 = f->x[0];
		else if ((size_t)k >= f->n - 1)
			x0 = f->x[f->n - 1];
		else {
			s = (f->x[k + 1] - f->x[k]) / (f->t[k + 1] - f->t[k]);
			x0 = f->x[k] + s * (tc - f->t[k]);
		}
		if (f->kind == WHISKER_FORCE_FLOW_REC) {
			/* U = x0 + s tau keeps its sign on the interval (knots at zero
			 * crossings): U|U| = sgn (x0^2 + 2 x0 s tau + s^2 tau^2) */
			double c = r->qdrag * r->m.A * r->m.z_cp, mid = x0 + s * h / 2;
			double sg = mid > 0 ? 1 : mid < 0 ? -1 : 0;
			a[0] = sg * c * x0 * x0;
			a[1] = sg * c * 2 * x0 * s;
			a[2] = sg * c * s * s;
		} else {
			double z = f->kind == WHISKER_FORCE_FORCE_REC ? r->m.z_cp : 1;
			a[0] = z * x0;
			a[1] = z * s;
		}
	}
}

static void advance_exact(struct run *r, struct prop *p, double tc, double h,
                          double *x)
{
	double z[XN], out[2];
	const double (*E)[XN] = prop_get(p, h);
	z[0] = x[0];
	z[1] = x[1];
	if (p->n == 4) {
		double ph = r->wf * (tc - r->t0);
		z[2] = sin(ph);
		z[3] = cos(ph);
	} else {
		double a[3];
		poly_at(r, tc, h, a);
		z[2] = a[0];
		z[3] = a[1];
		z[4] = 2 * a[2];
	}
	for (int i = 0; i < 2; i++) {
		double v = 0;
		for (int j = 0; j < p->n; j++)
			v += E[i][j] * z[j];
		out[i] = v;
	}
	x[0] = out[0];
	x[1] = out[1];
}

static whisker_status run_exact(struct run *r, const double *y0,
                                const outclock *oc0, whisker_sim_sink sink,
                                void *ctx, whisker_sim_stats *stats,
                                whisker_error *err)
{
	struct prop p;
	outclock oc = *oc0;
	double x[3] = { y0[0], y0[1], 0 }, tc = r->t0;
	whisker_status st;

	prop_init(&p, r, r->f->kind == WHISKER_FORCE_SINE);
	enter_interval(r, r->t0);
	if (oc.i < oc.n && out_time(r, &oc, oc.i) <= r->t0) {
		if ((st = emit(r, sink, ctx, r->t0, x, stats, err)) != WHISKER_OK)
			return st;
		oc.i++;
	}
	while (tc < r->t_end) {
		int jump;
		double b = next_knot(r, tc, &jump);
		while (oc.i < oc.n) {
			double to = out_time(r, &oc, oc.i);
			if (to > b + snap(r, b))
				break;
			/* uniform rate: the same h each time (cached propagator) */
			double h = fmin(to, b) - tc;
			if (h > 0) {
				if (oc.mode == 0 && fabs(h - oc.dt) <= 1e-9 * oc.dt)
					h = oc.dt; /* differs by rounding only */
				advance_exact(r, &p, tc, h, x);
				stats->steps++;
			}
			tc = fmin(to, b);
			if ((st = emit(r, sink, ctx, to, x, stats, err)) != WHISKER_OK)
				return st;
			oc.i++;
		}
		if (b > tc) {
			advance_exact(r, &p, tc, b - tc, x);
			stats->steps++;
		}
		tc = b;
		enter_interval(r, b);
		stats->stops++;
	}
	stats->t_reached = tc;
	stats->jac_evals = p.nexp;
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* The driver                                                          */

/* A response scale (rad) for the default absolute tolerance. */
static double response_scale(const struct run *r, const double *y0)
{
	const whisker_forcing *f = r->f;
	const whisker_sim_model *m = &r->m;
	double wn = sqrt(m->K / m->J), s = fmax(fabs(y0[0]), fabs(y0[1]) / wn);
	switch (f->kind) {
	case WHISKER_FORCE_STEP:
	case WHISKER_FORCE_PULSE:
	case WHISKER_FORCE_SINE:
	case WHISKER_FORCE_CHIRP:
		s = fmax(s, fabs(m->z_cp * f->F0) / m->K);
		break;
	case WHISKER_FORCE_FORCE_REC:
	case WHISKER_FORCE_MOMENT_REC:
	case WHISKER_FORCE_FLOW_REC:
		for (size_t i = 0; i < f->n; i++) {
			double x = fabs(f->x[i]);
			if (f->kind == WHISKER_FORCE_FORCE_REC)
				x *= fabs(m->z_cp);
			else if (f->kind == WHISKER_FORCE_FLOW_REC)
				x *= x * r->qdrag * m->A * fabs(m->z_cp);
			s = fmax(s, x / m->K);
		}
		break;
	default:
		break;
	}
	return s > 0 ? s : 1e-6;
}

static whisker_status simulate(const whisker_sim_model *m,
                               const whisker_forcing *f,
                               const whisker_sim_opts *o,
                               whisker_sim_sink sink, void *ctx,
                               whisker_sim_stats *stats, size_t *plan,
                               whisker_error *err)
{
	whisker_sim_stats dummy;
	whisker_sim_opts oo = *o;
	struct run r;
	whisker_freqs fq;
	outclock oc;
	double y0[3], atol;
	whisker_status st;

	if (!stats)
		stats = &dummy;
	memset(stats, 0, sizeof *stats);
	if ((st = check_model(m, err)) != WHISKER_OK)
		return st;
	memset(&r, 0, sizeof r);
	r.m = *m;
	r.f = f;
	r.o = &oo;
	r.max_step_given = !isnan(o->max_step);
	r.seg = -1;
	r.qdrag = 0.5 * m->rho * m->cd;
	r.Md = m->A * m->z_cp;
	whisker_frequencies(m->K, m->B, m->J, &fq);

	if (!(oo.rtol > 0) || !(oo.rtol < 1))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "relative tolerance must lie in (0, 1) (got %g)", oo.rtol);
	if (!isnan(oo.atol) && !(oo.atol > 0 && isfinite(oo.atol)))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "absolute tolerance must be positive (got %g)", oo.atol);
	if (!isfinite(oo.theta0) || !isfinite(oo.omega0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "initial angle and angular velocity must be finite");
	if (oo.method != WHISKER_SIM_ADAMS && oo.method != WHISKER_SIM_BDF && oo.method != WHISKER_SIM_EXACT)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "unknown method %d", (int)oo.method);
	if (oo.method == WHISKER_SIM_EXACT) {
		if (whisker_sim_nonlinear(&oo))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "the exact method is for the linear model: relative-velocity drag, contact and shedding lift need adams or bdf");
		if (f->kind == WHISKER_FORCE_CHIRP)
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "the exact method has no exact discretisation of a chirp: use adams or bdf");
		if (oo.every_step)
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "every-step output needs adams or bdf (the exact method has no steps of its own)");
	}
	if (is_record(f->kind) && f->n >= 1 && f->t)
		r.t0 = isfinite(oo.t0) ? oo.t0 : f->t[0];
	else
		r.t0 = isfinite(oo.t0) ? oo.t0 : 0;
	if ((st = check_forcing(f, r.t0, err)) != WHISKER_OK)
		return st;
	if (f->kind == WHISKER_FORCE_FLOW_REC && !(m->A > 0 && m->rho > 0 && m->cd >= 0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "a flow record needs a positive projected area and fluid density");
	if (oo.lift != 0 && f->kind != WHISKER_FORCE_FLOW_REC)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "shedding lift needs a flow record (the shedding frequency is St U/d)");
	if (oo.lift != 0 && (!isfinite(oo.lift) || !(m->St > 0) || !(m->d > 0)))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "shedding lift needs a finite coefficient, a positive Strouhal number and diameter");
	if (oo.rel_drag && !(m->d > 0 && m->L > 0 && m->L_wet > 0 && m->rho > 0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "relative-velocity drag needs the shaft geometry and fluid density");
	if (oo.contact && !(m->theta_max > 0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "contact needs a positive max-angle");

	if (isnan(oo.duration)) {
		if (is_record(f->kind))
			oo.duration = f->t[f->n - 1] - r.t0;
		else if (m->B > 0)
			oo.duration = 10 * 8 * m->J / m->B; /* 10 settling times, eq 8 */
		else
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "no damping (B = 0), so no settling time: give a duration");
	}
	if (!(oo.duration > 0) || !isfinite(oo.duration))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "duration must be positive and finite (got %g s)", oo.duration);
	r.t_end = r.t0 + oo.duration;

	/* whisker(7), SIMULATION: max step <= 1/(20 max(fn, f_forcing)) */
	if (isnan(oo.max_step)) {
		double ff = fq.fn;
		if (f->kind == WHISKER_FORCE_SINE)
			ff = fmax(ff, f->f0);
		if (f->kind == WHISKER_FORCE_CHIRP)
			ff = fmax(ff, fmax(f->f0, f->f1));
		oo.max_step = 1 / (20 * ff);
	}
	if (!(oo.max_step >= 0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "max step must not be negative");
	r.wf = 2 * M_PI * f->f0;
	if (f->kind == WHISKER_FORCE_CHIRP)
		r.chirp_k = f->chirp_log ? log(f->f1 / f->f0) / oo.duration : (f->f1 - f->f0) / oo.duration;
	r.neq = oo.lift != 0 ? 3 : 2;
	r.kc = isfinite(oo.contact_stiffness) ? oo.contact_stiffness : 1e6 * m->K;
	if (oo.contact && !(r.kc > 0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "contact stiffness must be positive");
	{
		double zc = isfinite(oo.contact_damping) ? oo.contact_damping : 1;
		if (oo.contact && !(zc >= 0))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "contact damping ratio must not be negative");
		r.cc = 2 * zc * sqrt(r.kc * m->J);
	}

	/* output clock */
	memset(&oc, 0, sizeof oc);
	if (oo.every_step) {
		oc.mode = 2;
	} else if (isnan(oo.rate) && is_record(f->kind)) {
		oc.mode = 1;
		while (oc.i < f->n && f->t[oc.i] < r.t0)
			oc.i++;
		oc.n = oc.i;
		while (oc.n < f->n && f->t[oc.n] <= r.t_end)
			oc.n++;
		oc.nreg = oc.n;
		/* the last row is the state at the end of the run */
		if (oc.n == oc.i || f->t[oc.n - 1] < r.t_end - snap(&r, r.t_end))
			oc.n++;
	} else {
		double rate = oo.rate;
		if (isnan(rate)) {
			double fr = fq.has_fd ? fq.fd : fq.fn;
			if (f->kind == WHISKER_FORCE_SINE)
				fr = fmax(fr, f->f0);
			if (f->kind == WHISKER_FORCE_CHIRP)
				fr = fmax(fr, fmax(f->f0, f->f1));
			rate = 20 * fr;
		}
		if (!(rate > 0) || !isfinite(rate))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "output rate must be positive (got %g Hz)", rate);
		oc.dt = 1 / rate;
		oc.n = oc.nreg = (size_t)floor(oo.duration * rate + 1e-9) + 1;
		/* the last row is the state at the end of the run, also when
		 * the rate does not divide the duration */
		if ((double)(oc.nreg - 1) * oc.dt < oo.duration - 1e-9 * oc.dt)
			oc.n++;
	}

	y0[0] = oo.theta0;
	y0[1] = oo.omega0 + (f->kind == WHISKER_FORCE_IMPULSE ? f->P / m->J : 0);
	y0[2] = 0;
	atol = isfinite(oo.atol) ? oo.atol : 0.1 * oo.rtol * response_scale(&r, y0);
	stats->rtol = oo.rtol;
	stats->atol = atol;
	stats->t0 = r.t0;
	stats->t_end = r.t_end;
	if (plan) {
		*plan = oc.mode == 2 ? 0 : oc.n - oc.i;
		return WHISKER_OK;
	}
	if (oo.method == WHISKER_SIM_EXACT)
		return run_exact(&r, y0, &oc, sink, ctx, stats, err);
	return run_cvode(&r, y0, atol, &oc, sink, ctx, stats, err);
}

whisker_status whisker_simulate(const whisker_sim_model *m,
                                const whisker_forcing *f,
                                const whisker_sim_opts *o,
                                whisker_sim_sink sink, void *ctx,
                                whisker_sim_stats *stats,
                                whisker_error *err)
{
	return simulate(m, f, o, sink, ctx, stats, NULL, err);
}

whisker_status whisker_sim_plan(const whisker_sim_model *m,
                                const whisker_forcing *f,
                                const whisker_sim_opts *o, size_t *rows,
                                whisker_sim_stats *stats, whisker_error *err)
{
	return simulate(m, f, o, NULL, NULL, stats, rows, err);
}

/* ------------------------------------------------------------------ */
/* Closed forms (linear model, any damping ratio)                      */

/* E = e^(-sigma t) c(t), S = e^(-sigma t) s(t) with c = cos wd t,
 * s = sin(wd t)/wd (underdamped), cosh and sinh(wo t)/wo (overdamped),
 * 1 and t (critical).  They solve the free equation:
 * theta = theta0 E + (omega0 + sigma theta0) S. */
static void es(const whisker_sim_model *m, double t, double *E, double *S)
{
	double sg = m->B / (2 * m->J), D = (4 * m->K * m->J - m->B * m->B) / (4 * m->J * m->J);
	if (D > 0) {
		double wd = sqrt(D), e = exp(-sg * t);
		*E = e * cos(wd * t);
		*S = e * sin(wd * t) / wd;
	} else if (D < 0) {
		double wo = sqrt(-D), e = exp(-(sg - wo) * t), x = -expm1(-2 * wo * t);
		*E = e * (1 - 0.5 * x);         /* e^(-(s-wo)t) (1 + e^(-2wo t))/2 */
		*S = e * x / (2 * wo);
	} else {
		*E = exp(-sg * t);
		*S = t * *E;
	}
}

static void free_resp(const whisker_sim_model *m, double th0, double om0,
                      double t, double *th, double *om)
{
	double E, S, sg = m->B / (2 * m->J), wn2 = m->K / m->J;
	es(m, t, &E, &S);
	*th = th0 * E + (om0 + sg * th0) * S;
	*om = om0 * E - (wn2 * th0 + sg * om0) * S;
}

/* response from rest to a moment step M0 applied at tau = 0 */
static void step_resp(const whisker_sim_model *m, double M0, double tau,
                      double *th, double *om)
{
	double E, S, sg = m->B / (2 * m->J);
	if (tau <= 0) {
		*th = *om = 0;
		return;
	}
	es(m, tau, &E, &S);
	*th = M0 / m->K * (1 - E - sg * S);
	*om = M0 / m->J * S;
}

int whisker_sim_has_closed_form(const whisker_forcing *f)
{
	switch (f->kind) {
	case WHISKER_FORCE_NONE:
	case WHISKER_FORCE_IMPULSE:
	case WHISKER_FORCE_STEP:
	case WHISKER_FORCE_PULSE:
	case WHISKER_FORCE_SINE:
		return 1;
	default:
		return 0;
	}
}

whisker_status whisker_sim_closed_form(const whisker_sim_model *m,
                                       const whisker_forcing *f, double t0,
                                       double theta0, double omega0, double t,
                                       double *theta, double *omega,
                                       whisker_error *err)
{
	double om0 = omega0, th, om, a, b;
	whisker_status st;

	if ((st = check_model(m, err)) != WHISKER_OK)
		return st;
	if (!whisker_sim_has_closed_form(f))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "no closed form for this forcing (chirp and records have none)");
	if ((st = check_forcing(f, t0, err)) != WHISKER_OK)
		return st;
	if (f->kind == WHISKER_FORCE_IMPULSE)
		om0 += f->P / m->J; /* angular impulse (whisker(7), SIMULATION) */
	free_resp(m, theta0, om0, t - t0, &th, &om);
	if (f->kind == WHISKER_FORCE_STEP || f->kind == WHISKER_FORCE_PULSE) {
		double s = isfinite(f->start) ? f->start : t0, M0 = m->z_cp * f->F0;
		step_resp(m, M0, t - s, &a, &b);
		th += a;
		om += b;
		if (f->kind == WHISKER_FORCE_PULSE) {
			step_resp(m, M0, t - s - f->width, &a, &b);
			th -= a;
			om -= b;
		}
	} else if (f->kind == WHISKER_FORCE_SINE) {
		/* eq 3 corrected: steady theta_p = G M0 sin(w tau - psi), plus the
		 * free response that cancels theta_p and its rate at tau = 0 */
		double w = 2 * M_PI * f->f0, G, psi, M0 = m->z_cp * f->F0, tau = t - t0;
		whisker_response(m->K, m->B, m->J, w, &G, &psi);
		free_resp(m, G * M0 * sin(psi), -G * M0 * w * cos(psi), tau, &a, &b);
		th += G * M0 * sin(w * tau - psi) + a;
		om += G * M0 * w * cos(w * tau - psi) + b;
	}
	*theta = th;
	*omega = om;
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* Frequency response                                                  */

struct fourier {
	double w, t0, tm;  /* measure samples with t >= tm */
	double a, b;
	size_t n;
};

static whisker_status fourier_sink(void *ctx, const whisker_sim_sample *s,
                                   whisker_error *err)
{
	struct fourier *q = ctx;
	if (s->t >= q->tm - 1e-12 * q->tm) {
		double ph = q->w * (s->t - q->t0);
		q->a += s->theta * sin(ph);
		q->b += s->theta * cos(ph);
		q->n++;
	}
	return WHISKER_OK;
}

whisker_status whisker_sim_steady(const whisker_sim_model *m,
                                  const whisker_sim_opts *o, double F0,
                                  double f, whisker_freq_point *pt,
                                  whisker_error *err)
{
	whisker_status st = check_model(m, err);
	double w = 2 * M_PI * f;

	if (st != WHISKER_OK)
		return st;
	if (!(f > 0) || !isfinite(f))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "frequency must be positive (got %g Hz)", f);
	memset(pt, 0, sizeof *pt);
	pt->f = f;
	if (!whisker_sim_nonlinear(o)) {
		double G, psi;
		whisker_response(m->K, m->B, m->J, w, &G, &psi);
		pt->gain = G;
		pt->lag = psi;
		pt->theta_amp = G * fabs(m->z_cp * F0);
	} else {
		/* from rest: the transient decays at least as e^(-sigma t) (the
		 * optional physics only add dissipation); wait until it is below
		 * 1e-7 of the forced amplitude, then project over 10 periods
		 * sampled 64 times each (exact for harmonics below 32). */
		whisker_sim_opts so = *o;
		whisker_forcing fc;
		struct fourier q;
		double sg = m->B / (2 * m->J), T = 1 / f, settle;
		const int per = 10, spp = 64;
		if (!(sg > 0))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "a simulated steady state needs damping (B > 0)");
		settle = ceil(log(1e7) / sg / T) * T;
		whisker_forcing_init(&fc, WHISKER_FORCE_SINE);
		fc.F0 = F0;
		fc.f0 = f;
		so.t0 = 0;
		so.theta0 = so.omega0 = 0;
		so.every_step = 0;
		so.rate = spp * f;
		so.duration = settle + (per * spp - 1) * T / spp;
		if (so.method == WHISKER_SIM_EXACT)
			so.method = WHISKER_SIM_ADAMS;
		memset(&q, 0, sizeof q);
		q.w = w;
		q.tm = settle;
		if ((st = whisker_simulate(m, &fc, &so, fourier_sink, &q, NULL, err)) != WHISKER_OK)
			return st;
		if (q.n != (size_t)(per * spp))
			return whisker_fail(err, WHISKER_EINTERNAL, NULL, 0, NULL, "steady state: %zu samples measured, %d expected", q.n, per * spp);
		/* theta = a sin + b cos = amp sin(w t - psi) */
		double a = 2 * q.a / (double)q.n, b = 2 * q.b / (double)q.n;
		pt->theta_amp = hypot(a, b);
		pt->lag = atan2(-b, a);
		if (pt->lag < 0)
			pt->lag += 2 * M_PI;
		pt->gain = m->z_cp * F0 != 0 ? pt->theta_amp / fabs(m->z_cp * F0) : NAN;
		pt->simulated = 1;
	}
	pt->v_amp = fabs(m->C * m->ell) * pt->theta_amp;
	pt->gain_dc = pt->gain * m->K;
	return WHISKER_OK;
}

whisker_status whisker_sim_peak(const whisker_sim_model *m,
                                const whisker_sim_opts *o, double F0,
                                double f_lo, double f_hi,
                                whisker_freq_point *pt, double *peak_gain,
                                whisker_error *err)
{
	whisker_status st;
	double dc = 1 / m->K;

	if ((st = check_model(m, err)) != WHISKER_OK)
		return st;
	if (!(f_lo > 0) || !(f_hi > f_lo) || !isfinite(f_hi))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "frequency band must satisfy 0 < f_lo < f_hi");
	if (!whisker_sim_nonlinear(o)) {
		whisker_freqs fq;
		double f;
		whisker_frequencies(m->K, m->B, m->J, &fq);
		/* eq 4: |H| peaks at f_r; without one it falls from DC */
		f = fq.has_fr ? fq.fr : f_lo;
		if (f < f_lo)
			f = f_lo;
		if (f > f_hi)
			f = f_hi;
		st = whisker_sim_steady(m, o, F0, f, pt, err);
	} else {
		/* golden section in log f; the simulated amplitude is unimodal
		 * near a single resonance */
		const double g = 0.6180339887498949;
		double a = log(f_lo), b = log(f_hi), c = b - g * (b - a), d = a + g * (b - a);
		whisker_freq_point pc, pd;
		if ((st = whisker_sim_steady(m, o, F0, exp(c), &pc, err)) != WHISKER_OK ||
		    (st = whisker_sim_steady(m, o, F0, exp(d), &pd, err)) != WHISKER_OK)
			return st;
		while (b - a > 1e-6) {
			if (pc.theta_amp >= pd.theta_amp) {
				b = d; d = c; pd = pc;
				c = b - g * (b - a);
				if ((st = whisker_sim_steady(m, o, F0, exp(c), &pc, err)) != WHISKER_OK)
					return st;
			} else {
				a = c; c = d; pc = pd;
				d = a + g * (b - a);
				if ((st = whisker_sim_steady(m, o, F0, exp(d), &pd, err)) != WHISKER_OK)
					return st;
			}
		}
		*pt = pc.theta_amp >= pd.theta_amp ? pc : pd;
	}
	if (st == WHISKER_OK && peak_gain)
		*peak_gain = pt->gain / dc;
	return st;
}

/* ------------------------------------------------------------------ */
/* Output columns                                                      */

#define S(name, unit, help, field) WHISKER_COLUMN_NUM(name, unit, help, whisker_sim_sample, field)
static const whisker_column sample_cols[] = {
	S("t", "s", "time", t),
	S("F", "N", "applied force (the drag for a flow record)", F),
	S("M", "N m", "moment about the pivot, M = z_cp F (with the optional physics)", M),
	S("theta", "rad", "base rotation", theta),
	S("omega", "rad/s", "angular velocity", omega),
	S("v", "V", "sensor voltage C l theta", v),
	S("U", "m/s", "flow speed (flow records)", U),
	{ "contact", "1", "1 while pressing on the follicle wall (with contact)", WHISKER_COL_INT,
	  offsetof(whisker_sim_sample, contact), 0, NULL },
};
#undef S

#define P(name, unit, help, field) WHISKER_COLUMN_NUM(name, unit, help, whisker_freq_point, field)
static const whisker_column freq_cols[] = {
	P("f", "Hz", "forcing frequency", f),
	P("theta_amp", "rad", "steady amplitude of theta", theta_amp),
	P("v_amp", "V", "steady amplitude of v", v_amp),
	P("lag", "rad", "phase lag of theta behind the force", lag),
	P("gain", "rad/(N m)", "theta_amp per unit moment amplitude", gain),
	P("gain_dc", "1", "gain over the DC gain 1/K", gain_dc),
	{ "simulated", "1", "1: from a simulated steady state, 0: closed form (eq 3)", WHISKER_COL_INT,
	  offsetof(whisker_freq_point, simulated), 0, NULL },
};
#undef P

const whisker_column *whisker_sim_columns(size_t *n)
{
	*n = sizeof sample_cols / sizeof sample_cols[0];
	return sample_cols;
}

const whisker_column *whisker_freq_columns(size_t *n)
{
	*n = sizeof freq_cols / sizeof freq_cols[0];
	return freq_cols;
}
