/* calib.c - flex-sensor and tow-tank calibration (whisker(7), eq 2, 12, 21
 * and CALIBRATION): the bench line v = v0 + C l theta,
 * the tow curve v = v0 + a U|U| by (weighted) least squares, the split of a
 * raw tow record into steady runs, the inverse voltage -> theta, U with an
 * inverse-prediction uncertainty, a Butterworth low-pass, the datasheet
 * figures (ANSI/ISA-S37.1 terms) and the calibration record. */
#include "whisker.h"

#include <complex.h>
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* ------------------------------------------------------------------ */
/* Student t quantile (regularised incomplete beta, Lentz's method)     */
/* ------------------------------------------------------------------ */

static double betacf(double a, double b, double x)
{
	const double tiny = 1e-300;
	double qab = a + b, qap = a + 1, qam = a - 1, c = 1, d = 1 - qab * x / qap, h;

	if (fabs(d) < tiny)
		d = tiny;
	d = 1 / d;
	h = d;
	for (int m = 1; m <= 10000; m++) {
		double m2 = 2.0 * m, aa = m * (b - m) * x / ((qam + m2) * (a + m2)), del;
		d = 1 + aa * d;
		d = fabs(d) < tiny ? 1 / tiny : 1 / d;
		c = 1 + aa / c;
		if (fabs(c) < tiny)
			c = tiny;
		h *= d * c;
		aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
		d = 1 + aa * d;
		d = fabs(d) < tiny ? 1 / tiny : 1 / d;
		c = 1 + aa / c;
		if (fabs(c) < tiny)
			c = tiny;
		del = d * c;
		h *= del;
		if (fabs(del - 1) < 1e-16)
			break;
	}
	return h;
}

/* I_x(a, b) */
static double incbeta(double a, double b, double x)
{
	if (x <= 0)
		return 0;
	if (x >= 1)
		return 1;
	double bt = exp(lgamma(a + b) - lgamma(a) - lgamma(b) + a * log(x) + b * log1p(-x));
	if (x < (a + 1) / (a + b + 2))
		return bt * betacf(a, b, x) / a;
	return 1 - bt * betacf(b, a, 1 - x) / b;
}

/* P(|T| <= k) */
static double t_central(double k, double dof)
{
	if (isinf(dof) || dof > 1e7)
		return erf(k / M_SQRT2);
	return 1 - incbeta(dof / 2, 0.5, dof / (dof + k * k));
}

double whisker_t_quantile(double p, double dof)
{
	double lo = 0, hi = 1;

	if (!(p > 0 && p < 1) || !(dof > 0))
		return NAN;
	while (t_central(hi, dof) < p) {
		lo = hi;
		hi *= 2;
		if (hi > 1e12)
			return NAN;
	}
	for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
		double mid = 0.5 * (lo + hi);
		if (t_central(mid, dof) < p)
			lo = mid;
		else
			hi = mid;
	}
	return 0.5 * (lo + hi);
}

/* ------------------------------------------------------------------ */
/* Speed limits (whisker(7), eq 12), the one home                     */
/* ------------------------------------------------------------------ */

double whisker_sensitivity(double a, double U)
{
	return 2 * a * fabs(U); /* d(a U|U|)/dU */
}

void whisker_speed_limits(double a, double v0, double load, double stiff,
                          double theta_max, double v_sat, double dv,
                          double *umin, double *umax)
{
	double lo = NAN, hi = NAN;

	/* U_max: theta = load U^2/stiff reaches theta_max ... */
	if (load > 0 && isfinite(load) && stiff > 0 && isfinite(stiff) &&
	    theta_max > 0 && isfinite(theta_max))
		hi = sqrt(theta_max * stiff / load);
	if (isfinite(a) && a != 0) {
		/* U_min = sqrt(dv/a): the signal a U^2 equals the resolution */
		if (isfinite(dv) && dv > 0)
			lo = sqrt(dv / fabs(a));
		/* ... or v = v0 + a U^2 reaches the saturation voltage */
		if (isfinite(v_sat)) {
			double x = (v_sat - (isfinite(v0) ? v0 : 0)) / a;
			double uv = x > 0 ? sqrt(x) : 0;
			hi = isfinite(hi) ? fmin(hi, uv) : uv;
		}
	}
	if (umin)
		*umin = lo;
	if (umax)
		*umax = hi;
}

/* ------------------------------------------------------------------ */
/* Weighted straight line y = c + m x (centred sums)                    */
/* ------------------------------------------------------------------ */

typedef struct {
	double m, c;             /* slope, intercept                    */
	double vm, vc, cmc;      /* unscaled covariance (X'WX)^-1       */
	double ssr, sst, xm, sxx;
	size_t n;
	int ok;
} fitline;

/* w NULL: unit weights; sel NULL or sel[i] == want selects sample i */
static void line_fit(const double *x, const double *y, const double *w,
                     const long *sel, long want, size_t n, fitline *L)
{
	double sw = 0, swx = 0, swy = 0;

	memset(L, 0, sizeof *L);
	for (size_t i = 0; i < n; i++) {
		if (sel && sel[i] != want)
			continue;
		double wi = w ? w[i] : 1;
		sw += wi; swx += wi * x[i]; swy += wi * y[i];
		L->n++;
	}
	if (L->n < 2 || !(sw > 0))
		return;
	double xm = swx / sw, ym = swy / sw, sxx = 0, sxy = 0;
	for (size_t i = 0; i < n; i++) {
		if (sel && sel[i] != want)
			continue;
		double wi = w ? w[i] : 1;
		sxx += wi * (x[i] - xm) * (x[i] - xm);
		sxy += wi * (x[i] - xm) * (y[i] - ym);
		L->sst += wi * (y[i] - ym) * (y[i] - ym);
	}
	if (!(sxx > 0))
		return;
	L->m = sxy / sxx;
	L->c = ym - L->m * xm;
	L->vm = 1 / sxx;
	L->vc = 1 / sw + xm * xm / sxx;
	L->cmc = -xm / sxx;
	L->xm = xm;
	L->sxx = sxx;
	for (size_t i = 0; i < n; i++) {
		if (sel && sel[i] != want)
			continue;
		double r = y[i] - L->c - L->m * x[i];
		L->ssr += (w ? w[i] : 1) * r * r;
	}
	L->ok = 1;
}

/* ------------------------------------------------------------------ */
/* Bench: v = v0 + C l theta (whisker(7), CALIBRATION)                */
/* ------------------------------------------------------------------ */

void whisker_bench_defaults(whisker_bench_opts *o)
{
	o->ell = NAN;
	o->min_points = 5;
	o->min_t = 3;
}

typedef struct { long id; size_t i; } idpair;

static int idpair_cmp(const void *pa, const void *pb)
{
	const idpair *a = pa, *b = pb;
	if (a->id != b->id)
		return a->id < b->id ? -1 : 1;
	return a->i < b->i ? -1 : a->i > b->i;
}

/* map arbitrary ids to 0..k-1 in order of first appearance; returns k,
 * or (size_t)-1 without memory */
static size_t dense_ids(const long *ids, size_t n, long *out)
{
	idpair *p = malloc((n ? n : 1) * sizeof *p);
	size_t *first = malloc((n ? n : 1) * sizeof *first);
	size_t k = 0;

	if (!p || !first) {
		free(p);
		free(first);
		return (size_t)-1;
	}
	for (size_t i = 0; i < n; i++)
		p[i] = (idpair){ ids[i], i };
	qsort(p, n, sizeof *p, idpair_cmp);
	/* group number by sorted order, then renumber by first appearance */
	for (size_t j = 0; j < n; j++) {
		if (j == 0 || p[j].id != p[j - 1].id)
			first[k++] = p[j].i;
		out[p[j].i] = (long)(k - 1);
	}
	/* rank groups by their first index */
	{
		idpair *q = malloc((k ? k : 1) * sizeof *q);
		long *rank = malloc((k ? k : 1) * sizeof *rank);
		if (!q || !rank) {
			free(q); free(rank); free(p); free(first);
			return (size_t)-1;
		}
		for (size_t g = 0; g < k; g++)
			q[g] = (idpair){ (long)first[g], g };
		qsort(q, k, sizeof *q, idpair_cmp);
		for (size_t r = 0; r < k; r++)
			rank[q[r].i] = (long)r;
		for (size_t i = 0; i < n; i++)
			out[i] = rank[out[i]];
		free(q);
		free(rank);
	}
	free(p);
	free(first);
	return k;
}

whisker_status whisker_phase_cell(const char *f, double *v, whisker_error *err)
{
	if (!strcasecmp(f, "load") || !strcasecmp(f, "loading"))
		*v = WHISKER_PHASE_LOAD;
	else if (!strcasecmp(f, "unload") || !strcasecmp(f, "unloading"))
		*v = WHISKER_PHASE_UNLOAD;
	else
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "expected load or unload: \"%s\"", f);
	return WHISKER_OK;
}

typedef struct { const char *s; size_t i; } strpair;

static int strpair_cmp(const void *pa, const void *pb)
{
	const strpair *a = pa, *b = pb;
	int c = strcmp(a->s ? a->s : "", b->s ? b->s : "");
	return c ? c : (a->i < b->i ? -1 : a->i > b->i);
}

size_t whisker_calib_text_ids(const char *const *text, size_t n, long *ids)
{
	strpair *p = malloc((n ? n : 1) * sizeof *p);
	long *num = malloc((n ? n : 1) * sizeof *num);
	size_t k = 0;

	if (!p || !num) {
		free(p);
		free(num);
		return (size_t)-1;
	}
	for (size_t i = 0; i < n; i++)
		p[i] = (strpair){ text[i], i };
	qsort(p, n, sizeof *p, strpair_cmp);
	for (size_t j = 0; j < n; j++) {
		if (j && strpair_cmp(&(strpair){ p[j].s, 0 }, &(strpair){ p[j - 1].s, 0 }))
			k++;
		num[p[j].i] = (long)k;
	}
	k = dense_ids(num, n, ids);
	free(p);
	free(num);
	return k;
}

