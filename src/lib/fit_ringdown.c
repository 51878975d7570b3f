/* fit_ringdown.c - damping, frequency and inertia from an impulse
 * ring-down (whisker(7), RING-DOWN FIT, eq 23 and 24).
 *
 * theta(t) = e^(-sigma tau) (a cos wd tau + b sin wd tau) + c + d tau,
 * tau = t - t0; A = hypot(a, b), phi = atan2(-b, a).
 *
 * Steps: a first start past the last held, ramped or energy-gaining lobe
 * (clipped flat tops excluded), omega_d from the spectrum peak, omega_d
 * and sigma refined by
 * complex demodulation (phase slope, log-envelope regression), linear
 * parameters by least squares, then NLopt LD_LBFGS on the full model with
 * analytic gradients in coordinates whitened by the Gauss-Newton matrix
 * (Gauss-Newton outer rounds, NLopt inner minimisation); the window is
 * then extended back to the release (rd_extend) and a record without an
 * identifiable ring-down refused (rd_identifiable).  Standard errors
 * from s^2 (J^T J)^-1 at the optimum.  On uniform samples the model is
 * evaluated by a complex-rotation recurrence, re-anchored every
 * RD_ANCHOR samples; non-uniform time uses exp/cos/sin per sample. */
#include "whisker.h"
#include "fit_linalg.h"
#include "rd_kernel.h"
#include "warnings_internal.h"

#include <fftw3.h>
#include <math.h>
#include <nlopt.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RD_FFT_MAX 32768    /* samples in the spectrum estimate            */
#define RD_SUB_MAX 65536    /* samples of the first (subsampled) stage     */
#define RD_MAXROUND 8       /* Gauss-Newton rounds per stage               */
#define RD_NEWTON_TOL 1e-2  /* Newton decrement (standard errors) to stop  */

void whisker_rd_defaults(whisker_rd_opts *o)
{
	memset(o, 0, sizeof *o);
	o->t_from = o->t_to = NAN;
	o->drift = 1;
	o->detect_clip = 1;
	o->allow_exponential = 1;
	o->xtol = 1e-3;
	o->maxeval = 500;
	o->J = o->u_J = NAN;
	o->medium_known = 1;
	o->K = o->u_K = NAN;
	o->b2ell2 = 0;
	o->settle = 0.02;
}

/* ------------------------------------------------------------------ */
/* The problem and one pass over the data                              */
/* ------------------------------------------------------------------ */

typedef struct {
	const double *t, *y;
	const unsigned char *clip; /* 1: sample excluded (NULL: none)   */
	size_t i0, i1, q;          /* samples i0, i0+q, ... < i1         */
	double t0, dt;             /* origin; step of the uniform grid   */
	int uniform;
	int expo;                  /* exponential model                  */
	int drift;
	int np;                    /* number of parameters               */
	size_t nobs;               /* samples that enter                 */
	int nevals;
} rd_prob;

static size_t count_obs(const rd_prob *P)
{
	if (!P->clip)
		return (P->i1 - P->i0 + P->q - 1) / P->q;
	size_t n = 0;
	for (size_t i = P->i0; i < P->i1; i += P->q)
		n += !(P->clip && P->clip[i]);
	return n;
}

/* F = 1/2 sum r^2, r = y - m.  g = dF/dp (may be NULL), H = J^T J (may be
 * NULL; full symmetric on return).  Returns HUGE_VAL on overflow. */
static double rd_pass(rd_prob *P, const double *p, double *g, double *H)
{
	rd_span S = { P->t, P->y, P->clip, P->i0, P->i1, P->q, P->t0, P->dt,
	              P->uniform, P->expo, P->drift, P->np };
	P->nevals++;
	return whisker_rd_pass_(&S, p, g, H);
}

/* Linear parameters (a, b, c, d) or (A, c, d) for fixed sigma, w by least
 * squares; returns F or HUGE_VAL. */
static double rd_linear(rd_prob *P, double *p)
{
	int np = P->np, nl = np - (P->expo ? 1 : 2);
	int idx[FIT_MAXP], m = 0;
	double H[FIT_MAXP * FIT_MAXP], g[FIT_MAXP], A[FIT_MAXP * FIT_MAXP], rhs[FIT_MAXP];

	for (int j = 0; j < np; j++)
		if (P->expo ? j != ES : (j != PS && j != PW))
			idx[m++] = j;
	/* the model is linear in these: one pass at zero gives H and -J^T y */
	double p0[FIT_MAXP];
	memcpy(p0, p, sizeof(double) * (size_t)np);
	for (int j = 0; j < m; j++)
		p0[idx[j]] = 0;
	if (rd_pass(P, p0, g, H) == HUGE_VAL)
		return HUGE_VAL;
	for (int j = 0; j < nl; j++) {
		rhs[j] = -g[idx[j]];
		for (int k = 0; k < nl; k++)
			A[j * nl + k] = H[idx[j] * np + idx[k]];
	}
	for (int j = 0; j < nl; j++)
		A[j * nl + j] *= 1 + 1e-12;
	if (fit_spd_solve(A, nl, rhs))
		return HUGE_VAL;
	for (int j = 0; j < nl; j++)
		p[idx[j]] = rhs[j];
	return rd_pass(P, p, NULL, NULL);
}

/* ------------------------------------------------------------------ */
/* NLopt refinement in whitened coordinates                            */
/* ------------------------------------------------------------------ */

typedef struct {
	rd_prob *P;
	double pref[FIT_MAXP], dsc[FIT_MAXP], L[FIT_MAXP * FIT_MAXP];
	double s2; /* objective scale (noise variance)  */
	double ptmp[FIT_MAXP];
} rd_white;

static void white_to_p(const rd_white *W, const double *x, double *p)
{
	int n = W->P->np;
	double v[FIT_MAXP];
	memcpy(v, x, sizeof(double) * (size_t)n);
	fit_ltsolve(W->L, n, v);
	double s = sqrt(W->s2);
	for (int j = 0; j < n; j++)
		p[j] = W->pref[j] + s * W->dsc[j] * v[j];
}

static double white_obj(unsigned n, const double *x, double *grad, void *data)
{
	rd_white *W = data;
	double gp[FIT_MAXP];
	white_to_p(W, x, W->ptmp);
	double F = rd_pass(W->P, W->ptmp, grad ? gp : NULL, NULL);
	if (F == HUGE_VAL) {
		if (grad)
			for (unsigned j = 0; j < n; j++)
				grad[j] = 0;
		return HUGE_VAL;
	}
	if (grad) {
		double s = sqrt(W->s2);
		for (unsigned j = 0; j < n; j++)
			gp[j] *= W->dsc[j] / s;
		fit_lsolve(W->L, (int)n, gp);
		memcpy(grad, gp, sizeof(double) * n);
	}
	return F / W->s2;
}

/* Gauss-Newton matrix at p, equilibrated and factored into W. */
static int white_setup(rd_white *W, const double *p, double F, const double *H)
{
	int n = W->P->np;
	memcpy(W->pref, p, sizeof(double) * (size_t)n);
	for (int j = 0; j < n; j++)
		W->dsc[j] = H[j * n + j] > 0 ? 1 / sqrt(H[j * n + j]) : 1;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			W->L[i * n + j] = H[i * n + j] * W->dsc[i] * W->dsc[j] *
			                  (i == j ? 1 + 1e-12 : 1);
	if (fit_cholesky(W->L, n))
		return -1;
	size_t dof = W->P->nobs > (size_t)n ? W->P->nobs - (size_t)n : 1;
	W->s2 = 2 * F / (double)dof;
	if (!(W->s2 > 0))
		W->s2 = 1e-300;
	return 0;
}

/* Newton decrement in standard errors: sqrt(g^T H^-1 g / s2). */
static double newton_decrement(const rd_white *W, const double *g)
{
	int n = W->P->np;
	double v[FIT_MAXP];
	for (int j = 0; j < n; j++)
		v[j] = g[j] * W->dsc[j];
	fit_lsolve(W->L, n, v);
	double s = 0;
	for (int j = 0; j < n; j++)
		s += v[j] * v[j];
	return sqrt(s / W->s2);
}

/* Minimise over P from p (updated).  H returns J^T J at the optimum. */
static whisker_status rd_refine(rd_prob *P, double *p, const whisker_rd_opts *o,
                                const double *Hinit, double *H, double *Fout,
                                int *code, int *rounds, whisker_error *err)
{
	int n = P->np;
	double g[FIT_MAXP];
	rd_white W;

	memset(&W, 0, sizeof W);
	W.P = P;
	P->nobs = count_obs(P);
	if (P->nobs <= (size_t)n + 2)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "free decay has %zu sample%s, too few to fit %d parameters",
		                    P->nobs, P->nobs == 1 ? "" : "s", n);
	/* Hinit: a Gauss-Newton matrix from a subsample, scaled, good enough
	 * to whiten the first round (saves a pass over the full data) */
	double F;
	if (Hinit) {
		/* NLopt's first evaluation gives F at p: use the subsample's
		 * scaled F (passed in *Fout) for the objective scale meanwhile */
		F = *Fout;
		memset(g, 0, sizeof g);
		memcpy(H, Hinit, sizeof(double) * (size_t)(n * n));
	} else {
		F = rd_pass(P, p, g, H);
	}
	double Fscale = 0; /* square of the signal scale, for the rounding floor */
	for (size_t i = P->i0; i < P->i1; i += P->q * 64 + 1)
		Fscale = fmax(Fscale, P->y[i] * P->y[i]);
	if (F == HUGE_VAL)
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "ring-down fit: model overflows at the initial estimate");
	for (int round = 0; round < RD_MAXROUND; round++) {
		if (white_setup(&W, p, F, H))
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "ring-down fit did not converge: its parameters are not identifiable in this window (singular Jacobian)");
		double dec = newton_decrement(&W, g);
		*rounds = round;
		if (dec < RD_NEWTON_TOL && !(Hinit && round == 0))
			break;
		nlopt_opt opt = nlopt_create(NLOPT_LD_LBFGS, (unsigned)n);
		if (!opt)
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "NLopt: out of memory");
		double x[FIT_MAXP] = { 0 }, fmin = 0;
		nlopt_result rc = nlopt_set_min_objective(opt, white_obj, &W);
		if (rc > 0) rc = nlopt_set_xtol_abs1(opt, o->xtol);
		if (rc > 0) rc = nlopt_set_ftol_abs(opt, 1e-7);
		if (rc > 0) rc = nlopt_set_maxeval(opt, o->maxeval);
		if (rc > 0) rc = nlopt_set_vector_storage(opt, (unsigned)n);
		if (rc <= 0) {
			nlopt_destroy(opt);
			return whisker_fail(err, WHISKER_EINTERNAL, NULL, 0, NULL,
			                    "NLopt set-up failed: %s", nlopt_result_to_string(rc));
		}
		rc = nlopt_optimize(opt, x, &fmin);
		nlopt_destroy(opt);
		*code = (int)rc;
		/* roundoff-limited at the optimum is normal for an exact quadratic
		 * model; accept it when the objective improved */
		if (rc < 0 && rc != NLOPT_ROUNDOFF_LIMITED) {
			/* a failure after a previous round that already reached the
			 * optimum to 0.1 standard errors (or the rounding floor of a
			 * noise-free record) keeps that optimum */
			if (rc != NLOPT_OUT_OF_MEMORY && round > 0 &&
			    (dec < 0.1 || F <= 1e-24 * W.P->nobs * Fscale)) {
				*rounds = round;
				break;
			}
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "ring-down fit did not converge: the optimiser (NLopt) stopped with %s: the free-decay model does not follow this window (a contact or hold inside it?)",
			                    nlopt_result_to_string(rc));
		}
		double pn[FIT_MAXP];
		white_to_p(&W, x, pn);
		double Fn = rd_pass(P, pn, g, H);
		if (Fn == HUGE_VAL || (!(Hinit && round == 0) && !(Fn <= F * (1 + 1e-12)))) {
			/* no progress: keep p and its H */
			rd_pass(P, p, g, H);
			if (rc == NLOPT_ROUNDOFF_LIMITED || Fn == HUGE_VAL) {
				if (newton_decrement(&W, g) < 1e-2)
					break;
				return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
				                    "ring-down fit: NLopt: %s before convergence",
				                    nlopt_result_to_string(rc));
			}
			break;
		}
		memcpy(p, pn, sizeof(double) * (size_t)n);
		F = Fn;
		if (round == RD_MAXROUND - 1) {
			if (white_setup(&W, p, F, H) || newton_decrement(&W, g) > 1e-2)
				return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
				                    "ring-down fit did not converge in %d rounds",
				                    RD_MAXROUND);
		}
	}
	*Fout = F;
	return WHISKER_OK;
}

/* ------------------------------------------------------------------ */
/* Initial estimates                                                   */
/* ------------------------------------------------------------------ */

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* The k-th smallest of a[0 .. n) (k < n), in place: a[k] then holds
 * it, a[0 .. k) nothing larger and a[k + 1 .. n) nothing smaller (the
 * value a sort would put at k, in O(n) on average: Wirth's selection by
 * partition).  The values must not be NaN. */
static double select_kth(double *a, size_t n, size_t k)
{
	long l = 0, m = (long)n - 1, kk = (long)k;
	while (l < m) {
		double x = a[kk];
		long i = l, j = m;
		do {
			while (a[i] < x)
				i++;
			while (x < a[j])
				j--;
			if (i <= j) {
				double tmp = a[i];
				a[i] = a[j];
				a[j] = tmp;
				i++;
				j--;
			}
		} while (i <= j);
		if (j < kk)
			l = i;
		if (kk < i)
			m = j;
	}
	return a[k];
}

/* The median of a[0 .. n), n > 0, in place (the mean of the middle two
 * for even n). */
static double median_in(double *a, size_t n)
{
	double hi = select_kth(a, n, n / 2);
	if (n % 2)
		return hi;
	double lo = a[0];
	for (size_t i = 1; i < n / 2; i++)
		lo = fmax(lo, a[i]);
	return 0.5 * (lo + hi);
}

/* Median of y[i0..i1) (at most 4001 evenly spaced samples). */
static double median_of(const double *y, const unsigned char *clip, size_t i0, size_t i1)
{
	size_t m = i1 - i0, step = m > 4001 ? m / 4001 : 1, k = 0;
	double buf[4002];
	for (size_t i = i0; i < i1 && k < 4001; i += step)
		if (!(clip && clip[i]))
			buf[k++] = y[i];
	if (!k)
		return NAN;
	return median_in(buf, k);
}

/* Noise standard deviation from the MAD of second differences. */
static double noise_of(const double *y, size_t i0, size_t i1)
{
	size_t m = i1 - i0;
	if (m < 8)
		return NAN;
	size_t step = m > 12003 ? m / 4001 : 3, k = 0;
	double buf[4002];
	for (size_t i = i0 + 1; i + 1 < i1 && k < 4001; i += step)
		buf[k++] = fabs(y[i + 1] - 2 * y[i] + y[i - 1]);
	return select_kth(buf, k, k / 2) / (0.67449 * sqrt(6.0));
}

/* Noise standard deviation over a lag of L samples: the MAD, about its
 * median, of e_i = y[i + L] - r y[i], r >= 0 the least-squares ratio of
 * the two, scaled by sqrt(1 + r^2).  With L one period of a ring-down, a
 * decaying oscillation (y[i + L] = e^(-sigma P) y[i]) mostly drops out,
 * so does a drift's constant step; noise correlated over fewer than L
 * samples counts in full, where second differences see only its
 * high-frequency part (first-order autoregressive noise of lag-1
 * correlation 0.9 reads 0.26 x its sd in them). */
static double noise_lag(const double *y, size_t i0, size_t i1, size_t L)
{
	if (L < 1 || i1 < i0 + L + 8)
		return NAN;
	size_t m = i1 - i0 - L, step = m > 4001 ? m / 4001 : 1, k = 0;
	double buf[4002], a[4002], sab = 0, saa = 0, ma = 0, mb = 0;
	for (size_t i = i0; i + L < i1 && k < 4001; i += step) {
		a[k] = y[i];
		buf[k] = y[i + L];
		ma += a[k];
		mb += buf[k];
		k++;
	}
	ma /= (double)k;
	mb /= (double)k;
	for (size_t j = 0; j < k; j++) {
		sab += (a[j] - ma) * (buf[j] - mb);
		saa += (a[j] - ma) * (a[j] - ma);
	}
	double r = saa > 0 && sab > 0 ? sab / saa : 0;
	for (size_t j = 0; j < k; j++)
		buf[j] -= r * a[j];
	double med = select_kth(buf, k, k / 2);
	for (size_t j = 0; j < k; j++)
		buf[j] = fabs(buf[j] - med);
	return select_kth(buf, k, k / 2) / (0.67449 * sqrt(1 + r * r));
}

/* Standard deviation of y about its least-squares line over [i0, i1),
 * from the MAD. */
static double spread_line(const double *t, const double *y, size_t i0, size_t i1)
{
	size_t m = i1 - i0, step = m > 4001 ? m / 4001 : 1, k = 0;
	double buf[4002], st = 0, sy = 0, stt = 0, sty = 0, tm = t[i0];
	if (m < 8)
		return NAN;
	for (size_t i = i0; i < i1; i++) {
		double x = t[i] - tm;
		st += x; sy += y[i]; stt += x * x; sty += x * y[i];
	}
	double n = (double)m, den = n * stt - st * st;
	double b1 = den > 0 ? (n * sty - st * sy) / den : 0, b0 = (sy - b1 * st) / n;
	for (size_t i = i0; i < i1 && k < 4001; i += step)
		buf[k++] = y[i] - (b0 + b1 * (t[i] - tm));
	double med = select_kth(buf, k, k / 2);
	for (size_t j = 0; j < k; j++)
		buf[j] = fabs(buf[j] - med);
	return select_kth(buf, k, k / 2) / 0.67449;
}

/* FFTW's plans, one per power-of-two length 2^k (made on first use and
 * kept: making one computes its twiddle factors, which would cost more
 * than the transform).  FFTW's planner is not thread-safe, the execution
 * of a plan on new arrays is: plans are made under this lock. */
#define RD_FFT_LOG2 17
static pthread_mutex_t rd_fft_lock = PTHREAD_MUTEX_INITIALIZER;
static fftw_plan rd_fft_plan[RD_FFT_LOG2 + 1];

/* The power |X_k|^2, k = 0 .. n/2, of the DFT of the real x[0 .. n) (n a
 * power of 2 up to 2^RD_FFT_LOG2; x from fftw_malloc, may be
 * overwritten) into pw[0 .. n/2] (FFTW, real to complex).  -1 when out of
 * memory. */
static int power_spectrum(double *x, size_t n, double *pw)
{
	int k = 0;
	while (((size_t)1 << k) < n)
		k++;
	if (k > RD_FFT_LOG2 || ((size_t)1 << k) != n)
		return -1;
	fftw_complex *X = fftw_malloc(sizeof *X * (n / 2 + 1));
	if (!X)
		return -1;
	pthread_mutex_lock(&rd_fft_lock);
	if (!rd_fft_plan[k])
		rd_fft_plan[k] = fftw_plan_dft_r2c_1d((int)n, x, X, FFTW_ESTIMATE | FFTW_DESTROY_INPUT);
	fftw_plan pl = rd_fft_plan[k];
	pthread_mutex_unlock(&rd_fft_lock);
	if (!pl) {
		fftw_free(X);
		return -1;
	}
	/* the same alignment as the plan's arrays: both from fftw_malloc */
	fftw_execute_dft_r2c(pl, x, X);
	for (size_t j = 0; j <= n / 2; j++)
		pw[j] = X[j][0] * X[j][0] + X[j][1] * X[j][1];
	fftw_free(X);
	return 0;
}

/* Angular frequency of the spectrum peak of the first m samples of the
 * window (box-averaged by up to 8, linearly resampled when non-uniform,
 * detrended, zero-padded x2, parabolic interpolation); *score: the peak's
 * significance (below).  Returns 0 when the peak is at DC. */
static double spectrum_window(const rd_prob *P, double base, size_t m, double *score,
                              whisker_status *st)
{
	size_t box = (m + RD_FFT_MAX - 1) / RD_FFT_MAX;
	if (box > 8)
		box = 8;
	if (box < 1)
		box = 1;
	size_t nb = m / box;
	if (nb > RD_FFT_MAX)
		nb = RD_FFT_MAX;
	size_t nfft = 1;
	while (nfft < 2 * nb)
		nfft <<= 1;
	double *re = fftw_malloc(nfft * sizeof *re), *pw = malloc((nfft / 2 + 1) * sizeof *pw);
	if (!re || !pw) {
		fftw_free(re); free(pw);
		*st = WHISKER_ENOMEM;
		return 0;
	}
	double span = P->t[P->i0 + nb * box - 1] - P->t0;
	double h = span / (double)(nb * box - 1) * (double)box; /* box step */
	if (P->uniform) {
		for (size_t k = 0; k < nb; k++) {
			double s = 0;
			for (size_t j = 0; j < box; j++)
				s += P->y[P->i0 + k * box + j];
			re[k] = s / (double)box - base;
		}
	} else {
		size_t i = P->i0;
		for (size_t k = 0; k < nb; k++) {
			double tt = P->t0 + (double)k * h;
			while (i + 2 < P->i1 && P->t[i + 1] < tt)
				i++;
			double f = (tt - P->t[i]) / (P->t[i + 1] - P->t[i]);
			f = f < 0 ? 0 : f > 1 ? 1 : f;
			re[k] = P->y[i] + f * (P->y[i + 1] - P->y[i]) - base;
		}
	}
	/* remove a straight line so drift does not leak into low bins */
	double sx = 0, sy = 0, sxx = 0, sxy = 0;
	for (size_t k = 0; k < nb; k++) {
		double x = (double)k;
		sx += x; sy += re[k]; sxx += x * x; sxy += x * re[k];
	}
	double den = (double)nb * sxx - sx * sx;
	double sl = den > 0 ? ((double)nb * sxy - sx * sy) / den : 0;
	double ic = (sy - sl * sx) / (double)nb;
	for (size_t k = 0; k < nb; k++)
		re[k] -= ic + sl * (double)k;
	memset(re + nb, 0, (nfft - nb) * sizeof *re);
	int fail = power_spectrum(re, nfft, pw);
	fftw_free(re);
	if (fail) {
		free(pw);
		*st = WHISKER_ENOMEM;
		return 0;
	}
	size_t kb = 0;
	double best = -1;
	for (size_t k = 1; k < nfft / 2; k++)
		if (pw[k] > best) {
			best = pw[k];
			kb = k;
		}
	double kk = (double)kb;
	if (kb >= 1 && kb + 1 < nfft / 2) {
		double a = sqrt(pw[kb - 1]), b = sqrt(best), c = sqrt(pw[kb + 1]);
		double dd = a - 2 * b + c;
		if (dd < 0)
			kk += 0.5 * (a - c) / dd;
	}
	/* the significance of the peak: the power of noise over the median
	 * (ln 2 x the mean) beats q ln 2 x the median in one bin with
	 * probability e^(-q ln 2), in one of the nk bins with about nk times
	 * that; *score = -ln of that (~0 for a window of noise) */
	size_t nk = nfft / 2 - 1;
	double med = select_kth(pw + 1, nk, nk / 2);
	*score = med > 0 ? M_LN2 * best / med - log((double)nk) : HUGE_VAL;
	free(pw);
	*st = WHISKER_OK;
	if (kb < 2)
		return 0;
	return 2 * M_PI * kk / ((double)nfft * h);
}

