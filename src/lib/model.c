/* model.c - the lumped model: inertia (whisker(7) eq 9), stiffness and
 * damping (eq 1, 5), frequencies (eq 4), response (eq 2, 3 corrected),
 * settling (eq 8), stiffness ratios (eq 7), speed range and VIV (eq 12, 13);
 * the checks of whisker(7), WARNINGS are warnings.c's. */
#include "whisker.h"
#include "warnings_internal.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#define below whisker_below_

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

/* ------------------------------------------------------------------ */
/* The membrane formulas (eq 5), one home each                         */

double whisker_disc_moment(double d)
{
	return M_PI * ipow(d, 4) / 64;
}

/* eq 5: k1 = n E1 I/h; a result out of the double range is refused by
 * the callers (whisker_lumped names the input) */
double whisker_eq5(double n, double material, double D, double h)
{
	return n * material * whisker_disc_moment(D) / h;
}

double whisker_eq5_material(double value, double n, double D, double h)
{
	return value * h / (n * whisker_disc_moment(D));
}

double whisker_eq5_thickness(double value, double n, double material, double D)
{
	return n * material * whisker_disc_moment(D) / value;
}

double whisker_implied_n(double value, double material, double D, double h)
{
	return value * h / (material * whisker_disc_moment(D));
}

/* ------------------------------------------------------------------ */

static double tip_delta(const whisker_geometry *g)
{
	return isfinite(g->d_tip) ? g->d_tip - g->d : 0.0;
}

/* wetted-length <= length is checked (whisker_design_check); fmin only
 * absorbs the 1e-9 slack of that check */
static double wet_length(const whisker_geometry *g)
{
	return isfinite(g->L_wet) ? fmin(g->L_wet, g->L) : g->L;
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

/* whisker(7), eq 9: rod over [-l, L] (uniform at d0 inside the capsule),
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

/* eq 5: k1 is used as given unless modulus, n or the membrane geometry
 * were set later (by a more specific source); likewise b1. */
static int membrane_from_eq5(const whisker_design *dsg, size_t given,
                             size_t material)
{
	unsigned char s = dsg->src[given];
	double v = whisker_param_value(dsg, given);

	if (!isfinite(v))
		return 1;
	return dsg->src[material] > s || dsg->src[WHISKER_P_BOUNDARY_CONSTANT] > s ||
	       dsg->src[WHISKER_P_MEMBRANE_DIAMETER] > s ||
	       dsg->src[WHISKER_P_MEMBRANE_THICKNESS] > s;
}

static whisker_status membrane(const whisker_design *dsg, double *k1,
                               double *b1, whisker_error *err)
{
	const whisker_membrane *m = &dsg->memb;
	double D = dsg->geom.D, h = dsg->geom.h;

	if (membrane_from_eq5(dsg, WHISKER_P_K1, WHISKER_P_MODULUS)) {
		if (!isfinite(m->E1))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "no membrane stiffness: give k1, or modulus with boundary-constant, or a preset");
		if (!isfinite(m->n))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "modulus needs boundary-constant (n of eq 5, e.g. from whisker-fit n); it has no default");
		*k1 = whisker_eq5(m->n, m->E1, D, h);
	} else {
		*k1 = m->k1;
	}
	if (membrane_from_eq5(dsg, WHISKER_P_B1, WHISKER_P_VISCOSITY)) {
		if (!isfinite(m->mu1))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "no membrane damping: give b1, or viscosity with boundary-constant, or a preset");
		if (!isfinite(m->n))
			return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
			                    "viscosity needs boundary-constant (n of eq 5); it has no default");
		*b1 = whisker_eq5(m->n, m->mu1, D, h);
	} else {
		*b1 = m->b1;
	}
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* Results out of range: a status naming the input                      */

/* The input that most likely pushed a result out of the double range:
 * of the parameters with a finite non-zero value, the one farthest, in
 * decades, from its default (or from 1 where there is none). */
static size_t culprit(const whisker_design *dsg)
{
	whisker_design def;
	size_t best = 0;
	double score = -1;

	whisker_design_defaults(&def);
	for (size_t id = 0; id < whisker_param_count(); id++) {
		double x = whisker_param_value(dsg, id), r = whisker_param_value(&def, id), s;
		if (!isfinite(x) || x == 0)
			continue;
		if (!isfinite(r) || r == 0)
			r = 1;
		s = fabs(log10(fabs(x)) - log10(fabs(r)));
		if (s > score) {
			score = s;
			best = id;
		}
	}
	return best;
}

