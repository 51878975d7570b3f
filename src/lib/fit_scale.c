/* fit_scale.c - rotational stiffness from a scale (torque-angle) log
 * (whisker(7), SCALE FIT, eq 22; eq 5 for the implied n).
 * Ordinary least squares in closed form: T = K theta through the origin
 * and T = K theta + T0, pooled and per loading/unloading branch. */
#include "whisker.h"
#include "warnings_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* |T0| below this fraction of the full-scale torque is rounding */
#define SCALE_T0_ROUNDING 1e-9

void whisker_scale_defaults(whisker_scale_opts *o)
{
	memset(o, 0, sizeof *o);
	o->intercept = 1;
	o->k2ell2 = 0;
	o->E1 = o->D = o->h = NAN;
	o->t_signif = 3;
}

double whisker_scale_torque(whisker_scale_kind kind, double value, double arm)
{
	switch (kind) {
	case WHISKER_SCALE_LOAD: return value * WHISKER_G0 * arm;
	case WHISKER_SCALE_FORCE: return value * arm;
	case WHISKER_SCALE_TORQUE: return value;
	}
	return NAN;
}

/* Fit the samples with sel[i] == want (want 0: all). fs: full-scale torque. */
static void line_fit(const double *x, const double *y, const int *sel, int want,
                     size_t n, double fs, int intercept, whisker_line_fit *f)
{
	double sx = 0, sy = 0, sxx0 = 0, sxy0 = 0;
	size_t m = 0;

	memset(f, 0, sizeof *f);
	for (size_t i = 0; i < n; i++) {
		if (want && sel[i] != want)
			continue;
		sx += x[i]; sy += y[i]; sxx0 += x[i] * x[i]; sxy0 += x[i] * y[i];
		m++;
	}
	f->n = m;
	f->K0 = f->u_K0 = f->K = f->u_K = f->T0 = f->u_T0 = f->t_T0 = NAN;
	f->r2 = f->r2_0 = f->lin_pct = NAN;
	if (m < 2 || !(sxx0 > 0))
		return;
	double xm = sx / (double)m, ym = sy / (double)m, sxx = 0, sxy = 0, syy = 0;
	for (size_t i = 0; i < n; i++) {
		if (want && sel[i] != want)
			continue;
		sxx += (x[i] - xm) * (x[i] - xm);
		sxy += (x[i] - xm) * (y[i] - ym);
		syy += (y[i] - ym) * (y[i] - ym);
	}
	/* through the origin */
	f->K0 = sxy0 / sxx0;
	double ssr0 = 0, ssr = 0, rmax0 = 0, rmax = 0;
	if (m >= 3 && sxx > 0) {
		f->K = sxy / sxx;
		f->T0 = ym - f->K * xm;
	}
	for (size_t i = 0; i < n; i++) {
		if (want && sel[i] != want)
			continue;
		double r0 = y[i] - f->K0 * x[i];
		ssr0 += r0 * r0;
		rmax0 = fmax(rmax0, fabs(r0));
		if (isfinite(f->K)) {
			double r = y[i] - f->K * x[i] - f->T0;
			ssr += r * r;
			rmax = fmax(rmax, fabs(r));
		}
	}
	f->u_K0 = sqrt(ssr0 / (double)(m - 1) / sxx0);
	f->r2_0 = syy > 0 ? 1 - ssr0 / syy : NAN;
	if (isfinite(f->K)) {
		double s2 = ssr / (double)(m - 2);
		f->u_K = sqrt(s2 / sxx);
		f->u_T0 = sqrt(s2 * (1 / (double)m + xm * xm / sxx));
		f->t_T0 = f->u_T0 > 0 ? f->T0 / f->u_T0 : (f->T0 == 0 ? 0 : INFINITY);
		f->r2 = syy > 0 ? 1 - ssr / syy : NAN;
	}
	f->lin_pct = 100 * (intercept && isfinite(f->K) ? rmax : rmax0) / fs;
}

