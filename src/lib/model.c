/* model.c - the lumped model: inertia (MODEL.md section 4), stiffness and
 * damping (eq 1, 5), frequencies (eq 4), response (eq 2, 3 corrected),
 * settling (eq 8), stiffness ratios (eq 7), speed range and VIV (section 6),
 * and the checks of section 7. */
#include "whisker.h"
#include "report_internal.h"

#include <math.h>
#include <pthread.h>
#include <stddef.h>
#include <string.h>

#define G0 9.80665

/* small integer powers without pow() (hot in sweeps) */
static double ipow(double x, int k)
{
	double r = 1;
	while (k-- > 0)
		r *= x;
	return r;
}
/* first root of cos(x) cosh(x) = -1 (clamped-free beam) */
#define BETA1 1.8751040687119611

/* MODEL.md section 0 item 4: thresholds are compared with a 1e-9 relative
 * tolerance, so 9.999999999999998 is not "below 10". */
static int below(double x, double thr) { return x < thr - 1e-9 * fabs(thr); }
static int above(double x, double thr) { return x > thr + 1e-9 * fabs(thr); }

static long pid(const char *name) { return whisker_param_lookup(name); }

static double tip_delta(const whisker_geometry *g)
{
	return isfinite(g->d_tip) ? g->d_tip - g->d : 0.0;
}

static double wet_length(const whisker_geometry *g)
{
	return (isfinite(g->L_wet) && g->L_wet < g->L) ? g->L_wet : g->L;
}

/* Moments of the diameter d(z) = d0 + D z/L over the wetted part [0, Lw]:
 * m_k = int_0^Lw d(z) z^k dz, q2 = int_0^Lw d(z)^2 z^2 dz. */
static double dz_moment(const whisker_geometry *g, int k)
{
	double d0 = g->d, dl = tip_delta(g), L = g->L, w = wet_length(g);
	return d0 * ipow(w, k + 1) / (k + 1) + dl / L * ipow(w, k + 2) / (k + 2);
}

static double d2z2(const whisker_geometry *g, double upto)
{
	double d0 = g->d, dl = tip_delta(g), L = g->L, w = upto;
	return d0 * d0 * ipow(w, 3) / 3 + d0 * dl / L * ipow(w, 4) / 2 +
	       dl * dl / (L * L) * ipow(w, 5) / 5;
}

/* MODEL.md section 4: rod over [-l, L] (uniform at d0 inside the capsule),
 * added mass over the wetted length only, plus J_extra. */
double whisker_inertia_geometry(const whisker_design *dsg)
{
	const whisker_geometry *g = &dsg->geom;
	double rod = dsg->geom.rho_w * M_PI / 4 *
	             (g->d * g->d * ipow(g->ell, 3) / 3 + d2z2(g, g->L));
	double added = 0;

	if (dsg->fluid.medium == WHISKER_WATER)
		added = dsg->fluid.Ca * dsg->fluid.rho * M_PI / 4 * d2z2(g, wet_length(g));
	return rod + added + dsg->J_extra;
}

/* Parameter ids, looked up once (the names are the vocabulary's). */
static struct {
	long k1, b1, modulus, viscosity, n, D, h, d;
} ids;

static void lookup_ids_once(void)
{
	ids.k1 = pid("k1");
	ids.b1 = pid("b1");
	ids.modulus = pid("modulus");
	ids.viscosity = pid("viscosity");
	ids.n = pid("boundary-constant");
	ids.D = pid("membrane-diameter");
	ids.h = pid("membrane-thickness");
	ids.d = pid("whisker-diameter");
}

static void lookup_ids(void)
{
	static pthread_once_t once = PTHREAD_ONCE_INIT;
	pthread_once(&once, lookup_ids_once);
}

/* eq 5 with I = pi D^4/64; k1 is used as given unless modulus, n or the
 * membrane geometry were set later (by a more specific source). */