static whisker_status out_of_range(const whisker_design *dsg, const char *what,
                                   whisker_error *err)
{
	const whisker_param_info *pi = whisker_param_get(culprit(dsg));
	char num[WHISKER_NUMBUF];
	int unit = strcmp(pi->si_unit, "1") != 0;

	whisker_format_double(whisker_param_value(dsg, (size_t)(pi - whisker_param_get(0))), 0, num);
	return whisker_fail_param(err, WHISKER_EUSAGE, pi->name,
	                          "%s%s%s is out of the model's range (%s is not finite)",
	                          num, unit ? " " : "", unit ? pi->si_unit : "", what);
}

/* eq 1 with the membrane values used (k1 and b1 as given or from eq 5) */
static whisker_status lumped(const whisker_design *dsg, int checked, double *k1, double *b1,
                             double *K, double *B, double *J, whisker_error *err)
{
	double ell = dsg->geom.ell;
	whisker_status st = checked ? WHISKER_OK : whisker_design_check(dsg, err);

	*k1 = *b1 = NAN;
	if (st == WHISKER_OK)
		st = membrane(dsg, k1, b1, err);
	if (st != WHISKER_OK)
		return st;
	/* eq 1: K = k1 + k2 l^2, B = b1 + b2 l^2 */
	*K = *k1 + dsg->sens.k2 * ell * ell;
	*B = *b1 + dsg->sens.b2 * ell * ell;
	*J = isfinite(dsg->J) ? dsg->J : whisker_inertia_geometry(dsg);
	if (!isfinite(*K))
		return out_of_range(dsg, isfinite(*k1) ? "K" : "k1", err);
	if (!isfinite(*B))
		return out_of_range(dsg, isfinite(*b1) ? "B" : "b1", err);
	if (!isfinite(*J) || !(*J > 0))
		return out_of_range(dsg, "J", err);
	if (!(*K > 0))
		return whisker_fail_param(err, WHISKER_EUSAGE, "k1", "the total stiffness K = k1 + k2 l^2 must be "
		                          "positive, got %g N m/rad with sensor-stiffness k2 = %g N/m",
		                          *K, dsg->sens.k2);
	return WHISKER_OK;
}

whisker_status whisker_lumped(const whisker_design *dsg, double *K, double *B,
                              double *J, whisker_error *err)
{
	double k1, b1;
	return lumped(dsg, 0, &k1, &b1, K, B, J, err);
}

/* eq 4, 10 and whisker(7) correction (c): wr < wd < wn; the peak exists only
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

/* eq 3 corrected (whisker(7), corrections (a), (b)): H = 1/(K - J w^2 + i B w)
 * per unit moment; the lag uses atan2 so it runs continuously 0..pi. */
void whisker_response(double K, double B, double J, double w, double *gain,
                      double *lag)
{
	double re = K - J * w * w, im = B * w;
	*gain = 1 / hypot(re, im);
	*lag = atan2(im, re);
}

/* eq 8 generalised (whisker(7)): t_s = ln(1/eps)/sigma; eps = e^-4 is eq 8. */
double whisker_settling_time(double B, double J, double eps)
{
	return B > 0 ? log(1 / eps) / (B / (2 * J)) : INFINITY;
}

/* whisker(7), eq 11: first clamped-free bending mode of the shaft in the
 * fluid, root diameter (a tapered shaft's); a conservative bound. */
double whisker_bending_frequency(const whisker_design *dsg)
{
	const whisker_geometry *g = &dsg->geom;
	double Iw = whisker_disc_moment(g->d);
	double added = dsg->fluid.medium == WHISKER_WATER ? dsg->fluid.Ca * dsg->fluid.rho : 0;
	double mlin = (g->rho_w + added) * M_PI * g->d * g->d / 4;
	return BETA1 * BETA1 / (2 * M_PI) * sqrt(g->E_w * Iw / (mlin * ipow(g->L, 4)));
}

static whisker_status predict(const whisker_design *dsg, whisker_prediction *p,
                              int text, int checked, whisker_error *err);

whisker_status whisker_predict(const whisker_design *dsg,
                               whisker_prediction *p, whisker_error *err)
{
	return predict(dsg, p, 1, 0, err);
}

whisker_status whisker_predict_codes(const whisker_design *dsg,
                                     whisker_prediction *p, whisker_error *err)
{
	return predict(dsg, p, 0, 0, err);
}

whisker_status whisker_predict_codes_checked(const whisker_design *dsg,
                                             whisker_prediction *p, whisker_error *err)
{
	return predict(dsg, p, 0, 1, err);
}

/* A prediction must not pass an overflow on as blanks or zeros: every
 * output that is defined for this design must be finite. */