whisker_status whisker_fit_scale(const double *theta, const double *T,
                                 const int *phase, size_t n,
                                 const whisker_scale_opts *o_in,
                                 whisker_scale_fit *r, whisker_error *err)
{
	whisker_scale_opts od;
	const whisker_scale_opts *o = o_in;
	if (!o) {
		whisker_scale_defaults(&od);
		o = &od;
	}
	memset(r, 0, sizeof *r);
	/* 3 rows: 2 for the line T = K theta + T0 and one more for the
	 * residual variance behind u_K and the test of T0 (through the origin:
	 * 1 for K, 1 for u_K and 1 for the test that T0 is not needed) */
	if (n < 3)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "scale log has %zu row%s; at least 3 are needed "
		                    "(the line, its uncertainty and the test of the intercept)",
		                    n, n == 1 ? "" : "s");
	double fs = 0, amin = INFINITY, amax = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(theta[i]) || !isfinite(T[i]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "sample %zu is not finite", i + 1);
		fs = fmax(fs, fabs(T[i]));
		amin = fmin(amin, theta[i]);
		amax = fmax(amax, theta[i]);
	}
	if (!(amax > amin))
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "the angle does not vary: no stiffness can be fitted");
	if (!(fs > 0))
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "the torque is zero throughout: no stiffness can be fitted");
	int *sel = malloc(n * sizeof *sel);
	if (!sel)
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	if (phase) {
		memcpy(sel, phase, n * sizeof *sel);
	} else {
		/* loading: |theta| growing; unloading: shrinking (central
		 * differences; a plateau keeps the previous branch) */
		int prev = WHISKER_PHASE_LOAD;
		for (size_t i = 0; i < n; i++) {
			double a = fabs(theta[i + 1 < n ? i + 1 : i]) - fabs(theta[i ? i - 1 : i]);
			int ph = a > 0 ? WHISKER_PHASE_LOAD : a < 0 ? WHISKER_PHASE_UNLOAD : prev;
			sel[i] = prev = ph;
		}
	}
	line_fit(theta, T, sel, 0, n, fs, o->intercept, &r->pooled);
	line_fit(theta, T, sel, WHISKER_PHASE_LOAD, n, fs, o->intercept, &r->load);
	line_fit(theta, T, sel, WHISKER_PHASE_UNLOAD, n, fs, o->intercept, &r->unload);
	r->has_branches = r->load.n >= 3 && r->unload.n >= 3 &&
	                  isfinite(r->load.K) && isfinite(r->unload.K);
	const whisker_line_fit *p = &r->pooled;
	if (!isfinite(p->K)) {
		free(sel);
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "too few distinct angles to fit T = K theta + T0");
	}
	/* The intercept is significant when |T0/u_T0| > t_signif and T0 is
	 * above rounding (1e-9 of full scale: exact synthetic data give a t
	 * of rounding over rounding). */
	int t0_signif = isfinite(p->t_T0) && fabs(p->t_T0) > o->t_signif &&
	                fabs(p->T0) > SCALE_T0_ROUNDING * fs;
	if (!o->intercept && t0_signif) {
		free(sel);
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "T = K theta through the origin does not fit: the line with "
		                    "an intercept has T0 = %.4g N m, t = %.3g (|t| > %g); "
		                    "fit T = K theta + T0 instead", p->T0, p->t_T0, o->t_signif);
	}
	/* every column follows the model fitted: through the origin, T0 is
	 * 0 by construction and has no uncertainty or t statistic */
	r->K = o->intercept ? p->K : p->K0;
	r->u_K = o->intercept ? p->u_K : p->u_K0;
	r->T0 = o->intercept ? p->T0 : 0;
	r->u_T0 = o->intercept ? p->u_T0 : NAN;
	r->t_T0 = o->intercept ? p->t_T0 : NAN;
	r->r2 = o->intercept ? p->r2 : p->r2_0;
	r->K_load = o->intercept ? r->load.K : r->load.K0;
	r->u_K_load = o->intercept ? r->load.u_K : r->load.u_K0;
	r->K_unload = o->intercept ? r->unload.K : r->unload.K0;
	r->u_K_unload = o->intercept ? r->unload.u_K : r->unload.u_K0;
	r->lin_pct = p->lin_pct;
	r->fs_torque = fs;
	r->angle_min = amin;
	r->angle_max = amax;
	/* k1 = K - k2 l^2 (whisker(7), eq 1) */
	r->k1 = r->K - o->k2ell2;
	r->u_k1 = r->u_K;
	/* hysteresis: largest gap between the branch lines over the common
	 * angle range, % of full scale */
	r->hyst_pct = NAN;
	if (r->has_branches) {
		double lo = -INFINITY, hi = INFINITY;
		for (int b = 0; b < 2; b++) {
			double mn = INFINITY, mx = -INFINITY;
			for (size_t i = 0; i < n; i++)
				if (sel[i] == (b ? WHISKER_PHASE_UNLOAD : WHISKER_PHASE_LOAD)) {
					mn = fmin(mn, theta[i]);
					mx = fmax(mx, theta[i]);
				}
			lo = fmax(lo, mn);
			hi = fmin(hi, mx);
		}
		if (hi >= lo) {
			double dT0 = o->intercept ? r->unload.T0 - r->load.T0 : 0;
			double g1 = (r->K_unload - r->K_load) * lo + dT0;
			double g2 = (r->K_unload - r->K_load) * hi + dT0;
			r->hyst_pct = 100 * fmax(fabs(g1), fabs(g2)) / fs;
		}
	}
	free(sel);
	/* eq 5: n = k1 h/(E1 I) */
	r->n = r->u_n = NAN;
	if (isfinite(o->E1) && isfinite(o->D) && isfinite(o->h)) {
		r->n = whisker_implied_n(r->k1, o->E1, o->D, o->h);
		r->u_n = whisker_implied_n(r->u_k1, o->E1, o->D, o->h);
		whisker_warn_n_(&r->warn, "implied n", r->n);
	}
	#define SCALE_DOF_FEW 10 /* fewer degrees of freedom: W10 gives the t factor */
	/* W10: fit quality (whisker(7), WARNINGS) */
	char buf[300];
	size_t k = 0;
	buf[0] = '\0';