#define RD_SPEC_MIN 64   /* the shortest window of spectrum_peak          */
#define RD_SPEC_GAIN 8   /* more significant than the whole's by e^8       */
#define RD_SPEC_HOLD 4   /* the decay lies within 4 x that window          */

/* Angular frequency of the spectrum peak of the window, 0 at DC.  A
 * ring-down much shorter than its window (a long record, most of it
 * baseline) holds a peak that the noise of the whole window drowns (a
 * 20 Hz, zeta 0.3 decay of 0.1 s at 15 dB in 10 s at 2 kHz: its peak
 * stands no higher than noise would, score -0.9; over the first 618
 * samples 22): of the window's first halves, quarters, ... (down to
 * RD_SPEC_MIN samples) the one whose peak is the most significant, when
 * that is more so than the whole window's by RD_SPEC_GAIN.  *span: then
 * RD_SPEC_HOLD x that window's length (where the decay lies: the initial
 * estimates look there), else 0; *sig (may be NULL): the significance of
 * the peak taken. */
static double spectrum_peak(const rd_prob *P, double base, size_t *span, double *sig,
                            whisker_status *st)
{
	size_t m = P->i1 - P->i0;
	double score, w = spectrum_window(P, base, m, &score, st);
	double best = score + RD_SPEC_GAIN;
	*span = 0;
	for (size_t L = m / 2; !*st && score < RD_SPEC_GAIN && L >= RD_SPEC_MIN; L /= 2) {
		double s2, w2 = spectrum_window(P, base, L, &s2, st);
		if (!*st && s2 > best) {
			best = s2;
			w = w2;
			*span = RD_SPEC_HOLD * L < m ? RD_SPEC_HOLD * L : 0;
		}
	}
	if (sig)
		*sig = *span ? best : score;
	return *st ? 0 : w;
}

/* Complex demodulation at w: per block of about one cycle (>= 8 samples),
 * Z = mean((y - c - d tau) e^(-i w tau)) ~ (A/2) e^(-sigma tau) e^(i((wd - w) tau + phi)).
 * Blocks whose |Z| is below 4 noise standard errors are dropped; the
 * first such block after three good ones ends the list (the envelope has
 * reached the noise).  Uniform samples rotate e^(-i w h) per sample. */
typedef struct {
	size_t n;
	double *t, *l, *a, *w; /* mean time, ln|Z|, unwrapped arg Z, weight */
} rd_demod;

static void demod_free(rd_demod *D)
{
	free(D->t);
	memset(D, 0, sizeof *D);
}

static int demodulate(const rd_prob *P, double w, double c, double d,
                      double noise, rd_demod *D)
{
	double period = 2 * M_PI / w, h = P->dt;
	size_t per = (size_t)(period / h + 0.5), blk;
	memset(D, 0, sizeof *D);
	if (per < 1)
		per = 1;
	blk = per;
	while (blk < 8)
		blk += per;
	size_t m = P->i1 - P->i0, nblk = m / blk;
	if (nblk < 3)
		return 0;
	D->t = malloc(nblk * 4 * sizeof *D->t);
	if (!D->t)
		return -1;
	D->l = D->t + nblk; D->a = D->l + nblk; D->w = D->a + nblk;
	double cr = cos(w * h), sr = -sin(w * h);
	size_t nu = 0;
	for (size_t bk = 0; bk < nblk; bk++) {
		double zr = 0, zi = 0, st = 0;
		size_t cnt = 0, ib = P->i0 + bk * blk;
		double tb = P->t[ib] - P->t0;
		double er = cos(w * tb), ei = -sin(w * tb); /* e^(-i w tau) */
		for (size_t j = 0; j < blk; j++) {
			size_t i = ib + j;
			double tau = P->t[i] - P->t0;
			if (!P->uniform) {
				er = cos(w * tau);
				ei = -sin(w * tau);
			}
			if (!(P->clip && P->clip[i])) {
				double r = P->y[i] - c - d * tau;
				zr += r * er;
				zi += r * ei;
				st += tau;
				cnt++;
			}
			if (P->uniform) {
				double nr = er * cr - ei * sr;
				ei = er * sr + ei * cr;
				er = nr;
			}
		}
		if (cnt < blk / 2 + 1)
			continue;
		zr /= (double)cnt; zi /= (double)cnt; st /= (double)cnt;
		double mag = hypot(zr, zi), se = noise / sqrt(2.0 * (double)cnt);
		if (mag < 4 * se) {
			if (nu >= 3)
				break;
			continue;
		}
		D->t[nu] = st;
		D->l[nu] = log(mag);
		D->a[nu] = atan2(zi, zr);
		D->w[nu] = mag * mag / (se * se);
		nu++;
	}
	for (size_t k = 1; k < nu; k++) {
		double dph = D->a[k] - D->a[k - 1];
		D->a[k] -= 2 * M_PI * floor(dph / (2 * M_PI) + 0.5);
	}
	D->n = nu;
	return (int)nu;
}

/* Weighted regressions over blocks [k0, k1): sigma = -d ln|Z|/dt with its
 * standard error, dw = d arg Z/dt (= wd - w).  Returns 0 when < 3 blocks. */
static int demod_slopes(const rd_demod *D, size_t k0, size_t k1,
                        double *sigma, double *u_sigma, double *dw)
{
	if (k1 > D->n)
		k1 = D->n;
	if (k1 < k0 + 3)
		return 0;
	double sw = 0, st = 0, sl = 0, sa = 0;
	for (size_t k = k0; k < k1; k++) {
		sw += D->w[k]; st += D->w[k] * D->t[k];
		sl += D->w[k] * D->l[k]; sa += D->w[k] * D->a[k];
	}
	double tm = st / sw, lm = sl / sw, am = sa / sw, stt = 0, stl = 0, sta = 0;
	for (size_t k = k0; k < k1; k++) {
		double e = D->t[k] - tm;
		stt += D->w[k] * e * e;
		stl += D->w[k] * e * (D->l[k] - lm);
		sta += D->w[k] * e * (D->a[k] - am);
	}
	if (!(stt > 0))
		return 0;
	*sigma = -stl / stt;
	*u_sigma = 1 / sqrt(stt);
	*dw = sta / stt;
	return (int)(k1 - k0);
}

/* ------------------------------------------------------------------ */
/* The fit                                                              */
/* ------------------------------------------------------------------ */

static double var2(double gs, double gw, const double *c)
{
	return gs * gs * c[0] + 2 * gs * gw * c[1] + gw * gw * c[2];
}

static size_t lower_index(const double *t, size_t n, double x)
{
	size_t lo = 0, hi = n;
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;
		if (t[mid] < x)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo;
}

double whisker_rd_eval(const whisker_rd_fit *r, double t)
{
	double tau = t - r->t0, e = exp(-r->sigma * tau);
	double osc = r->model == WHISKER_RD_OSCILLATING ?
	             r->amp * e * cos(r->wd * tau + r->phase) : r->amp * e;
	return osc + r->offset + r->drift * tau;
}

static int rd_warm_refit(rd_prob *P, double *p, double *H, double *F);

/* Fit with model (oscillating or exponential) from p; fills H, F. */
static whisker_status fit_stage(rd_prob *P, double *p, const whisker_rd_opts *o,
                                double *H, double *F, whisker_rd_fit *r,
                                whisker_error *err)
{
	whisker_status st;
	int code = 0, rounds = 0;
	size_t m = P->i1 - P->i0;

	P->nevals = 0;
	if (m > 2 * RD_SUB_MAX) {
		/* stage 1 on every q-th sample: a valid least-squares problem of
		 * its own that brings the full fit within a round or two */
		rd_prob S = *P;
		S.q = m / RD_SUB_MAX;
		st = rd_refine(&S, p, o, NULL, H, F, &code, &rounds, err);
		if (st)
			return st;
		/* the full data from there by Gauss-Newton steps (2 or 3 passes:
		 * the subsample's optimum lies within a few of the full data's
		 * standard errors), to the same Newton decrement as rd_refine
		 * ends at; else rd_refine from the subsample's scaled matrix */
		double pw[FIT_MAXP], Hw[FIT_MAXP * FIT_MAXP], Fw;
		memcpy(pw, p, sizeof pw);
		int warm = rd_warm_refit(P, pw, Hw, &Fw);
		P->nevals += S.nevals;
		if (!warm) {
			memcpy(p, pw, sizeof pw);
			memcpy(H, Hw, sizeof Hw);
			*F = Fw;
			r->nlopt_code = code;
			r->nevals = P->nevals;
			r->rounds = rounds;
			return WHISKER_OK;
		}
		double Hs[FIT_MAXP * FIT_MAXP], sc = (double)count_obs(P) / (double)S.nobs;
		for (int j = 0; j < P->np * P->np; j++)
			Hs[j] = H[j] * sc;
		*F *= sc;
		st = rd_refine(P, p, o, Hs, H, F, &code, &rounds, err);
	} else {
		st = rd_refine(P, p, o, NULL, H, F, &code, &rounds, err);
	}
	r->nlopt_code = code;
	r->nevals = P->nevals;
	r->rounds = rounds;
	return st;
}

/* ------------------------------------------------------------------ */
/* The phases of whisker_fit_ringdown                                   */
/* ------------------------------------------------------------------ */

#define RD_MIN_SAMPLES 16     /* samples a window or a free decay needs    */
#define RD_CLIP_RUN 3         /* samples at an extreme that make it a clip  */
#define RD_CLIP_EPS 1e-12     /* "at the extreme", relative to the range   */
#define RD_QUANT_SAME 0.05    /* quantised: > 5 % of neighbours equal      */
#define RD_TAIL_FRAC_SHORT (1 - 1.0 / 16) /* (or of the last 1/16, below) */
#define RD_TAIL_FRAC 0.75     /* the baseline is the median of the last    */
                              /* quarter of the window                      */
#define RD_NOISE_FLOOR 1e-9   /* noise floor relative to the range         */
#define RD_GRID_MAX 8192      /* samples of the initial-estimate grids      */
#define RD_GRID_NZ 16         /* zeta grid: RD_GRID_NZ points from ...      */
#define RD_GRID_Z0 0.003      /* ... RD_GRID_Z0 to RD_GRID_Z0 * RD_GRID_ZR,  */
#define RD_GRID_ZR 300.0      /* log-spaced, capped at RD_GRID_ZMAX         */
#define RD_GRID_ZMAX 0.95
#define RD_GRID_NW 6          /* wd grid: +-RD_GRID_NW steps of ...         */
#define RD_GRID_DW 0.05       /* ... 5 % around the demodulated wd         */
#define RD_NYQUIST 0.8     /* fd within 80 % of the Nyquist frequency: noise */
#define RD_CENSOR_RMS 3       /* model within 3 rms of a clip level: dropped */
#define RD_CENSOR_KEEP 0.5    /* ... unless that leaves < half the samples   */
#define RD_WD_SE 3            /* wd resolved: wd > 3 standard errors        */
#define RD_WD_SIGMA 0.2       /* and wd >= 0.2 sigma (not overdamped)       */
#define RD_EXP_NOISE 5        /* log-envelope samples above 5 noise sd      */
#define RD_EXP_DECAYS 3       /* default sigma: 3 e-folds over the window   */
#define RD_EXP_NS 8           /* sigma grid: 2^(k/2), |k| <= RD_EXP_NS      */
#define RD_PEAK_NOISE 3       /* a peak counts above 3 x residual rms       */
#define RD_SCHANGE 0.2        /* sigma change along the record (W10) ...    */
#define RD_SCHANGE_SE 3       /* ... beyond 20 % and 3 standard errors      */
#define RD_R2_MIN 0.99        /* W10: R^2 below this                        */
#define RD_PEAKS_MIN 5        /* W10: fewer ring-down peaks than this       */
#define RD_FS_FD 20           /* W10: sampling below 20 fd                  */
#define RD_COARSE_ZETA 0.1    /* ... severe with zeta above 0.1             */
#define RD_SETTLE 0.02        /* default settling fraction for ts_eps       */

/* One fit's state, passed from phase to phase. */
typedef struct {
	const double *t, *y;
	size_t n;
	const whisker_rd_opts *o;
	whisker_rd_fit *r;
	size_t w0, w1;             /* window [w0, w1) of the input           */
	double ymax, ymin, range;  /* extremes of the window                 */
	unsigned char *clip;       /* excluded samples (NULL: none)          */
	int chi, clo;              /* the top or the bottom is clipped       */
	size_t s0;                 /* first start, inside the free decay      */
	size_t *lpk, nlpk;         /* peaks of the big lobes                   */
	double noise_w;            /* noise sd over the window's second half  */
	double noise_lobe;         /* noise sd the lobes must beat, and the   */
	size_t lag;                /* period in samples it was read over (0: */
	                           /* noise_w; rd_noise_lobe)                */
	int lobe_spec;             /* lobe_hw holds rd_lobe_spectrum's half   */
	size_t lobe_hw;            /* width for the whole window (rd_noise_lobe) */
	size_t irel;               /* detected release (first free sample)    */
	double base, noise;        /* tail median; noise standard deviation  */
	double w;                  /* spectral estimate of wd, rad/s         */
	size_t span;               /* > 0: the decay lies in the first span  */
	                           /* samples of a longer window (the initial */
	                           /* estimates look there; spectrum_peak)    */
	rd_prob P;
	double p[FIT_MAXP], H[FIT_MAXP * FIT_MAXP], F;
	int oscillating;
	int sigma_drifts;          /* sigma changes along the record (W10)   */
	double tail_frac;          /* the baseline's tail: from this fraction */
	                           /* of the window on                        */
	int quantised;             /* steps of the ADC above the noise       */
	int late_start;            /* the first start fell in the last 16    */
	                           /* samples                                 */
	int censored;              /* the clip levels censor most samples    */
	double cov[FIT_MAXP * FIT_MAXP];
	double rho, gcorr;         /* residual lag-1 autocorrelation; the   */
	                           /* variance factor it gave the errors    */
	const double *seed;        /* a replicate's (sigma, wd) to start the */
	                           /* oscillating fits from (rd_bootstrap_full) */
	int full;                  /* errors from replicates of the whole fit */
	int wgrid;                 /* the window's time grid: uniform with a */
	                           /* margin (1), not (-1), not looked at (0) */
} rd_fit;

/* Finite samples, strictly increasing time. */
static whisker_status rd_check_input(const double *t, const double *y, size_t n,
                                     whisker_error *err)
{
	if (n < RD_MIN_SAMPLES)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "ring-down has %zu sample%s; at least 16 are needed",
		                    n, n == 1 ? "" : "s");
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(t[i]) || !isfinite(y[i]))
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "sample %zu is not finite", i + 1);
		if (i && !(t[i] > t[i - 1])) {
			char a[WHISKER_NUMBUF], b[WHISKER_NUMBUF];
			whisker_format_double(t[i], 0, a);
			whisker_format_double(t[i - 1], 0, b);
			return whisker_fail(err, WHISKER_EDATA, NULL, (long)(i + 1), NULL,
			                    "time is not strictly increasing (t = %s after %s)", a, b);
		}
	}
	return WHISKER_OK;
}

/* Window from the options, and its extremes. */
static whisker_status rd_window(rd_fit *C, whisker_error *err)
{
	const whisker_rd_opts *o = C->o;
	const double *t = C->t, *y = C->y;
	size_t n = C->n;

	C->w0 = 0;
	C->w1 = n;
	if (isfinite(o->t_from))
		C->w0 = lower_index(t, n, o->t_from);
	if (isfinite(o->t_to))
		C->w1 = lower_index(t, n, o->t_to + 1e-12 * fabs(o->t_to));
	if (C->w1 < C->w0 + RD_MIN_SAMPLES)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "the window from %g s to %g s holds fewer than 16 samples",
		                    isfinite(o->t_from) ? o->t_from : t[0],
		                    isfinite(o->t_to) ? o->t_to : t[n - 1]);
	C->ymax = C->ymin = y[C->w0];
	size_t same = 0;
	for (size_t i = C->w0; i < C->w1; i++) {
		if (y[i] > C->ymax)
			C->ymax = y[i];
		if (y[i] < C->ymin)
			C->ymin = y[i];
		same += i > C->w0 && y[i] == y[i - 1];
	}
	C->range = C->ymax - C->ymin;
	/* a coarse ADC: many neighbours exactly equal (noise below a step) */
	C->quantised = (double)same > RD_QUANT_SAME * (double)(C->w1 - C->w0);
	if (!(C->range > 0))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "the signal is constant: no ring-down");
	return WHISKER_OK;
}

/* Clipped flat tops: >= RD_CLIP_RUN samples exactly at the window's max
 * or min are excluded. */
static whisker_status rd_clipping(rd_fit *C, whisker_error *err)
{
	const double *y = C->y;
	if (!C->o->detect_clip)
		return WHISKER_OK;
	double eps = RD_CLIP_EPS * C->range;
	size_t nhi = 0, nlo = 0;
	for (size_t i = C->w0; i < C->w1; i++) {
		nhi += y[i] >= C->ymax - eps;
		nlo += y[i] <= C->ymin + eps;
	}
	C->chi = nhi >= RD_CLIP_RUN;
	C->clo = nlo >= RD_CLIP_RUN;
	if (!C->chi && !C->clo)
		return WHISKER_OK;
	C->clip = calloc(C->n, 1);
	if (!C->clip)
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	for (size_t i = C->w0; i < C->w1; i++)
		if ((C->chi && y[i] >= C->ymax - eps) || (C->clo && y[i] <= C->ymin + eps))
			C->clip[i] = 1;
	return WHISKER_OK;
}

/* Lobes of y - base: the sign switches when y leaves the band of
 * +-RD_LOBE_HYST noise sd on the other side.  A lobe counts when it peaks
 * beyond RD_LOBE_SIG noise sd; its dwell is the time between its first and
 * last sample above half its peak (a third of a period for a free
 * oscillation, longer for a hold or a ramp), its level the mean of those
 * samples. */
typedef struct {
	size_t i0, i1;   /* samples [i0, i1)                          */
	double peak, level, dwell;
	size_t ipeak;    /* the peak                                    */
	size_t last_hi;  /* last sample above RD_LOBE_START x level    */
} rd_lobe;

#define RD_LOBE_HYST 3    /* sign band, noise sd                           */
#define RD_LOBE_SIG 6     /* a lobe counts beyond 6 noise sd               */
#define RD_LOBE_BIG 0.25  /* candidates peak at >= 1/4 of the largest lobe */
#define RD_LOBE_LONG 1.3  /* held: dwell > 1.3 x the median of the big    */
                          /* lobes and of the (up to 8) later lobes       */
#define RD_LOBE_LATER 8   /* ... of up to 8 later lobes                    */
#define RD_LOBE_GROW 1.25 /* a lobe 1.25 x its predecessor: a contact     */
#define RD_LOBE_NORMAL 1.15 /* a normal (free) lobe after a contact          */
#define RD_MISFIT 1.2      /* retry later when rms > 1.2 x the noise ...   */
#define RD_RETRY 4         /* ... up to 4 times, with >= 4 big lobes left, */
#define RD_RETRY_LOBES 4
#define RD_RETRY_GAIN 0.9  /* keeping a later fit whose rms is < 0.9 x     */
#define RD_FALLBACK_BOX 256 /* no lobe: box of 1/256 of the window         */
#define RD_LOBE_SLOPE_SE 3 /* drift line: slope beyond 3 standard errors   */
#define RD_LOBE_QUIET 4   /* drift line: tail residual below 2 noise sd    */
#define RD_LOBE_POOR 16   /* below 16 noise sd: lobes of a moving average */
#define RD_LOBE_SMOOTH 12 /* over 1/12 of the spectrum's period          */
#define RD_LOBE_START 0.7 /* the fit starts after the lobe's last sample   */
                          /* above 0.7 x its level (past the release)      */

static void lobe_stats(const double *y, const double *t, double b0, double b1,
                       const unsigned char *clip, rd_lobe *L)
{
	double half = 0.5 * L->peak, sum = 0;
	size_t first = L->i1, last = L->i0, cnt = 0;
	for (size_t i = L->i0; i < L->i1; i++) {
		double e = fabs(y[i] - (b0 + b1 * t[i]));
		if (e >= half) {
			if (first == L->i1)
				first = i;
			last = i;
			sum += e;
			cnt++;
		}
	}
	L->level = cnt ? sum / (double)cnt : L->peak;
	L->dwell = first < L->i1 ? t[last] - t[first] : 0;
	L->last_hi = L->i0;
	for (size_t i = L->i0; i < L->i1; i++)
		if (fabs(y[i] - (b0 + b1 * t[i])) >= RD_LOBE_START * L->level && !(clip && clip[i] == 1))
			L->last_hi = i;
}

/* What rd_lobe_find saw: the moving average's half width (0: none),
 * whether a lobe was held (or outgrew the one before), the big lobes, the
 * last one's last sample above its level. */
typedef struct {
	size_t hw;
	int held;
	size_t nbig, last_hi;
} rd_lobe_info;

/* The spectrum peak of the window's samples [i0, w1) (uniform time
 * step: the window's mean), *sig its significance (spectrum_peak), and
 * the half width of a moving average over 1/12 of its period (*hw; 0
 * when there is no peak above DC). */
static double rd_lobe_spectrum(const rd_fit *C, size_t i0, double *sig, size_t *hw,
                               whisker_status *st)
{
	rd_prob S;
	memset(&S, 0, sizeof S);
	S.t = C->t; S.y = C->y; S.i0 = i0; S.i1 = C->w1; S.q = 1; S.t0 = C->t[i0];
	S.uniform = 1;
	size_t span;
	double w = spectrum_peak(&S, C->base, &span, sig, st);
	double dt = (C->t[C->w1 - 1] - C->t[C->w0]) / (double)(C->w1 - C->w0 - 1);
	*hw = *st == WHISKER_OK && w > 0 ? (size_t)(2 * M_PI / w / dt / (2 * RD_LOBE_SMOOTH)) : 0;
	return w;
}