typedef struct { double x, y; } xy;

static int xy_cmp(const void *pa, const void *pb)
{
	const xy *a = pa, *b = pb;
	return a->x < b->x ? -1 : a->x > b->x;
}

/* largest |unload - load| at the unload angles, the load branch of the
 * same sweep interpolated linearly (inside its angle range only) */
static double hysteresis(const double *th, const double *v, const long *ph,
                         const long *sw, size_t n, size_t nsw, xy *buf)
{
	double worst = NAN;

	for (size_t s = 0; s < nsw; s++) {
		size_t m = 0;
		for (size_t i = 0; i < n; i++)
			if (sw[i] == (long)s && ph[i] == WHISKER_PHASE_LOAD)
				buf[m++] = (xy){ th[i], v[i] };
		if (m < 2)
			continue;
		qsort(buf, m, sizeof *buf, xy_cmp);
		for (size_t i = 0; i < n; i++) {
			if (sw[i] != (long)s || ph[i] != WHISKER_PHASE_UNLOAD)
				continue;
			double x = th[i];
			if (x < buf[0].x || x > buf[m - 1].x)
				continue;
			size_t lo = 0, hi = m - 1;
			while (hi - lo > 1) {
				size_t mid = (lo + hi) / 2;
				if (buf[mid].x <= x)
					lo = mid;
				else
					hi = mid;
			}
			double dx = buf[hi].x - buf[lo].x;
			double yl = dx > 0 ? buf[lo].y + (buf[hi].y - buf[lo].y) * (x - buf[lo].x) / dx
			                   : 0.5 * (buf[lo].y + buf[hi].y);
			double d = fabs(v[i] - yl);
			worst = isnan(worst) ? d : fmax(worst, d);
		}
	}
	return worst;
}

whisker_status whisker_fit_bench(const double *theta, const double *v,
                                 const int *phase, const long *sweep,
                                 size_t n, const whisker_bench_opts *o_in,
                                 whisker_bench_fit *r, whisker_error *err)
{
	whisker_bench_opts od;
	const whisker_bench_opts *o = o_in;
	whisker_status st = WHISKER_OK;
	double amin = INFINITY, amax = -INFINITY;

	if (!o) {
		whisker_bench_defaults(&od);
		o = &od;
	}
	memset(r, 0, sizeof *r);
	r->hyst_pct = r->rep_pct = r->C_sweep_sd = NAN;
	if (!(o->ell > 0) || !isfinite(o->ell))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "the follicle length l must be positive (C = slope/l): give --follicle-length or a --preset");
	if (n < (o->min_points > 3 ? o->min_points : 3))
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "bench log has %zu rows; at least %zu are needed", n,
		                    o->min_points > 3 ? o->min_points : (size_t)3);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(theta[i]) || !isfinite(v[i]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "sample %zu is not finite", i + 1);
		amin = fmin(amin, theta[i]);
		amax = fmax(amax, theta[i]);
	}
	if (!(amax > amin))
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "the angle does not vary (%g rad throughout): C cannot be fitted", amin);
	long *ph = malloc(n * sizeof *ph), *sw = malloc(n * sizeof *sw);
	xy *buf = malloc(n * sizeof *buf);
	if (!ph || !sw || !buf) {
		st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		goto out;
	}
	/* branches: given, or loading while |theta| grows (central
	 * differences; a plateau keeps the previous branch) */
	{
		int prev = WHISKER_PHASE_LOAD;
		for (size_t i = 0; i < n; i++) {
			int p;
			if (phase && phase[i] != WHISKER_PHASE_UNKNOWN) {
				p = phase[i];
			} else {
				double d = fabs(theta[i + 1 < n ? i + 1 : i]) - fabs(theta[i ? i - 1 : i]);
				p = d > 0 ? WHISKER_PHASE_LOAD : d < 0 ? WHISKER_PHASE_UNLOAD : prev;
			}
			ph[i] = prev = p;
			if (p == WHISKER_PHASE_LOAD)
				r->n_load++;
			else
				r->n_unload++;
		}
	}
	/* sweeps: given ids, or a new sweep where loading follows unloading */
	if (sweep) {
		size_t k = dense_ids(sweep, n, sw);
		if (k == (size_t)-1) {
			st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
			goto out;
		}
		r->nsweeps = k;
	} else {
		long s = 0;
		for (size_t i = 0; i < n; i++) {
			if (i && ph[i] == WHISKER_PHASE_LOAD && ph[i - 1] == WHISKER_PHASE_UNLOAD)
				s++;
			sw[i] = s;
		}
		r->nsweeps = (size_t)s + 1;
	}

	fitline L;
	line_fit(theta, v, NULL, NULL, 0, n, &L);
	r->n = n;
	r->dof = (double)n - 2;
	r->s = sqrt(L.ssr / r->dof);
	r->slope = L.m;
	r->u_slope = r->s * sqrt(L.vm);
	r->v0 = L.c;
	r->u_v0 = r->s * sqrt(L.vc);
	r->C = L.m / o->ell;
	r->u_C = r->u_slope / o->ell;
	r->cov_C_v0 = r->s * r->s * L.cmc / o->ell;
	r->r2 = L.sst > 0 ? 1 - L.ssr / L.sst : NAN;
	r->k95 = whisker_t_quantile(0.95, r->dof);
	r->angle_min = amin;
	r->angle_max = amax;
	r->fso = fabs(L.m) * (amax - amin);
	{
		double tstat = r->u_slope > 0 ? fabs(L.m) / r->u_slope : (L.m != 0 ? INFINITY : 0);
		if (!(tstat >= o->min_t)) {
			st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                  "the voltage does not follow the angle: slope %.4g V/rad with standard error %.3g (t = %.3g < %g); check the sensor and the columns",
			                  L.m, r->u_slope, tstat, o->min_t);
			goto out;
		}
	}
	/* ISA-S37.1 figures in % of the full-scale output */
	{
		double rmax = 0;
		for (size_t i = 0; i < n; i++)
			rmax = fmax(rmax, fabs(v[i] - L.c - L.m * theta[i]));
		r->lin_pct = 100 * rmax / r->fso;
	}
	r->hyst_pct = 100 * hysteresis(theta, v, ph, sw, n, r->nsweeps, buf) / r->fso;
	if (r->nsweeps >= 2) {
		double lo_min = INFINITY, lo_max = -INFINITY, hi_min = INFINITY, hi_max = -INFINITY;
		double sc = 0, scc = 0;
		size_t k = 0;
		for (size_t s = 0; s < r->nsweeps; s++) {
			fitline Ls;
			line_fit(theta, v, NULL, sw, (long)s, n, &Ls);
			if (!Ls.ok || Ls.n < 3)
				continue;
			double ylo = Ls.c + Ls.m * amin, yhi = Ls.c + Ls.m * amax;
			lo_min = fmin(lo_min, ylo); lo_max = fmax(lo_max, ylo);
			hi_min = fmin(hi_min, yhi); hi_max = fmax(hi_max, yhi);
			sc += Ls.m / o->ell;
			scc += (Ls.m / o->ell) * (Ls.m / o->ell);
			k++;
		}
		if (k >= 2) {
			r->rep_pct = 100 * fmax(lo_max - lo_min, hi_max - hi_min) / r->fso;
			double mean = sc / (double)k;
			r->C_sweep_sd = sqrt(fmax(0, (scc - (double)k * mean * mean) / (double)(k - 1)));
		}
	}
	/* W10 (whisker(7), WARNINGS): fit quality */
	{
		char b[300];
		size_t k = 0;
		b[0] = '\0';
#define ADDW(...) do { int q_ = snprintf(b + k, sizeof b - k, __VA_ARGS__); if (q_ > 0 && (size_t)q_ < sizeof b - k) k += (size_t)q_; } while (0)
		if (r->r2 < 0.99)
			ADDW("%sR^2 = %.4f < 0.99", k ? "; " : "", r->r2);
		if (r->hyst_pct > 5)
			ADDW("%shysteresis %.3g %% of full-scale output > 5 %%", k ? "; " : "", r->hyst_pct);
		if (r->lin_pct > 5)
			ADDW("%slinearity %.3g %% of full-scale output > 5 %%", k ? "; " : "", r->lin_pct);
#undef ADDW
		if (k)
			whisker_warn(&r->warn, WHISKER_W10, 0, "bench fit: %s: do not trust C", b);
	}
	/* W16: a sensitivity no whisker sensor has is a slip of a column unit */
	whisker_warn_fitted(&r->warn, WHISKER_FITTED_C, r->C);
out:
	free(ph);
	free(sw);
	free(buf);
	return st;
}

/* ------------------------------------------------------------------ */
/* Tow: v = v0 + a U|U| (eq 2 with reversing flow)                      */
/* ------------------------------------------------------------------ */

void whisker_tow_defaults(whisker_tow_opts *o)
{
	o->group_abs = 1e-3;
	o->group_rel = 0.01;
	o->weighted = 1;
	o->min_spread = 1e-3;
	o->min_t = 3;
}

typedef struct { double U; size_t i; } uidx;

static int uidx_cmp(const void *pa, const void *pb)
{
	const uidx *a = pa, *b = pb;
	if (a->U != b->U)
		return a->U < b->U ? -1 : 1;
	return a->i < b->i ? -1 : a->i > b->i;
}

/* The repeatability model s^2(u) = c0 + k2 u (u = U^4) fitted to the
 * per-speed variances sg[g] (ng[g] - 1 degrees of freedom) by iterated
 * weighted least squares, weights nu/(2 s^4) (the variance of a variance
 * estimate); c0 >= 0, k2 >= 0.  Returns the t statistic of k2 (0: none). */