#define ADDW(...) do { int q_ = snprintf(buf + k, sizeof buf - k, __VA_ARGS__); if (q_ > 0 && (size_t)q_ < sizeof buf - k) k += (size_t)q_; } while (0)
	if (r->r2 < 0.99)
		ADDW("%sR^2 = %.4f < 0.99", k ? "; " : "", r->r2);
	if (r->hyst_pct > 5)
		ADDW("%shysteresis %.3g %% of full scale > 5 %%", k ? "; " : "", r->hyst_pct);
	if (o->intercept && t0_signif)
		ADDW("%ssignificant intercept T0 = %.4g N m (t = %.3g)", k ? "; " : "", r->T0, r->t_T0);
	/* u_K is a standard uncertainty with n - 2 (n - 1) degrees of
	 * freedom: +-1.96 u_K covered K in 73..89 % of logs of 3..8 points */
	{
		double dof = (double)r->pooled.n - (o->intercept ? 2 : 1);
		if (dof >= 1 && dof < SCALE_DOF_FEW)
			ADDW("%sonly %zu points (%g degrees of freedom): the 95 %% interval of K is +-%.3g u_K, not +-1.96 u_K",
			     k ? "; " : "", r->pooled.n, dof, whisker_t_quantile(0.95, dof));
	}
#undef ADDW
	if (k)
		whisker_warn(&r->warn, WHISKER_W10, 0, "%s: do not trust the fit", buf);
	/* W16: a stiffness no whisker sensor has is a slip of the load or arm unit */
	whisker_warn_fitted(&r->warn, WHISKER_FITTED_K, r->K);
	if (!(r->warn.mask & (1u << WHISKER_W16)) && isfinite(r->k1) && r->k1 > 0)
		whisker_warn_fitted(&r->warn, WHISKER_FITTED_K1, r->k1);
	if (!(r->K > 0))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "fitted stiffness K = %g N m/rad is not positive", r->K);
	return WHISKER_OK;
}