/* A sample inside the last free decay, to start the first fit from: past
 * the level of the last held (long) lobe, or of the first big lobe when
 * none is held; (size_t)-1 when no lobe stands above the noise or out of
 * memory (*nomem).  hw_set: the moving average's half width at a poor
 * SNR, (size_t)-1 for 1/24 of the spectrum's period. */
static size_t rd_lobe_find(rd_fit *C, size_t hw_set, int *nomem, rd_lobe_info *I)
{
	const double *y = C->y, *t = C->t;
	double h = RD_LOBE_HYST * C->noise_lobe;
	size_t cap = 64, nl = 0, w0 = C->w0, w1 = C->w1, res = (size_t)-1;
	rd_lobe *L = malloc(cap * sizeof *L);
	int state = 0;
	double b0, b1;

	*nomem = 0;
	if (!L) {
		*nomem = 1;
		return res;
	}
	/* the baseline (offset and drift): a straight line through the tail */
	{
		size_t i0 = w0 + (size_t)((double)(w1 - w0) * C->tail_frac);
		double sw = 0, st = 0, sy = 0, stt = 0, sty = 0, tm = t[i0];
		for (size_t i = i0; i < w1; i++) {
			if (C->clip && C->clip[i])
				continue;
			double x = t[i] - tm;
			sw++; st += x; sy += y[i]; stt += x * x; sty += x * y[i];
		}
		double den = sw * stt - st * st;
		b1 = sw >= 3 && den > 0 ? (sw * sty - st * sy) / den : 0;
		b0 = sw > 0 ? (sy - b1 * st) / sw - b1 * tm : C->base;
		/* the line only where it explains a quiet tail (a drift, halving
		 * the variance or with a significant slope; not a ring-down still
		 * going on): else the tail median */
		double ss_line = 0, ss_med = 0;
		for (size_t i = i0; i < w1; i++) {
			if (C->clip && C->clip[i])
				continue;
			double e1 = y[i] - (b0 + b1 * t[i]), e0 = y[i] - C->base;
			ss_line += e1 * e1;
			ss_med += e0 * e0;
		}
		double sxx = sw > 0 ? stt - st * st / sw : 0;
		double se_b1 = sw > 3 && sxx > 0 ? sqrt(ss_line / (sw - 2) / sxx) : INFINITY;
		if (!(sw > 3 && (ss_line < 0.5 * ss_med || fabs(b1) > RD_LOBE_SLOPE_SE * se_b1) &&
		      ss_line / sw < RD_LOBE_QUIET * C->noise_lobe * C->noise_lobe)) {
			b0 = C->base;
			b1 = 0;
		}
	}
	/* at a poor SNR the holds and the free swings after them hardly rise
	 * above the 6 sd a lobe needs: the lobes of a centred moving average
	 * over ~1/12 of the spectrum's period (its noise sd falls as the
	 * root of the width, the swing hardly) */
	double nsd = C->noise_lobe;
	double *ys = NULL;
	{
		double big_raw = 0;
		for (size_t i = w0; i < w1; i++)
			if (!(C->clip && C->clip[i]))
				big_raw = fmax(big_raw, fabs(y[i] - (b0 + b1 * t[i])));
		size_t hw = 0;
		if (big_raw < RD_LOBE_POOR * C->noise_lobe && hw_set != (size_t)-1) {
			hw = hw_set;
		} else if (big_raw < RD_LOBE_POOR * C->noise_lobe) {
			whisker_status st2 = WHISKER_OK;
			double sig;
			/* a replicate (rd_bootstrap_full): the fit's wd */
			if (C->seed) {
				double dt = (t[w1 - 1] - t[w0]) / (double)(w1 - w0 - 1);
				if (fabs(C->seed[PW]) > 0)
					hw = (size_t)(2 * M_PI / fabs(C->seed[PW]) / dt / (2 * RD_LOBE_SMOOTH));
			} else if (C->lobe_spec) {
				hw = C->lobe_hw; /* rd_noise_lobe's spectrum of the window */
			} else {
				rd_lobe_spectrum(C, w0, &sig, &hw, &st2);
			}
			if (hw > (w1 - w0) / 16)
				hw = (w1 - w0) / 16;
		}
		I->hw = hw;
		if (hw >= 1 && (ys = malloc(C->n * sizeof *ys)) != NULL) {
			double sum = 0;
			size_t a = w0, b = w0; /* the box [a, b) around i */
			for (size_t i = w0; i < w1; i++) {
				size_t lo = i >= w0 + hw ? i - hw : w0, hi = i + hw + 1 < w1 ? i + hw + 1 : w1;
				while (b < hi)
					sum += y[b++];
				while (a < lo)
					sum -= y[a++];
				ys[i] = sum / (double)(b - a);
			}
			nsd = C->noise / sqrt(2.0 * (double)hw + 1);
			/* correlated noise averages down less: as it reads in
			 * the average itself */
			if (C->lag) {
				double nq = noise_lag(ys, w0 + (w1 - w0) / 2, w1, C->lag);
				if (nq > nsd)
					nsd = nq;
			}
			y = ys;
			h = RD_LOBE_HYST * nsd;
		}
	}
#define LOBE_E(i) (y[i] - (b0 + b1 * t[i]))
	for (size_t i = w0; i < w1; i++) {
		double e = LOBE_E(i);
		int sgn = e > h ? 1 : e < -h ? -1 : 0;
		if (sgn && sgn != state) {
			if (nl == cap) {
				rd_lobe *L2 = realloc(L, 2 * cap * sizeof *L);
				if (!L2) {
					free(L);
					free(ys);
					*nomem = 1;
					return res;
				}
				L = L2;
				cap *= 2;
			}
			if (nl)
				L[nl - 1].i1 = i;
			L[nl].i0 = i;
			L[nl].i1 = w1;
			L[nl].peak = 0;
			nl++;
			state = sgn;
		}
		if (nl && fabs(e) > L[nl - 1].peak) {
			L[nl - 1].peak = fabs(e);
			L[nl - 1].ipeak = i;
		}
	}
	/* keep the lobes above the noise */
	size_t ns = 0;
	double big = 0;
	for (size_t k = 0; k < nl; k++)
		if (L[k].peak >= RD_LOBE_SIG * nsd) {
			L[ns] = L[k];
			lobe_stats(y, t, b0, b1, C->clip, &L[ns]);
			big = fmax(big, L[ns].peak);
			ns++;
		}
	/* the big lobes' peaks, for a later start (rd_retry_later) */
	C->lpk = malloc((ns ? ns : 1) * sizeof *C->lpk);
	if (!C->lpk) {
		free(L);
		free(ys);
		*nomem = 1;
		return res;
	}
	C->nlpk = 0;
	for (size_t k = 0; k < ns; k++)
		if (L[k].peak >= RD_LOBE_BIG * big)
			C->lpk[C->nlpk++] = L[k].ipeak;
	/* the typical dwell of the big lobes (mostly free ones) */
	double ref = 0;
	{
		size_t nb = 0;
		double *d = malloc((ns ? ns : 1) * sizeof *d);
		if (!d) {
			free(L);
			free(ys);
			*nomem = 1;
			return res;
		}
		for (size_t k = 0; k < ns; k++)
			if (L[k].peak >= RD_LOBE_BIG * big)
				d[nb++] = L[k].dwell;
		if (nb)
			ref = median_in(d, nb);
		free(d);
	}
	size_t pick = (size_t)-1;
	for (size_t k = ns; k-- > 0 && pick == (size_t)-1;) {
		if (L[k].peak < RD_LOBE_BIG * big || k + 1 >= ns || !(L[k].dwell > RD_LOBE_LONG * ref))
			continue;
		double d[RD_LOBE_LATER];
		size_t nd = 0;
		for (size_t j = k + 1; j < ns && nd < RD_LOBE_LATER; j++)
			d[nd++] = L[j].dwell;
		double med = median_in(d, nd);
		if (!(L[k].dwell > RD_LOBE_LONG * med))
			continue;
		/* one later lobe is a weak reference, its dwell as noisy as the
		 * lobe's own: the first lobe of a free decay at a poor SNR, with
		 * a single big lobe after it, looked held (a 20 Hz, zeta 0.3
		 * tap at 15 dB in a 10 s log: dwell 18 ms against 8 ms; the
		 * fit then started a lobe late and was refused).  Where the
		 * spectrum after the lobe has a significant peak, a held lobe
		 * must also outlast a free lobe of that period (a sine's lobe
		 * stays above half its peak for a third of a period) */
		if (nd == 1 && !C->seed && L[k].last_hi + RD_SPEC_MIN < w1) {
			whisker_status st2 = WHISKER_OK;
			size_t hw2;
			double sig2, w2 = rd_lobe_spectrum(C, L[k].last_hi, &sig2, &hw2, &st2);
			if (st2 == WHISKER_ENOMEM) {
				free(L);
				free(ys);
				*nomem = 1;
				return res;
			}
			if (!st2 && w2 > 0 && sig2 >= RD_SPEC_GAIN &&
			    !(L[k].dwell > RD_LOBE_LONG * (2 * M_PI / w2) / 3))
				continue;
		}
		pick = k;
	}
	/* or a big lobe that outgrows the free (not long) lobe before it: a
	 * free decay cannot gain energy, so a contact came in between */
	for (size_t k = ns; k-- > 1;) {
		if (pick != (size_t)-1 && k <= pick)
			break;
		if (L[k].peak >= RD_LOBE_BIG * big && L[k - 1].dwell <= RD_LOBE_LONG * ref &&
		    L[k].peak > RD_LOBE_GROW * L[k - 1].peak &&
		    L[k].peak - L[k - 1].peak > RD_LOBE_SIG * C->noise_lobe) {
			pick = k;
			break;
		}
	}
	I->held = pick != (size_t)-1;
	I->nbig = 0;
	for (size_t k = 0; k < ns; k++)
		if (L[k].peak >= RD_LOBE_BIG * big) {
			I->nbig++;
			I->last_hi = L[k].last_hi;
		}
	if (pick != (size_t)-1) {
		/* a contact can span several lobes: past the last long one, to
		 * the peak of the first normal lobe after it */
		size_t j = pick;
		while (j + 1 < ns && L[j + 1].dwell > RD_LOBE_NORMAL * ref)
			j++;
		if (j + 1 < ns && L[j + 1].peak >= RD_LOBE_BIG * big)
			res = L[j + 1].ipeak + 1;
		else
			res = L[j].last_hi + 1;
	} else {
		/* nothing held: after the peak of the largest lobe (a free decay
		 * peaks in its first cycle; an earlier big lobe may be the
		 * pre-trigger stretch off a tail baseline, and a start before the
		 * kick cannot be undone, while rd_extend recovers a late one) */
		for (size_t k = 0; k < ns; k++)
			if (L[k].peak >= big)
				pick = k;
		if (pick != (size_t)-1)
			res = L[pick].ipeak + 1;
	}
#undef LOBE_E
	free(L);
	free(ys);
	return res;
}

#define RD_LOBE_RESMOOTH 2 /* a free decay's period 2 x shorter than the whole's */
#define RD_LOBE_CYCLES 4   /* ... of which that stretch holds 4 or more      */

/* rd_lobe_find, and again with a narrower moving average where that one
 * was set by holds: at a poor SNR the spectrum of a record of several
 * holds peaks at their low frequency, and a moving average over 1/12 of
 * that period wipes out the free swings between and after them (two
 * 0.1 s holds at 12 dB, 20 Hz, zeta 0.3: 1/12 of 0.7 s); the big lobes
 * are then the holds, none longer than the others, and the first start
 * fell in the first hold.  With two or more big lobes, the spectrum
 * after the last of them (the last release and the free decay) gives the
 * period, when its peak is significant (not the noise after a noise
 * lobe), RD_LOBE_RESMOOTH x shorter and RD_LOBE_CYCLES x shorter than the
 * stretch (not the edge of a step); the lobes of that narrower
 * average count when they show a held lobe (a step of the baseline in
 * noise shows none, and stays refused). */
static size_t rd_lobe_start(rd_fit *C, int *nomem)
{
	rd_lobe_info I = { 0, 0, 0, 0 };
	size_t res = rd_lobe_find(C, (size_t)-1, nomem, &I);
	if (*nomem || C->seed || I.nbig < 2 || I.hw < 2 ||
	    I.last_hi + RD_SPEC_MIN > C->w1)
		return res;
	whisker_status st = WHISKER_OK;
	size_t hw;
	double sig, w = rd_lobe_spectrum(C, I.last_hi, &sig, &hw, &st);
	double dt = (C->t[C->w1 - 1] - C->t[C->w0]) / (double)(C->w1 - C->w0 - 1);
	if (st == WHISKER_ENOMEM)
		*nomem = 1;
	if (st || !(w > 0) || !(sig >= RD_SPEC_GAIN) ||
	    2 * M_PI / w > (double)(C->w1 - I.last_hi) * dt / RD_LOBE_CYCLES ||
	    !(hw * RD_LOBE_RESMOOTH < I.hw))
		return res;
	size_t *lpk = C->lpk, nlpk = C->nlpk;
	C->lpk = NULL;
	C->nlpk = 0;
	size_t res2 = rd_lobe_find(C, hw, nomem, &I);
	if (!*nomem && I.held) {
		free(lpk);
		return res2;
	}
	free(C->lpk);
	C->lpk = lpk;
	C->nlpk = nlpk;
	return res;
}

/* The free decay starts at sample i0: origin, grid step, uniform grid? */
static void rd_set_start(rd_fit *C, size_t i0)
{
	rd_prob *P = &C->P;
	const double *t = C->t;

	P->i0 = i0;
	P->t0 = t[i0];
	/* every stretch of a window uniform with a margin is uniform: its
	 * step from its ends, as whisker_rd_uniform_grid_ takes it, without
	 * a pass over its times (a long record's refits start at many
	 * samples) */
	if (!C->wgrid)
		C->wgrid = whisker_rd_uniform_margin_(t, C->w0, C->w1) ? 1 : -1;
	if (C->wgrid > 0 && i0 >= C->w0 && P->i1 <= C->w1 && P->i1 > i0 + 1) {
		P->dt = whisker_rd_grid_step_(t, i0, P->i1);
		P->uniform = 1;
	} else {
		P->uniform = whisker_rd_uniform_grid_(t, P->i0, P->i1, &P->dt);
	}
	C->r->uniform = P->uniform;
	C->r->fs = 1 / P->dt;
}

#define RD_COLOUR_READ 1.3 /* correlated noise: reads 1.3 x over a period  */
#define RD_COLOUR_RAW 1.2  /* ... and the spread is that noise's (no ring) */
#define RD_COLOUR_LAG 4    /* ... of 4 samples or more                    */
#define RD_COLOUR_SPAN 8   /* ... over 8 periods or more                  */
#define RD_COLOUR_STEADY 1.4 /* ... as much in both halves of those         */

/* C->noise_lobe and C->lag, the noise the lobes of the first start must
 * beat: second differences see only the high-frequency part of correlated
 * noise, and the slow swings of such noise after a kick passed for held
 * lobes (a 64.7 Hz kick at 5 kHz, 20 dB, rho 0.9, followed by 1.2 s of
 * it: the first start fell late in the record and 35 of 40 seeded
 * records were refused).  Where the window's second half holds
 * RD_COLOUR_SPAN periods (of the window's spectrum peak; a replicate's
 * wd) of noise alone, its noise over one period (noise_lag) reads
 * RD_COLOUR_READ x the second-difference value or more, agrees with its
 * spread about a line within RD_COLOUR_RAW (a ring, a hold or a ramp
 * there leaves the two apart) and alike in both halves of it: that
 * noise, else the second-difference value (lag 0).  -1: out of memory. */
static int rd_noise_lobe(rd_fit *C)
{
	size_t w0 = C->w0, w1 = C->w1;
	double dt = (C->t[w1 - 1] - C->t[w0]) / (double)(w1 - w0 - 1), w = 0;
	C->noise_lobe = C->noise;
	C->lag = 0;
	if (C->seed) {
		w = fabs(C->seed[PW]);
	} else {
		whisker_status st = WHISKER_OK;
		size_t hw;
		double sig;
		w = rd_lobe_spectrum(C, w0, &sig, &hw, &st);
		if (st == WHISKER_ENOMEM)
			return -1;
		C->lobe_spec = 1; /* rd_lobe_find takes the half width from it */
		C->lobe_hw = hw;
		if (st)
			w = 0;
	}
	if (!(w > 0 && dt > 0))
		return 0;
	double L = 2 * M_PI / w / dt;
	size_t i0 = w0 + (w1 - w0) / 2, im = i0 + (w1 - i0) / 2;
	if (!(L >= RD_COLOUR_LAG && L * RD_COLOUR_SPAN <= (double)(w1 - i0)))
		return 0;
	size_t lag = (size_t)(L + 0.5);
	double nl = noise_lag(C->y, i0, w1, lag), raw = spread_line(C->t, C->y, i0, w1);
	double na = noise_lag(C->y, i0, im, lag), nb = noise_lag(C->y, im, w1, lag);
	if (nl > RD_COLOUR_READ * C->noise && raw < RD_COLOUR_RAW * nl && nl < RD_COLOUR_RAW * raw &&
	    na < RD_COLOUR_STEADY * nb && nb < RD_COLOUR_STEADY * na) {
		C->noise_lobe = nl;
		C->lag = lag;
	}
	return 0;
}

/* Free decay, first start: after the last held lobe (rd_lobe_start;
 * extended back to the release later, rd_extend), or from --from. */
static whisker_status rd_free_decay(rd_fit *C, whisker_error *err)
{
	const whisker_rd_opts *o = C->o;
	const double *t = C->t, *y = C->y;
	size_t w0 = C->w0, w1 = C->w1;
	rd_prob *P = &C->P;

	memset(P, 0, sizeof *P);
	P->t = t; P->y = y; P->clip = C->clip; P->q = 1; P->drift = o->drift != 0;
	C->base = median_of(y, C->clip, w0 + (size_t)((double)(w1 - w0) * C->tail_frac), w1);
	if (!isfinite(C->base))
		C->base = median_of(y, NULL, w0, w1);
	size_t ia = w0;
	if (!isfinite(o->t_from)) {
		int nomem;
		C->noise = noise_of(y, w0 + (w1 - w0) / 2, w1);
		if (!(C->noise > 0))
			C->noise = RD_NOISE_FLOOR * C->range;
		C->noise_w = C->noise;
		if (rd_noise_lobe(C) < 0)
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		ia = rd_lobe_start(C, &nomem);
		if (nomem)
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		if (ia == (size_t)-1) {
			/* no lobe above the noise: after the largest excursion in
			 * the box (1/RD_FALLBACK_BOX of the window) of the largest
			 * mean excursion (a single noisy sample does not decide) */
			size_t b = (w1 - w0) / RD_FALLBACK_BOX, ib = w0;
			double big = -1, sum = 0;
			if (b < 1)
				b = 1;
			for (size_t i = w0; i < w1; i++) {
				sum += y[i] - C->base;
				if (i >= w0 + b)
					sum -= y[i - b] - C->base;
				if (i + 1 >= w0 + b && fabs(sum) > big) {
					big = fabs(sum);
					ib = i + 1 - b;
				}
			}
			/* after the largest sample of that box */
			double e = -1;
			ia = ib;
			for (size_t i = ib; i < ib + b && i < w1; i++)
				if (fabs(y[i] - C->base) > e) {
					e = fabs(y[i] - C->base);
					ia = i + 1;
				}
			if (ia >= w1)
				ia = w1 - 1;
		}
		while (ia + 1 < w1 && C->clip && C->clip[ia])
			ia++;
		if (ia >= w1)
			ia = w1 - 1;
	}
	C->s0 = ia;
	P->i1 = w1;
	return WHISKER_OK;
}

static whisker_status rd_fit_model(rd_fit *C, whisker_error *err);

/* The fit with the free decay from s0 (extended back to the release):
 * sampling grid, noise, spectral estimate of wd, the model. */
static whisker_status rd_fit_from(rd_fit *C, size_t s0, whisker_error *err)
{
	const double *t = C->t, *y = C->y;
	rd_prob *P = &C->P;
	whisker_status st;

	C->s0 = C->irel = s0;
	if (P->i1 < s0 + RD_MIN_SAMPLES)
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "no identifiable ring-down: the free decay after t = %g s holds fewer than 16 samples",
		                    t[s0]);
	rd_set_start(C, s0);
	size_t m = P->i1 - P->i0;

	C->noise = noise_of(y, P->i0 + m / 2, P->i1);
	if (!(C->noise > 0))
		C->noise = RD_NOISE_FLOOR * C->range;

	/* omega_d from the spectrum (a replicate, rd_bootstrap_full: the
	 * fit's) */
	st = WHISKER_OK;
	C->span = 0;
	C->w = C->seed ? fabs(C->seed[PW]) : spectrum_peak(P, C->base, &C->span, NULL, &st);
	if (st)
		return whisker_fail(err, st, NULL, 0, NULL, "out of memory");
	return rd_fit_model(C, err);
}

/* Fit a copy D of C from sample s0, with its own copy of the clip mask
 * (C stays as it was, but for *C->r, which D shares).  A failure, "out of
 * memory" included, is in *e2; free D.clip when it is not C's. */
static whisker_status rd_refit_copy(const rd_fit *C, size_t s0, rd_fit *D,
                                    whisker_error *e2)
{
	*D = *C;
	whisker_error_clear(e2);
	if (C->clip) {
		D->clip = malloc(C->n);
		if (!D->clip)
			return whisker_fail(e2, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		for (size_t i = 0; i < C->n; i++)
			D->clip[i] = C->clip[i] == 1;
		D->P.clip = D->clip;
	}
	return rd_fit_from(D, s0, e2);
}

/* A fit whose residual rms stays well above the noise spans something
 * the free-decay model cannot explain: a contact that did not show in the
 * lobes (a brief push, a release while moving).  Start later (at the
 * middle big lobe after s0) and extend back again; keep the later fit
 * when it explains the data markedly better. */
static whisker_status rd_retry_later(rd_fit *C, whisker_error *err)
{
	double rms = sqrt(2 * C->F / (double)C->P.nobs);

	for (int a = 0; a < RD_RETRY && rms > RD_MISFIT * C->noise_w; a++) {
		size_t k = 0;
		while (k < C->nlpk && C->lpk[k] <= C->s0)
			k++;
		if (C->nlpk - k < RD_RETRY_LOBES)
			break;
		size_t s1 = C->lpk[k + (C->nlpk - k) / 2] + 1;
		rd_fit D;
		whisker_rd_fit rsave = *C->r;
		whisker_error e2;
		whisker_status st = rd_refit_copy(C, s1, &D, &e2);
		if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL) {
			free(D.clip);
			if (err)
				*err = e2;
			return st;
		}
		double rms2 = st ? HUGE_VAL : sqrt(2 * D.F / (double)D.P.nobs);
		if (!(rms2 < RD_RETRY_GAIN * rms)) {
			free(D.clip);
			*C->r = rsave;
			break;
		}
		free(C->clip);
		*C = D;
		rms = rms2;
	}
	return WHISKER_OK;
}