static double var_model(const double *ug, const double *sg, const double *ng,
                        size_t G, double pooled, double *c0, double *k2)
{
	double c = pooled, k = 0, t = 0;

	for (int it = 0; it < 8; it++) {
		double sw = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
		for (size_t g = 0; g < G; g++) {
			if (ng[g] < 2)
				continue;
			double pr = c + k * ug[g], w = (ng[g] - 1) / (2 * pr * pr);
			sw += w; sx += w * ug[g]; sy += w * sg[g];
			sxx += w * ug[g] * ug[g]; sxy += w * ug[g] * sg[g];
		}
		double den = sw * sxx - sx * sx;
		if (!(den > 0))
			return 0;
		double kk = (sw * sxy - sx * sy) / den, cc = (sy - kk * sx) / sw;
		t = kk / sqrt(sw / den);
		if (!(kk > 0))
			return 0;
		if (!(cc > 0)) {
			/* no floor: proportional scatter, floored at a tiny c0 so
			 * that the weights stay finite */
			kk = sxy / sxx;
			t = kk * sqrt(sxx);
			cc = 1e-6 * kk * (sx / sw);
		}
		if (fabs(kk - k) <= 1e-9 * kk && fabs(cc - c) <= 1e-9 * cc) {
			c = cc;
			k = kk;
			break;
		}
		c = cc;
		k = kk;
	}
	*c0 = c;
	*k2 = k;
	return t;
}

whisker_status whisker_fit_tow(const double *U, const double *v,
                               const long *run, size_t n,
                               const whisker_tow_opts *o_in, whisker_tow_fit *r,
                               double *resid, whisker_error *err)
{
	whisker_tow_opts od;
	const whisker_tow_opts *o = o_in;
	whisker_status st = WHISKER_OK;
	size_t m;

	if (!o) {
		whisker_tow_defaults(&od);
		o = &od;
	}
	memset(r, 0, sizeof *r);
	r->repeat_sd = NAN;
	if (n == 0)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "tow log has no runs");
	for (size_t i = 0; i < n; i++)
		if (!isfinite(U[i]) || !isfinite(v[i]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "sample %zu is not finite", i + 1);
	long *rid = malloc(n * sizeof *rid), *grp = NULL;
	double *ru = calloc(n, sizeof *ru), *rv = calloc(n, sizeof *rv), *x = NULL, *w = NULL;
	double *cnt = calloc(n, sizeof *cnt);
	double *sg = NULL, *mg = NULL, *ng = NULL, *ug = NULL, sp = 0, dp = 0, s0 = 0, k2 = 0;
	uidx *ord = malloc(n * sizeof *ord);
	if (!rid || !ru || !rv || !cnt || !ord)
		goto nomem;
	/* runs: rows sharing a run id are averaged into one run */
	if (run) {
		m = dense_ids(run, n, rid);
		if (m == (size_t)-1)
			goto nomem;
	} else {
		for (size_t i = 0; i < n; i++)
			rid[i] = (long)i;
		m = n;
	}
	for (size_t i = 0; i < n; i++) {
		ru[rid[i]] += U[i];
		rv[rid[i]] += v[i];
		cnt[rid[i]] += 1;
	}
	for (size_t j = 0; j < m; j++) {
		ru[j] /= cnt[j];
		rv[j] /= cnt[j];
	}
	r->n_rows = n;
	r->n_runs = m;
	/* speed set points: sorted runs within the tolerance of a group's
	 * first run */
	grp = malloc(m * sizeof *grp);
	x = malloc(m * sizeof *x);
	w = malloc(m * sizeof *w);
	if (!grp || !x || !w)
		goto nomem;
	for (size_t j = 0; j < m; j++)
		ord[j] = (uidx){ ru[j], j };
	qsort(ord, m, sizeof *ord, uidx_cmp);
	{
		long g = -1;
		double ref = 0;
		for (size_t k = 0; k < m; k++) {
			double u = ord[k].U;
			if (g < 0 || u - ref > fmax(o->group_abs, o->group_rel * fabs(ref))) {
				g++;
				ref = u;
			}
			grp[ord[k].i] = g;
		}
		r->n_speeds = (size_t)g + 1;
	}
	r->U_lo = ord[0].U;
	r->U_hi = ord[m - 1].U;
	if (r->n_speeds < 2) {
		st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                  "a single speed (U = %g m/s in all %zu runs): a and v0 cannot be separated; tow at two or more speeds",
		                  ru[0], m);
		goto out;
	}
	for (size_t j = 0; j < m; j++)
		x[j] = ru[j] * fabs(ru[j]);
	fitline L;
	line_fit(x, rv, NULL, NULL, 0, m, &L);
	{
		double xmax = 0;
		for (size_t j = 0; j < m; j++)
			xmax = fmax(xmax, fabs(x[j]));
		if (!L.ok || !(sqrt(L.sxx / (double)m) > o->min_spread * xmax)) {
			st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                  "the speeds (%g to %g m/s) are too close to separate a and v0 (ill-conditioned); tow over a wider range of speeds",
			                  r->U_lo, r->U_hi);
			goto out;
		}
	}
	if (m < 3) {
		st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                  "only %zu runs: no degree of freedom is left for the uncertainty of a and v0; tow at least 3 runs", m);
		goto out;
	}
	/* repeatability weights: the scatter of each repeated speed about
	 * the line, s_g^2, fitted by the model s^2(U) = s0^2 + k^2 U^4 (a
	 * floor and a part that grows with the signal a U^2; var_model), used
	 * only when the trend k is significant (t >= 2); raw per-speed
	 * variances from a few repeats would make the weights, and the
	 * intervals, noisy */
	{
		size_t G = r->n_speeds;
		sg = calloc(G, sizeof *sg);
		mg = calloc(G, sizeof *mg);
		ng = calloc(G, sizeof *ng);
		ug = calloc(G, sizeof *ug);
		if (!sg || !mg || !ng || !ug)
			goto nomem;
		for (size_t j = 0; j < m; j++) {
			mg[grp[j]] += rv[j] - L.c - L.m * x[j];
			ug[grp[j]] += x[j] * x[j];
			ng[grp[j]] += 1;
		}
		for (size_t g = 0; g < G; g++) {
			mg[g] /= ng[g];
			ug[g] /= ng[g]; /* mean U^4 */
		}
		for (size_t j = 0; j < m; j++) {
			double d = rv[j] - L.c - L.m * x[j] - mg[grp[j]];
			sg[grp[j]] += d * d;
		}
		for (size_t g = 0; g < G; g++) {
			if (ng[g] < 2)
				continue;
			r->n_repeated++;
			sp += sg[g];
			dp += ng[g] - 1;
			sg[g] /= ng[g] - 1;
		}
		if (dp > 0) {
			r->repeat_sd = sqrt(sp / dp);
			s0 = sp / dp;
			if (r->n_repeated >= 3 && var_model(ug, sg, ng, G, s0, &s0, &k2) < 2)
				k2 = 0, s0 = sp / dp;
		}
		r->weighted = o->weighted && dp > 0 && sp > 0 && k2 > 0;
		r->repeat_s0 = dp > 0 ? sqrt(s0) : NAN;
		r->repeat_k = dp > 0 ? sqrt(k2) : NAN;
		for (size_t j = 0; j < m; j++) {
			double s2 = s0 + k2 * x[j] * x[j];
			w[j] = (r->weighted && s2 > 0) ? 1 / s2 : 1;
		}
	}
	if (r->weighted)
		line_fit(x, rv, w, NULL, 0, m, &L);
	/* covariance scaled by the residual variance (the weights are
	 * estimates: only their ratios are used) */
	r->dof = (double)m - 2;
	r->chi2 = L.ssr;
	{
		double s2 = L.ssr / r->dof;
		r->a = L.m;
		r->v0 = L.c;
		r->u_a = sqrt(s2 * L.vm);
		r->u_v0 = sqrt(s2 * L.vc);
		r->cov_a_v0 = s2 * L.cmc;
		r->r2 = L.sst > 0 ? 1 - L.ssr / L.sst : NAN;
		r->k95 = whisker_t_quantile(0.95, r->dof);
		r->dof_a = r->dof_v0 = r->dof;
		r->k95_a = r->k95_v0 = r->k95;
	}
	if (r->weighted) {
		/* the weights are estimates: the covariance by the sandwich
		 * A^-1 (sum w^2 var_i x x') A^-1 with each speed's own scatter
		 * (its repeats; the model's where it has none), and degrees of
		 * freedom by Welch-Satterthwaite, instead of the weights' scale */
		size_t G = r->n_speeds;
		double *ca = calloc(G, sizeof *ca), *cv = calloc(G, sizeof *cv), *cx = calloc(G, sizeof *cx);
		double *vg = calloc(G, sizeof *vg), *nu = calloc(G, sizeof *nu);
		if (!ca || !cv || !cx || !vg || !nu) {
			free(ca); free(cv); free(cx); free(vg); free(nu);
			goto nomem;
		}
		for (size_t g = 0; g < G; g++) {
			vg[g] = ng[g] >= 2 ? sg[g] : s0 + k2 * ug[g];
			nu[g] = ng[g] >= 2 ? ng[g] - 1 : dp;
		}
		for (size_t j = 0; j < m; j++) {
			double lc = w[j] * (L.vc + L.cmc * x[j]), lm = w[j] * (L.cmc + L.vm * x[j]);
			ca[grp[j]] += lm * lm;
			cv[grp[j]] += lc * lc;
			cx[grp[j]] += lc * lm;
		}
		double va = 0, vv = 0, vx = 0, da = 0, dv = 0;
		for (size_t g = 0; g < G; g++) {
			va += ca[g] * vg[g];
			vv += cv[g] * vg[g];
			vx += cx[g] * vg[g];
			da += ca[g] * vg[g] * ca[g] * vg[g] / nu[g];
			dv += cv[g] * vg[g] * cv[g] * vg[g] / nu[g];
		}
		r->u_a = sqrt(va);
		r->u_v0 = sqrt(vv);
		r->cov_a_v0 = vx;
		r->dof_a = da > 0 ? va * va / da : r->dof;
		r->dof_v0 = dv > 0 ? vv * vv / dv : r->dof;
		r->k95_a = whisker_t_quantile(0.95, r->dof_a);
		r->k95_v0 = whisker_t_quantile(0.95, r->dof_v0);
		free(ca); free(cv); free(cx); free(vg); free(nu);
	}
	{
		double ss = 0;
		for (size_t j = 0; j < m; j++) {
			double e = rv[j] - r->v0 - r->a * x[j];
			ss += e * e;
			r->max_resid = fmax(r->max_resid, fabs(e));
		}
		r->s = sqrt(ss / r->dof);
	}
	if (resid)
		for (size_t i = 0; i < n; i++)
			resid[i] = v[i] - r->v0 - r->a * U[i] * fabs(U[i]);
	{
		double tstat = r->u_a > 0 ? fabs(r->a) / r->u_a : (r->a != 0 ? INFINITY : 0);
		if (!(tstat >= o->min_t)) {
			st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                  "the voltage does not follow U|U|: a = %.4g V s2/m2 with standard error %.3g (t = %.3g < %g)",
			                  r->a, r->u_a, tstat, o->min_t);
			goto out;
		}
	}
	/* lack of fit against the pure error of the repeats (F test) */
	r->lof_p = NAN;
	if (r->n_repeated > 0 && r->n_speeds > 2 && m > r->n_speeds) {
		double pe = 0, lof = 0, *gm = calloc(r->n_speeds, sizeof *gm), *gn = calloc(r->n_speeds, sizeof *gn);
		if (!gm || !gn) {
			free(gm);
			free(gn);
			goto nomem;
		}
		for (size_t j = 0; j < m; j++) {
			gm[grp[j]] += rv[j] - r->v0 - r->a * x[j];
			gn[grp[j]] += 1;
		}
		for (size_t j = 0; j < m; j++) {
			double e = rv[j] - r->v0 - r->a * x[j], d = e - gm[grp[j]] / gn[grp[j]];
			pe += d * d;
			lof += e * e - d * d;
		}
		double d1 = (double)r->n_speeds - 2, d2 = (double)(m - r->n_speeds), F = (lof / d1) / (pe / d2);
		if (pe > 0)
			r->lof_p = 1 - incbeta(d1 / 2, d2 / 2, d1 * F / (d1 * F + d2));
		free(gm);
		free(gn);
	}
	if (r->r2 < 0.99 || r->lof_p < 1e-3) {
		char b[200];
		int k = 0;
		if (r->r2 < 0.99)
			k = snprintf(b, sizeof b, "R^2 = %.4f < 0.99", r->r2);
		if (r->lof_p < 1e-3)
			snprintf(b + k, sizeof b - (size_t)k, "%slack of fit: the speeds' means leave v0 + a U|U| beyond their repeatability (p = %.2g)",
			         k ? "; " : "", r->lof_p);
		whisker_warn(&r->warn, WHISKER_W10, 0, "tow fit: %s: do not trust a", b);
	}