static const char *not_finite(const whisker_design *dsg, const whisker_prediction *p)
{
#define NEED(cond, x) do { if ((cond) && !isfinite(p->x)) return #x; } while (0)
	NEED(1, wn); NEED(1, fn); NEED(1, zeta); NEED(1, sigma);
	NEED(p->has_fd, fd); NEED(p->has_fr, fr); NEED(p->has_fr && p->zeta > 0, peak_gain); /* undamped: unbounded */
	NEED(p->B > 0, ts); NEED(p->B > 0, ts_eps);
	NEED(1, J_geom); NEED(1, A); NEED(1, z_cp); NEED(1, kstar); NEED(1, f_bend);
	NEED(1, a); NEED(dsg->fluid.rho * dsg->fluid.cd > 0, umax);
	NEED(isfinite(dsg->sens.dv) && p->a > 0, umin);
	NEED(1, u_cf); NEED(1, u_il); NEED(1, B_f); NEED(1, self_weight);
	NEED(isfinite(dsg->memb.E1), kstar_paper);
	NEED(isfinite(dsg->memb.E1) || isfinite(dsg->memb.n), n);
	NEED(isfinite(dsg->memb.mu1) && isfinite(dsg->memb.E1), tau);
	NEED(isfinite(dsg->U), theta_dc); NEED(isfinite(dsg->U), v_dc);
	NEED(isfinite(dsg->freq), theta_ac); NEED(isfinite(dsg->freq), v_ac);
	NEED(isfinite(dsg->freq), phase);
#undef NEED
	return NULL;
}

static whisker_status predict(const whisker_design *dsg, whisker_prediction *p,
                              int text, int checked, whisker_error *err)
{
	const whisker_geometry *g = &dsg->geom;
	const whisker_fluid *fl = &dsg->fluid;
	const whisker_sensors *s = &dsg->sens;
	double I = whisker_disc_moment(g->D), Iw = whisker_disc_moment(g->d);
	double Md, ell = g->ell;
	whisker_freqs f;
	whisker_status st;
	const char *bad;

	/* the message texts (most of the struct) are written only when set */
	memset(p, 0, offsetof(whisker_prediction, warn));
	p->warn.mask = p->warn.severe = 0;
	p->warn.notext = !text;
	/* k1 and b1 are reported as used: as given, or from eq 5 */
	st = lumped(dsg, checked, &p->k1, &p->b1, &p->K, &p->B, &p->J, err);
	if (st != WHISKER_OK)
		return st;
	/* the n that made k1 (eq 5), or the one a given k1 implies with E1 (W07) */
	if (membrane_from_eq5(dsg, WHISKER_P_K1, WHISKER_P_MODULUS))
		p->n = dsg->memb.n;
	else if (isfinite(dsg->memb.E1))
		p->n = whisker_implied_n(p->k1, dsg->memb.E1, g->D, g->h);
	else
		p->n = dsg->memb.n;
	/* lumped() took J from the geometry unless J was given */
	p->J_geom = isfinite(dsg->J) ? whisker_inertia_geometry(dsg) : p->J;
	p->tau = isfinite(dsg->memb.mu1) && isfinite(dsg->memb.E1) ? dsg->memb.mu1 / dsg->memb.E1 : NAN;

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

	/* statics: M = 0.5 rho cd U|U| int d z dz (whisker(7), eq 1) */
	p->A = dz_moment(g, 0);
	Md = dz_moment(g, 1);
	p->z_cp = Md / p->A;
	p->a = s->C * ell * 0.5 * fl->rho * fl->cd * Md / p->K;   /* eq 2 */
	p->kstar = dsg->c_w * g->E_w * Iw / (g->L * p->K);        /* eq 7, physical */
	p->kstar_paper = isfinite(dsg->memb.E1)
		? g->E_w * Iw * g->h / (dsg->memb.E1 * I * g->L) : NAN; /* eq 7 as printed */
	p->f_bend = whisker_bending_frequency(dsg);

	/* eq 12: umax from theta_max (and v_sat), umin from dv */
	whisker_speed_limits(p->a, 0, 0.5 * fl->rho * fl->cd * Md, p->K, s->theta_max,
	                     s->v_sat, s->dv, &p->umin, &p->umax);
	p->u_cf = p->fn * g->d / fl->St;
	p->u_il = p->fn * g->d / (2 * fl->St);
	/* linearised in-line hydrodynamic damping, rho cd U int d z^2 dz */
	p->B_f = fl->rho * fl->cd * (isfinite(dsg->U) ? fabs(dsg->U) : dsg->U_lo) * dz_moment(g, 2);
	{
		/* whisker(7) eq 14, W15: (rho_w - rho) g pi/4 int d^2 z dz / K */
		double dl = tip_delta(g), d0 = g->d, L = g->L;
		double d2z = L * L * (d0 * d0 / 2 + 2 * d0 * dl / 3 + dl * dl / 4);
		p->self_weight = (g->rho_w - fl->rho) * WHISKER_G0 * M_PI / 4 * d2z / p->K;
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
	if ((bad = not_finite(dsg, p)))
		return out_of_range(dsg, bad, err);
	whisker_warn_prediction_(dsg, p);
	return WHISKER_OK;
}