static void rd_model_at(const rd_prob *P, const double *p, double tau,
                        double *m, double *acc);
#define RD_MBLOCK 64 /* model values per anchor of rd_model_run */
static void rd_model_run(const rd_prob *P, const double *p, const double *t,
                         size_t i, size_t k, double *m);

/* The fitted model at every sample of the window [i0, i1) into m[0 ..
 * i1 - i0), block by block from i0. */
static void rd_model_window(const rd_fit *C, double *m)
{
	const rd_prob *P = &C->P;
	for (size_t i = P->i0; i < P->i1; i += RD_MBLOCK)
		rd_model_run(P, C->p, C->t, i, P->i1 - i < RD_MBLOCK ? P->i1 - i : RD_MBLOCK, m + (i - P->i0));
}

#define RD_TRIM_GAIN 10  /* a head trimmed when baseline-then-model beats */
                         /* the model by 2 ln N + 10 noise variances      */
#define RD_TRIM_TRIES 2

/* Where the free decay starts within [lo, hi): the least-squares change
 * point c between the fitted baseline (offset and drift: the record
 * before a kick) on [lo, c) and the fitted model on [c, hi).  *gain: the
 * drop of the sum of squares against c = lo, in noise variances. */
static size_t rd_head_change(const rd_fit *C, size_t lo, size_t hi, double *gain)
{
	const rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y, *p = C->p;
	double s2 = C->noise_w * C->noise_w, d = 0, best = 0;
	double off = P->expo ? p[EC] : p[PC];
	double dr = P->drift ? p[P->np - 1] : 0;
	size_t kb = lo;

	double m[RD_MBLOCK];
	for (size_t i0 = lo; i0 < hi; i0 += RD_MBLOCK) {
		size_t k = hi - i0 < RD_MBLOCK ? hi - i0 : RD_MBLOCK;
		rd_model_run(P, p, t, i0, k, m);
		for (size_t j = 0; j < k; j++) {
			size_t i = i0 + j;
			if (C->clip && C->clip[i])
				continue;
			double tau = t[i] - P->t0, rb = y[i] - (off + dr * tau);
			d += rb * rb - (y[i] - m[j]) * (y[i] - m[j]);
			if (d < best) {
				best = d;
				kb = i + 1;
			}
		}
	}
	*gain = s2 > 0 ? -best / s2 : 0;
	return kb;
}

/* A window that starts with a stretch the model does not explain (the
 * pre-trigger stretch, off a baseline taken from the tail, chosen as the
 * first start, which rd_extend cannot undo): start after it, extend back
 * again, and keep the later fit when it explains the data better. */
static whisker_status rd_trim_start(rd_fit *C, whisker_error *err)
{
	for (int a = 0; a < RD_TRIM_TRIES; a++) {
		double gain;
		size_t k = rd_head_change(C, C->P.i0, C->P.i1, &gain);
		if (!(gain > 2 * log((double)C->P.nobs) + RD_TRIM_GAIN) ||
		    k + RD_MIN_SAMPLES > C->P.i1)
			break;
		double rms = sqrt(2 * C->F / (double)C->P.nobs);
		rd_fit D;
		whisker_rd_fit rsave = *C->r;
		whisker_error e2;
		whisker_status st = rd_refit_copy(C, k, &D, &e2);
		if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL) {
			free(D.clip);
			if (err)
				*err = e2;
			return st;
		}
		double rms2 = st ? HUGE_VAL : sqrt(2 * D.F / (double)D.P.nobs);
		if (!(rms2 < rms)) {
			free(D.clip);
			*C->r = rsave;
			break;
		}
		free(C->clip);
		*C = D;
	}
	return WHISKER_OK;
}

#define RD_LATER_CHI2 20    /* a later start moves (sigma, wd) by chi^2 > 20 */
#define RD_LATER_CHI2_EXP 16 /* (sigma alone, exponential: > 16)             */
#define RD_LATER_AMP 2      /* later starts while the model stays > 2 noise sd */
#define RD_LATER_AMP_GOOD 20 /* (at a good SNR: > 20, where the linearised  */
                             /* errors of a later start hold)                */
#define RD_LATER_MOVES 3    /* moves to a later start before refusing        */
#define RD_SPLIT_CHI2 6     /* split test: beyond 6 np residual variances    */
#define RD_SPLIT_ZETA 0.1   /* ... where zeta <= 0.1 (heavier damping: the   */
                            /* start choice decides, rd_start_spread)        */
#define RD_POOR_SNR 50      /* these checks where the fitted amplitude is    */
                            /* below 50 noise sd (the lobes and the release */
                            /* scan see the contacts above that)            */

/* A poor SNR: the fitted amplitude below RD_POOR_SNR noise sd. */
static int rd_poor_snr(const rd_fit *C)
{
	const double *p = C->p;
	double A = C->P.expo ? fabs(p[EA]) : hypot(p[PA], p[PB]);
	return !(A >= RD_POOR_SNR * C->noise_w);
}

/* Covariance of (sigma, wd) (exponential: sigma, 0) of a fit; -1 when
 * singular. */
static int rd_cov_sw(const rd_fit *C, double *V)
{
	const rd_prob *P = &C->P;
	double inv[FIT_MAXP * FIT_MAXP];
	if (fit_spd_inverse(C->H, P->np, inv) || P->nobs <= (size_t)P->np + 2)
		return -1;
	double s2 = 2 * C->F / (double)(P->nobs - (size_t)P->np);
	int js = P->expo ? ES : PS, jw = P->expo ? ES : PW;
	V[0] = inv[js * P->np + js] * s2;
	V[1] = P->expo ? 0 : inv[js * P->np + jw] * s2;
	V[2] = P->expo ? 1 : inv[jw * P->np + jw] * s2;
	return 0;
}

#define RD_WARM_IT 4    /* Gauss-Newton steps of a warm refit ...       */
#define RD_WARM_HALVE 3 /* ... each halved up to 3 times to lower F     */

/* The parameters of p (origin P->t0) for the origin P->t0 + dt: the same
 * curve, a u + b v = Re((a - i b) z) with z = e^((-sigma + i w) tau). */
static void rd_shift_origin(const rd_prob *P, double *p, double dt)
{
	if (P->expo) {
		p[EA] *= exp(-p[ES] * dt);
		p[EC] += P->drift ? p[ED] * dt : 0;
	} else {
		double e = exp(-p[PS] * dt), c = e * cos(p[PW] * dt), sn = e * sin(p[PW] * dt);
		double a = p[PA], b = p[PB];
		p[PA] = a * c + b * sn;
		p[PB] = b * c - a * sn;
		p[PC] += P->drift ? p[PD] * dt : 0;
	}
}

/* A refit of a nested window from the parameters of the fit of the whole
 * window (which differ from the nested window's optimum by a standard
 * error or so): full Gauss-Newton steps until the Newton decrement is
 * below RD_NEWTON_TOL standard errors, every step lowering F, as
 * rd_refine ends.  Returns -1 where it does not get there within
 * RD_WARM_IT steps (the caller then fits the window from scratch); p, H
 * and *F are then unspecified. */
static int rd_warm_refit(rd_prob *P, double *p, double *H, double *F)
{
	int n = P->np;
	double g[FIT_MAXP];
	rd_white W;

	memset(&W, 0, sizeof W);
	W.P = P;
	P->nevals = 0;
	P->nobs = count_obs(P);
	if (P->nobs <= (size_t)n + 2)
		return -1;
	double f = rd_pass(P, p, g, H);
	for (int it = 0; it <= RD_WARM_IT && f != HUGE_VAL; it++) {
		if (white_setup(&W, p, f, H))
			return -1;
		if (newton_decrement(&W, g) < RD_NEWTON_TOL) {
			*F = f;
			return 0;
		}
		if (it == RD_WARM_IT)
			break;
		/* the step -H^-1 g in whitened coordinates */
		double x[FIT_MAXP], pn[FIT_MAXP], gn[FIT_MAXP], Hn[FIT_MAXP * FIT_MAXP];
		for (int j = 0; j < n; j++)
			x[j] = -g[j] * W.dsc[j];
		fit_lsolve(W.L, n, x);
		fit_ltsolve(W.L, n, x);
		/* the full step, else halved (a window that holds little of
		 * the decay is far from linear over a standard error) */
		double fn = HUGE_VAL;
		for (int h = 0; h <= RD_WARM_HALVE && !(fn <= f * (1 + 1e-12)); h++) {
			for (int j = 0; j < n; j++)
				pn[j] = p[j] + ldexp(x[j], -h) * W.dsc[j];
			fn = rd_pass(P, pn, gn, Hn);
		}
		if (!(fn <= f * (1 + 1e-12)))
			return -1;
		memcpy(p, pn, sizeof(double) * (size_t)n);
		memcpy(g, gn, sizeof(double) * (size_t)n);
		memcpy(H, Hn, sizeof(double) * (size_t)(n * n));
		f = fn;
	}
	return -1;
}

/* Does the window hold a clipped sample? */
static int rd_window_clipped(const rd_fit *C)
{
	for (size_t i = C->P.i0; C->clip && i < C->P.i1; i++)
		if (C->clip[i])
			return 1;
	return 0;
}

/* A refit of C's model on [s, i1) into *D (a copy of C): from C's
 * parameters, else from scratch.  0 when it succeeded. */
static int rd_refit_at(const rd_fit *C, size_t s, size_t i1, rd_fit *D)
{
	whisker_error e2;
	whisker_error_clear(&e2);
	*D = *C;
	D->P.i1 = i1;
	rd_set_start(D, s);
	rd_shift_origin(&D->P, D->p, D->P.t0 - C->P.t0);
	if (!rd_warm_refit(&D->P, D->p, D->H, &D->F))
		return 0;
	memcpy(D->p, C->p, sizeof D->p);
	return rd_linear(&D->P, D->p) == HUGE_VAL ||
	       fit_stage(&D->P, D->p, C->o, D->H, &D->F, C->r, &e2) != WHISKER_OK;
}

/* The free decay seen from a later start s (the same model refitted on
 * [s, i1)) must agree with the fit from the start: its (sigma, wd) differ
 * by noise only, with the covariance of the difference var(later) -
 * var(full) (nested windows of one free decay).  A window whose head
 * holds something else (a contact the release scan missed at low SNR)
 * fails this.  A contact inside the window, released while moving, can
 * leave sigma and wd of the later start within their (wide) errors and
 * change only the phase and amplitude there: the head [i0, s) and the
 * tail [s, i1) fitted apart must not explain the data markedly better
 * than the one decay does (split test: the drop of the residual sum of
 * squares in residual variances of the split fits, chi^2 with np degrees
 * of freedom for one free decay).  At a good SNR (where the lobes and the
 * release scan see most contacts) the test is of wd alone: a contact on
 * a whisker still ringing (a second tap) leaves a window whose wd moves
 * at later starts, while an amplitude-dependent damping moves only sigma
 * (W10); the variance is scaled for correlated residuals as in
 * rd_covariance (slow wobble, filtered noise), later starts go only as
 * far as the model stays RD_LATER_AMP_GOOD noise sd high, and there is
 * no split test (any model imperfection explains more fitted apart).
 * Returns the chi^2 of the worst later start (*at: its sample; 0 and *at
 * = 0 when none applies), *split the largest split statistic (*at_split
 * its start). */
static double rd_colour_gain(const rd_fit *C, double *rho);
static double rd_later_chi2(rd_fit *C, size_t *at, double *split, size_t *at_split)
{
	const rd_prob *P = &C->P;
	const double *p = C->p, *t = C->t;
	double V0[3], worst = 0;
	int expo = P->expo;

	*at = *at_split = 0;
	*split = 0;
	if (rd_cov_sw(C, V0))
		return 0;
	int good = !rd_poor_snr(C);
	int split_ok = !good && !expo && p[PS] <= RD_SPLIT_ZETA * hypot(p[PS], p[PW]);
	double rate = expo ? p[ES] : p[PS];
	double A = expo ? fabs(p[EA]) : hypot(p[PA], p[PB]);
	double unit = expo ? 1 / p[ES] : 2 * M_PI / fabs(p[PW]);
	double tend = t[P->i1 - 1];
	whisker_rd_fit rsave = *C->r;
	double rho_g, gc = good ? rd_colour_gain(C, &rho_g) : 1;
	double amp = good ? RD_LATER_AMP_GOOD : RD_LATER_AMP;
	for (double c = 0.5 * unit; P->t0 + c < tend; c *= 2) {
		if (A * exp(-rate * c) < amp * C->noise_w)
			break;
		size_t s = lower_index(t, C->n, P->t0 + c);
		if (s + 3 * RD_MIN_SAMPLES > P->i1)
			break;
		rd_fit D;
		whisker_error e2;
		double V1[3];
		if (rd_refit_at(C, s, P->i1, &D) || rd_cov_sw(&D, V1))
			continue;
		double ds = D.p[expo ? ES : PS] - p[expo ? ES : PS];
		double dw = expo ? 0 : fabs(D.p[PW]) - fabs(p[PW]);
		double a = V1[0] - V0[0], b = V1[1] - V0[1], d = V1[2] - V0[2];
		/* nested windows: var(later) > var(full); where noise in the
		 * estimates breaks that, the later variance alone (smaller chi^2) */
		if (!(a > 0 && d > 0 && a * d - b * b > 0)) {
			a = V1[0]; b = V1[1]; d = V1[2];
		}
		double chi2 = good ? dw * dw / d / gc : expo ? ds * ds / a :
		              (d * ds * ds - 2 * b * ds * dw + a * dw * dw) / (a * d - b * b);
		/* a later window without noise (a quantised record's flat
		 * stretch: zero variance) says nothing */
		if (!isfinite(chi2))
			continue;
		if (chi2 > worst) {
			worst = chi2;
			*at = s;
		}
		/* the head alone, from the full fit's parameters */
		if (!split_ok)
			continue;
		rd_fit E = *C;
		E.P.i1 = s;
		rd_set_start(&E, P->i0);
		whisker_error_clear(&e2);
		if (s < P->i0 + RD_MIN_SAMPLES)
			continue;
		if (rd_warm_refit(&E.P, E.p, E.H, &E.F)) {
			memcpy(E.p, p, sizeof E.p);
			if (fit_stage(&E.P, E.p, C->o, E.H, &E.F, C->r, &e2))
				continue;
		}
		size_t nsplit = E.P.nobs + D.P.nobs;
		if (nsplit <= 2 * (size_t)P->np + 2)
			continue;
		double s2 = 2 * (E.F + D.F) / (double)(nsplit - 2 * (size_t)P->np);
		double lr = s2 > 0 ? 2 * (C->F - E.F - D.F) / s2 : 0;
		if (lr > *split) {
			*split = lr;
			*at_split = s;
		}
	}
	/* C itself is untouched (the refits are copies); the start-up
	 * fields they wrote to the result come back with it */
	*C->r = rsave;
	return worst;
}

/* Where rd_later_chi2 applies: a poor SNR, or an oscillating fit sampled
 * at 20 fd or more (below, the whole fit's replicates carry the start
 * choice, rd_bootstrap_full) whose record is not quantised above its
 * noise (an ADC step then sets the residuals, not the noise the
 * variances assume: later starts disagree by chance). */
static int rd_later_applies(const rd_fit *C)
{
	return rd_poor_snr(C) ||
	       (!C->P.expo && !C->quantised && 2 * M_PI / C->P.dt >= RD_FS_FD * fabs(C->p[PW]));
}

/* A fit that its own later samples contradict is not one free decay:
 * start at the later start that disagrees most (extending back to the
 * release again), up to RD_LATER_MOVES times; refuse when the
 * contradiction stays. */
static whisker_status rd_later_check(rd_fit *C, whisker_error *err)
{
	for (int a = 0; rd_later_applies(C); a++) {
		size_t at, at_split;
		double lim = C->P.expo ? RD_LATER_CHI2_EXP : RD_LATER_CHI2, split;
		double chi2 = rd_later_chi2(C, &at, &split, &at_split);
		double lim_split = RD_SPLIT_CHI2 * C->P.np;
		int by_split = split > lim_split && !(chi2 / lim >= split / lim_split);
		if (!(chi2 > lim) && !by_split)
			return WHISKER_OK;
		if (by_split)
			at = at_split;
		if (a == RD_LATER_MOVES && by_split)
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "no trustworthy ring-down: the decay fitted from t = %g s is not one free decay: fitted apart before and after t = %g s it explains %.3g residual variances more: the record holds more than one free decay (a contact, a push) that cannot be told apart at this noise",
			                    C->t[C->P.i0], C->t[at], split);
		if (a == RD_LATER_MOVES)
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "no trustworthy ring-down: the decay fitted from t = %g s is contradicted by its own later samples from t = %g s (chi^2 %.3g of %s): the record holds more than one free decay (a contact, a push) that %s",
			                    C->t[C->P.i0], C->t[at], chi2,
			                    !rd_poor_snr(C) ? "wd" : C->P.expo ? "sigma" : "sigma and wd",
			                    !rd_poor_snr(C) ? "the fit cannot tell apart (give --from after the last contact)" :
			                    "cannot be told apart at this noise");
		rd_fit D;
		whisker_rd_fit rsave = *C->r;
		whisker_error e2;
		whisker_status st = rd_refit_copy(C, at, &D, &e2);
		if (st) {
			if (D.clip != C->clip)
				free(D.clip);
			*C->r = rsave;
			if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL) {
				if (err)
					*err = e2;
				return st;
			}
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "no trustworthy ring-down: the decay fitted from t = %g s is contradicted by its own later samples from t = %g s (chi^2 %.3g), and these alone do not fit: %s",
			                    C->t[C->P.i0], C->t[at], chi2, e2.msg);
		}
		if (D.clip != C->clip)
			free(C->clip);
		*C = D;
	}
	return WHISKER_OK;
}

#define RD_BLOCKS 16       /* misfit: the window in 16 blocks; the last 4 */
#define RD_TAIL_BLOCKS 4   /* give the residual variance of the tail      */
#define RD_MISFIT_SD 5     /* a block's residual variance beyond 5 sd of  */
#define RD_MISFIT_AMP 0.2  /* the tail's, and its excess rms beyond 0.2 x */
                           /* the fitted amplitude: not one free decay    */

/* Does the model explain the head of the window as well as its tail?
 * Residual variance per block (RD_BLOCKS of the window) against that of
 * the last RD_TAIL_BLOCKS (noise, white or not: the effective sample
 * count from the tail's lag-1 autocorrelation).  A block whose excess is
 * both significant and a sizeable fraction of the fitted amplitude holds
 * what the free-decay model cannot follow (a contact, a second kick): a
 * nonlinear damping at a good SNR leaves a small excess (W10), a contact
 * at a poor SNR one of the order of the signal.  Returns the worst
 * block's excess rms over the amplitude (0: none), *at its start. */
static double rd_misfit(const rd_fit *C, size_t *at)
{
	const rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y, *p = C->p;
	size_t m = P->i1 - P->i0, bl = m / RD_BLOCKS;
	double ss[RD_BLOCKS] = { 0 }, cnt[RD_BLOCKS] = { 0 };
	double r_prev = NAN, sxy = 0, sxx = 0;

	*at = P->i0;
	if (bl < 8)
		return 0;
	double mv[RD_MBLOCK];
	size_t iend = P->i0 + bl * RD_BLOCKS, ia = P->i0, ka = 0;
	for (size_t i = P->i0, b = 0, bend = P->i0 + bl; i < iend; i++) {
		if (i == bend) {
			b++;
			bend += bl;
		}
		if (i == ia + ka) {
			ia = i;
			ka = iend - i < RD_MBLOCK ? iend - i : RD_MBLOCK;
			rd_model_run(P, p, t, ia, ka, mv);
		}
		if (C->clip && C->clip[i]) {
			r_prev = NAN;
			continue;
		}
		double e = y[i] - mv[i - ia];
		ss[b] += e * e;
		cnt[b]++;
		if (b >= RD_BLOCKS - RD_TAIL_BLOCKS) {
			if (isfinite(r_prev)) {
				sxy += e * r_prev;
				sxx += r_prev * r_prev;
			}
			r_prev = e;
		}
	}
	double st = 0, nt = 0;
	for (int b = RD_BLOCKS - RD_TAIL_BLOCKS; b < RD_BLOCKS; b++) {
		st += ss[b];
		nt += cnt[b];
	}
	if (nt < 16)
		return 0;
	double vt = st / nt, rho = sxx > 0 ? sxy / sxx : 0;
	if (rho < 0)
		rho = 0;
	if (rho > 0.98)
		rho = 0.98;
	double eff = (1 - rho) / (1 + rho);
	double A = P->expo ? fabs(p[EA]) : hypot(p[PA], p[PB]), worst = 0;
	/* the whole window against the noise of the raw signal (second
	 * differences, rd_free_decay): a model that follows nothing of it
	 * (a slow wobble through several contacts) leaves the tail as
	 * misfit as the head */
	{
		double nw = C->noise_w, v = 2 * C->F / (double)P->nobs;
		size_t k = m / 3 < 4001 ? m / 3 : 4001;
		double sd = sqrt(2 / (eff * (double)P->nobs) + 5.4 / (double)(k ? k : 1));
		double ex = sqrt(fmax(0, v - nw * nw)) / A;
		if (nw > 0 && v > nw * nw * (1 + RD_MISFIT_SD * sd) && ex > RD_MISFIT_AMP)
			worst = ex;
	}
	for (int b = 0; b < RD_BLOCKS - RD_TAIL_BLOCKS; b++) {
		if (cnt[b] < 8)
			continue;
		double vb = ss[b] / cnt[b];
		double sd = sqrt(2 / (eff * cnt[b]) + 2 / (eff * nt));
		double ex = sqrt(fmax(0, vb - vt)) / A;
		/* an exponential is the fallback for what does not oscillate:
		 * it must explain every block, an underdamped ring-down at a
		 * poor SNR leaves its oscillation in the residuals */
		double need = P->expo ? 0 : RD_MISFIT_AMP;
		if (vb > vt * (1 + RD_MISFIT_SD * sd) && ex > need && ex > worst) {
			worst = ex;
			*at = P->i0 + (size_t)b * bl;
		}
	}
	return worst;
}