out:
	free(rid); free(grp); free(ru); free(rv); free(x); free(w); free(cnt); free(ord);
	free(sg); free(mg); free(ng); free(ug);
	return st;
nomem:
	st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	goto out;
}

/* eq 2 is linear in cd: the prediction with cd = 1 gives cd_eff = a/a_1,
 * i.e. 4 K a/(C l L rho A) for a uniform shaft (A and z_cp of the
 * geometry come from whisker_predict, their one home). */
whisker_status whisker_tow_cd_eff(const whisker_design *dsg, double a,
                                  double u_a, double C, double u_C,
                                  whisker_cd_eff *r, whisker_error *err)
{
	whisker_design d = *dsg;
	whisker_prediction p;
	whisker_status st;

	memset(r, 0, sizeof *r);
	if (isfinite(C))
		d.sens.C = C;
	d.fluid.cd = 1;
	st = whisker_predict_codes(&d, &p, err);
	if (st != WHISKER_OK)
		return st;
	if (!(p.a != 0) || !isfinite(p.a))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "the module predicts no DC response (a = %g): check follicle-length and calibration", p.a);
	r->cd_eff = a / p.a;
	{
		double ra = u_a / a, rc = (isfinite(u_C) && isfinite(C) && C != 0) ? u_C / C : 0;
		r->u_cd_eff = fabs(r->cd_eff) * sqrt(ra * ra + rc * rc);
	}
	r->ratio = dsg->fluid.cd > 0 ? r->cd_eff / dsg->fluid.cd : NAN;
	r->a_pred = p.a * dsg->fluid.cd;
	r->K = p.K;
	r->A = p.A;
	r->z_cp = p.z_cp;
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* Raw tow record -> steady runs                                        */
/* ------------------------------------------------------------------ */

void whisker_split_defaults(whisker_split_opts *o)
{
	o->window = 0.5;
	o->accel_max = 0.02;
	o->min_duration = 2;
	o->trim = 0.2;
}

whisker_status whisker_tow_split(const double *t, const double *U,
                                 const double *v, size_t n,
                                 const whisker_split_opts *o_in,
                                 whisker_tow_run **runs, size_t *nruns,
                                 double *noise, whisker_error *err)
{
	whisker_split_opts od;
	const whisker_split_opts *o = o_in;
	whisker_status st = WHISKER_OK;

	if (!o) {
		whisker_split_defaults(&od);
		o = &od;
	}
	*runs = NULL;
	*nruns = 0;
	if (noise)
		*noise = NAN;
	if (!(o->window > 0) || !(o->accel_max > 0) || !(o->min_duration > 0) ||
	    !(o->trim >= 0 && o->trim < 0.5))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "steady-run rule: window, acceleration and duration must be positive, trim in [0, 0.5)");
	if (n < 3)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "raw tow record has %zu samples; at least 3 are needed", n);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(t[i]) || !isfinite(U[i]) || !isfinite(v[i]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "sample %zu is not finite", i + 1);
		if (i && !(t[i] > t[i - 1]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "time does not increase at sample %zu (%.17g after %.17g s)", i + 1, t[i], t[i - 1]);
	}
	/* prefix sums of t - t[0] and U for the half-window means */
	double *pt = malloc((n + 1) * sizeof *pt), *pu = malloc((n + 1) * sizeof *pu);
	unsigned char *steady = malloc(n);
	size_t cap = 16, k = 0;
	whisker_tow_run *out = malloc(cap * sizeof *out);
	if (!pt || !pu || !steady || !out) {
		st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		goto done;
	}
	pt[0] = pu[0] = 0;
	for (size_t i = 0; i < n; i++) {
		pt[i + 1] = pt[i] + (t[i] - t[0]);
		pu[i + 1] = pu[i] + U[i];
	}
	/* dU/dt at i: (mean U of (t_i, t_i + w/2] - mean U of [t_i - w/2, t_i))
	 * over the difference of the halves' mean times */
	{
		size_t lo = 0, hi = 0;
		double h = o->window / 2;
		for (size_t i = 0; i < n; i++) {
			while (t[lo] < t[i] - h)
				lo++;
			if (hi < i + 1)
				hi = i + 1;
			while (hi < n && t[hi] <= t[i] + h)
				hi++;
			size_t nl = i - lo, nr = hi - (i + 1);
			steady[i] = 0;
			if (nl == 0 || nr == 0)
				continue;
			double ul = (pu[i] - pu[lo]) / (double)nl, ur = (pu[hi] - pu[i + 1]) / (double)nr;
			double tl = (pt[i] - pt[lo]) / (double)nl, tr = (pt[hi] - pt[i + 1]) / (double)nr;
			steady[i] = fabs(ur - ul) <= o->accel_max * (tr - tl);
		}
	}
	/* runs: maximal stretches of steady samples without a gap longer than
	 * the window, at least min_duration long; trimmed, then averaged */
	{
		double sp = 0, dp = 0;
		size_t i = 0;
		while (i < n) {
			if (!steady[i]) {
				i++;
				continue;
			}
			size_t j = i + 1;
			while (j < n && steady[j] && t[j] - t[j - 1] <= o->window)
				j++;
			double dur = t[j - 1] - t[i];
			if (dur >= o->min_duration) {
				double ta = t[i] + o->trim * dur, tb = t[j - 1] - o->trim * dur;
				size_t a0 = i, a1 = j;
				while (a0 < j && t[a0] < ta)
					a0++;
				while (a1 > a0 && t[a1 - 1] > tb)
					a1--;
				if (a1 - a0 >= 2) {
					whisker_tow_run rr = { a0, a1, t[a0], t[a1 - 1], 0, 0, 0, 0 };
					double mu = 0, mv = 0, su = 0, sv = 0, c = (double)(a1 - a0);
					for (size_t q = a0; q < a1; q++) {
						mu += U[q];
						mv += v[q];
					}
					mu /= c;
					mv /= c;
					for (size_t q = a0; q < a1; q++) {
						su += (U[q] - mu) * (U[q] - mu);
						sv += (v[q] - mv) * (v[q] - mv);
					}
					rr.U = mu;
					rr.v = mv;
					rr.sd_U = sqrt(su / (c - 1));
					rr.sd_v = sqrt(sv / (c - 1));
					sp += sv;
					dp += c - 1;
					if (k == cap) {
						whisker_tow_run *nw = realloc(out, 2 * cap * sizeof *out);
						if (!nw) {
							st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
							goto done;
						}
						out = nw;
						cap *= 2;
					}
					out[k++] = rr;
				}
			}
			i = j;
		}
		if (noise && dp > 0)
			*noise = sqrt(sp / dp);
	}
	if (k == 0)
		st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                  "no steady run in the raw record (|dU/dt| <= %g m/s2 over %g s windows for at least %g s)",
		                  o->accel_max, o->window, o->min_duration);
done:
	free(pt);
	free(pu);
	free(steady);
	if (st == WHISKER_OK) {
		*runs = out;
		*nruns = k;
	} else {
		free(out);
	}
	return st;
}