static int membrane_from_eq5(const whisker_design *dsg, long given,
                             long material)
{
	unsigned char s = dsg->src[given];
	double v = whisker_param_value(dsg, (size_t)given);

	if (!isfinite(v))
		return 1;
	return dsg->src[material] > s || dsg->src[ids.n] > s ||
	       dsg->src[ids.D] > s || dsg->src[ids.h] > s;
}

static whisker_status membrane(const whisker_design *dsg, double *k1,
                               double *b1, whisker_error *err)
{
	const whisker_membrane *m = &dsg->memb;
	double I = M_PI * ipow(dsg->geom.D, 4) / 64, h = dsg->geom.h;

	lookup_ids();
	if (membrane_from_eq5(dsg, ids.k1, ids.modulus)) {
		if (!isfinite(m->E1))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "no membrane stiffness: give --k1, or --modulus with --boundary-constant, or a --preset");
		if (!isfinite(m->n))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "--modulus needs --boundary-constant (n of eq 5, e.g. from whisker-fit n); it has no default");
		if (!(h > 0) || !(dsg->geom.D > 0))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "membrane-diameter and membrane-thickness must be positive");
		*k1 = m->n * m->E1 * I / h;
	} else {
		*k1 = m->k1;
	}
	if (membrane_from_eq5(dsg, ids.b1, ids.viscosity)) {
		if (!isfinite(m->mu1))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "no membrane damping: give --b1, or --viscosity with --boundary-constant, or a --preset");
		if (!isfinite(m->n))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "--viscosity needs --boundary-constant (n of eq 5); it has no default");
		*b1 = m->n * m->mu1 * I / h;
	} else {
		*b1 = m->b1;
	}
	return WHISKER_OK;
}

static whisker_status check_inputs(const whisker_design *dsg, whisker_error *err)
{
#define NEED(cond, name, what) \
	if (!(cond)) \
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "%s must %s", name, what)
#define POS(v, name) NEED((v) > 0 && isfinite(v), name, "be positive and finite")
#define NONNEG(v, name) NEED(!((v) < 0) && !isinf(v), name, "not be negative")
	const whisker_geometry *g = &dsg->geom;
	POS(g->L, "length");
	POS(g->d, "whisker-diameter");
	POS(g->rho_w, "whisker-density");
	POS(g->E_w, "whisker-modulus");
	POS(dsg->fluid.rho, "fluid-density");
	POS(dsg->fluid.nu, "kinematic-viscosity");
	POS(dsg->fluid.St, "strouhal");
	POS(dsg->c_w, "shaft-coefficient");
	POS(dsg->settle, "settling-fraction");
	POS(dsg->sens.theta_max, "max-angle");
	POS(dsg->sens.C, "calibration");
	NONNEG(g->ell, "follicle-length");
	NONNEG(dsg->fluid.Ca, "added-mass");
	NONNEG(dsg->fluid.cd, "drag-coefficient");
	NONNEG(dsg->sens.k2, "sensor-stiffness");
	NONNEG(dsg->sens.b2, "sensor-damping");
	NONNEG(dsg->J_extra, "inertia-extra");
	NONNEG(dsg->memb.k1, "k1");
	NONNEG(dsg->memb.b1, "b1");
	NONNEG(dsg->memb.E1, "modulus");
	NONNEG(dsg->memb.mu1, "viscosity");
	NONNEG(dsg->U_lo, "speed-min");
	NONNEG(dsg->U_hi, "speed-max");
	NONNEG(dsg->F0, "force-amplitude");
	NEED(dsg->settle < 1, "settling-fraction", "lie between 0 and 1");
	NEED(!(g->d_tip < 0), "tip-diameter", "not be negative");
	NEED(isnan(g->L_wet) || g->L_wet > 0, "wetted-length", "be positive");
	NEED(isnan(dsg->J) || dsg->J > 0, "inertia", "be positive");
	NEED(isnan(dsg->freq) || dsg->freq > 0, "frequency", "be positive");
	NEED(isnan(dsg->sens.dv) || dsg->sens.dv > 0, "resolution", "be positive");
	NEED(isnan(dsg->sens.v_sat) || dsg->sens.v_sat > 0, "saturation-voltage", "be positive");
	NEED(isnan(dsg->U) || isfinite(dsg->U), "speed", "be finite");
	NEED(!(dsg->U_lo > dsg->U_hi), "speed-min", "not be above speed-max");