#define RD_RUN_MIN 4        /* residual runs: stretches of 4, 8, 16, ...   */
#define RD_RUN_MARGIN 2.0   /* samples; beyond sqrt(2 ln M) + 2 (M of them) */

/* Does the model sit on one side of the data for a stretch where the
 * decay stands above the noise?  A record that is not a free decay (a
 * step of the baseline, a random walk, a push the release scan took for
 * the release) can leave the fitted amplitude above the noise and the
 * blocks of rd_misfit quiet while the residuals run: the largest
 * |sum r| / (s sqrt(L (1 + rho)/(1 - rho))) over the M stretches of L =
 * 4, 8, 16, ... samples (stride L/2) inside the first ln(A / 2 noise) /
 * sigma seconds (at least a period); rho the lag-1 autocorrelation of
 * the last quarter's residuals, s their rms.  For white residuals the
 * largest of M such normal scores stays below sqrt(2 ln M) (the largest
 * over 400 seeded ring-downs per corner: 2.9 .. 5.3); the limit adds
 * RD_RUN_MARGIN.  Returns the score over the limit (> 1: a run), *at and
 * *len the stretch; 0 where nothing applies, -1 out of memory. */
static double rd_run_score(const rd_fit *C, size_t *at, size_t *len)
{
	const rd_prob *P = &C->P;
	const double *y = C->y, *p = C->p;
	size_t m = P->i1 - P->i0;
	*at = P->i0;
	*len = 0;
	if (P->expo || m < 8 * RD_RUN_MIN)
		return 0;
	double A = hypot(p[PA], p[PB]), per = 2 * M_PI / fabs(p[PW]);
	double nz = C->noise_w > 0 ? C->noise_w : sqrt(2 * C->F / (double)P->nobs);
	double ta = A > 2 * nz ? log(A / (2 * nz)) / p[PS] : 0;
	if (!(ta >= per))
		ta = per;
	size_t na = ta / P->dt + 1 < (double)m ? (size_t)(ta / P->dt) + 1 : m;
	double *r = malloc((m + 1) * sizeof *r);
	if (!r)
		return -1;
	r[0] = 0;
	rd_model_window(C, r + 1);
	for (size_t q = 0; q < m; q++)
		r[q + 1] = C->clip && C->clip[P->i0 + q] ? 0 : y[P->i0 + q] - r[q + 1];
	double sxy = 0, sxx = 0, s2 = 0;
	size_t ns = 0;
	for (size_t q = m - m / 4; q + 1 < m; q++) {
		sxy += r[q + 1] * r[q + 2];
		sxx += r[q + 1] * r[q + 1];
	}
	for (size_t q = 0; q < m; q++)
		if (!(C->clip && C->clip[P->i0 + q])) {
			s2 += r[q + 1] * r[q + 1];
			ns++;
		}
	double rho = sxx > 0 ? sxy / sxx : 0;
	rho = rho < 0 ? 0 : rho > 0.98 ? 0.98 : rho;
	double sd = sqrt(s2 / (double)(ns ? ns : 1) * (1 + rho) / (1 - rho)), best = 0;
	for (size_t q = 1; q <= m; q++)
		r[q] += r[q - 1];
	size_t M = 0;
	for (size_t L = RD_RUN_MIN; L <= na; L *= 2)
		for (size_t a = 0; a + L <= na; a += L / 2) {
			double z = fabs(r[a + L] - r[a]) / (sd * sqrt((double)L));
			M++;
			if (z > best) {
				best = z;
				*at = P->i0 + a;
				*len = L;
			}
		}
	free(r);
	if (!(sd > 0) || M < 2)
		return 0;
	return best / (sqrt(2 * log((double)M)) + RD_RUN_MARGIN);
}

#define RD_EXP_REL 0.1   /* exponential only when it fixes sigma to 10 % */
#define RD_POOR_REL 0.5  /* sigma to 50 % at least                       */

static double rd_se(const rd_fit *C, int j);

static whisker_status rd_misfit_check(rd_fit *C, whisker_error *err)
{
	size_t at;
	/* the exponential is the fallback when no oscillation is resolved;
	 * at a poor SNR an underdamped ring-down is not resolved either, and
	 * an exponential through it gives a sigma off by far more than its
	 * error: only a well-determined decay stands as an exponential */
	/* no ring-down peak above the noise (the fitted amplitude within
	 * RD_PEAK_NOISE residual rms): a heavily damped pulse at a poor SNR,
	 * or noise fitted as an oscillation; its sigma and wd are not
	 * determined beyond what the Gaussian errors say */
	if (!C->P.expo) {
		double A = hypot(C->p[PA], C->p[PB]), rms = sqrt(2 * C->F / (double)C->P.nobs);
		if (!(A > RD_PEAK_NOISE * rms))
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "no identifiable ring-down: the fitted amplitude %.3g is within %d x the residual rms %.3g: no ring-down peak stands above the noise",
			                    A, RD_PEAK_NOISE, rms);
	}
	if (C->P.expo) {
		double us = rd_se(C, ES);
		if (!(us <= RD_EXP_REL * C->p[ES]))
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "no trustworthy ring-down: no oscillation resolved, and the exponential decay (sigma = %.4g +- %.2g 1/s) is too poorly determined to tell an overdamped record from an underdamped ring-down lost in the noise",
			                    C->p[ES], us);
	}
	if (C->censored) {
		char lv[64];
		if (C->chi && C->clo)
			snprintf(lv, sizeof lv, "%g and %g", C->ymax, C->ymin);
		else
			snprintf(lv, sizeof lv, "%g", C->chi ? C->ymax : C->ymin);
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "no trustworthy ring-down: the signal is clipped at %s, within %d rms (%g) of most of the fitted free decay: the sensor's range censors the noise, and a fit of the samples left is biased",
		                    lv, RD_CENSOR_RMS, sqrt(2 * C->F / (double)C->P.nobs));
	}
	if (rd_poor_snr(C)) {
		size_t ra, rl;
		double z = rd_run_score(C, &ra, &rl);
		if (z < 0)
			return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
		if (z > 1)
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "no trustworthy ring-down: the residuals of the free-decay model fitted from t = %g s stay on one side of the data over %zu samples from t = %g s (%.3g x the limit for noise): the record is not one free decay there (a step, a drift, a push)",
			                    C->t[C->P.i0], rl, C->t[ra], z);
	}
	double ex = rd_poor_snr(C) ? rd_misfit(C, &at) : 0;
	if (!(ex > 0))
		return WHISKER_OK;
	return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
	                    "no trustworthy ring-down: the free-decay model fitted from t = %g s leaves residuals %.2g x its amplitude above the noise near t = %g s: the window holds more than one free decay (a contact, a push) that cannot be told apart at this noise",
	                    C->t[C->P.i0], ex, C->t[at]);
}

/* A subsample of the free decay for the initial-estimate grids. */
static rd_prob grid_problem(const rd_prob *P)
{
	rd_prob S = *P;
	size_t m = P->i1 - P->i0;
	S.q = m > RD_GRID_MAX ? m / RD_GRID_MAX : 1;
	return S;
}

/* Oscillating model, initial estimate: wd and sigma by demodulation (two
 * passes), else the best of a (zeta, wd) grid; linear parameters by least
 * squares.  Returns -1 when the linear solve fails. */
static int rd_estimate_osc(rd_fit *C, whisker_status *st)
{
	rd_prob *P = &C->P;
	double w = C->w, sg = NAN;
	double us = 0, dw = 0, s1 = NAN;

	*st = WHISKER_OK;
	P->expo = 0;
	P->np = P->drift ? 6 : 5;
	/* where the decay lies (a long record's baseline only dilutes) */
	rd_prob E = *P;
	if (C->span && E.i0 + C->span < E.i1)
		E.i1 = E.i0 + C->span;
	/* a replicate of a fit: from the fit's values (the basin is known) */
	for (int it = C->seed ? 2 : 0; it < 2; it++) {
		rd_demod D;
		if (demodulate(&E, w, C->base, 0, C->noise, &D) < 0) {
			*st = WHISKER_ENOMEM;
			return -1;
		}
		int nb = demod_slopes(&D, 0, D.n, &s1, &us, &dw);
		demod_free(&D);
		if (nb < 3)
			break;
		w += dw;
		sg = s1;
	}
	if (C->seed) {
		sg = C->seed[PS];
		w = fabs(C->seed[PW]);
	}
	rd_prob S = grid_problem(&E);
	/* sigma unknown (heavy damping, short record): best of a grid */
	if (!(sg > 0) || !isfinite(sg)) {
		double best = HUGE_VAL, bw = w, bs = 0;
		for (int iz = 0; iz < RD_GRID_NZ; iz++) {
			double z = RD_GRID_Z0 * pow(RD_GRID_ZR, iz / (RD_GRID_NZ - 1.0));
			if (z >= RD_GRID_ZMAX)
				z = RD_GRID_ZMAX;
			for (int iw = -RD_GRID_NW; iw <= RD_GRID_NW; iw++) {
				double ww = w * (1 + RD_GRID_DW * iw);
				double q[FIT_MAXP] = { 0 };
				q[PS] = z * ww / sqrt(1 - z * z);
				q[PW] = ww;
				double f = rd_linear(&S, q);
				if (f < best) {
					best = f;
					bw = ww;
					bs = q[PS];
				}
			}
		}
		w = bw;
		sg = bs;
	}
	C->p[PS] = sg;
	C->p[PW] = w;
	return rd_linear(&S, C->p) == HUGE_VAL ? -1 : 0;
}

/* Censoring: samples whose model value lies within RD_CENSOR_RMS rms of
 * the clip level were kept only because noise pulled them below it;
 * drop them too.  Returns how many were dropped. */
static size_t rd_censor(rd_fit *C)
{
	const rd_prob *P = &C->P;
	const double *p = C->p, *t = C->t;
	double rms = sqrt(2 * C->F / (double)P->nobs);
	size_t added = 0;
	for (size_t i = P->i0; i < P->i1; i++) {
		if (C->clip[i])
			continue;
		double tau = t[i] - P->t0;
		double mv = exp(-p[PS] * tau) * (p[PA] * cos(p[PW] * tau) + p[PB] * sin(p[PW] * tau)) +
		            p[PC] + (P->drift ? p[PD] * tau : 0);
		if ((C->chi && mv >= C->ymax - RD_CENSOR_RMS * rms) ||
		    (C->clo && mv <= C->ymin + RD_CENSOR_RMS * rms)) {
			C->clip[i] = 2;
			added++;
		}
	}
	/* a clip level within a few rms of most of the model (noise as large
	 * as the sensor's range) would censor nearly everything: keep the
	 * samples, the fit is then judged as it stands */
	size_t kept = 0;
	for (size_t i = P->i0; i < P->i1; i++)
		kept += !C->clip[i];
	if (added && kept < RD_CENSOR_KEEP * (double)(kept + added)) {
		for (size_t i = P->i0; i < P->i1; i++)
			if (C->clip[i] == 2)
				C->clip[i] = 0;
		added = 0;
		C->censored = 1;
	}
	return added;
}

#define RD_SCAN_H 4        /* backward CUSUM of z^2 - 4: |z| > 2 counts   */
#define RD_SCAN_ALARM 40   /* against the free decay; alarm beyond 40     */
#define RD_SCAN_GROWTH 30  /* or where the model grows backward by e^30   */
#define RD_SCAN_PRED 1     /* extrapolation variance counted up to 1 rms^2 */
#define RD_EXTEND_SE 3     /* an extension may move sigma, wd by 3 SE     */
#define RD_SCAN_PASSES 5   /* scans and refits                            */
#define RD_SCAN_ZETA 0.1   /* no extension to the window's start without   */
                           /* a change point, zeta > 0.1, poor SNR         */

/* The model's value and second derivative at tau. */
static void rd_model_at(const rd_prob *P, const double *p, double tau,
                        double *m, double *acc)
{
	if (P->expo) {
		double e = p[EA] * exp(-p[ES] * tau);
		*m = e + p[EC] + (P->drift ? p[ED] * tau : 0);
		*acc = p[ES] * p[ES] * e;
	} else {
		double sg = p[PS], w = p[PW], e = exp(-sg * tau);
		double c = cos(w * tau), sn = sin(w * tau);
		double u = p[PA] * c + p[PB] * sn, v = p[PB] * c - p[PA] * sn;
		*m = e * u + p[PC] + (P->drift ? p[PD] * tau : 0);
		*acc = e * ((sg * sg - w * w) * u - 2 * sg * w * v);
	}
}

/* The model's values at samples i, i + 1, ..., i + k - 1 (k <=
 * RD_MBLOCK) into m: on a uniform grid from the value at t[i] by the
 * recurrence z_(j+1) = z_j e^((-sigma + i w) dt) (one complex multiply
 * per sample, anchored anew every block: the rounding of 64 complex
 * multiplies, some 1e-14 of the amplitude), else rd_model_at sample by
 * sample. */
static void rd_model_run(const rd_prob *P, const double *p, const double *t,
                         size_t i, size_t k, double *m)
{
	double acc, d = P->drift ? p[P->expo ? ED : PD] : 0;
	if (!P->uniform) {
		for (size_t j = 0; j < k; j++)
			rd_model_at(P, p, t[i + j] - P->t0, &m[j], &acc);
		return;
	}
	double tau = t[i] - P->t0, h = P->dt, c = P->expo ? p[EC] : p[PC];
	if (P->expo) {
		double e = p[EA] * exp(-p[ES] * tau), f = exp(-p[ES] * h);
		for (size_t j = 0; j < k; j++, e *= f)
			m[j] = e + c + d * (tau + (double)j * h);
		return;
	}
	double sg = p[PS], w = p[PW], e = exp(-sg * tau);
	/* a u + b v = Re((a - i b) z) */
	double zr = e * cos(w * tau), zi = e * sin(w * tau);
	double eh = exp(-sg * h), fr = eh * cos(w * h), fi = eh * sin(w * h);
	for (size_t j = 0; j < k; j++) {
		m[j] = p[PA] * zr + p[PB] * zi + c + d * (tau + (double)j * h);
		double nr = zr * fr - zi * fi;
		zi = zr * fi + zi * fr;
		zr = nr;
	}
}

/* The model's prediction variance at tau in units of the residual
 * variance: j^T (J^T J)^-1 j, j the Jacobian row (the backward scan
 * extrapolates, and the extrapolation's uncertainty grows). */
/* The model's gradient in its parameters at tau, into j[0..np). */
static void rd_jac(const rd_prob *P, const double *p, double tau, double *j)
{
	if (P->expo) {
		double u = exp(-p[ES] * tau);
		j[EA] = u; j[ES] = -tau * p[EA] * u; j[EC] = 1;
	} else {
		double e = exp(-p[PS] * tau), u = e * cos(p[PW] * tau), v = e * sin(p[PW] * tau);
		j[PA] = u; j[PB] = v; j[PS] = -tau * (p[PA] * u + p[PB] * v);
		j[PW] = tau * (p[PB] * u - p[PA] * v); j[PC] = 1;
	}
	if (P->drift)
		j[P->np - 1] = tau;
}

static double rd_pred_var(const rd_prob *P, const double *p, const double *inv, double tau)
{
	double j[FIT_MAXP], q = 0;
	int np = P->np;
	rd_jac(P, p, tau, j);
	for (int a = 0; a < np; a++)
		for (int b = 0; b < np; b++)
			q += j[a] * inv[a * np + b] * j[b];
	return q > 0 ? q : 0;
}

/* Where the contact ends and the free decay begins, near the first
 * sample k the free-decay model explains: before k the shaft is held or
 * ramped, locally a straight line (fitted over a quarter period before
 * k).  The release *rel is the least-squares change point between line
 * and model; where the two meet without a kink (a pin letting go at rest
 * or moving) they stay within 2 rms of each other for a while, and the
 * fit starts where they have parted for good.  Returns the start. */
static size_t rd_release_refine(const rd_fit *C, size_t k, size_t *rel)
{
	const rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y, *p = C->p;
	double s = sqrt(2 * C->F / (double)P->nobs);
	double quarter = P->expo ? 0.25 / p[ES] : 0.5 * M_PI / fabs(p[PW]);
	double sw = 0, st = 0, sy = 0, stt = 0, sty = 0, tk = t[k];
	double m, acc;

	for (size_t i = k; i-- > C->w0 && tk - t[i] <= quarter;) {
		if (C->clip && C->clip[i])
			continue;
		double x = t[i] - tk;
		sw++; st += x; sy += y[i]; stt += x * x; sty += x * y[i];
	}
	double den = sw * stt - st * st;
	if (sw < 3 || !(den > 0))
		return k;
	double b1 = (sw * sty - st * sy) / den, b0 = (sy - b1 * st) / sw;
	/* change point in [k, k + a quarter period]: line before, model from
	 * it on (k is inside the contact: the scan stops where the residuals
	 * already exceed the noise) */
	size_t e = k;
	while (e < C->s0 && t[e] - tk <= quarter)
		e++;
	double cl = 0, best = HUGE_VAL, cm = 0;
	for (size_t i = k; i < e; i++) {
		if (C->clip && C->clip[i])
			continue;
		rd_model_at(P, p, t[i] - P->t0, &m, &acc);
		cm += (y[i] - m) * (y[i] - m);
	}
	size_t kb = k;
	for (size_t i = k; i <= e; i++) {
		if (cl + cm < best) {
			best = cl + cm;
			kb = i;
		}
		if (i == e || (C->clip && C->clip[i]))
			continue;
		double l = y[i] - (b0 + b1 * (t[i] - tk));
		rd_model_at(P, p, t[i] - P->t0, &m, &acc);
		cl += l * l;
		cm -= (y[i] - m) * (y[i] - m);
	}
	*rel = kb;
	/* the fit starts where line and model part by 2 rms for good */
	size_t f = kb;
	for (size_t i = k; i < e; i++) {
		rd_model_at(P, p, t[i] - P->t0, &m, &acc);
		if (fabs(b0 + b1 * (t[i] - tk) - m) <= sqrt(RD_SCAN_H) * s && i + 1 > f)
			f = i + 1;
	}
	return f > C->s0 ? C->s0 : f;
}

/* The release: scanning back from the first start s0 with the fitted
 * model, the last contact is where the residuals stop looking like noise
 * (a one-sided CUSUM of z^2 - RD_SCAN_H, z = residual/rms), or a clipped
 * run longer than half a period (a hold beyond the sensor's range) ends;
 * then rd_release_refine.  Returns the start of the fit, *rel the
 * release. */
static size_t rd_release_scan(const rd_fit *C, size_t *rel)
{
	const rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y, *p = C->p;
	double s = sqrt(2 * C->F / (double)P->nobs);
	double rate = P->expo ? p[ES] : p[PS];
	double half = P->expo ? INFINITY : M_PI / fabs(p[PW]);
	double cs = 0, inv[FIT_MAXP * FIT_MAXP];
	size_t onset = C->s0, k = C->w0, run = (size_t)-1;
	int found = 0, have_inv = !fit_spd_inverse(C->H, P->np, inv);

	for (size_t i = C->s0; i-- > C->w0;) {
		if (C->clip && C->clip[i] == 1) {
			if (run == (size_t)-1)
				run = i;
			if (t[run] - t[i] > half) {
				k = run + 1;
				found = 1;
				break;
			}
			continue;
		}
		run = (size_t)-1;
		double tau = t[i] - P->t0, m, acc;
		if (-rate * tau > RD_SCAN_GROWTH) {
			k = cs > 0 ? onset + 1 : i + 1;
			found = 1;
			break;
		}
		rd_model_at(P, p, tau, &m, &acc);
		double z = (y[i] - m) / s, inc;
		if (have_inv)
			z /= sqrt(1 + fmin(rd_pred_var(P, p, inv, tau), RD_SCAN_PRED));
		inc = z * z - RD_SCAN_H;
		if (!isfinite(inc))
			inc = HUGE_VAL;
		if (cs == 0 && inc > 0)
			onset = i;
		cs = fmax(0, cs + inc);
		if (cs > RD_SCAN_ALARM) {
			k = onset + 1;
			found = 1;
			break;
		}
	}
	/* a clipped run right after the contact hides the release: the free
	 * decay is seen from the run's end */
	while (found && C->clip && k < C->s0 && C->clip[k] == 1)
		k++;
	if (!found && k < C->s0) {
		/* the scan reached the window's start: a kick from rest a few
		 * samples into the record leaves too few samples for the alarm;
		 * the change point between baseline and model decides.  Where
		 * it does not, at a poor SNR with zeta > 0.1, the kick is not
		 * told from the noise before it, and a start in that baseline
		 * bends the model (sigma low: covered in 55..87 % of seeded
		 * records whose fit started at their first sample, against
		 * 83..96 % for the others): stay at the first start, inside
		 * the free decay */
		double gain;
		size_t c = rd_head_change(C, k, C->s0, &gain);
		if (gain > RD_SCAN_H * RD_SCAN_H)
			k = c;
		else if (!P->expo && rd_poor_snr(C) && p[PS] > RD_SCAN_ZETA * hypot(p[PS], p[PW]))
			k = C->s0;
	}
	*rel = k;
	if (!found || k >= C->s0)
		return k;
	return rd_release_refine(C, k, rel);
}

/* Standard error of parameter j at the current fit (INFINITY if singular). */
static double rd_se(const rd_fit *C, int j)
{
	const rd_prob *P = &C->P;
	double inv[FIT_MAXP * FIT_MAXP];
	if (fit_spd_inverse(C->H, P->np, inv) || P->nobs <= (size_t)P->np)
		return INFINITY;
	return sqrt(inv[j * P->np + j] * 2 * C->F / (double)(P->nobs - (size_t)P->np));
}

/* Extend the free decay back to the release and refit (a few passes:
 * each refit sharpens the model the next scan compares with). */