whisker_status whisker_fit_tow_raw(const double *t, const double *U,
                                   const double *v, size_t n,
                                   const whisker_split_opts *so,
                                   const whisker_tow_opts *to,
                                   whisker_tow_fit *r, whisker_tow_run **runs,
                                   size_t *nruns, double **resid,
                                   double *noise, whisker_error *err)
{
	whisker_tow_run *rr;
	size_t m;
	double *ru = NULL, *rv = NULL, *res = NULL;
	whisker_status st = whisker_tow_split(t, U, v, n, so, &rr, &m, noise, err);

	*nruns = 0;
	if (runs)
		*runs = NULL;
	if (resid)
		*resid = NULL;
	if (st)
		return st;
	ru = malloc(m * sizeof *ru);
	rv = malloc(m * sizeof *rv);
	res = malloc(m * sizeof *res);
	if (!ru || !rv || !res) {
		st = whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	} else {
		for (size_t i = 0; i < m; i++) {
			ru[i] = rr[i].U;
			rv[i] = rr[i].v;
		}
		st = whisker_fit_tow(ru, rv, NULL, m, to, r, res, err);
		if (st && err)
			err->line = 0; /* a run, not a sample */
	}
	free(ru);
	free(rv);
	if (!st && resid)
		*resid = res;
	else
		free(res);
	if (!st && runs)
		*runs = rr;
	else
		free(rr);
	if (!st)
		*nruns = m;
	return st;
}

/* ------------------------------------------------------------------ */
/* Inverse                                                              */
/* ------------------------------------------------------------------ */

static double sqrt_signed(double x) { return x < 0 ? -sqrt(-x) : sqrt(x); }

int whisker_calib_invert(const whisker_inverse *c, double v, double *theta,
                         double *U, double *u_U)
{
	double dv = v - c->v0, x = dv / c->a, u;
	double mm = c->m > 0 ? c->m : 1;

	if (theta)
		*theta = isfinite(c->Cl) ? dv / c->Cl : NAN;
	*U = sqrt_signed(x);
	if (u_U) {
		/* inverse prediction (chemCal): var x = (noise^2/m + var v0 +
		 * x^2 var a + 2 x cov(a, v0))/a^2 */
		double vx = (c->noise * c->noise / mm + c->var_v0 + x * x * c->var_a +
		             2 * x * c->cov_a_v0) / (c->a * c->a);
		/* U +- 2 u_U covers the k = 2 interval g(x +- 2 u_x) of the
		 * monotone g = sign sqrt, also where g bends (near U = 0) and the
		 * interval is lopsided; at speed it is the first-order
		 * u_x/(2|U|) (whisker(7), eq 12) */
		double U0 = sqrt_signed(x);
		u = sqrt(fmax(vx, 0));
		*u_U = 0.5 * fmax(sqrt_signed(x + 2 * u) - U0, U0 - sqrt_signed(x - 2 * u));
	}
	return isfinite(c->U_min) && fabs(*U) < c->U_min;
}

/* ------------------------------------------------------------------ */
/* Butterworth low-pass: bilinear transform, second-order sections      */
/* ------------------------------------------------------------------ */

whisker_status whisker_lowpass_design(whisker_lowpass *lp, int order,
                                      double fc, double fs, whisker_error *err)
{
	memset(lp, 0, sizeof *lp);
	if (order < 1 || order > WHISKER_LP_MAXORDER)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "low-pass order must be 1 to %d, not %d", WHISKER_LP_MAXORDER, order);
	if (!(fs > 0) || !isfinite(fs))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "low-pass: sampling rate must be positive, not %g Hz", fs);
	if (!(fc > 0) || !(fc < fs / 2))
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "low-pass cut-off %g Hz must lie between 0 and half the sampling rate (%g Hz)", fc, fs / 2);
	lp->order = order;
	lp->fc = fc;
	lp->fs = fs;
	/* pre-warped analog cut-off; s = (1 - 1/z)/(1 + 1/z) */
	double W = tan(M_PI * fc / fs), W2 = W * W;
	int k = 0;
	for (; k < order / 2; k++) {
		/* poles of the pair: s^2 + 2 zeta W s + W^2 */
		double z = sin(M_PI * (2 * k + 1) / (2.0 * order));
		double a0 = 1 + 2 * z * W + W2;
		lp->b[k][0] = W2 / a0;
		lp->b[k][1] = 2 * W2 / a0;
		lp->b[k][2] = W2 / a0;
		lp->a[k][0] = 1;
		lp->a[k][1] = (2 * W2 - 2) / a0;
		lp->a[k][2] = (1 - 2 * z * W + W2) / a0;
	}
	if (order % 2) {
		double a0 = 1 + W;
		lp->b[k][0] = lp->b[k][1] = W / a0;
		lp->b[k][2] = 0;
		lp->a[k][0] = 1;
		lp->a[k][1] = (W - 1) / a0;
		lp->a[k][2] = 0;
		k++;
	}
	lp->nsec = k;
	/* unit DC gain to the last bit: the sensor is calibrated at DC */
	for (int s = 0; s < lp->nsec; s++) {
		double g = (lp->b[s][0] + lp->b[s][1] + lp->b[s][2]) /
		           (1 + lp->a[s][1] + lp->a[s][2]);
		for (int j = 0; j < 3; j++)
			lp->b[s][j] /= g;
	}
	return WHISKER_OK;
}

whisker_status whisker_sample_rate(const double *t, size_t n, double tol,
                                   double *fs, whisker_error *err)
{
	if (tol <= 0)
		tol = 0.01;
	if (n < 2 || !(t[n - 1] > t[0]))
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "a sampling rate needs at least 2 samples in increasing time");
	*fs = (double)(n - 1) / (t[n - 1] - t[0]);
	for (size_t i = 1; i < n; i++)
		if (fabs((t[i] - t[i - 1]) * *fs - 1) > tol)
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "the low-pass needs uniform sampling: step %g s against %g s on average (or give --sample-rate)",
			                    t[i] - t[i - 1], 1 / *fs);
	return WHISKER_OK;
}

void whisker_lowpass_reset(whisker_lowpass *lp)
{
	memset(lp->z, 0, sizeof lp->z);
	lp->primed = 0;
}

/* steady state at x of every (unit DC gain) section */
static void lp_prime(whisker_lowpass *lp, double x)
{
	for (int s = 0; s < lp->nsec; s++) {
		lp->z[s][1] = (lp->b[s][2] - lp->a[s][2]) * x;
		lp->z[s][0] = (lp->b[s][1] - lp->a[s][1]) * x + lp->z[s][1];
	}
	lp->primed = 1;
}

double whisker_lowpass_step(whisker_lowpass *lp, double x)
{
	if (!lp->primed)
		lp_prime(lp, x);
	for (int s = 0; s < lp->nsec; s++) {
		const double *b = lp->b[s], *a = lp->a[s];
		double *z = lp->z[s];
		double y = b[0] * x + z[0];
		z[0] = b[1] * x - a[1] * y + z[1];
		z[1] = b[2] * x - a[2] * y;
		x = y;
	}
	return x;
}

whisker_status whisker_lowpass_stream_init(whisker_lowpass_stream *s, int order,
                                           double fc, double fs,
                                           whisker_error *err)
{
	memset(s, 0, sizeof *s);
	s->order = order;
	s->fc = fc;
	s->fixed = fs > 0;
	s->fs = s->fixed ? fs : NAN;
	/* without a rate, check what can be checked now (1e300: any fc) */
	return whisker_lowpass_design(&s->lp, order, fc, s->fixed ? fs : 1e300, err);
}

whisker_status whisker_lowpass_feed(whisker_lowpass_stream *s, double t,
                                    double x, double *y, whisker_error *err)
{
	whisker_status st;

	if (s->n == 0) {
		whisker_lowpass_reset(&s->lp);
		*y = s->fixed ? whisker_lowpass_step(&s->lp, x) : x;
	} else if (s->n == 1 && !s->fixed) {
		if (!(t > s->tp))
			return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
			                    "the low-pass needs increasing times or a sampling rate");
		s->fs = 1 / (t - s->tp);
		if ((st = whisker_lowpass_design(&s->lp, s->order, s->fc, s->fs, err)))
			return st;
		whisker_lowpass_step(&s->lp, s->xp); /* steady state at the first sample */
		*y = whisker_lowpass_step(&s->lp, x);
	} else {
		if (!s->fixed && !(fabs((t - s->tp) * s->fs - 1) <= 0.01))
			return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
			                    "the low-pass needs uniform sampling: step %g s against %g s at first (or give --sample-rate)",
			                    t - s->tp, 1 / s->fs);
		*y = whisker_lowpass_step(&s->lp, x);
	}
	s->tp = t;
	s->xp = x;
	s->n++;
	return WHISKER_OK;
}

whisker_status whisker_lowpass_filtfilt(const whisker_lowpass *lp_in,
                                        const double *x, double *y, size_t n,
                                        whisker_error *err)
{
	whisker_lowpass lp = *lp_in;

	if (n == 0)
		return WHISKER_OK;
	if (n == 1) {
		y[0] = x[0];
		return WHISKER_OK;
	}
	/* padding: several time constants of the slowest section */
	double want = ceil((double)lp.order * lp.fs / lp.fc);
	size_t pad = want < (double)(n - 1) ? (size_t)want : n - 1;
	if (pad < 1)
		pad = 1;
	size_t m = n + 2 * pad;
	double *e = malloc(m * sizeof *e);
	if (!e)
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	for (size_t k = 1; k <= pad; k++) {
		e[pad - k] = 2 * x[0] - x[k];
		e[pad + n - 1 + k] = 2 * x[n - 1] - x[n - 1 - k];
	}
	memcpy(e + pad, x, n * sizeof *x);
	whisker_lowpass_reset(&lp);
	for (size_t i = 0; i < m; i++)
		e[i] = whisker_lowpass_step(&lp, e[i]);
	whisker_lowpass_reset(&lp);
	for (size_t i = m; i-- > 0;)
		e[i] = whisker_lowpass_step(&lp, e[i]);
	memmove(y, e + pad, n * sizeof *y);
	free(e);
	return WHISKER_OK;
}