#undef NEED
#undef POS
#undef NONNEG
	return WHISKER_OK;
}

whisker_status whisker_lumped(const whisker_design *dsg, double *K, double *B,
                              double *J, whisker_error *err)
{
	double k1 = NAN, b1 = NAN, ell = dsg->geom.ell;
	whisker_status st = check_inputs(dsg, err);

	if (st == WHISKER_OK)
		st = membrane(dsg, &k1, &b1, err);
	if (st != WHISKER_OK)
		return st;
	/* eq 1: K = k1 + k2 l^2, B = b1 + b2 l^2 */
	*K = k1 + dsg->sens.k2 * ell * ell;
	*B = b1 + dsg->sens.b2 * ell * ell;
	*J = isfinite(dsg->J) ? dsg->J : whisker_inertia_geometry(dsg);
	if (!(*K > 0))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL, "total stiffness K must be positive");
	return WHISKER_OK;
}

/* eq 4 and MODEL.md section 2 check (c): wr < wd < wn; the peak exists only
 * for zeta < 1/sqrt 2, the ring-down frequency only for zeta < 1. */
void whisker_frequencies(double K, double B, double J, whisker_freqs *f)
{
	f->wn = sqrt(K / J);
	f->zeta = B / (2 * sqrt(K * J));
	f->sigma = B / (2 * J);
	f->fn = f->wn / (2 * M_PI);
	f->has_fd = below(f->zeta, 1.0);
	f->has_fr = below(f->zeta, M_SQRT1_2);
	f->fd = f->has_fd ? f->fn * sqrt(1 - f->zeta * f->zeta) : NAN;
	f->fr = f->has_fr ? f->fn * sqrt(1 - 2 * f->zeta * f->zeta) : NAN;
}

/* eq 3 corrected (MODEL.md section 2 checks a, b): H = 1/(K - J w^2 + i B w)
 * per unit moment; the lag uses atan2 so it runs continuously 0..pi. */
void whisker_response(double K, double B, double J, double w, double *gain,
                      double *lag)
{
	double re = K - J * w * w, im = B * w;
	*gain = 1 / hypot(re, im);
	*lag = atan2(im, re);
}

/* eq 8 generalised (check d): t_s = ln(1/eps)/sigma; eps = e^-4 is eq 8. */
double whisker_settling_time(double B, double J, double eps)
{
	return B > 0 ? log(1 / eps) / (B / (2 * J)) : INFINITY;
}

/* MODEL.md eq 7 check: first clamped-free bending mode of the shaft in the
 * fluid, root diameter (section 0 item 10); a conservative bound (item 11). */
double whisker_bending_frequency(const whisker_design *dsg)
{
	const whisker_geometry *g = &dsg->geom;
	double Iw = M_PI * ipow(g->d, 4) / 64;
	double added = dsg->fluid.medium == WHISKER_WATER ? dsg->fluid.Ca * dsg->fluid.rho : 0;
	double mlin = (g->rho_w + added) * M_PI * g->d * g->d / 4;
	return BETA1 * BETA1 / (2 * M_PI) * sqrt(g->E_w * Iw / (mlin * ipow(g->L, 4)));
}

static void checks(const whisker_design *dsg, whisker_prediction *p);

static whisker_status predict(const whisker_design *dsg, whisker_prediction *p,
                              int text, whisker_error *err);