static whisker_status rd_extend(rd_fit *C, whisker_error *err)
{
	rd_prob *P = &C->P;
	whisker_status st;

	/* the first fit's sigma and wd with their standard errors: every
	 * extension is held to them (a creeping run of small moves too) */
	int js = P->expo ? ES : PS, jw = P->expo ? ES : PW;
	double s1 = C->p[js], w1 = fabs(C->p[jw]), us = rd_se(C, js), uw = rd_se(C, jw);

	for (int pass = 0; pass < RD_SCAN_PASSES; pass++) {
		size_t rel, k = rd_release_scan(C, &rel);
		if (k == P->i0 || P->i1 < k + RD_MIN_SAMPLES) {
			C->irel = rel;
			break;
		}
		/* the linear parameters at the new origin, then the full fit;
		 * a refit that fails keeps the fit before it */
		rd_prob P0 = *P;
		double p0[FIT_MAXP], H0[FIT_MAXP * FIT_MAXP], F0 = C->F;
		memcpy(p0, C->p, sizeof p0);
		memcpy(H0, C->H, sizeof H0);
		rd_set_start(C, k);
		/* from the fit before, moved to the new origin (a few Gauss-
		 * Newton passes), else from its sigma and wd alone */
		rd_shift_origin(P, C->p, P->t0 - P0.t0);
		if (!rd_warm_refit(P, C->p, C->H, &C->F)) {
			C->r->nevals = P->nevals;
			st = WHISKER_OK;
		} else {
			memcpy(C->p, p0, sizeof p0);
			st = rd_linear(P, C->p) == HUGE_VAL ? WHISKER_ENOSOLUTION :
			     fit_stage(P, C->p, C->o, C->H, &C->F, C->r, err);
		}
		if (st == WHISKER_OK && C->clip && rd_censor(C))
			st = fit_stage(P, C->p, C->o, C->H, &C->F, C->r, err);
		if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL)
			return st;
		/* samples of the same free decay move the estimates by no more
		 * than their uncertainty: a larger move means they are not */
		if (st == WHISKER_OK && (fabs(C->p[js] - s1) > RD_EXTEND_SE * us ||
		                         fabs(fabs(C->p[jw]) - w1) > RD_EXTEND_SE * uw))
			st = WHISKER_ENOSOLUTION;
		if (st) {
			*P = P0;
			rd_set_start(C, P0.i0);
			memcpy(C->p, p0, sizeof p0);
			memcpy(C->H, H0, sizeof H0);
			C->F = F0;
			if (err)
				whisker_error_clear(err);
			break;
		}
		C->irel = rel;
	}
	return WHISKER_OK;
}

/* Oscillation resolved?  sigma > 0, wd determined, at least a half cycle
 * inside the fitted window, and not overdamped. */
static int rd_resolved(const rd_fit *C)
{
	const rd_prob *P = &C->P;
	const double *p = C->p;
	double inv[FIT_MAXP * FIT_MAXP];
	double uw = fit_spd_inverse(C->H, P->np, inv) ? INFINITY :
	            sqrt(inv[PW * P->np + PW] * 2 * C->F / (double)(P->nobs - (size_t)P->np));
	double span = C->t[P->i1 - 1] - P->t0;
	return p[PS] > 0 && p[PW] > RD_WD_SE * uw && p[PW] * span >= M_PI &&
	       p[PW] >= RD_WD_SIGMA * p[PS];
}

/* Oscillating model, refinement.  Sets C->oscillating; a failure that
 * only says "not an oscillation" leaves the exponential model to try
 * (or fails when it is not allowed). */
static whisker_status rd_refine_osc(rd_fit *C, whisker_error *err)
{
	rd_prob *P = &C->P;
	whisker_error e2;
	whisker_status st;

	whisker_error_clear(&e2);
	st = fit_stage(P, C->p, C->o, C->H, &C->F, C->r, &e2);
	if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL) {
		if (err)
			*err = e2;
		return st;
	}
	if (st == WHISKER_OK && C->clip && rd_censor(C))
		st = fit_stage(P, C->p, C->o, C->H, &C->F, C->r, &e2);
	if (st == WHISKER_OK && !isfinite(C->o->t_from))
		st = rd_extend(C, &e2);
	if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL) {
		if (err)
			*err = e2;
		return st;
	}
	if (st == WHISKER_OK) {
		if (C->p[PW] < 0) {
			C->p[PW] = -C->p[PW];
			C->p[PB] = -C->p[PB];
		}
		if (!rd_resolved(C))
			st = WHISKER_ENOSOLUTION;
	}
	if (st != WHISKER_OK) {
		if (!C->o->allow_exponential)
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "the record does not oscillate (overdamped, or no free decay)%s%s",
			                    e2.msg[0] ? ": " : "", e2.msg);
		C->oscillating = 0;
	}
	return WHISKER_OK;
}

/* Exponential model: sigma from ln|y - base| against time, the best of
 * a grid around it, then the full fit. */
static whisker_status rd_fit_exponential(rd_fit *C, whisker_error *err)
{
	rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y;
	whisker_status st;

	P->expo = 1;
	P->np = P->drift ? 4 : 3;
	double sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
	for (size_t i = P->i0; i < P->i1; i++) {
		double e = fabs(y[i] - C->base);
		if ((C->clip && C->clip[i]) || e < RD_EXP_NOISE * C->noise)
			continue;
		double tau = t[i] - P->t0, l = log(e);
		sx += tau; sy += l; sxx += tau * tau; sxy += tau * l; cnt++;
	}
	double den = cnt * sxx - sx * sx;
	double sg = (cnt >= 3 && den > 0) ? -(cnt * sxy - sx * sy) / den : NAN;
	if (!(sg > 0))
		sg = RD_EXP_DECAYS / (t[P->i1 - 1] - P->t0);
	double best = HUGE_VAL, bs = sg;
	rd_prob S = grid_problem(P);
	for (int k = -RD_EXP_NS; k <= RD_EXP_NS; k++) {
		double q[FIT_MAXP] = { 0 };
		q[ES] = sg * pow(2.0, k / 2.0);
		double f = rd_linear(&S, q);
		if (f < best) {
			best = f;
			bs = q[ES];
		}
	}
	memset(C->p, 0, sizeof C->p);
	C->p[ES] = bs;
	rd_linear(&S, C->p);
	st = fit_stage(P, C->p, C->o, C->H, &C->F, C->r, err);
	if (st == WHISKER_OK && C->p[ES] > 0 && !isfinite(C->o->t_from))
		st = rd_extend(C, err);
	if (st)
		return st;
	if (!(C->p[ES] > 0))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "the record neither oscillates nor decays (fitted rate %g 1/s)",
		                    C->p[ES]);
	return WHISKER_OK;
}

/* Covariance s^2 (J^T J)^-1 at the optimum. */
#define RD_RHO_SIG 3 /* residual autocorrelation beyond 3 / sqrt(N) */
#define RD_RHO_W10 2 /* W10 where it widens the variances 2-fold    */

/* Lag-1 autocorrelation of the residuals over the window (0 where it is
 * within RD_RHO_SIG / sqrt(N) of white noise's). */
static double rd_resid_rho(const rd_fit *C)
{
	const rd_prob *P = &C->P;
	double mv[RD_MBLOCK], prev = NAN, sxy = 0, sxx = 0;
	size_t n = 0;
	for (size_t i = P->i0; i < P->i1; i += RD_MBLOCK) {
		size_t k = P->i1 - i < RD_MBLOCK ? P->i1 - i : RD_MBLOCK;
		rd_model_run(P, C->p, C->t, i, k, mv);
		for (size_t j = 0; j < k; j++) {
			if (C->clip && C->clip[i + j]) {
				prev = NAN;
				continue;
			}
			double e = C->y[i + j] - mv[j];
			if (isfinite(prev)) {
				sxy += e * prev;
				sxx += prev * prev;
				n++;
			}
			prev = e;
		}
	}
	double rho = sxx > 0 ? sxy / sxx : 0;
	if (!(n > 16) || !(rho > RD_RHO_SIG / sqrt((double)n)))
		return 0;
	return rho > 0.999 ? 0.999 : rho;
}

/* How much correlated residuals widen the variance of a decaying
 * sinusoid's parameters over white noise of the same variance: for lag-1
 * correlation rho (first-order autoregressive noise), the noise's
 * spectral density at fd, (1 - rho^2) / (1 - 2 rho cos(wd dt) + rho^2),
 * where that exceeds 1, else 1. */
static double rd_ar1_gain(const rd_fit *C, double rho)
{
	if (!(rho > 0))
		return 1;
	double c = C->P.expo ? 1 : cos(C->p[PW] * C->P.dt);
	double g = (1 - rho * rho) / (1 - 2 * rho * c + rho * rho);
	return g > 1 ? g : 1;
}

/* rd_ar1_gain at the residuals' own rho (into *rho). */
static double rd_colour_gain(const rd_fit *C, double *rho)
{
	*rho = rd_resid_rho(C);
	return rd_ar1_gain(C, *rho);
}

#define RD_RHO_MAXN 20000 /* the fit's share of correlated noise: windows  */
                          /* of up to 20000 samples (beyond it is small)  */

/* The least-squares fit takes up part of first-order autoregressive
 * noise, more of it the slower the noise: the residuals' variance and
 * lag-1 autocorrelation come out low in a window not much longer than
 * the noise's correlation time (autoregressive noise of rho 0.9 read as
 * 0.5..0.85 in windows of 100..450 samples, and the errors 0.3..0.7 of
 * what the true rho gives).  Under noise of correlation rho and variance
 * s^2 the residuals e = (I - P) n (P = J H^-1 J^T, H = J^T J) have
 * E[e^T e] = s^2 (N - tr(H^-1 M)) and E[sum e_i e_(i-1)] = s^2 ((N - 1)
 * rho - 2 tr(H^-1 A) + tr(H^-1 B H^-1 M)), M = J^T R J (R_ik =
 * rho^|i-k|), A = J^T R S J = (1 + rho^2) / (2 rho) (M - H) + rho H
 * (S the symmetric lag-1 shift, ends aside), B = J^T S J.  The rho whose
 * expected ratio matches the observed r (bisection) is returned, *share
 * the fit's share tr(H^-1 M) of the noise variance (Hi: H^-1); r where
 * that fails or the window is longer than RD_RHO_MAXN (*share = np). */
static double rd_rho_unbiased(const rd_fit *C, const double *Hi, double r, double *share)
{
	const rd_prob *P = &C->P;
	int np = P->np;
	*share = np;
	if (!(r > 0) || P->nobs > RD_RHO_MAXN || P->nobs < 4 * (size_t)np)
		return r;
	double *J = malloc((size_t)np * P->nobs * sizeof *J);
	unsigned char *brk = malloc(P->nobs);
	if (!J || !brk) {
		free(J);
		free(brk);
		return r;
	}
	double B[FIT_MAXP * FIT_MAXP] = { 0 };
	size_t m = 0;
	int run = 0;
	for (size_t i = P->i0; i < P->i1 && m < P->nobs; i++) {
		if (C->clip && C->clip[i]) {
			run = 0;
			continue;
		}
		double *j = J + m * (size_t)np;
		rd_jac(P, C->p, C->t[i] - P->t0, j);
		brk[m] = !run;
		if (run)
			for (int a = 0; a < np; a++)
				for (int b = 0; b < np; b++)
					B[a * np + b] += 0.5 * (j[a] * j[b - np] + j[a - np] * j[b]);
		run = 1;
		m++;
	}
	double HB[FIT_MAXP * FIT_MAXP] = { 0 };
	for (int a = 0; a < np; a++)
		for (int b = 0; b < np; b++)
			for (int k = 0; k < np; k++)
				HB[a * np + b] += Hi[a * np + k] * B[k * np + b];
	double lo = r, hi = 0.999, trm = np;
	for (int it = 0; it < 40; it++) {
		double rho = it ? 0.5 * (lo + hi) : hi;
		/* M = J^T R J by u_i = J_i + rho u_(i-1): sum J_i u_i^T +
		 * u_i J_i^T - J_i J_i^T, restarted after an excluded sample */
		double M[FIT_MAXP * FIT_MAXP] = { 0 }, u[FIT_MAXP];
		for (size_t k = 0; k < m; k++) {
			const double *j = J + k * (size_t)np;
			for (int a = 0; a < np; a++)
				u[a] = j[a] + (brk[k] ? 0 : rho * u[a]);
			for (int a = 0; a < np; a++)
				for (int b = 0; b < np; b++)
					M[a * np + b] += j[a] * u[b] + u[a] * j[b] - j[a] * j[b];
		}
		double tHM = 0, tHBHM = 0;
		for (int a = 0; a < np; a++)
			for (int b = 0; b < np; b++) {
				tHM += Hi[a * np + b] * M[b * np + a];
				double q = 0;
				for (int k = 0; k < np; k++)
					q += HB[a * np + k] * Hi[k * np + b];
				tHBHM += q * M[b * np + a];
			}
		double tHA = (1 + rho * rho) / (2 * rho) * (tHM - np) + rho * np;
		double den = (double)m - tHM, num = ((double)m - 1) * rho - 2 * tHA + tHBHM;
		double f = den > 0 ? num / den : HUGE_VAL;
		if (it == 0) {
			if (!(f > r)) { /* even rho -> 1 reads as low as r */
				lo = hi;
				trm = tHM;
				break;
			}
			continue;
		}
		if (f > r)
			hi = rho;
		else
			lo = rho;
		trm = tHM;
	}
	free(J);
	free(brk);
	double rho = 0.5 * (lo + hi);
	if (!isfinite(trm) || !((double)m > trm))
		return r;
	*share = trm;
	return rho;
}

/* s^2 (J^T J)^-1, s^2 the residual variance; where the residuals are
 * correlated (filtered or box-averaged sensor noise, a slow wobble)
 * widened by rd_colour_gain (whisker(7), RING-DOWN FIT). */
static whisker_status rd_covariance(rd_fit *C, whisker_error *err)
{
	int np = C->P.np;
	size_t dof = C->P.nobs - (size_t)np;
	double s2 = 2 * C->F / (double)dof;
	if (fit_spd_inverse(C->H, np, C->cov))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "ring-down fit: singular covariance");
	double rho, g = rd_colour_gain(C, &rho);
	if (rho > 0) {
		/* the rho and variance of the noise, not of the residuals */
		double share, r = rd_rho_unbiased(C, C->cov, rho, &share);
		if (r > rho) {
			rho = r;
			g = rd_ar1_gain(C, r);
			s2 = 2 * C->F / ((double)C->P.nobs - share);
		}
	}
	if (g > 1) {
		s2 *= g;
		C->rho = rho;
		C->gcorr = g;
	}
	for (int j = 0; j < np * np; j++)
		C->cov[j] *= s2;
	return WHISKER_OK;
}

#define RD_PROF_ZETA 0.1    /* profile intervals where zeta > 0.1 ...       */
#define RD_PROF_MAXN 20000  /* ... and the window holds <= 20000 samples    */
#define RD_PROF_GN 30       /* Gauss-Newton steps of one profile point       */
#define RD_PROF_CAP 8       /* a limit searched up to 8 linearised widths    */
#define RD_PROF_IT 12       /* secant steps of one limit                     */
#define RD_PROF_ASYM 1.25   /* used where one side exceeds the other by 25 % */
#define RD_PROF_SDT 0.03    /* not with the bootstrap-t at a poor SNR over  */
                            /* more than 1/0.03 samples a decay time 1/sigma */

/* F at the optimum of the other parameters with p[j] held at v (a
 * profile point): damped Gauss-Newton from q (updated).  HUGE_VAL when
 * the model overflows. */
static double rd_profile_F(rd_prob *P, int j, double v, double *q)
{
	int np = P->np, n = np - 1, idx[FIT_MAXP];
	double g[FIT_MAXP], H[FIT_MAXP * FIT_MAXP], A[FIT_MAXP * FIT_MAXP], b[FIT_MAXP];
	double lam = 1e-6;

	for (int k = 0, m = 0; k < np; k++)
		if (k != j)
			idx[m++] = k;
	q[j] = v;
	double F = rd_pass(P, q, g, H);
	for (int it = 0; it < RD_PROF_GN && F != HUGE_VAL; it++) {
		double trial[FIT_MAXP], dec = 0;
		for (int a = 0; a < n; a++) {
			for (int c = 0; c < n; c++)
				A[a * n + c] = H[idx[a] * np + idx[c]];
			A[a * n + a] *= 1 + lam;
			b[a] = -g[idx[a]];
		}
		if (fit_spd_solve(A, n, b))
			break;
		memcpy(trial, q, sizeof trial);
		for (int a = 0; a < n; a++) {
			trial[idx[a]] += b[a];
			dec -= b[a] * g[idx[a]];
		}
		double g2[FIT_MAXP], H2[FIT_MAXP * FIT_MAXP];
		double F2 = rd_pass(P, trial, g2, H2);
		if (F2 != HUGE_VAL && F2 <= F) {
			int done = F - F2 <= 1e-10 * F || dec <= 1e-10 * F;
			memcpy(q, trial, sizeof trial);
			memcpy(g, g2, sizeof g2);
			memcpy(H, H2, sizeof H2);
			F = F2;
			lam = fmax(lam * 0.1, 1e-9);
			if (done)
				break;
		} else {
			lam *= 10;
			if (lam > 1e6)
				break;
		}
	}
	return F;
}

/* One limit of the profile interval of parameter j on the side dir (+1,
 * -1): where 2 (F(v) - F) / s^2 reaches k^2 (secant on its root, which
 * is linear in v for a linear model).  u is the linearised standard
 * error; the search stops at RD_PROF_CAP k u. */
static double rd_profile_limit(rd_fit *C, int j, int dir, double u, double k)
{
	rd_prob *P = &C->P;
	double s2 = 2 * C->F / (double)(P->nobs - (size_t)P->np), p0 = C->p[j];
	double q[FIT_MAXP];
	memcpy(q, C->p, sizeof q);
	/* r(d) = sqrt(2 (F(p0 + dir d) - F) / s2), r(0) = 0 */
	double da = 0, ra = 0, db = k * u, rb;
	double F = rd_profile_F(P, j, p0 + dir * db, q);
	rb = F == HUGE_VAL ? HUGE_VAL : sqrt(fmax(0, 2 * (F - C->F) / s2));
	while (rb < k && db < RD_PROF_CAP * k * u) {
		da = db; ra = rb;
		db *= 2;
		F = rd_profile_F(P, j, p0 + dir * db, q);
		rb = F == HUGE_VAL ? HUGE_VAL : sqrt(fmax(0, 2 * (F - C->F) / s2));
	}
	if (rb < k)
		return p0 + dir * db;
	double qa[FIT_MAXP];
	memcpy(qa, q, sizeof qa);
	for (int it = 0; it < RD_PROF_IT; it++) {
		double d = isfinite(rb) && rb > ra ? da + (k - ra) * (db - da) / (rb - ra) : 0.5 * (da + db);
		if (!(d > da && d < db))
			d = 0.5 * (da + db);
		F = rd_profile_F(P, j, p0 + dir * d, qa);
		double r = F == HUGE_VAL ? HUGE_VAL : sqrt(fmax(0, 2 * (F - C->F) / s2));
		if (fabs(r - k) < 1e-3 * k)
			return p0 + dir * d;
		if (r < k) {
			da = d; ra = r;
		} else {
			db = d; rb = r;
		}
	}
	return p0 + dir * 0.5 * (da + db);
}

/* Heavy damping over a short window: the model is far from linear in
 * sigma and wd over their errors, s^2 (J^T J)^-1 understates them, and
 * the estimate of sigma is skewed (a long tail below the truth).  The
 * profile-likelihood interval of each (the others re-optimised; the
 * limits where 2 dF / s^2 = t(0.975, N - p)^2) is asymmetric there;
 * where one side exceeds the other by more than RD_PROF_ASYM the
 * standard uncertainty becomes the larger side / 1.96 (a symmetric
 * interval that holds the profile interval), if that exceeds the
 * linearised one (whisker(7), RING-DOWN FIT).  lin is the linearised
 * covariance; what C->cov holds beyond it (the start-choice spread) is
 * kept, and (sigma, wd) keep their correlation. */
static void rd_profile(rd_fit *C, const double *lin)
{
	rd_prob *P = &C->P;
	int np = P->np, js[2] = { PS, PW };
	if (P->expo || P->nobs > RD_PROF_MAXN ||
	    !(C->p[PS] > RD_PROF_ZETA * hypot(C->p[PS], C->p[PW])))
		return;
	double k = whisker_t_quantile(0.95, (double)(P->nobs - (size_t)np)), scale[2] = { 1, 1 };
	if (!isfinite(k))
		return;
	whisker_rd_fit rsave = *C->r;
	for (int a = 0; a < 2; a++) {
		int j = js[a];
		double u = sqrt(lin[j * np + j]);
		if (!(u > 0))
			continue;
		double lo = rd_profile_limit(C, j, -1, u, k), hi = rd_profile_limit(C, j, 1, u, k);
		double dh = hi - C->p[j], dl = C->p[j] - lo;
		double up = fmax(dh, dl) / 1.959964;
		if (dh > 0 && dl > 0 && fmax(dh, dl) > RD_PROF_ASYM * fmin(dh, dl) && up > u)
			scale[a] = up / u;
	}
	*C->r = rsave;
	for (int a = 0; a < 2; a++)
		for (int b = 0; b < 2; b++) {
			int i = js[a] * np + js[b];
			C->cov[i] += lin[i] * (scale[a] * scale[b] - 1);
		}
}

#define RD_SPREAD_ZETA 0.1  /* start-choice spread where zeta > 0.1 ...     */
#define RD_SPREAD_STEP 0.02 /* refits at starts 1 and 2 steps of 2 % of a  */
                            /* period (at least a sample)                   */

/* The start is chosen from the data (rd_release_scan), and where the
 * first period carries much of the information (heavy damping) that
 * choice moves sigma and wd by more than their errors from a fixed
 * window say: refit at neighbouring starts and add the mean square of
 * the moves to the covariance of (sigma, wd). */
static void rd_start_spread(rd_fit *C)
{
	const rd_prob *P = &C->P;
	int np = P->np;
	if (P->expo || isfinite(C->o->t_from) ||
	    !(C->p[PS] > RD_SPREAD_ZETA * hypot(C->p[PS], C->p[PW])))
		return;
	double per = 2 * M_PI / fabs(C->p[PW]) / P->dt;
	long step = lround(RD_SPREAD_STEP * per);
	if (step < 1)
		step = 1;
	double ss = 0, sw = 0, ww = 0;
	int n = 0;
	whisker_rd_fit rsave = *C->r;
	for (long k = 1; k <= 4; k *= 2) {
		long s = (long)P->i0 + k * step;
		if (!k || s < (long)C->w0 || (size_t)s + 3 * RD_MIN_SAMPLES > P->i1)
			continue;
		rd_fit D = *C;
		whisker_error e2;
		whisker_error_clear(&e2);
		rd_set_start(&D, (size_t)s);
		if (rd_linear(&D.P, D.p) == HUGE_VAL || fit_stage(&D.P, D.p, C->o, D.H, &D.F, C->r, &e2))
			continue;
		double ds = D.p[PS] - C->p[PS], dw = fabs(D.p[PW]) - fabs(C->p[PW]);
		if (!isfinite(ds) || !isfinite(dw))
			continue;
		ss += ds * ds; sw += ds * dw; ww += dw * dw;
		n++;
	}
	*C->r = rsave;
	rd_set_start(C, P->i0);
	if (n < 2)
		return;
	C->cov[PS * np + PS] += ss / n;
	C->cov[PW * np + PW] += ww / n;
	C->cov[PS * np + PW] += sw / n;
	C->cov[PW * np + PS] += sw / n;
}