whisker_status whisker_lowpass_record(int order, double fc, double fs,
                                      const double *t, const double *x,
                                      double *y, size_t n, whisker_error *err)
{
	whisker_lowpass lp;
	whisker_status st = WHISKER_OK;

	if (!(fs > 0))
		st = t ? whisker_sample_rate(t, n, 0, &fs, err)
		       : whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL, "the low-pass needs a time column or --sample-rate");
	if (!st)
		st = whisker_lowpass_design(&lp, order, fc, fs, err);
	return st ? st : whisker_lowpass_filtfilt(&lp, x, y, n, err);
}

void whisker_lowpass_response(const whisker_lowpass *lp, double f,
                              double *mag, double *phase)
{
	double complex zi = cexp(-I * 2 * M_PI * f / lp->fs), h = 1;
	for (int s = 0; s < lp->nsec; s++)
		h *= (lp->b[s][0] + lp->b[s][1] * zi + lp->b[s][2] * zi * zi) /
		     (1 + lp->a[s][1] * zi + lp->a[s][2] * zi * zi);
	if (mag)
		*mag = cabs(h);
	if (phase)
		*phase = carg(h);
}

/* ------------------------------------------------------------------ */
/* The calibration record                                               */
/* ------------------------------------------------------------------ */

#define CF(f) offsetof(whisker_calibration, f)
#define NUMC(name, unit, help, f) WHISKER_COLUMN_NUM(name, unit, help, whisker_calibration, f)
#define BENCH_COLUMNS \
	NUMC("C", "V/m", "calibration constant of v = v0 + C l theta (bench)", C), \
	NUMC("u_C", "V/m", "standard uncertainty of C", u_C), \
	NUMC("v0_bench", "V", "bench offset voltage", v0_bench), \
	NUMC("u_v0_bench", "V", "standard uncertainty of v0_bench", u_v0_bench), \
	NUMC("follicle_length", "m", "follicle length l of C = slope/l", follicle_length), \
	NUMC("r2_bench", "1", "R^2 of the bench line", r2_bench), \
	NUMC("s_bench", "V", "residual standard deviation of the bench line", s_bench), \
	NUMC("linearity", "1", "largest residual of the bench line, % of full-scale output", linearity), \
	NUMC("hysteresis", "1", "largest unloading - loading difference, % of full-scale output", hysteresis), \
	NUMC("repeatability", "1", "spread of the sweeps' lines, % of full-scale output", repeatability), \
	NUMC("angle_min", "rad", "smallest bench angle", angle_min), \
	NUMC("angle_max", "rad", "largest bench angle", angle_max), \
	NUMC("n_bench", "1", "bench rows fitted", n_bench), \
	NUMC("sweeps", "1", "bench sweeps", sweeps)
#define WARN_COLUMN { "warnings", NULL, "warning codes of the fits", WHISKER_COL_WARN, CF(warn), 0, NULL }
static const whisker_column calib_cols[] = {
	BENCH_COLUMNS,
	NUMC("a", "V s2/m2", "tow coefficient of v = v0 + a U|U|", a),
	NUMC("u_a", "V s2/m2", "standard uncertainty of a", u_a),
	NUMC("v0", "V", "tow offset voltage (still water)", v0),
	NUMC("u_v0", "V", "standard uncertainty of v0", u_v0),
	NUMC("cov_a_v0", "V2 s2/m2", "covariance of a and v0", cov_a_v0),
	NUMC("r2_tow", "1", "R^2 of the tow fit", r2_tow),
	NUMC("s_tow", "V", "residual standard deviation of a run", s_tow),
	NUMC("dof_tow", "1", "degrees of freedom of the tow fit (runs - 2)", dof_tow),
	NUMC("dof_a", "1", "effective degrees of freedom of u_a (Student t interval)", dof_a),
	NUMC("dof_v0", "1", "effective degrees of freedom of u_v0", dof_v0),
	NUMC("runs", "1", "tow runs fitted", runs),
	NUMC("speeds", "1", "distinct tow speeds", speeds),
	NUMC("speed_lo", "m/s", "lowest tow speed", speed_lo),
	NUMC("speed_hi", "m/s", "highest tow speed", speed_hi),
	NUMC("weighted", "1", "1: weighted by the repeatability model", weighted),
	NUMC("repeat_sd", "V", "pooled run-to-run SD at one speed", repeat_sd),
	NUMC("noise", "V", "reading noise of one sample (raw record, within runs)", noise),
	NUMC("cd_eff", "1", "effective drag coefficient of eq 2", cd_eff),
	NUMC("u_cd_eff", "1", "standard uncertainty of cd_eff", u_cd_eff),
	NUMC("cd_ratio", "1", "cd_eff over the module's drag coefficient (eq 2 prediction)", cd_ratio),
	NUMC("a_pred", "V s2/m2", "a predicted by eq 2 for the module", a_pred),
	NUMC("window", "s", "steady-run rule: slope window", window),
	NUMC("accel_max", "m/s2", "steady-run rule: largest |dU/dt|", accel_max),
	NUMC("min_duration", "s", "steady-run rule: shortest run", min_duration),
	NUMC("trim", "1", "steady-run rule: fraction dropped at each end", trim),
	WARN_COLUMN,
};
static const whisker_column bench_cols[] = { BENCH_COLUMNS, WARN_COLUMN };
#undef CF
#define NCOL (sizeof calib_cols / sizeof calib_cols[0])

const whisker_column *whisker_calib_columns(size_t *n)
{
	*n = NCOL;
	return calib_cols;
}

const whisker_column *whisker_calib_bench_columns(size_t *n)
{
	*n = sizeof bench_cols / sizeof bench_cols[0];
	return bench_cols;
}

long whisker_calib_column_lookup(const char *name)
{
	for (size_t i = 0; i < NCOL; i++)
		if (calib_cols[i].kind == WHISKER_COL_NUM && !strcasecmp(calib_cols[i].name, name))
			return (long)i;
	return -1;
}

static double *calib_field(whisker_calibration *c, size_t i)
{
	return (double *)((char *)c + calib_cols[i].offset);
}

void whisker_calibration_init(whisker_calibration *c)
{
	memset(c, 0, sizeof *c);
	for (size_t i = 0; i < NCOL; i++)
		if (calib_cols[i].kind == WHISKER_COL_NUM)
			*calib_field(c, i) = NAN;
}

static void merge_warnings(whisker_warnings *to, const whisker_warnings *from)
{
	for (int k = 1; k < WHISKER_NWARN; k++) {
		if (!(from->mask & (1u << k)))
			continue;
		if (to->mask & (1u << k)) { /* both fits: one message */
			char b[sizeof to->text[k]];
			snprintf(b, sizeof b, "%s", to->text[k]);
			whisker_warn(to, k, (from->severe >> k) & 1, "%s; %s", b, from->text[k]);
		} else {
			whisker_warn(to, k, (from->severe >> k) & 1, "%s", from->text[k]);
		}
	}
}

void whisker_calibration_from_bench(whisker_calibration *c,
                                    const whisker_bench_fit *b, double ell)
{
	c->C = b->C;
	c->u_C = b->u_C;
	c->v0_bench = b->v0;
	c->u_v0_bench = b->u_v0;
	c->follicle_length = ell;
	c->r2_bench = b->r2;
	c->s_bench = b->s;
	c->linearity = b->lin_pct;
	c->hysteresis = b->hyst_pct;
	c->repeatability = b->rep_pct;
	c->angle_min = b->angle_min;
	c->angle_max = b->angle_max;
	c->n_bench = (double)b->n;
	c->sweeps = (double)b->nsweeps;
	merge_warnings(&c->warn, &b->warn);
}

void whisker_calibration_copy_bench(whisker_calibration *dst,
                                    const whisker_calibration *src)
{
	size_t n = sizeof bench_cols / sizeof bench_cols[0] - 1;
	for (size_t j = 0; j < n; j++)
		*(double *)((char *)dst + bench_cols[j].offset) =
			*(const double *)((const char *)src + bench_cols[j].offset);
}

void whisker_calibration_from_split(whisker_calibration *c,
                                    const whisker_split_opts *o, double noise)
{
	c->window = o->window;
	c->accel_max = o->accel_max;
	c->min_duration = o->min_duration;
	c->trim = o->trim;
	c->noise = noise;
}

void whisker_calibration_from_cd(whisker_calibration *c, const whisker_cd_eff *cd)
{
	c->cd_eff = cd->cd_eff;
	c->u_cd_eff = cd->u_cd_eff;
	c->cd_ratio = cd->ratio;
	c->a_pred = cd->a_pred;
	/* W16: a drag coefficient far from O(1) is a slip of the speed or
	 * voltage unit (a scales as v/U^2) */
	whisker_warn_fitted(&c->warn, WHISKER_FITTED_CD, cd->cd_eff);
}

void whisker_calibration_from_tow(whisker_calibration *c,
                                  const whisker_tow_fit *t)
{
	c->a = t->a;
	c->u_a = t->u_a;
	c->v0 = t->v0;
	c->u_v0 = t->u_v0;
	c->cov_a_v0 = t->cov_a_v0;
	c->r2_tow = t->r2;
	c->s_tow = t->s;
	c->dof_tow = t->dof;
	c->dof_a = t->dof_a;
	c->dof_v0 = t->dof_v0;
	c->runs = (double)t->n_runs;
	c->speeds = (double)t->n_speeds;
	c->speed_lo = t->U_lo;
	c->speed_hi = t->U_hi;
	c->weighted = t->weighted;
	c->repeat_sd = t->repeat_sd;
	merge_warnings(&c->warn, &t->warn);
}