whisker_status whisker_predict(const whisker_design *dsg,
                               whisker_prediction *p, whisker_error *err)
{
	return predict(dsg, p, 1, err);
}

whisker_status whisker_predict_codes(const whisker_design *dsg,
                                     whisker_prediction *p, whisker_error *err)
{
	return predict(dsg, p, 0, err);
}

static whisker_status predict(const whisker_design *dsg, whisker_prediction *p,
                              int text, whisker_error *err)
{
	const whisker_geometry *g = &dsg->geom;
	const whisker_fluid *fl = &dsg->fluid;
	const whisker_sensors *s = &dsg->sens;
	double I = M_PI * ipow(g->D, 4) / 64, Iw = M_PI * ipow(g->d, 4) / 64;
	double Md, ell = g->ell;
	whisker_freqs f;
	whisker_status st;

	/* the message texts (most of the struct) are written only when set */
	memset(p, 0, offsetof(whisker_prediction, warn));
	p->warn.mask = p->warn.severe = 0;
	p->warn.notext = !text;
	st = whisker_lumped(dsg, &p->K, &p->B, &p->J, err);
	if (st != WHISKER_OK)
		return st;
	p->k1 = p->K - s->k2 * ell * ell;
	p->b1 = p->B - s->b2 * ell * ell;
	/* the n that made k1 (eq 5), or the one a given k1 implies with E1 (W07) */
	if (membrane_from_eq5(dsg, ids.k1, ids.modulus))
		p->n = dsg->memb.n;
	else if (isfinite(dsg->memb.E1) && dsg->memb.E1 > 0 && g->h > 0 && g->D > 0)
		p->n = p->k1 * g->h / (dsg->memb.E1 * I);
	else
		p->n = dsg->memb.n;
	p->J_geom = whisker_inertia_geometry(dsg);
	p->tau = (isfinite(dsg->memb.mu1) && dsg->memb.E1 > 0) ? dsg->memb.mu1 / dsg->memb.E1 : NAN;

	whisker_frequencies(p->K, p->B, p->J, &f);
	p->wn = f.wn;
	p->fn = f.fn;
	p->zeta = f.zeta;
	p->sigma = f.sigma;
	p->fd = f.fd;
	p->fr = f.fr;
	p->has_fd = f.has_fd;
	p->has_fr = f.has_fr;
	p->ts = p->B > 0 ? 8 * p->J / p->B : NAN;   /* eq 8 as printed */
	p->ts_eps = p->B > 0 ? whisker_settling_time(p->B, p->J, dsg->settle) : NAN;
	p->peak_gain = f.has_fr ? 1 / (2 * f.zeta * sqrt(1 - f.zeta * f.zeta)) : NAN;

	/* statics: M = 0.5 rho cd U|U| int d z dz (section 0 item 10) */
	p->A = dz_moment(g, 0);
	Md = dz_moment(g, 1);
	p->z_cp = Md / p->A;
	p->a = s->C * ell * 0.5 * fl->rho * fl->cd * Md / p->K;   /* eq 2 */
	p->kstar = dsg->c_w * g->E_w * Iw / (g->L * p->K);        /* eq 7, physical */
	p->kstar_paper = (isfinite(dsg->memb.E1) && dsg->memb.E1 > 0)
		? g->E_w * Iw * g->h / (dsg->memb.E1 * I * g->L) : NAN; /* eq 7 as printed */
	p->f_bend = whisker_bending_frequency(dsg);

	/* section 6: umax from theta_max (and v_sat), umin from dv */
	p->umax = (fl->rho * fl->cd > 0) ? sqrt(s->theta_max * p->K / (0.5 * fl->rho * fl->cd * Md)) : NAN;
	if (isfinite(s->v_sat) && p->a > 0)
		p->umax = fmin(p->umax, sqrt(s->v_sat / p->a));
	p->umin = (isfinite(s->dv) && p->a > 0) ? sqrt(s->dv / p->a) : NAN;
	p->u_cf = p->fn * g->d / fl->St;
	p->u_il = p->fn * g->d / (2 * fl->St);
	/* linearised in-line hydrodynamic damping, rho cd U int d z^2 dz */
	p->B_f = fl->rho * fl->cd * (isfinite(dsg->U) ? fabs(dsg->U) : dsg->U_lo) * dz_moment(g, 2);
	{
		double dl = tip_delta(g), d0 = g->d, L = g->L;
		double d2z = L * L * (d0 * d0 / 2 + 2 * d0 * dl / 3 + dl * dl / 4);
		p->self_weight = (g->rho_w - fl->rho) * G0 * M_PI / 4 * d2z / p->K;
	}

	p->theta_dc = p->v_dc = NAN;
	if (isfinite(dsg->U)) {
		p->theta_dc = 0.5 * fl->rho * fl->cd * dsg->U * fabs(dsg->U) * Md / p->K;
		p->v_dc = s->C * ell * p->theta_dc;
	}
	p->theta_ac = p->v_ac = p->phase = NAN;
	if (isfinite(dsg->freq)) {
		double gain, lag;
		whisker_response(p->K, p->B, p->J, 2 * M_PI * dsg->freq, &gain, &lag);
		p->theta_ac = dsg->F0 * p->z_cp * gain;
		p->v_ac = s->C * ell * p->theta_ac;
		p->phase = lag;
	}
	checks(dsg, p);
	return WHISKER_OK;
}