/* A replicate's samples: the model values mod[0 .. m) plus noise of sd
 * s, white or first-order autoregressive with lag-1 autocorrelation rho,
 * into out[0 .. m). */
static void rd_boot_noise(whisker_rng *g, const double *mod, size_t m, double s, double rho,
                          double *out)
{
	double sa = s * sqrt(1 - rho * rho), e = s * whisker_rng_normal(g);
	for (size_t i = 0; i < m; i++) {
		out[i] = mod[i] + e;
		e = rho * e + sa * whisker_rng_normal(g);
	}
}

/* The bootstrap-t's verdict: z[0 .. n) the |sigma* - sigma| / u* of the
 * replicates, z[stride ..) those of wd (sorted here); k = the 95th
 * percentile / 1.96, and u(sigma) becomes k times its linearised value
 * (lin) where that is larger than C->cov holds; wd alike; (sigma, wd)
 * keep their correlation. */
static void rd_boot_widen(rd_fit *C, const double *lin, double *z, int stride, int n)
{
	int np = C->P.np, js[2] = { PS, PW };
	double sc[2];
	size_t iq = (size_t)ceil(0.95 * n) - 1;
	for (int a = 0; a < 2; a++) {
		double *za = z + a * stride;
		qsort(za, (size_t)n, sizeof *za, cmp_double);
		int j = js[a];
		double k = za[iq] / 1.959964, u = sqrt(lin[j * np + j]), uc = sqrt(C->cov[j * np + j]);
		sc[a] = k * u > uc ? k * u / uc : 1;
	}
	for (int a = 0; a < 2; a++)
		for (int b = 0; b < 2; b++)
			C->cov[js[a] * np + js[b]] *= sc[a] * sc[b];
}

#define RD_BOOT_N 200       /* bootstrap-t: replicates, ...                */
#define RD_BOOT_REL 0.03    /* ... where u_sigma > 3 % of sigma ...         */
#define RD_BOOT_MAXN 20000  /* ... over windows of <= 20000 samples         */
#define RD_BOOT_OK 0.9      /* used when >= 90 % of the replicates refit    */
#define RD_BOOT_SEED 0x5eedb0075eedULL /* fixed: the same log, the same u  */

/* Does the window's bootstrap-t apply (rd_bootstrap_t)? */
static int rd_boot_applies(const rd_fit *C, const double *lin)
{
	const rd_prob *P = &C->P;
	return !P->expo && P->nobs <= RD_BOOT_MAXN &&
	       sqrt(lin[PS * P->np + PS]) > RD_BOOT_REL * C->p[PS];
}

/* Where the decay is known to a few per cent or worse, its linearised
 * standard errors are estimated at the estimate: a sigma drawn low comes
 * with a u_wd (~ sigma^3/2) drawn low, and error / u spreads wider than
 * the normal's (sd 1.1..1.2 at 10 dB and zeta 0.2).  Calibrate them by a
 * parametric bootstrap-t (whisker(7), RING-DOWN FIT): RD_BOOT_N records
 * of the fitted model plus white noise of the residual rms on the
 * window's samples, each refitted from the estimate; k = the 95th
 * percentile of |sigma* - sigma| / u*(sigma) over the replicates, / 1.96
 * (u* the replicate's own linearised error); u(sigma) becomes k times
 * the linearised one where that is larger than what C->cov holds (the
 * start-choice spread and the profile interval stay when larger); wd
 * alike; (sigma, wd) keep their correlation.  Deterministic: a fixed
 * seed.  Returns WHISKER_ENOMEM or WHISKER_OK. */
static whisker_status rd_bootstrap_t(rd_fit *C, const double *lin)
{
	rd_prob *P = &C->P;
	int np = P->np;
	size_t dof = P->nobs - (size_t)np;
	if (!rd_boot_applies(C, lin))
		return WHISKER_OK;
	size_t m = P->i1 - P->i0;
	double *ys = malloc(P->i1 * sizeof *ys), *mod = malloc(m * sizeof *mod);
	double *z = malloc(2 * RD_BOOT_N * sizeof *z);
	if (!ys || !mod || !z) {
		free(ys);
		free(mod);
		free(z);
		return WHISKER_ENOMEM;
	}
	rd_model_window(C, mod);
	double s = sqrt(2 * C->F / (double)dof);
	whisker_rng g;
	whisker_rng_seed(&g, RD_BOOT_SEED);
	whisker_rd_fit rsave = *C->r;
	int n = 0;
	/* the noise of the replicates: white, or first-order autoregressive with the residuals'
	 * lag-1 autocorrelation where rd_covariance found it */
	double rho = C->gcorr > 1 ? C->rho : 0, gc = C->gcorr > 1 ? C->gcorr : 1;
	for (int b = 0; b < RD_BOOT_N; b++) {
		rd_boot_noise(&g, mod, m, s, rho, ys + P->i0);
		rd_prob Q = *P;
		Q.y = ys;
		double q[FIT_MAXP], H[FIT_MAXP * FIT_MAXP], inv[FIT_MAXP * FIT_MAXP], F;
		memcpy(q, C->p, sizeof q);
		if (rd_warm_refit(&Q, q, H, &F)) {
			whisker_error e2;
			whisker_error_clear(&e2);
			memcpy(q, C->p, sizeof q);
			if (fit_stage(&Q, q, C->o, H, &F, C->r, &e2))
				continue;
		}
		if (fit_spd_inverse(H, np, inv))
			continue;
		double s2 = 2 * F / (double)dof * gc;
		double zs = (q[PS] - C->p[PS]) / sqrt(s2 * inv[PS * np + PS]);
		double zw = (fabs(q[PW]) - fabs(C->p[PW])) / sqrt(s2 * inv[PW * np + PW]);
		if (!isfinite(zs) || !isfinite(zw))
			continue;
		z[n] = fabs(zs);
		z[RD_BOOT_N + n] = fabs(zw);
		n++;
	}
	*C->r = rsave;
	if (n >= RD_BOOT_OK * RD_BOOT_N)
		rd_boot_widen(C, lin, z, RD_BOOT_N, n);
	free(ys);
	free(mod);
	free(z);
	return WHISKER_OK;
}

/* What the window holds: samples, clipped ones, residual rms, R^2. */
static void rd_window_stats(const rd_fit *C)
{
	const rd_prob *P = &C->P;
	whisker_rd_fit *r = C->r;
	const double *y = C->y;

	r->model = C->oscillating ? WHISKER_RD_OSCILLATING : WHISKER_RD_EXPONENTIAL;
	r->n_clipped = 0;
	for (size_t i = P->i0; C->clip && i < P->i1; i++)
		r->n_clipped += C->clip[i] != 0;
	r->i0 = P->i0; r->i1 = P->i1; r->n_used = P->nobs;
	r->t0 = P->t0; r->t1 = C->t[P->i1 - 1];
	r->t_release = isfinite(C->o->t_from) ? NAN : C->t[C->irel];
	r->rms = sqrt(2 * C->F / (double)P->nobs);
	/* one pass, shifted by the fitted offset for accuracy */
	double y0 = C->oscillating ? C->p[PC] : C->p[EC], sum = 0, ss = 0;
	for (size_t i = P->i0; i < P->i1; i++)
		if (!(C->clip && C->clip[i])) {
			double e = y[i] - y0;
			sum += e;
			ss += e * e;
		}
	ss -= sum * sum / (double)P->nobs;
	r->r2 = ss > 0 ? 1 - 2 * C->F / ss : NAN;
}

/* Sigma drift along the record (nonlinear damping): demodulated envelope
 * slopes of the first and second half of the cycles (W10). */
static void rd_sigma_change(rd_fit *C)
{
	whisker_rd_fit *r = C->r;
	const double *p = C->p;
	double s_a, u_a, s_b, u_b, dw;
	rd_demod D;
	int na = 0, nb = 0;

	if (demodulate(&C->P, r->wd, p[PC], C->P.drift ? p[PD] : 0, r->rms, &D) > 0) {
		na = demod_slopes(&D, 0, D.n / 2, &s_a, &u_a, &dw);
		nb = demod_slopes(&D, D.n / 2, D.n, &s_b, &u_b, &dw);
	}
	demod_free(&D);
	if (na >= 3 && nb >= 3) {
		r->sigma_change = (s_b - s_a) / r->sigma;
		if (fabs(r->sigma_change) > RD_SCHANGE &&
		    fabs(s_b - s_a) > RD_SCHANGE_SE * hypot(u_a, u_b))
			C->sigma_drifts = 1;
	}
}

/* Oscillating model: the fitted parameters and what follows from them
 * (whisker(7), eq 24), with first-order uncertainties. */
static void rd_derived_osc(rd_fit *C)
{
	const whisker_rd_opts *o = C->o;
	whisker_rd_fit *r = C->r;
	const double *p = C->p, *cov = C->cov;
	int np = C->P.np;
	double Kst = o->K, uK = isfinite(o->u_K) ? o->u_K : 0;
#define SE(j) sqrt(cov[(j) * np + (j)])
	double a = p[PA], b = p[PB], A = hypot(a, b);
	double c_ab = cov[PA * np + PB];
	r->amp = A;
	r->u_amp = sqrt((a * a * cov[PA * np + PA] + 2 * a * b * c_ab +
	                 b * b * cov[PB * np + PB])) / A;
	r->phase = atan2(-b, a);
	r->u_phase = sqrt(b * b * cov[PA * np + PA] - 2 * a * b * c_ab +
	                  a * a * cov[PB * np + PB]) / (A * A);
	r->sigma = p[PS]; r->u_sigma = SE(PS);
	r->wd = p[PW]; r->u_wd = SE(PW);
	r->offset = p[PC]; r->u_offset = SE(PC);
	r->drift = C->P.drift ? p[PD] : 0;
	r->u_drift = C->P.drift ? SE(PD) : 0;
#undef SE
	double Cv[3] = { cov[PS * np + PS], cov[PS * np + PW], cov[PW * np + PW] };
	memcpy(r->cov_sw, Cv, sizeof Cv);
	double s = r->sigma, wd = r->wd, wn2 = s * s + wd * wd, wn = sqrt(wn2);
	/* whisker(7), eq 24: wn^2 = wd^2 + sigma^2, zeta = sigma/wn */
	r->fd = wd / (2 * M_PI); r->u_fd = r->u_wd / (2 * M_PI);
	r->wn = wn; r->fn = wn / (2 * M_PI);
	r->u_fn = sqrt(var2(s / wn, wd / wn, Cv)) / (2 * M_PI);
	r->zeta = s / wn;
	r->u_zeta = sqrt(var2(wd * wd / (wn2 * wn), -s * wd / (wn2 * wn), Cv));
	r->Q = wn / (2 * s);
	r->u_Q = r->u_zeta / (2 * r->zeta * r->zeta);
	/* log decrement between same-sign peaks: 2 pi sigma/wd */
	r->logdec = 2 * M_PI * s / wd;
	r->u_logdec = sqrt(var2(2 * M_PI / wd, -2 * M_PI * s / (wd * wd), Cv));
	if (isfinite(o->J)) {
		double J = o->J, uJ = r->u_J;
		r->B = 2 * J * s;
		r->u_B = sqrt(4 * s * s * uJ * uJ + 4 * J * J * Cv[0]);
		r->b1 = r->B - o->b2ell2;
		r->u_b1 = r->u_B;
		r->K_dyn = J * wn2;
		r->u_K_dyn = sqrt(var2(2 * J * s, 2 * J * wd, Cv) + wn2 * wn2 * uJ * uJ);
	}
	if (isfinite(Kst)) {
		double w4 = wn2 * wn2;
		r->J_eff = Kst / wn2;
		r->u_J_eff = sqrt(var2(-2 * Kst * s / w4, -2 * Kst * wd / w4, Cv) +
		                  uK * uK / w4);
		r->B_K = 2 * Kst * s / wn2;
		r->u_B_K = sqrt(var2(2 * Kst * (wd * wd - s * s) / w4,
		                     -4 * Kst * s * wd / w4, Cv) +
		                4 * s * s / w4 * uK * uK);
	}
	/* cycles and peaks above the noise (RD_PEAK_NOISE x residual rms) */
	double tsig = C->t[C->P.i1 - 1] - C->P.t0;
	if (A > RD_PEAK_NOISE * r->rms)
		tsig = fmin(tsig, log(A / (RD_PEAK_NOISE * r->rms)) / s);
	else
		tsig = 0;
	r->cycles = tsig * r->fd;
	r->peaks = (int)floor(2 * r->cycles) + (tsig > 0);
	rd_sigma_change(C);
}

/* Exponential model: amplitude, rate, offset, drift. */
static void rd_derived_exp(const rd_fit *C)
{
	whisker_rd_fit *r = C->r;
	const double *p = C->p, *cov = C->cov;
	int np = C->P.np;
#define SE(j) sqrt(cov[(j) * np + (j)])
	r->amp = p[EA]; r->u_amp = SE(EA);
	r->sigma = p[ES]; r->u_sigma = SE(ES);
	r->offset = p[EC]; r->u_offset = SE(EC);
	r->drift = C->P.drift ? p[ED] : 0;
	r->u_drift = C->P.drift ? SE(ED) : 0;
#undef SE
	r->cov_sw[0] = cov[ES * np + ES];
	r->peaks = 0;
	r->cycles = 0;
	whisker_warn(&r->warn, WHISKER_W03, 1,
	             "the record does not oscillate: exponential decay fitted (sigma = %.4g 1/s); overdamped or unresolved, so fd, zeta, B and the log decrement are not determined",
	             r->sigma);
}

/* Derived values of either model, and the settling times. */
static void rd_derived(rd_fit *C)
{
	const whisker_rd_opts *o = C->o;
	whisker_rd_fit *r = C->r;

	r->J = o->J; r->u_J = isfinite(o->u_J) ? o->u_J : 0;
	r->fd = r->u_fd = r->wn = r->fn = r->u_fn = r->zeta = r->u_zeta = NAN;
	r->Q = r->u_Q = r->logdec = r->u_logdec = r->wd = r->u_wd = NAN;
	r->phase = r->u_phase = NAN;
	r->B = r->u_B = r->b1 = r->u_b1 = r->K_dyn = r->u_K_dyn = NAN;
	r->J_eff = r->u_J_eff = r->B_K = r->u_B_K = NAN;
	r->sigma_change = NAN;
	r->cycles = NAN;
	if (C->oscillating)
		rd_derived_osc(C);
	else
		rd_derived_exp(C);
	/* settling: eq 8 convention t_s = 8J/B = 4/sigma, and ln(1/eps)/sigma */
	r->ts = 4 / r->sigma;
	r->u_ts = 4 * r->u_sigma / (r->sigma * r->sigma);
	r->ts_eps = log(1 / (o->settle > 0 && o->settle < 1 ? o->settle : RD_SETTLE)) / r->sigma;
}

/* Warnings (whisker(7), WARNINGS): W03 on zeta, W10 on the fit's quality,
 * W12 on J. */
static void rd_warnings(const rd_fit *C)
{
	const whisker_rd_opts *o = C->o;
	whisker_rd_fit *r = C->r;
	int osc = C->oscillating;

	if (osc) {
		whisker_warn_zeta_(&r->warn, r->zeta, r->ts);
		/* W16: a frequency no whisker rings at is a slip of the time unit */
		whisker_warn_fitted(&r->warn, WHISKER_FITTED_FD, r->fd);
		if (!(r->warn.mask & (1u << WHISKER_W16)))
			whisker_warn_fitted(&r->warn, WHISKER_FITTED_FN, r->fn);
	}
	char buf[400];
	size_t k = 0;
	buf[0] = '\0';
#define ADDW(...) do { int q_ = snprintf(buf + k, sizeof buf - k, __VA_ARGS__); if (q_ > 0 && (size_t)q_ < sizeof buf - k) k += (size_t)q_; } while (0)
	if (C->sigma_drifts)
		ADDW("sigma changes by %.0f %% along the record (nonlinear damping?)",
		     100 * r->sigma_change);
	if (r->r2 < RD_R2_MIN)
		ADDW("%sR^2 = %.4f < 0.99", k ? "; " : "", r->r2);
	if (osc && r->peaks < RD_PEAKS_MIN)
		ADDW("%sonly %d ring-down peak%s above the noise (< 5)", k ? "; " : "",
		     r->peaks, r->peaks == 1 ? "" : "s");
	/* below 20 samples a period with zeta > 0.1 the start of the decay,
	 * found to a sample, costs more than a fixed window's errors carry
	 * (fd covered in 86..93 % of seeded records at 10 samples a period
	 * even at 40 dB, rd_coverage -p 10): severe, unless the errors come
	 * from replicates of the whole fit (rd_bootstrap_full) and the SNR
	 * is good (at a poor SNR sigma is still covered in 80..95 % only) */
	int coarse = osc && r->fs < RD_FS_FD * r->fd;
	int sev = coarse && r->zeta > RD_COARSE_ZETA && (!C->full || rd_poor_snr(C));
	if (coarse)
		ADDW("%ssampling %.4g Hz is below 20 fd = %.4g Hz%s", k ? "; " : "", r->fs, RD_FS_FD * r->fd,
		     !sev ? "" : C->full ? " (with zeta > 0.1 at this noise: sigma and fd errors too small)" :
		     " (with zeta > 0.1: sigma and fd errors too small)");
	if (C->gcorr > RD_RHO_W10)
		ADDW("%sresiduals correlated (lag-1 autocorrelation %.3f): errors widened %.3g x for it",
		     k ? "; " : "", C->rho, sqrt(C->gcorr));
	if (k)
		whisker_warn(&r->warn, WHISKER_W10, sev, "%s: do not trust the fit", buf);
#undef ADDW
	if (isfinite(o->J) && (o->J_from_geometry || !o->medium_known))
		whisker_warn(&r->warn, WHISKER_W12, 0,
		             o->J_from_geometry ?
		             "J = %.4g kg m2 taken from the default geometry: B = 2 J sigma is only as good as J" :
		             "ring-down medium unknown: J = %.4g kg m2 may lack or wrongly include added mass",
		             o->J);
}

#define RD_DETECT 30       /* a ring-down explains 2 ln N + 30 noise      */
                           /* variances more than offset and drift do    */
#define RD_DECAY_SAMPLES 3 /* a decay resolved over >= 3 samples (1/sigma), */
#define RD_DECAY_SAMPLES_EXP 8 /* 8 without an oscillation to follow       */

/* Is there a ring-down at all?  The fitted decay must explain markedly
 * more than a straight line (offset and drift) would: the drop in the
 * residual sum of squares, in noise variances, beyond what fitting noise
 * with a searched frequency and rate gives (about 2 ln N); and fd must
 * lie clear of the Nyquist frequency. */
static whisker_status rd_identifiable(const rd_fit *C, whisker_error *err)
{
	const rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y;
	double sw = 0, st = 0, sy = 0, stt = 0, sty = 0, syy = 0;
	for (size_t i = P->i0; i < P->i1; i++) {
		if (C->clip && C->clip[i])
			continue;
		double x = t[i] - P->t0, v = y[i] - y[P->i0];
		sw++; st += x; sy += v; stt += x * x; sty += x * v; syy += v * v;
	}
	double ss0 = syy - sy * sy / sw;
	if (P->drift) {
		double sxx = stt - st * st / sw, sxy = sty - st * sy / sw;
		if (sxx > 0)
			ss0 -= sxy * sxy / sxx;
	}
	size_t dof = P->nobs - (size_t)P->np;
	double s2 = 2 * C->F / (double)dof, gain = (ss0 - 2 * C->F) / s2;
	double need = 2 * log((double)P->nobs) + RD_DETECT;
	if (!(gain >= need))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "no identifiable ring-down: the decay model explains %.3g noise variances more than offset and drift over %zu samples, no more than noise would (%.3g needed)",
		                    gain, P->nobs, need);
	double rate = C->oscillating ? C->p[PS] : C->p[ES];
	int ns = C->oscillating ? RD_DECAY_SAMPLES : RD_DECAY_SAMPLES_EXP;
	if (rate * P->dt > 1.0 / ns)
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "no identifiable ring-down: the fitted decay (sigma = %.4g 1/s) is over within %d samples",
		                    rate, ns);
	if (C->oscillating && C->p[PW] / (2 * M_PI) > RD_NYQUIST * 0.5 * C->r->fs && P->uniform)
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "no identifiable ring-down: fd = %.4g Hz lies near the Nyquist frequency %.4g Hz (noise?)",
		                    C->p[PW] / (2 * M_PI), 0.5 * C->r->fs);
	/* a window with gaps: its mean rate is not the sampling's */
	if (C->oscillating && C->p[PW] / (2 * M_PI) > RD_NYQUIST * 0.5 * C->r->fs)
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "no identifiable ring-down: fd = %.4g Hz lies near half the window's mean sampling rate, %.4g Hz (%zu samples over %.4g s, with gaps): too few samples to follow a decay",
		                    C->p[PW] / (2 * M_PI), 0.5 * C->r->fs, P->nobs, C->t[P->i1 - 1] - C->t[P->i0]);
	return WHISKER_OK;
}

/* The model: oscillating when the spectrum has a peak and the fit
 * resolves it, else (if allowed) exponential. */
static whisker_status rd_fit_model(rd_fit *C, whisker_error *err)
{
	whisker_status st = WHISKER_OK;

	C->oscillating = C->w > 0;
	if (C->oscillating) {
		if (rd_estimate_osc(C, &st)) {
			if (st)
				return whisker_fail(err, st, NULL, 0, NULL, "out of memory");
			C->oscillating = 0;
		} else {
			st = rd_refine_osc(C, err);
			if (st)
				return st;
		}
	} else if (!C->o->allow_exponential) {
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "the record does not oscillate: no spectral peak above DC");
	}
	if (!C->oscillating)
		st = rd_fit_exponential(C, err);
	if (!st)
		st = rd_identifiable(C, err);
	return st;
}

#define RD_KICK_ZETA 0.1   /* the kick's change point where zeta > 0.1, ... */
#define RD_KICK_SPAN 0.5   /* ... over later starts within half a period,  */
#define RD_KICK_STEPS 24   /* ... in at most 24 steps; a later start is     */
#define RD_KICK_BONUS 1    /* ... favoured by 1 noise variance              */
#define RD_KICK_TAIL 12    /* compared over the decay and 12 decay times     */