/* a JSON line: {"key": number|null|"text"|true|false, ...}, flat */
static whisker_status read_json(const char *s, const char *path, long line,
                                whisker_calibration *c, int *found,
                                whisker_error *err)
{
	const char *p = s + 1;
	for (;;) {
		while (isspace((unsigned char)*p) || *p == ',')
			p++;
		if (*p == '}')
			return WHISKER_OK;
		if (*p != '"')
			break;
		char key[128];
		size_t k = 0;
		for (p++; *p && *p != '"'; p++)
			if (k + 1 < sizeof key)
				key[k++] = *p;
		key[k] = '\0';
		if (*p != '"')
			break;
		p++;
		while (isspace((unsigned char)*p))
			p++;
		if (*p != ':')
			break;
		p++;
		while (isspace((unsigned char)*p))
			p++;
		/* a unit suffix as the writers' --units makes it: "C[V/m]" */
		char unit[64] = "";
		char *br = strchr(key, '[');
		if (br) {
			char *e = strchr(br, ']');
			if (e) {
				size_t ul = (size_t)(e - br - 1);
				if (ul >= sizeof unit)
					ul = sizeof unit - 1;
				memcpy(unit, br + 1, ul);
				unit[ul] = '\0';
			}
			*br = '\0';
		}
		long col = whisker_calib_column_lookup(key);
		if (*p == '"') {
			for (p++; *p && *p != '"'; p++)
				if (*p == '\\' && p[1])
					p++;
			if (*p != '"')
				break;
			p++;
			continue;
		}
		const char *q = p;
		while (*q && *q != ',' && *q != '}' && !isspace((unsigned char)*q))
			q++;
		if (col >= 0) {
			double x;
			if ((size_t)(q - p) == 4 && !strncmp(p, "null", 4)) {
				x = NAN;
			} else if (whisker_parse_double_n(p, (size_t)(q - p), &x)) {
				return whisker_fail(err, WHISKER_EDATA, path, line, key,
				                    "not a number: \"%.*s\"", (int)(q - p), p);
			} else if (unit[0]) {
				double sc, off;
				whisker_error sub;
				if (whisker_unit_factor(unit, calib_cols[col].unit, &sc, &off, &sub))
					return whisker_fail(err, WHISKER_EDATA, path, line, key, "%s", sub.msg);
				x = x * sc + off;
			}
			*calib_field(c, (size_t)col) = x;
			(*found)++;
		}
		p = q;
	}
	return whisker_fail(err, WHISKER_EDATA, path, line, NULL,
	                    "not a flat JSON object of a calibration");
}

/* The first row of a CSV record at path (messages name shown). */
static whisker_status read_csv_record(const char *path, const char *shown,
                                      whisker_calibration *c, whisker_error *err)
{
	whisker_csv *csv;
	int got;
	whisker_status st = whisker_csv_open(&csv, path, err);
	if (st != WHISKER_OK)
		return st;
	size_t nc = whisker_csv_ncols(csv);
	long *map = malloc((nc ? nc : 1) * sizeof *map);
	if (!map) {
		whisker_csv_close(csv);
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	}
	for (size_t j = 0; j < nc; j++) {
		map[j] = whisker_calib_column_lookup(whisker_csv_colname(csv, j));
		if (map[j] >= 0 && (st = whisker_csv_set_unit(csv, j, calib_cols[map[j]].unit, err)))
			goto out;
	}
	st = whisker_csv_next(csv, &got, err);
	if (st == WHISKER_OK && !got)
		st = whisker_fail(err, WHISKER_EDATA, shown, 0, NULL,
		                  "calibration file has a header but no row");
	for (size_t j = 0; st == WHISKER_OK && j < nc; j++)
		if (map[j] >= 0 && whisker_csv_field_len(csv, j) > 0)
			st = whisker_csv_number(csv, j, calib_field(c, (size_t)map[j]), err);
	/* one calibration: a record of several (whisker-calib tow with
	 * several logs writes a row each) does not say which applies */
	if (st == WHISKER_OK && (isfinite(c->a) || isfinite(c->C)) &&
	    (st = whisker_csv_next(csv, &got, err)) == WHISKER_OK && got)
		st = whisker_fail(err, WHISKER_EDATA, shown, whisker_csv_line(csv), NULL,
		                  "the record holds more than one calibration row: keep the one that applies (a tow -o of one log)");
out:
	free(map);
	whisker_csv_close(csv);
	return st;
}

whisker_status whisker_calibration_read(const char *path,
                                        whisker_calibration *c,
                                        whisker_error *err)
{
	int in = !path || !strcmp(path, "-"), found = 0, json = 0;
	const char *shown = in ? "<stdin>" : path;
	char *text = NULL, tmpname[64];
	size_t len = 0, cap = 0;
	long line = 1;
	whisker_status st = WHISKER_OK;
	FILE *f = in ? stdin : fopen(path, "rb"), *tmp = NULL;

	whisker_calibration_init(c);
	if (!f)
		return whisker_fail(err, WHISKER_ENOINPUT, NULL, 0, NULL, "cannot open %s: %s", path, strerror(errno));
	/* a record is small: read it whole, then JSON or CSV by its first
	 * byte that is not space or part of a comment line */
	for (;;) {
		if (len + 4096 > cap) {
			char *nb = cap < (64u << 20) ? realloc(text, cap ? 2 * cap : 8192) : NULL;
			if (!nb) {
				st = whisker_fail(err, cap ? WHISKER_EDATA : WHISKER_ENOMEM, shown, 0, NULL,
				                  cap ? "too large for a calibration record" : "out of memory");
				goto done;
			}
			text = nb;
			cap = cap ? 2 * cap : 8192;
		}
		size_t r = fread(text + len, 1, cap - len - 1, f);
		len += r;
		if (r == 0)
			break;
	}
	if (ferror(f)) {
		st = whisker_fail(err, WHISKER_EIO, shown, 0, NULL, "read error");
		goto done;
	}
	text[len] = '\0';
	{
		const char *p = text;
		if (!strncmp(p, "\xef\xbb\xbf", 3))
			p += 3;
		for (;;) {
			while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')
				line += *p++ == '\n';
			if (*p != '#')
				break;
			while (*p && *p != '\n')
				p++;
		}
		if ((json = *p == '{'))
			st = read_json(p, shown, line, c, &found, err);
		/* one object: JSON lines of several calibrations do not say
		 * which applies */
		long l2 = line;
		for (const char *q = p + 1; json && !st && *q; q++) {
			l2 += *q == '\n';
			if (*q == '\n' && q[1] == '{')
				st = whisker_fail(err, WHISKER_EDATA, shown, l2, NULL,
				                  "the record holds more than one calibration object: keep the one that applies (a tow -o of one log)");
		}
	}
	if (!json && !in) {
		st = read_csv_record(path, shown, c, err);
	} else if (!json) {
		/* standard input, already read: the CSV reader takes a path */
		if (!(tmp = tmpfile()) || fwrite(text, 1, len, tmp) != len || fflush(tmp)) {
			st = whisker_fail(err, WHISKER_EIO, shown, 0, NULL, "cannot buffer the record");
			goto done;
		}
		snprintf(tmpname, sizeof tmpname, "/dev/fd/%d", fileno(tmp));
		st = read_csv_record(tmpname, shown, c, err);
		if (st && err && !strcmp(err->file, tmpname))
			snprintf(err->file, sizeof err->file, "%s", shown);
	}
	if (!st && !isfinite(c->a) && !isfinite(c->C))
		st = whisker_fail(err, WHISKER_EDATA, shown, 0, NULL,
		                  "not a calibration: no value in column \"a\" or \"C\" (make one with whisker-calib tow -o or bench -o)");
done:
	free(text);
	if (tmp)
		fclose(tmp);
	if (f && !in)
		fclose(f);
	return st;
}

double whisker_calibration_noise(const whisker_calibration *c, double noise)
{
	if (isfinite(noise) && noise >= 0)
		return noise;
	if (isfinite(c->noise) && c->noise > 0)
		return c->noise;   /* a raw record: pooled within-run SD */
	if (isfinite(c->s_tow) && c->s_tow > 0)
		return c->s_tow;   /* the scatter of a reading about the fit */
	return 0;
}

whisker_status whisker_calibration_inverse(const whisker_calibration *c,
                                           double noise, double U_min,
                                           whisker_inverse *inv,
                                           whisker_error *err)
{
	if (!isfinite(c->a) || c->a == 0)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "the calibration has no tow coefficient a: run whisker-calib tow first");
	inv->a = c->a;
	inv->v0 = isfinite(c->v0) ? c->v0 : 0;
	inv->var_a = isfinite(c->u_a) ? c->u_a * c->u_a : 0;
	inv->var_v0 = isfinite(c->u_v0) ? c->u_v0 * c->u_v0 : 0;
	inv->cov_a_v0 = isfinite(c->cov_a_v0) ? c->cov_a_v0 : 0;
	inv->Cl = (isfinite(c->C) && isfinite(c->follicle_length)) ? c->C * c->follicle_length : NAN;
	inv->noise = whisker_calibration_noise(c, noise);
	inv->m = 1;
	inv->U_min = U_min;
	return WHISKER_OK;
}

int whisker_calib_outside(const whisker_calibration *c, const whisker_inverse *inv,
                          double v, double U)
{
	double lo = c->speed_lo, hi = c->speed_hi;

	if (!isfinite(v) || !isfinite(U) || !isfinite(lo) || !isfinite(hi))
		return WHISKER_CALIB_INSIDE;
	/* one-sided: every tow speed of one sign, and the reading lies on the
	 * other side of v0 by more than its noise (whisker(7), W05) */
	if (lo >= 0 || hi <= 0) {
		double s = sqrt(inv->noise * inv->noise / (inv->m > 0 ? inv->m : 1) + inv->var_v0);
		double x = (v - inv->v0) * (inv->a > 0 ? 1 : -1) * (hi > 0 ? 1 : -1);
		if (x < -WHISKER_CALIB_K_NOISE * s && (s > 0 || x < 0))
			return WHISKER_CALIB_BELOW_V0;
	}
	{
		double top = fmax(fabs(lo), fabs(hi)) * (1 + WHISKER_CALIB_MARGIN);
		if (fabs(U) > top)
			return WHISKER_CALIB_BEYOND;
	}
	return WHISKER_CALIB_INSIDE;
}