/* MODEL.md section 7 (with section 0 items 11-13). */
static void checks(const whisker_design *dsg, whisker_prediction *p)
{
	const whisker_geometry *g = &dsg->geom;
	const whisker_fluid *fl = &dsg->fluid;
	whisker_warnings *w = &p->warn;
	double fb = p->f_bend;

	if (below(p->kstar, 10))
		whisker_warn(w, WHISKER_W01, !above(p->kstar, 1),
		             "k* = %.3g %s: rigid-shaft assumption %s (c_w = %g, n = %.4g)",
		             p->kstar, above(p->kstar, 1) ? "< 10" : "<= 1",
		             above(p->kstar, 1) ? "doubtful" : "invalid", dsg->c_w, p->n);
	if (above(p->fn, fb / 3))
		whisker_warn(w, WHISKER_W02, !below(p->fn, fb),
		             "fn = %.4g Hz %s: the lumped mode is not separated from shaft bending (f_b1 = %.4g Hz, clamped-free bound)",
		             p->fn, below(p->fn, fb) ? "> f_b1/3" : ">= f_b1", fb);
	if (!below(p->zeta, 1))
		whisker_warn(w, WHISKER_W03, 0, "zeta = %.4g >= 1: overdamped, no resonance peak and no ring-down frequency; eq 8 and the log decrement do not apply", p->zeta);
	else if (!below(p->zeta, M_SQRT1_2))
		whisker_warn_w03_nopeak(w, p->zeta);
	else if (below(p->zeta, 1e-3))
		whisker_warn_w03_slow(w, p->zeta, p->ts);
	if (isfinite(p->theta_dc)) {
		double th = fabs(p->theta_dc);
		if (above(th, dsg->sens.theta_max))
			whisker_warn(w, WHISKER_W04, 1, "theta = %.4g rad at U = %g m/s exceeds max-angle %.4g rad (saturation)", th, dsg->U, dsg->sens.theta_max);
		else if (above(th, 0.27))
			whisker_warn(w, WHISKER_W04, 0, "theta = %.4g rad at U = %g m/s beyond the tested linear range 0.27 rad (geometric error ~theta^2 = %.2g %%, MODEL.md section 0 item 12)", th, dsg->U, 100 * th * th);
	}
	if (isfinite(dsg->U)) {
		double u = fabs(dsg->U), re = u * g->d / fl->nu;
		if (below(u, dsg->U_lo) || above(u, dsg->U_hi))
			whisker_warn(w, WHISKER_W05, 0, "U = %g m/s outside the operating range %g-%g m/s: extrapolation", dsg->U, dsg->U_lo, dsg->U_hi);
		else if (re <= 1 || re >= 2e5)
			whisker_warn(w, WHISKER_W05, 0, "Re = %.4g outside the cd-model range 1-2e5", re);
		/* section 6: reduced velocity bands, for fn and for f_b1 */
		{
			double fs[2] = { p->fn, fb };
			const char *nm[2] = { "fn", "f_b1" };
			for (int i = 0; i < 2; i++) {
				double ur = u / (fs[i] * g->d);
				if (!below(ur, 4) && !above(ur, 12)) {
					whisker_warn(w, WHISKER_W06, 0, "U_r = U/(%s d) = %.3g in the cross-flow lock-in band 4-12 (%s = %.4g Hz)", nm[i], ur, nm[i], fs[i]);
					break;
				}
				if (!below(ur, 1.5) && !above(ur, 4)) {
					whisker_warn(w, WHISKER_W06, 0, "U_r = U/(%s d) = %.3g in the in-line lock-in band 1.5-4 (%s = %.4g Hz)", nm[i], ur, nm[i], fs[i]);
					break;
				}
			}
		}
	}
	if (isfinite(p->n) && (below(p->n, 0.1) || above(p->n, 10)))
		whisker_warn(w, WHISKER_W07, 0, "implied n = %.4g outside [0.1, 10]: check units (Table I has a 10^3 ambiguity)", p->n);
	if (isfinite(p->tau) && p->tau > 0 && p->k1 > 0) {
		double r = p->b1 / p->k1, dev = (r - p->tau) / p->tau;
		if (above(fabs(dev), 0.2))
			whisker_warn(w, WHISKER_W08, 0, "b1/k1 = %.4g s differs from mu1/E1 = %.4g s by %+.0f %%: inconsistent data or transposed values", r, p->tau, 100 * dev);
	}
	{
		double kl2 = dsg->sens.k2 * g->ell * g->ell;
		if (above(kl2, 0.1 * p->k1))
			whisker_warn(w, WHISKER_W09, 0, "k2 l^2 = %.4g N m/rad > 0.1 k1: sensor stiffness not negligible (eqs 6, 7 neglect it)", kl2);
	}
	{
		double fa = isfinite(dsg->freq) ? dsg->freq : (p->has_fr ? p->fr : p->fn);
		if (above(fa, 0.3 * fb))
			whisker_warn(w, WHISKER_W11, 0, "%s = %.4g Hz > 0.3 f_b1: higher shaft modes, AC predictions invalid above %.3g Hz",
			             isfinite(dsg->freq) ? "forcing" : (p->has_fr ? "fr" : "fn"), fa, 0.3 * fb);
	}
	if (!isfinite(dsg->J) && dsg->src[ids.d] < WHISKER_SRC_USER)
		whisker_warn(w, WHISKER_W12, 0, "J = %.4g kg m^2 from the default shaft geometry (d = %.4g mm): B, K_dyn and every frequency are only as good as J",
		             p->J, 1e3 * g->d);
	if (above(p->B_f, 0.2 * p->B))
		whisker_warn(w, WHISKER_W14, 0, "hydrodynamic damping B_f = %.3g N m s/rad is %.3g B at U = %g m/s: the resonance is overstated",
		             p->B_f, p->B > 0 ? p->B_f / p->B : INFINITY, isfinite(dsg->U) ? fabs(dsg->U) : dsg->U_lo);
	if (above(fabs(p->self_weight), 0.1 * dsg->sens.theta_max))
		whisker_warn(w, WHISKER_W15, 0, "self-weight offset %.3g rad > 0.1 max-angle: orientation matters", p->self_weight);
}