/* At a poor SNR the first samples after a kick from rest hardly leave the
 * baseline, and the noise decides whether the window starts a few samples
 * before the kick or after it.  Before it, the model bends to the
 * baseline it holds (sigma drawn low: in seeded records at 10 dB with
 * zeta > 0.1, 3..27 % of the fits, their sigma covered in 48..88 %).  A
 * change point between baseline and decay decides: for each later start
 * s within half a period the model is refitted on [s, i1) (i1 at most
 * RD_KICK_TAIL decay times on), the samples [i0, s) counted against its
 * offset and drift, and the start with the least total residual sum of
 * squares over [i0, i1) wins, a later one favoured by
 * RD_KICK_BONUS noise variances (a sample of baseline in the window bends
 * the decay, a sample of decay left out costs only precision).  The
 * release moves with the start.  Not below 20 samples a period, where
 * the whole fit's replicates carry the start choice (rd_bootstrap_full). */
static void rd_kick_change(rd_fit *C)
{
	const rd_prob *P = &C->P;
	const double *t = C->t, *y = C->y, *p = C->p;
	if (P->expo || isfinite(C->o->t_from) || !rd_poor_snr(C) ||
	    !(p[PS] > RD_KICK_ZETA * hypot(p[PS], p[PW])) ||
	    2 * M_PI / P->dt < RD_FS_FD * fabs(p[PW]))
		return;
	if (rd_window_clipped(C))
		return;
	size_t K = (size_t)(RD_KICK_SPAN * 2 * M_PI / fabs(p[PW]) / P->dt);
	size_t step = K / RD_KICK_STEPS ? K / RD_KICK_STEPS : 1;
	/* the starts compete over the decay and RD_KICK_TAIL decay times
	 * after it (beyond, a long record holds only baseline) */
	double tail = RD_KICK_TAIL / (p[PS] * P->dt) + (double)K;
	size_t cut = tail < (double)(P->i1 - P->i0) ? P->i0 + (size_t)tail : P->i1;
	double best = HUGE_VAL, bonus = RD_KICK_BONUS * C->noise_w * C->noise_w;
	size_t sb = P->i0;
	whisker_rd_fit rsave = *C->r;
	for (size_t s = P->i0; s <= P->i0 + K && s + 3 * RD_MIN_SAMPLES <= cut; s += step) {
		rd_fit D;
		if (rd_refit_at(C, s, cut, &D))
			continue;
		double tot = 2 * D.F - (s > P->i0 ? bonus : 0);
		for (size_t i = P->i0; i < s; i++) {
			double e = y[i] - (D.p[PC] + (P->drift ? D.p[PD] * (t[i] - D.P.t0) : 0));
			tot += e * e;
		}
		if (tot < best) {
			best = tot;
			sb = s;
		}
	}
	rd_fit B;
	if (sb > P->i0 && !rd_refit_at(C, sb, P->i1, &B)) {
		*C = B;
		if (C->irel < C->P.i0)
			C->irel = C->P.i0;
	}
	*C->r = rsave;
}

#define RD_HOLD_SPAN 1   /* the hold's change point: later starts within a period */

/* The residual sum of squares of the least-squares line through
 * (t, y) on [i0, s), about its mean time, clipped samples (clip, may be
 * NULL) left out; 0 for one or two samples. */
static double line_sse(const double *t, const double *y, const unsigned char *clip,
                       size_t i0, size_t s)
{
	double n = 0, mt = 0, my = 0, stt = 0, sty = 0, syy = 0;
	for (size_t i = i0; i < s; i++) {
		if (clip && clip[i])
			continue;
		n++; mt += t[i]; my += y[i];
	}
	if (n < 3)
		return 0;
	mt /= n; my /= n;
	for (size_t i = i0; i < s; i++) {
		if (clip && clip[i])
			continue;
		double a = t[i] - mt, b = y[i] - my;
		stt += a * a; sty += a * b; syy += b * b;
	}
	return stt > 0 ? fmax(0, syy - sty * sty / stt) : 0;
}

/* One candidate of rd_hold_point: the line on [i0, s) and the model
 * refitted on [s, cut); keeps the least total in *best, its start in *sb
 * and the later fit's residual variance in *vb.  0 when the line alone
 * already exceeds *best (no later start can win: it only grows). */
static int rd_hold_try(const rd_fit *C, size_t s, size_t cut, double *best, size_t *sb,
                       double *vb)
{
	const rd_prob *P = &C->P;
	double head = line_sse(C->t, C->y, C->clip, P->i0, s);
	if (head >= *best)
		return 0;
	rd_fit D;
	if (!rd_refit_at(C, s, cut, &D) && 2 * D.F + head < *best) {
		*best = 2 * D.F + head;
		*sb = s;
		*vb = D.P.nobs > (size_t)P->np ? 2 * D.F / (double)(D.P.nobs - (size_t)P->np) : 0;
	}
	return 1;
}

#define RD_HOLD_GROW 1.25 /* later starts at offsets growing by 1.25 x  */

/* The change point between a straight line (a held or ramped shaft, or
 * the baseline before a kick: its level and slope, fitted on the head
 * [i0, s)) and the free decay (the model refitted on [s, cut)), over
 * later starts s up to span samples on: at offsets growing by
 * RD_HOLD_GROW (1, 2, 3, 4, 5, 7, 9, ... samples: the release may lie a
 * sample or a hold away), then about the best, between its neighbours,
 * in steps 16 times finer down to one sample: the start with the least
 * total residual sum of squares over [i0, cut).  Returns it (i0: none,
 * or the start itself), *gain its drop against the start's fit in noise
 * variances (s2), or in the later fit's residual variances where those
 * are larger.  The comparison runs over the span, the decay and
 * RD_KICK_TAIL decay times after it. */
static size_t rd_hold_point(const rd_fit *C, size_t span, double s2, double *gain)
{
	const rd_prob *P = &C->P;
	const double *p = C->p;
	*gain = 0;
	double tail = RD_KICK_TAIL / (p[PS] * P->dt) + (double)span;
	size_t cut = tail < (double)(P->i1 - P->i0) ? P->i0 + (size_t)tail : P->i1;
	if (!(s2 > 0) || cut < P->i0 + RD_MIN_SAMPLES + 1)
		return P->i0;
	rd_fit D;
	whisker_rd_fit rsave = *C->r;
	if (rd_refit_at(C, P->i0, cut, &D)) {
		*C->r = rsave;
		return P->i0;
	}
	double f0 = 2 * D.F, best = f0, vb = 0;
	size_t sb = P->i0, lo = P->i0, hi = P->i0, prev = P->i0;
	for (double h = 1; h <= (double)span; h = fmax(h + 1, ceil(h * RD_HOLD_GROW))) {
		size_t s = P->i0 + (size_t)h;
		if (s + RD_MIN_SAMPLES > cut)
			break;
		size_t was = sb;
		int go = rd_hold_try(C, s, cut, &best, &sb, &vb);
		if (sb != was) {
			lo = prev;
			hi = s + (s - prev);
		}
		prev = s;
		if (!go)
			break;
	}
	/* about the best, between its neighbours */
	for (size_t step = (hi - lo) / 16; sb > P->i0 && hi > lo + 2; step /= 16) {
		if (step < 1)
			step = 1;
		size_t c = sb;
		for (size_t s = lo + step; s < hi && s + RD_MIN_SAMPLES <= cut; s += step)
			if (s != c)
				rd_hold_try(C, s, cut, &best, &sb, &vb);
		if (step == 1)
			break;
		lo = sb > step ? sb - step : P->i0;
		hi = sb + step;
	}
	*C->r = rsave;
	/* in noise variances, or the later fit's residual variance where
	 * that is larger (a model that misses every sample by as much does
	 * not call for a later start) */
	*gain = (f0 - best) / fmax(s2, vb);
	return sb;
}

/* The line-then-decay change point wins: by 2 ln N + RD_TRIM_GAIN noise
 * variances (as rd_trim_start). */
static int rd_hold_wins(const rd_fit *C, double gain)
{
	return gain > 2 * log((double)C->P.nobs) + RD_TRIM_GAIN;
}

/* A window may start inside the hold or ramp that a pin or hand let go:
 * below 40 samples a period, where a quarter period of contact
 * holds too few samples for the release scan's line, a sample or three
 * inside (the model bends through the held samples: fd drawn low by up
 * to 30 % at zeta 0.2..0.5, where the decay lasts a period or two), and
 * now and then more at any sampling.  The change point between line and
 * decay (rd_hold_point, over later starts within a period) moves the start,
 * as for a kick at a poor SNR (rd_kick_change), where the later fit is
 * an identifiable ring-down.  Only at a good SNR (rd_poor_snr): within
 * the noise a straight stretch is no sign of a hold (a random walk and
 * a step in noise have them, and their fits from there came back
 * oscillating). */
static void rd_hold_change(rd_fit *C)
{
	const rd_prob *P = &C->P;
	if (P->expo || isfinite(C->o->t_from) || rd_poor_snr(C) || rd_window_clipped(C))
		return;
	size_t K = (size_t)ceil(RD_HOLD_SPAN * 2 * M_PI / fabs(C->p[PW]) / P->dt);
	double gain;
	size_t sb = rd_hold_point(C, K, C->noise_w * C->noise_w, &gain);
	whisker_rd_fit rsave = *C->r;
	rd_fit B;
	if (sb > P->i0 && rd_hold_wins(C, gain) && !rd_refit_at(C, sb, P->i1, &B) &&
	    rd_identifiable(&B, NULL) == WHISKER_OK) {
		*C = B;
		if (C->irel < C->P.i0)
			C->irel = C->P.i0;
	}
	*C->r = rsave;
}

/* A --from inside a hold, a ramp or the baseline before a kick: the
 * model bends through the straight stretch at the window's head (at
 * 100 samples a period, --from half a period early gave fd 5.5 standard
 * errors low, exit 0).  The line-then-decay change point, at every
 * sampling rate, refuses it and says where the free decay starts. */
static whisker_status rd_from_check(const rd_fit *C, whisker_error *err)
{
	const rd_prob *P = &C->P;
	if (P->expo)
		return WHISKER_OK;
	/* later starts over the window's first half (a --from far inside a
	 * long hold or baseline); the noise as without --from: over the
	 * window's second half */
	double nz = noise_of(C->y, P->i0 + (P->i1 - P->i0) / 2, P->i1), gain;
	size_t sb = rd_hold_point(C, (P->i1 - P->i0) / 2, nz * nz, &gain);
	/* a refusal of the start given needs more: correlated residuals
	 * count at their low-frequency variance, (1 + rho) / (1 - rho) times
	 * theirs (red noise has straight stretches: autoregressive noise of rho 0.9
	 * had 28 of 200 --from at the true release refused without it) */
	double rho = rd_resid_rho(C);
	gain *= (1 - rho) / (1 + rho);
	if (sb > P->i0 && rd_hold_wins(C, gain))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "--from %.6g s starts before the free decay: from t = %.6g s to t = %.6g s the record is a straight line (a hold, a ramp, or the baseline before a kick: a fit better by %.3g residual variances), not a free decay: set --from at the release",
		                    C->o->t_from, C->t[P->i0], C->t[sb], gain);
	return WHISKER_OK;
}

/* The fit up to its linearised covariance (in C->cov; also what a
 * replicate of the whole procedure runs, rd_bootstrap_full): window,
 * clipping, the first start, the fit extended back to the release, the
 * later-start, head-trim and misfit checks, and the refusal of a decay
 * not determined at a poor SNR.  C->t, y, n, o, r set; lin: the
 * covariance before the start-choice spread; frees nothing (rd_fit_free). */
static whisker_status rd_run(rd_fit *C, double *lin, whisker_error *err)
{
	const whisker_rd_opts *o_in = C->o;
	whisker_status st = rd_window(C, err);
	if (!st)
		st = rd_clipping(C, err);
	if (!st)
		st = rd_free_decay(C, err);
	int fitting = !st;
	if (!st) {
		st = rd_fit_from(C, C->s0, err);
		C->late_start = st == WHISKER_ENOSOLUTION && C->P.i1 < C->s0 + RD_MIN_SAMPLES;
	}
	if (!st && isfinite(o_in->t_from))
		st = rd_from_check(C, err);
	if (!st && !isfinite(o_in->t_from))
		st = rd_retry_later(C, err);
	if (!st && !isfinite(o_in->t_from))
		st = rd_trim_start(C, err);
	if (!st)
		rd_kick_change(C);
	if (!st)
		rd_hold_change(C);
	if (!st && !isfinite(o_in->t_from))
		st = rd_later_check(C, err);
	if (!st && !isfinite(o_in->t_from))
		st = rd_misfit_check(C, err);
	/* too few samples left to fit once the clipped ones are out: the
	 * record is valid, its ring-down not identifiable */
	if (fitting && st == WHISKER_EDATA && err) {
		char m[sizeof err->msg];
		snprintf(m, sizeof m, "%s", err->msg);
		whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL, "no identifiable ring-down: %s", m);
	}
	if (fitting && st == WHISKER_EDATA)
		st = WHISKER_ENOSOLUTION;
	if (!st)
		st = rd_covariance(C, err);
	memcpy(lin, C->cov, FIT_MAXP * FIT_MAXP * sizeof *lin);
	if (!st)
		rd_start_spread(C);
	/* a sigma known to no better than half its value is a fit that
	 * locked onto what it could (a contact's edge, a slow wobble, a
	 * window that starts inside a hold, narrow-band noise with no
	 * decay in it), and its wd is no better */
	if (!st && C->oscillating && !isfinite(o_in->t_from) &&
	    !(sqrt(C->cov[PS * C->P.np + PS]) <= RD_POOR_REL * C->p[PS]))
		st = whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                  "no identifiable ring-down: the decay is not determined (sigma = %.4g +- %.2g 1/s)%s",
		                  C->p[PS], sqrt(C->cov[PS * C->P.np + PS]),
		                  rd_poor_snr(C) ? " at this noise" :
		                  ": the window holds too little of one free decay to fix its rate (it ends within a decay time, starts inside a hold, or holds no decay; --from sets the start)");
	return st;
}

/* A fit of y(t) with options o into r, its baseline from the tail_frac
 * point of the window on (RD_TAIL_FRAC, or RD_TAIL_FRAC_SHORT). */
static void rd_fit_init(rd_fit *C, const double *t, const double *y, size_t n,
                        const whisker_rd_opts *o, whisker_rd_fit *r, double tail_frac)
{
	memset(C, 0, sizeof *C);
	C->t = t; C->y = y; C->n = n; C->o = o; C->r = r;
	C->tail_frac = tail_frac;
}

static void rd_fit_free(rd_fit *C)
{
	free(C->clip);
	free(C->lpk);
	C->clip = NULL;
	C->lpk = NULL;
}

static void rd_profile(rd_fit *C, const double *lin);

#define RD_FULL_ZETA 0.05  /* whole-fit replicates below 20 fd, zeta > 0.05, */
#define RD_FULL_MAXN 20000 /* the start automatic, the window <= 20000       */
#define RD_FULL_N 200      /* replicates                                     */

/* Below 20 samples a period with some damping the first period carries
 * much of the information, and the start the fit chose from the data
 * (rd_release_scan and its refinement, the head trim, found to a sample)
 * moves sigma and wd by more than a fixed window's errors say (fd
 * covered in 86..93 % at 10 samples a period even at 40 dB).  Calibrate
 * the errors by a bootstrap-t of the whole procedure (whisker(7),
 * RING-DOWN FIT): RD_FULL_N records that keep the samples before the
 * detected release and carry the fitted model (extended back to the
 * release) plus noise of the residual rms (white, or first-order
 * autoregressive as rd_covariance found) from there on, each fitted as
 * the record was (start choice, checks and refusals included; the
 * oscillating fits start from the fit's sigma and wd, the basin being
 * known, instead of the grid); k = the 95th percentile of |sigma* -
 * sigma| / u*(sigma) over the replicates that were fitted, / 1.96 (u*
 * the replicate's own linearised error), at least 1.  u(sigma) becomes k
 * times the linearised one, or the profile interval's where wider (the
 * replicates carry the start-choice spread, which rd_start_spread
 * approximated); wd alike.  Used when a quarter of the replicates or
 * more were fitted.  Deterministic: a fixed seed.  *done: the replicates
 * decided. */
static whisker_status rd_bootstrap_full(rd_fit *C, const double *lin, int *done)
{
	rd_prob *P = &C->P;
	int np = P->np;
	*done = 0;
	if (P->expo || isfinite(C->o->t_from) || P->i1 - P->i0 > RD_FULL_MAXN ||
	    !(C->p[PS] > RD_FULL_ZETA * hypot(C->p[PS], C->p[PW])) ||
	    !(2 * M_PI / P->dt < RD_FS_FD * fabs(C->p[PW])))
		return WHISKER_OK;
	if (rd_window_clipped(C))
		return WHISKER_OK;
	/* the model over the window, with room for its extension back */
	size_t m = P->i1 - P->i0, dof = P->nobs - (size_t)np;
	double *ys = malloc(C->n * sizeof *ys), *mod = malloc((RD_MBLOCK + m) * sizeof *mod);
	double *z = malloc(2 * RD_FULL_N * sizeof *z);
	if (!ys || !mod || !z) {
		free(ys);
		free(mod);
		free(z);
		return WHISKER_ENOMEM;
	}
	memcpy(ys, C->y, C->n * sizeof *ys);
	double *base = mod + RD_MBLOCK;
	rd_model_window(C, base);
	/* the replicates' free decay starts at the detected release, the
	 * model extended back to it (unless it grows beyond the window's
	 * extremes there) */
	size_t r0 = P->i0;
	if (C->irel < P->i0 && C->irel >= C->w0 && P->i0 - C->irel <= RD_MBLOCK) {
		double c = C->p[PC], lim = 1.5 * fmax(C->ymax - c, c - C->ymin);
		size_t k = P->i0 - C->irel;
		rd_model_run(P, C->p, C->t, C->irel, k, base - k);
		int okb = 1;
		for (size_t j = 0; j < k; j++)
			okb &= fabs((base - k)[j] - c) <= lim;
		if (okb) {
			base -= k;
			r0 = C->irel;
		}
	}
	double s = sqrt(2 * C->F / (double)dof), rho = C->gcorr > 1 ? C->rho : 0;
	whisker_rng g;
	whisker_rng_seed(&g, RD_BOOT_SEED);
	int n = 0;
	whisker_status st = WHISKER_OK;
	for (int b = 0; b < RD_FULL_N; b++) {
		rd_boot_noise(&g, base, P->i1 - r0, s, rho, ys + r0);
		rd_fit D;
		whisker_rd_fit rr;
		whisker_error e2;
		double l2[FIT_MAXP * FIT_MAXP];
		memset(&rr, 0, sizeof rr);
		whisker_error_clear(&e2);
		rd_fit_init(&D, C->t, ys, C->n, C->o, &rr, C->tail_frac);
		D.seed = C->p;
		whisker_status s2 = rd_run(&D, l2, &e2);
		if (s2 == WHISKER_ENOMEM || s2 == WHISKER_EINTERNAL) {
			rd_fit_free(&D);
			st = s2;
			break;
		}
		if (!s2 && D.oscillating && !D.P.expo && D.P.np == np) {
			double zs = (D.p[PS] - C->p[PS]) / sqrt(l2[PS * np + PS]);
			double zw = (fabs(D.p[PW]) - fabs(C->p[PW])) / sqrt(l2[PW * np + PW]);
			if (isfinite(zs) && isfinite(zw)) {
				z[n] = fabs(zs);
				z[RD_FULL_N + n] = fabs(zw);
				n++;
			}
		}
		rd_fit_free(&D);
	}
	if (!st && n >= RD_FULL_N / 4) {
		/* the replicates hold the start-choice spread (no start spread):
		 * the profile interval (skewness) stays where wider */
		memcpy(C->cov, lin, FIT_MAXP * FIT_MAXP * sizeof *lin);
		rd_profile(C, lin);
		rd_boot_widen(C, lin, z, RD_FULL_N, n);
		*done = 1;
	}
	free(ys);
	free(mod);
	free(z);
	return st;
}

whisker_status whisker_fit_ringdown(const double *t, const double *y,
                                    size_t n, const whisker_rd_opts *o_in,
                                    whisker_rd_fit *r, whisker_error *err)
{
	whisker_rd_opts od;
	rd_fit C;
	whisker_status st;

	if (!o_in) {
		whisker_rd_defaults(&od);
		o_in = &od;
	}
	memset(r, 0, sizeof *r);
	st = rd_check_input(t, y, n, err);
	if (st)
		return st;
	rd_fit_init(&C, t, y, n, o_in, r, RD_TAIL_FRAC);
	double lin[FIT_MAXP * FIT_MAXP];
	st = rd_run(&C, lin, err);
	/* a first start in the record's last samples: the baseline, taken
	 * from the last quarter, lay in a long hold (a hold of 40 periods
	 * released shortly before the record ends); again with the baseline
	 * from the last 1/16, keeping the refusal where that fails too */
	if (st == WHISKER_ENOSOLUTION && C.late_start && !isfinite(o_in->t_from)) {
		rd_fit D;
		whisker_error e2;
		whisker_rd_fit rsave = *r;
		memset(r, 0, sizeof *r);
		whisker_error_clear(&e2);
		rd_fit_init(&D, t, y, n, o_in, r, RD_TAIL_FRAC_SHORT);
		whisker_status s2 = rd_run(&D, lin, &e2);
		if (s2 == WHISKER_OK || s2 == WHISKER_ENOMEM || s2 == WHISKER_EINTERNAL) {
			rd_fit_free(&C);
			C = D;
			st = s2;
			if (err)
				*err = e2;
		} else {
			rd_fit_free(&D);
			*r = rsave;
		}
	}
	int full = 0;
	if (!st && C.oscillating)
		st = rd_bootstrap_full(&C, lin, &full);
	C.full = full;
	/* at a poor SNR over more than 1/RD_PROF_SDT samples a decay time
	 * the window's bootstrap-t calibrates the symmetric interval alone:
	 * the larger side of the profile interval on top over-covers */
	int prof = !(rd_poor_snr(&C) && C.p[PS] * C.P.dt < RD_PROF_SDT && rd_boot_applies(&C, lin));
	if (!st && C.oscillating && !full && prof)
		rd_profile(&C, lin);
	if (!st && C.oscillating && !full)
		st = rd_bootstrap_t(&C, lin);
	if (st == WHISKER_ENOMEM)
		whisker_fail(err, st, NULL, 0, NULL, "out of memory");
	if (!st) {
		rd_window_stats(&C);
		rd_derived(&C);
		rd_warnings(&C);
	}
	rd_fit_free(&C);
	return st;
}