/* ------------------------------------------------------------------ */
/* Datasheet figures (whisker(7), eq 12, 21; ANSI/ISA-S37.1 terms)    */
/* ------------------------------------------------------------------ */

void whisker_report_defaults(whisker_report_opts *o)
{
	o->dv = o->noise = o->theta_max = o->v_sat = o->u_noise = NAN;
	o->k_noise = 2;
}

whisker_status whisker_noise_sd(const double *v, size_t n, double *mean,
                                double *sd, whisker_error *err)
{
	double m = 0, s = 0;
	if (n < 2)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "a still-water record needs at least 2 samples, not %zu", n);
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(v[i]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "sample %zu is not finite", i + 1);
		m += v[i];
	}
	m /= (double)n;
	for (size_t i = 0; i < n; i++)
		s += (v[i] - m) * (v[i] - m);
	if (mean)
		*mean = m;
	*sd = sqrt(s / (double)(n - 1));
	return WHISKER_OK;
}

/* the SD s of n normal samples: (n - 1) s^2/sigma^2 is chi^2 with n - 1
 * degrees of freedom, so var(s^2) = 2 sigma^4/(n - 1) and, to first
 * order, u(s)/s = 1/sqrt(2 (n - 1)) */
double whisker_noise_sd_u(double sd, size_t n)
{
	return n >= 2 ? sd / sqrt(2.0 * (double)(n - 1)) : NAN;
}

whisker_status whisker_calib_report(const whisker_calibration *c,
                                    const whisker_report_opts *o,
                                    whisker_report *r, whisker_error *err)
{
	whisker_status st;
	double a = c->a, stiff, u_dv = NAN;

	memset(r, 0, sizeof *r);
	r->dv = r->noise = r->umin = r->umax = r->u_umin = r->range = r->span = r->range_check = NAN;
	r->u_noise = NAN;
	r->linearity = c->linearity;
	r->hysteresis = c->hysteresis;
	r->repeatability = c->repeatability;
	if ((st = whisker_calibration_inverse(c, NAN, NAN, &r->inv, err)))
		return st;
	if (isfinite(o->dv) && o->dv > 0)
		r->dv = o->dv;
	else if (isfinite(o->noise) && o->noise > 0) {
		r->dv = o->k_noise * o->noise;
		u_dv = o->k_noise * o->u_noise; /* NAN when not known */
	} else
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "the threshold speed needs a resolution (--resolution) or the noise of a still-water record");
	/* reading noise of the inverse prediction: measured, else dv/k */
	r->noise = whisker_calibration_noise(c, o->noise);
	if (isfinite(o->noise) && o->noise == r->noise)
		r->u_noise = o->u_noise;
	if (!(r->noise > 0))
		r->noise = r->dv / o->k_noise;
	r->inv.noise = r->noise;
	r->u_a = c->u_a;
	/* theta = a U^2/(C l) */
	stiff = fabs(r->inv.Cl);
	whisker_speed_limits(a, r->inv.v0, fabs(a), stiff, o->theta_max, o->v_sat, r->dv, &r->umin, &r->umax);
	if (isfinite(r->umax)) {
		double ua;
		whisker_speed_limits(a, r->inv.v0, fabs(a), stiff, o->theta_max, NAN, NAN, NULL, &ua);
		r->umax_by = (isfinite(ua) && ua == r->umax) ? WHISKER_UMAX_ANGLE : WHISKER_UMAX_VOLTAGE;
	}
	/* umin = sqrt(dv/|a|): u(umin)/umin = (1/2) sqrt((u_a/a)^2 + (u_dv/dv)^2),
	 * the second term only when dv came from a noise of known u */
	{
		double ra = c->u_a / fabs(a), rd = isfinite(u_dv) ? u_dv / r->dv : 0;
		r->u_umin = isfinite(c->u_a) ? 0.5 * r->umin * sqrt(ra * ra + rd * rd) : NAN;
	}
	r->range = r->umax / r->umin;
	r->span = r->umax - r->umin;
	/* eq 21: U_max/U_min = sqrt(C l theta_max/dv) when the angle limits */
	if (r->umax_by == WHISKER_UMAX_ANGLE)
		r->range_check = sqrt(stiff * o->theta_max / r->dv);
	return WHISKER_OK;
}

void whisker_calib_report_at(const whisker_report *r, double U,
                             whisker_report_speed *out)
{
	const whisker_inverse *inv = &r->inv;
	double a = inv->a, Ug;

	out->speed = U;
	out->S = whisker_sensitivity(a, U);
	out->u_S = isfinite(r->u_a) ? 2 * fabs(U) * r->u_a : NAN;
	out->dU = U != 0 ? r->dv / (2 * fabs(a) * fabs(U)) : INFINITY; /* eq 12 */
	out->v = inv->v0 + a * U * fabs(U);
	whisker_calib_invert(inv, out->v, &out->theta, &Ug, &out->u_U);
}

#define RF(f) offsetof(whisker_report, f)
static const char *const umax_names[] = { "", "angle", "voltage", NULL };
static const whisker_column report_cols[] = {
	{ "resolution", "V", "voltage resolution dv used for the threshold", WHISKER_COL_NUM, RF(dv), 0, NULL },
	{ "noise", "V", "reading noise used for u_U", WHISKER_COL_NUM, RF(noise), 0, NULL },
	{ "u_noise", "V", "standard uncertainty of the noise SD (a still-water record's; empty: not known)", WHISKER_COL_NUM, RF(u_noise), 0, NULL },
	{ "umin", "m/s", "threshold speed sqrt(dv/|a|)", WHISKER_COL_NUM, RF(umin), 0, NULL },
	{ "u_umin", "m/s", "standard uncertainty of umin (from u_a and u_noise)", WHISKER_COL_NUM, RF(u_umin), 0, NULL },
	{ "umax", "m/s", "saturation speed (max-angle or saturation voltage)", WHISKER_COL_NUM, RF(umax), 0, NULL },
	{ "umax_by", NULL, "what sets umax: angle or voltage", WHISKER_COL_ENUM, RF(umax_by), 0, umax_names },
	{ "range", "1", "dynamic range umax/umin", WHISKER_COL_NUM, RF(range), 0, NULL },
	{ "span", "m/s", "span umax - umin", WHISKER_COL_NUM, RF(span), 0, NULL },
	{ "range_check", "1", "sqrt(C l theta_max/dv) of whisker(7) eq 21 (when the angle limits)", WHISKER_COL_NUM, RF(range_check), 0, NULL },
	{ "linearity", "1", "bench: largest residual of the line, % of full-scale output", WHISKER_COL_NUM, RF(linearity), 0, NULL },
	{ "hysteresis", "1", "bench: largest unloading - loading difference, % of full-scale output", WHISKER_COL_NUM, RF(hysteresis), 0, NULL },
	{ "repeatability", "1", "bench: spread of the sweeps' lines, % of full-scale output", WHISKER_COL_NUM, RF(repeatability), 0, NULL },
};
#undef RF
#define SF(f) offsetof(whisker_report_speed, f)
static const whisker_column speed_cols[] = {
	{ "speed", "m/s", "flow speed U of this row", WHISKER_COL_NUM, SF(speed), 0, NULL },
	{ "sensitivity", "V s/m", "sensitivity dv/dU = 2 a |U|", WHISKER_COL_NUM, SF(S), 0, NULL },
	{ "u_sensitivity", "V s/m", "standard uncertainty of the sensitivity", WHISKER_COL_NUM, SF(u_S), 0, NULL },
	{ "resolution_speed", "m/s", "smallest resolvable speed step dv/(2 |a| U)", WHISKER_COL_NUM, SF(dU), 0, NULL },
	{ "u_U", "m/s", "inverse-prediction uncertainty of U read at this speed", WHISKER_COL_NUM, SF(u_U), 0, NULL },
	{ "theta", "rad", "deflection at this speed", WHISKER_COL_NUM, SF(theta), 0, NULL },
	{ "v", "V", "voltage at this speed", WHISKER_COL_NUM, SF(v), 0, NULL },
};
#undef SF
#define AF(f) offsetof(whisker_apply_row, f)
static const whisker_column apply_cols[] = {
	{ "t", "s", "time, as read", WHISKER_COL_NUM, AF(t), 0, NULL },
	{ "v", "V", "voltage, as read", WHISKER_COL_NUM, AF(v), 0, NULL },
	{ "v_filtered", "V", "low-passed voltage (with --lowpass)", WHISKER_COL_NUM, AF(v_filtered), 1 + AF(has_filter), NULL },
	{ "theta", "rad", "deflection (v - v0)/(C l)", WHISKER_COL_NUM, AF(theta), 0, NULL },
	{ "U", "m/s", "flow speed from v = v0 + a U|U| (negative: reversed flow)", WHISKER_COL_NUM, AF(U), 0, NULL },
	{ "u_U", "m/s", "inverse-prediction uncertainty of U", WHISKER_COL_NUM, AF(u_U), 0, NULL },
	{ "below_threshold", "1", "1 when |U| is below the threshold speed", WHISKER_COL_INT, AF(below), 1 + AF(has_flag), NULL },
};
#undef AF

const whisker_column *whisker_report_columns(size_t *n)
{
	*n = sizeof report_cols / sizeof report_cols[0];
	return report_cols;
}

const whisker_column *whisker_report_speed_columns(size_t *n)
{
	*n = sizeof speed_cols / sizeof speed_cols[0];
	return speed_cols;
}

const whisker_column *whisker_apply_columns(size_t *n)
{
	*n = sizeof apply_cols / sizeof apply_cols[0];
	return apply_cols;
}
