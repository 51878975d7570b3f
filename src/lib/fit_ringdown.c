/* fit_ringdown.c - damping, frequency and inertia from an impulse
 * ring-down (MODEL.md eq 8 check (d), section 9 "whisker-fit, ring-down").
 *
 * theta(t) = e^(-sigma tau) (a cos wd tau + b sin wd tau) + c + d tau,
 * tau = t - t0; A = hypot(a, b), phi = atan2(-b, a).
 *
 * Steps: free decay after the largest excursion (clipped flat tops
 * excluded), omega_d from the spectrum peak, omega_d and sigma refined by
 * complex demodulation (phase slope, log-envelope regression), linear
 * parameters by least squares, then NLopt LD_LBFGS on the full model with
 * analytic gradients in coordinates whitened by the Gauss-Newton matrix
 * (Gauss-Newton outer rounds, NLopt inner minimisation).  Standard errors
 * from s^2 (J^T J)^-1 at the optimum.  On uniform samples the model is
 * evaluated by a complex-rotation recurrence, re-anchored every
 * RD_ANCHOR samples; non-uniform time uses exp/cos/sin per sample. */
#include "whisker.h"
#include "fit_linalg.h"

#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RD_ANCHOR 2048      /* recurrence re-anchoring interval, samples  */
#define RD_UNDERFLOW 600.0  /* sigma tau beyond which e^(-sigma tau) = 0  */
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

/* Parameter layout: osc [a, b, sigma, w, c, (d)], exp [A, sigma, c, (d)]. */
enum { PA = 0, PB = 1, PS = 2, PW = 3, PC = 4, PD = 5 };
enum { EA = 0, ES = 1, EC = 2, ED = 3 };

static size_t count_obs(const rd_prob *P)
{
	size_t n = 0;
	for (size_t i = P->i0; i < P->i1; i += P->q)
		n += !(P->clip && P->clip[i]);
	return n;
}

/* Accumulate derivative row dm (length np) with residual r. */
static inline void acc_h(double *H, const double *dm, int np)
{
	if (np == 6) { /* the common case, unrolled */
		H[0] += dm[0] * dm[0];
		H[6] += dm[1] * dm[0]; H[7] += dm[1] * dm[1];
		H[12] += dm[2] * dm[0]; H[13] += dm[2] * dm[1]; H[14] += dm[2] * dm[2];
		H[18] += dm[3] * dm[0]; H[19] += dm[3] * dm[1]; H[20] += dm[3] * dm[2];
		H[21] += dm[3] * dm[3];
		H[24] += dm[4] * dm[0]; H[25] += dm[4] * dm[1]; H[26] += dm[4] * dm[2];
		H[27] += dm[4] * dm[3]; H[28] += dm[4] * dm[4];
		H[30] += dm[5] * dm[0]; H[31] += dm[5] * dm[1]; H[32] += dm[5] * dm[2];
		H[33] += dm[5] * dm[3]; H[34] += dm[5] * dm[4]; H[35] += dm[5] * dm[5];
		return;
	}
	for (int j = 0; j < np; j++)
		for (int k = 0; k <= j; k++)
			H[j * np + k] += dm[j] * dm[k];
}

/* One sample's row of the model's Jacobian, accumulated into H = J^T J. */
static inline void add_jacobian_row(double *H, double *dm, int np, int osc,
                                    int drift, double u, double v, double tau,
                                    double osv, double a, double b)
{
	if (osc) {
		dm[PA] = u; dm[PB] = v; dm[PS] = -tau * osv;
		dm[PW] = tau * (b * u - a * v); dm[PC] = 1;
	} else {
		dm[EA] = u; dm[ES] = -tau * osv; dm[EC] = 1;
	}
	if (drift)
		dm[np - 1] = tau;
	acc_h(H, dm, np);
}

/* F = 1/2 sum r^2, r = y - m.  g = dF/dp (may be NULL), H = J^T J (may be
 * NULL; full symmetric on return).  Returns HUGE_VAL on overflow. */
static double rd_pass(rd_prob *P, const double *p, double *g, double *H)
{
	const int np = P->np, osc = !P->expo;
	const double a = osc ? p[PA] : p[EA], b = osc ? p[PB] : 0;
	const double sg = osc ? p[PS] : p[ES], w = osc ? p[PW] : 0;
	const double c = osc ? p[PC] : p[EC];
	const double d = P->drift ? p[np - 1] : 0;
	const double h = P->dt * (double)P->q;
	double F = 0, Sru = 0, Srv = 0, Srtu = 0, Srtv = 0, Sr = 0, Srt = 0;
	double dm[FIT_MAXP];
	size_t k = 0, kzero;

	P->nevals++;
	if (H)
		memset(H, 0, sizeof(double) * (size_t)(np * np));
	{
		/* growth (sigma < 0) over the window must stay finite */
		double tmax = P->t[P->i1 - 1] - P->t0;
		if (-sg * tmax > 600)
			return HUGE_VAL;
	}
	if (P->uniform) {
		/* two interleaved rotators (even and odd samples, each advanced by
		 * e^((-sigma + i w) 2h)) keep the recurrence off the critical path */
		double er = exp(-2 * sg * h), cr = er * cos(2 * w * h), sr = er * sin(2 * w * h);
		size_t K = (P->i1 - P->i0 + P->q - 1) / P->q;
		kzero = sg > 0 ? (size_t)fmin(RD_UNDERFLOW / (sg * h), 1e18) : (size_t)-1;
		const double *yy = P->y + P->i0;
		const unsigned char *cl = P->clip ? P->clip + P->i0 : NULL;
		const size_t q = P->q;
		for (size_t k0 = 0; k0 < K; k0 += RD_ANCHOR) {
			size_t kend = k0 + RD_ANCHOR < K ? k0 + RD_ANCHOR : K;
			size_t kosc = kend < kzero ? kend : (k0 > kzero ? k0 : kzero);
			double tau0 = (double)k0 * h;
			double e0 = exp(-sg * tau0), e1 = exp(-sg * (tau0 + h));
			double ar = e0 * cos(w * tau0), ai = e0 * sin(w * tau0);
			double br = e1 * cos(w * (tau0 + h)), bi = e1 * sin(w * (tau0 + h));
			for (k = k0; k < kend; k++) {
				double tau = (double)k * h, u, v;
				if (k < kosc) {
					if ((k - k0) & 1) {
						u = br; v = bi;
						double nr = br * cr - bi * sr;
						bi = br * sr + bi * cr;
						br = nr;
					} else {
						u = ar; v = ai;
						double nr = ar * cr - ai * sr;
						ai = ar * sr + ai * cr;
						ar = nr;
					}
				} else {
					u = v = 0;
				}
				if (cl && cl[k * q])
					continue;
				double osv = a * u + b * v;
				double r = yy[k * q] - (osv + c + d * tau);
				F += r * r;
				if (H)
					add_jacobian_row(H, dm, np, osc, P->drift, u, v, tau, osv, a, b);
				double ru = r * u, rv = r * v;
				Sru += ru; Srv += rv; Srtu += tau * ru;
				Srtv += tau * rv; Sr += r; Srt += r * tau;
			}
		}
	} else {
		for (size_t i = P->i0; i < P->i1; i += P->q) {
			if (P->clip && P->clip[i])
				continue;
			double tau = P->t[i] - P->t0, u, v;
			double st = sg * tau;
			if (st > RD_UNDERFLOW) {
				u = v = 0;
			} else {
				double e = exp(-st);
				u = osc ? e * cos(w * tau) : e;
				v = osc ? e * sin(w * tau) : 0;
			}
			double osv = a * u + b * v;
			double r = P->y[i] - (osv + c + d * tau);
			F += r * r;
			if (H)
				add_jacobian_row(H, dm, np, osc, P->drift, u, v, tau, osv, a, b);
			Sru += r * u; Srv += r * v; Srtu += r * tau * u;
			Srtv += r * tau * v; Sr += r; Srt += r * tau;
		}
	}
	if (g) {
		if (osc) {
			g[PA] = -Sru; g[PB] = -Srv;
			g[PS] = a * Srtu + b * Srtv;
			g[PW] = a * Srtv - b * Srtu;
			g[PC] = -Sr;
		} else {
			g[EA] = -Sru; g[ES] = a * Srtu; g[EC] = -Sr;
		}
		if (P->drift)
			g[np - 1] = -Srt;
	}
	if (H)
		for (int j = 0; j < np; j++)
			for (int kk = j + 1; kk < np; kk++)
				H[j * np + kk] = H[kk * np + j];
	return isfinite(F) ? 0.5 * F : HUGE_VAL;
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
			                    "ring-down fit: parameters not identifiable (singular Jacobian)");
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
			                    "ring-down fit: NLopt failed: %s",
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
	qsort(buf, k, sizeof *buf, cmp_double);
	return k % 2 ? buf[k / 2] : 0.5 * (buf[k / 2 - 1] + buf[k / 2]);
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
	qsort(buf, k, sizeof *buf, cmp_double);
	return buf[k / 2] / (0.67449 * sqrt(6.0));
}

/* In-place radix-2 complex FFT, n a power of 2. */
static void fft(double *re, double *im, size_t n)
{
	for (size_t i = 1, j = 0; i < n; i++) {
		size_t bit = n >> 1;
		for (; j & bit; bit >>= 1)
			j ^= bit;
		j ^= bit;
		if (i < j) {
			double t = re[i]; re[i] = re[j]; re[j] = t;
			t = im[i]; im[i] = im[j]; im[j] = t;
		}
	}
	for (size_t len = 2; len <= n; len <<= 1) {
		double ang = -2 * M_PI / (double)len;
		double wr = cos(ang), wi = sin(ang);
		for (size_t i = 0; i < n; i += len) {
			double cr = 1, ci = 0;
			for (size_t j = 0; j < len / 2; j++) {
				size_t u = i + j, v = i + j + len / 2;
				double xr = re[v] * cr - im[v] * ci;
				double xi = re[v] * ci + im[v] * cr;
				re[v] = re[u] - xr; im[v] = im[u] - xi;
				re[u] += xr; im[u] += xi;
				double nr = cr * wr - ci * wi;
				ci = cr * wi + ci * wr;
				cr = nr;
			}
		}
	}
}

/* Angular frequency of the spectrum peak of the window (box-averaged
 * by up to 8, linearly resampled when non-uniform, detrended, zero-padded
 * x2, parabolic interpolation).  Returns 0 when the peak is at DC. */
static double spectrum_peak(const rd_prob *P, double base, whisker_status *st)
{
	size_t m = P->i1 - P->i0;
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
	double *re = calloc(nfft, sizeof *re), *im = calloc(nfft, sizeof *im);
	if (!re || !im) {
		free(re); free(im);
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
	fft(re, im, nfft);
	size_t kb = 0;
	double best = -1;
	for (size_t k = 1; k < nfft / 2; k++) {
		double p = re[k] * re[k] + im[k] * im[k];
		if (p > best) {
			best = p;
			kb = k;
		}
	}
	double kk = (double)kb;
	if (kb >= 1 && kb + 1 < nfft / 2) {
		double a = sqrt(re[kb - 1] * re[kb - 1] + im[kb - 1] * im[kb - 1]);
		double b = sqrt(best);
		double c = sqrt(re[kb + 1] * re[kb + 1] + im[kb + 1] * im[kb + 1]);
		double dd = a - 2 * b + c;
		if (dd < 0)
			kk += 0.5 * (a - c) / dd;
	}
	free(re);
	free(im);
	*st = WHISKER_OK;
	if (kb < 2)
		return 0;
	return 2 * M_PI * kk / ((double)nfft * h);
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
		P->nevals += S.nevals;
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

whisker_status whisker_fit_ringdown(const double *t, const double *y,
                                    size_t n, const whisker_rd_opts *o_in,
                                    whisker_rd_fit *r, whisker_error *err)
{
	whisker_rd_opts od;
	const whisker_rd_opts *o = o_in;
	unsigned char *clip = NULL;
	whisker_status st = WHISKER_OK;
	size_t nclip = 0;
	int chi = 0, clo = 0;

	if (!o) {
		whisker_rd_defaults(&od);
		o = &od;
	}
	memset(r, 0, sizeof *r);
	if (n < 16)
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
	/* window from the options */
	size_t w0 = 0, w1 = n;
	if (isfinite(o->t_from))
		w0 = lower_index(t, n, o->t_from);
	if (isfinite(o->t_to))
		w1 = lower_index(t, n, o->t_to + 1e-12 * fabs(o->t_to));
	if (w1 < w0 + 16)
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "the window from %g s to %g s holds fewer than 16 samples",
		                    isfinite(o->t_from) ? o->t_from : t[0],
		                    isfinite(o->t_to) ? o->t_to : t[n - 1]);

	/* clipped flat tops: >= 3 samples exactly at the record's max or min */
	double ymax = y[w0], ymin = y[w0];
	for (size_t i = w0; i < w1; i++) {
		if (y[i] > ymax)
			ymax = y[i];
		if (y[i] < ymin)
			ymin = y[i];
	}
	double range = ymax - ymin;
	if (!(range > 0))
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "the signal is constant: no ring-down");
	if (o->detect_clip) {
		double eps = 1e-12 * range;
		size_t nhi = 0, nlo = 0;
		for (size_t i = w0; i < w1; i++) {
			nhi += y[i] >= ymax - eps;
			nlo += y[i] <= ymin + eps;
		}
		chi = nhi >= 3;
		clo = nlo >= 3;
		if (chi || clo) {
			clip = calloc(n, 1);
			if (!clip)
				return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
			for (size_t i = w0; i < w1; i++)
				if ((chi && y[i] >= ymax - eps) || (clo && y[i] <= ymin + eps)) {
					clip[i] = 1;
					nclip++;
				}
		}
	}

	rd_prob P;
	memset(&P, 0, sizeof P);
	P.t = t; P.y = y; P.clip = clip; P.q = 1; P.drift = o->drift != 0;

	/* free decay: from the largest excursion from the baseline (the tail
	 * median), unless --from was given */
	double base = median_of(y, clip, w0 + (w1 - w0) * 3 / 4, w1);
	if (!isfinite(base))
		base = median_of(y, NULL, w0, w1);
	size_t ia = w0, ia_max;
	if (!isfinite(o->t_from)) {
		double big = -1;
		for (size_t i = w0; i < w1; i++) {
			double e = fabs(y[i] - base);
			if (e > big) {
				big = e;
				ia = i;
			}
		}
	}
	ia_max = ia;
	/* the largest excursion was selected for its noise: start after it */
	if (!isfinite(o->t_from) && ia + 1 < w1)
		ia++;
	P.i0 = ia; P.i1 = w1; P.t0 = t[ia];
	if (P.i1 < P.i0 + 16) {
		free(clip);
		return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
		                    "the free decay after the largest excursion (t = %g s) holds fewer than 16 samples",
		                    t[ia]);
	}
	/* uniform time grid? */
	size_t m = P.i1 - P.i0;
	P.dt = (t[P.i1 - 1] - t[P.i0]) / (double)(m - 1);
	P.uniform = 1;
	for (size_t i = P.i0; i < P.i1; i++)
		if (fabs(t[i] - (t[P.i0] + (double)(i - P.i0) * P.dt)) > 1e-6 * P.dt) {
			P.uniform = 0;
			break;
		}
	r->uniform = P.uniform;
	r->fs = 1 / P.dt;

	double noise = noise_of(y, P.i0 + m / 2, P.i1);
	if (!(noise > 0))
		noise = 1e-9 * range;

	/* omega_d from the spectrum */
	double w = spectrum_peak(&P, base, &st);
	if (st) {
		free(clip);
		return whisker_fail(err, st, NULL, 0, NULL, "out of memory");
	}
	/* a clipped first peak: start after the clipped run around it */
	if (clip && clip[ia_max] && w > 0 && !isfinite(o->t_from)) {
		double half = M_PI / w;
		size_t last = ia_max;
		for (size_t i = ia_max; i < w1 && t[i] - t[ia_max] <= half; i++)
			if (clip[i])
				last = i;
		P.i0 = last + 1;
		P.t0 = t[P.i0];
		if (P.i1 < P.i0 + 16) {
			free(clip);
			return whisker_fail(err, WHISKER_EDATA, NULL, 0, NULL,
			                    "too few samples after the clipped peak");
		}
		m = P.i1 - P.i0;
	}

	double p[FIT_MAXP] = { 0 }, H[FIT_MAXP * FIT_MAXP], F = 0;
	int oscillating = w > 0;
	double sg = NAN;

	if (oscillating) {
		/* refine w and sigma by demodulation (two passes) */
		double us = 0, dw = 0, s1 = NAN;
		for (int it = 0; it < 2; it++) {
			rd_demod D;
			if (demodulate(&P, w, base, 0, noise, &D) < 0) {
				free(clip);
				return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
			}
			int nb = demod_slopes(&D, 0, D.n, &s1, &us, &dw);
			demod_free(&D);
			if (nb < 3)
				break;
			w += dw;
			sg = s1;
		}
		P.expo = 0;
		P.np = P.drift ? 6 : 5;
		/* sigma unknown (heavy damping, short record): best of a grid */
		rd_prob S = P;
		S.q = m > 8192 ? m / 8192 : 1;
		if (!(sg > 0) || !isfinite(sg)) {
			double best = HUGE_VAL, bw = w, bs = 0;
			for (int iz = 0; iz < 16; iz++) {
				double z = 0.003 * pow(300.0, iz / 15.0);
				if (z >= 0.95)
					z = 0.95;
				for (int iw = -6; iw <= 6; iw++) {
					double ww = w * (1 + 0.05 * iw);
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
		p[PS] = sg;
		p[PW] = w;
		if (rd_linear(&S, p) == HUGE_VAL) {
			oscillating = 0;
		} else {
			whisker_error e2;
			whisker_error_clear(&e2);
			st = fit_stage(&P, p, o, H, &F, r, &e2);
			if (st == WHISKER_ENOMEM || st == WHISKER_EINTERNAL) {
				if (err)
					*err = e2;
				free(clip);
				return st;
			}
			if (st == WHISKER_OK && clip) {
				/* censoring: samples whose model value lies within 3 rms of
				 * the clip level were kept only because noise pulled them
				 * below it; drop them too and refit */
				double rms = sqrt(2 * F / (double)P.nobs), tmp[FIT_MAXP];
				size_t added = 0;
				memcpy(tmp, p, sizeof tmp);
				for (size_t i = P.i0; i < P.i1; i++) {
					if (clip[i])
						continue;
					double tau = t[i] - P.t0;
					double mv = exp(-p[PS] * tau) * (p[PA] * cos(p[PW] * tau) + p[PB] * sin(p[PW] * tau)) +
					            p[PC] + (P.drift ? p[PD] * tau : 0);
					if ((chi && mv >= ymax - 3 * rms) || (clo && mv <= ymin + 3 * rms)) {
						clip[i] = 2;
						added++;
					}
				}
				if (added)
					st = fit_stage(&P, p, o, H, &F, r, &e2);
			}
			if (st == WHISKER_OK) {
				if (p[PW] < 0) {
					p[PW] = -p[PW];
					p[PB] = -p[PB];
				}
				/* oscillation resolved? sigma > 0, wd determined, and at
				 * least a half cycle inside the fitted window */
				double inv[FIT_MAXP * FIT_MAXP];
				double uw = fit_spd_inverse(H, P.np, inv) ? INFINITY :
				            sqrt(inv[PW * P.np + PW] * 2 * F / (double)(P.nobs - (size_t)P.np));
				double span = t[P.i1 - 1] - P.t0;
				if (!(p[PS] > 0) || !(p[PW] > 3 * uw) || p[PW] * span < M_PI ||
				    p[PW] < 0.2 * p[PS])
					st = WHISKER_ENOSOLUTION;
			}
			if (st != WHISKER_OK) {
				if (!o->allow_exponential) {
					free(clip);
					return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
					                    "the record does not oscillate (overdamped, or no free decay)%s%s",
					                    e2.msg[0] ? ": " : "", e2.msg);
				}
				oscillating = 0;
			}
		}
	} else if (!o->allow_exponential) {
		free(clip);
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "the record does not oscillate: no spectral peak above DC");
	}

	if (!oscillating) {
		/* exponential model: sigma from ln|y - base| against time */
		P.expo = 1;
		P.np = P.drift ? 4 : 3;
		double sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
		for (size_t i = P.i0; i < P.i1; i++) {
			double e = fabs(y[i] - base);
			if ((clip && clip[i]) || e < 5 * noise)
				continue;
			double tau = t[i] - P.t0, l = log(e);
			sx += tau; sy += l; sxx += tau * tau; sxy += tau * l; cnt++;
		}
		double den = cnt * sxx - sx * sx;
		sg = (cnt >= 3 && den > 0) ? -(cnt * sxy - sx * sy) / den : NAN;
		if (!(sg > 0))
			sg = 3 / (t[P.i1 - 1] - P.t0);
		double best = HUGE_VAL, bs = sg;
		rd_prob S = P;
		S.q = m > 8192 ? m / 8192 : 1;
		for (int k = -8; k <= 8; k++) {
			double q[FIT_MAXP] = { 0 };
			q[ES] = sg * pow(2.0, k / 2.0);
			double f = rd_linear(&S, q);
			if (f < best) {
				best = f;
				bs = q[ES];
			}
		}
		memset(p, 0, sizeof p);
		p[ES] = bs;
		rd_linear(&S, p);
		st = fit_stage(&P, p, o, H, &F, r, err);
		if (st) {
			free(clip);
			return st;
		}
		if (!(p[ES] > 0)) {
			free(clip);
			return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
			                    "the record neither oscillates nor decays (fitted rate %g 1/s)",
			                    p[ES]);
		}
	}

	/* covariance s^2 (J^T J)^-1 */
	int np = P.np;
	double cov[FIT_MAXP * FIT_MAXP];
	size_t dof = P.nobs - (size_t)np;
	double s2 = 2 * F / (double)dof;
	if (fit_spd_inverse(H, np, cov)) {
		free(clip);
		return whisker_fail(err, WHISKER_ENOSOLUTION, NULL, 0, NULL,
		                    "ring-down fit: singular covariance");
	}
	for (int j = 0; j < np * np; j++)
		cov[j] *= s2;
#define SE(j) sqrt(cov[(j) * np + (j)])

	r->model = oscillating ? WHISKER_RD_OSCILLATING : WHISKER_RD_EXPONENTIAL;
	r->n_clipped = 0;
	for (size_t i = P.i0; clip && i < P.i1; i++)
		r->n_clipped += clip[i] != 0;
	r->i0 = P.i0; r->i1 = P.i1; r->n_used = P.nobs;
	r->t0 = P.t0; r->t1 = t[P.i1 - 1];
	r->rms = sqrt(2 * F / (double)P.nobs);
	{
		/* one pass, shifted by the fitted offset for accuracy */
		double y0 = oscillating ? p[PC] : p[EC], sum = 0, ss = 0;
		for (size_t i = P.i0; i < P.i1; i++)
			if (!(clip && clip[i])) {
				double e = y[i] - y0;
				sum += e;
				ss += e * e;
			}
		ss -= sum * sum / (double)P.nobs;
		r->r2 = ss > 0 ? 1 - 2 * F / ss : NAN;
	}
	r->J = o->J; r->u_J = isfinite(o->u_J) ? o->u_J : 0;
	double Kst = o->K, uK = isfinite(o->u_K) ? o->u_K : 0;
	r->fd = r->u_fd = r->wn = r->fn = r->u_fn = r->zeta = r->u_zeta = NAN;
	r->Q = r->u_Q = r->logdec = r->u_logdec = r->wd = r->u_wd = NAN;
	r->phase = r->u_phase = NAN;
	r->B = r->u_B = r->b1 = r->u_b1 = r->K_dyn = r->u_K_dyn = NAN;
	r->J_eff = r->u_J_eff = r->B_K = r->u_B_K = NAN;
	r->sigma_change = NAN;
	r->cycles = NAN;

	if (oscillating) {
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
		r->drift = P.drift ? p[PD] : 0;
		r->u_drift = P.drift ? SE(PD) : 0;
		double C[3] = { cov[PS * np + PS], cov[PS * np + PW], cov[PW * np + PW] };
		memcpy(r->cov_sw, C, sizeof C);
		double s = r->sigma, wd = r->wd, wn2 = s * s + wd * wd, wn = sqrt(wn2);
		/* MODEL.md eq 8 check (d): wn^2 = wd^2 + sigma^2, zeta = sigma/wn */
		r->fd = wd / (2 * M_PI); r->u_fd = r->u_wd / (2 * M_PI);
		r->wn = wn; r->fn = wn / (2 * M_PI);
		r->u_fn = sqrt(var2(s / wn, wd / wn, C)) / (2 * M_PI);
		r->zeta = s / wn;
		r->u_zeta = sqrt(var2(wd * wd / (wn2 * wn), -s * wd / (wn2 * wn), C));
		r->Q = wn / (2 * s);
		r->u_Q = r->u_zeta / (2 * r->zeta * r->zeta);
		/* log decrement between same-sign peaks: 2 pi sigma/wd */
		r->logdec = 2 * M_PI * s / wd;
		r->u_logdec = sqrt(var2(2 * M_PI / wd, -2 * M_PI * s / (wd * wd), C));
		if (isfinite(o->J)) {
			double J = o->J, uJ = r->u_J;
			r->B = 2 * J * s;
			r->u_B = sqrt(4 * s * s * uJ * uJ + 4 * J * J * C[0]);
			r->b1 = r->B - o->b2ell2;
			r->u_b1 = r->u_B;
			r->K_dyn = J * wn2;
			r->u_K_dyn = sqrt(var2(2 * J * s, 2 * J * wd, C) + wn2 * wn2 * uJ * uJ);
		}
		if (isfinite(Kst)) {
			double w4 = wn2 * wn2;
			r->J_eff = Kst / wn2;
			r->u_J_eff = sqrt(var2(-2 * Kst * s / w4, -2 * Kst * wd / w4, C) +
			                  uK * uK / w4);
			r->B_K = 2 * Kst * s / wn2;
			r->u_B_K = sqrt(var2(2 * Kst * (wd * wd - s * s) / w4,
			                     -4 * Kst * s * wd / w4, C) +
			                4 * s * s / w4 * uK * uK);
		}
		/* cycles and peaks above the noise (3 x residual rms) */
		double tsig = t[P.i1 - 1] - P.t0;
		if (A > 3 * r->rms)
			tsig = fmin(tsig, log(A / (3 * r->rms)) / s);
		else
			tsig = 0;
		r->cycles = tsig * r->fd;
		r->peaks = (int)floor(2 * r->cycles) + (tsig > 0);
		/* sigma drift along the record (nonlinear damping): demodulated
		 * envelope slopes of the first and second half of the cycles */
		double s_a, u_a, s_b, u_b, dw;
		double rest_c = p[PC], rest_d = P.drift ? p[PD] : 0;
		double nz = r->rms;
		rd_demod D;
		int na = 0, nbk = 0;
		if (demodulate(&P, wd, rest_c, rest_d, nz, &D) > 0) {
			na = demod_slopes(&D, 0, D.n / 2, &s_a, &u_a, &dw);
			nbk = demod_slopes(&D, D.n / 2, D.n, &s_b, &u_b, &dw);
		}
		demod_free(&D);
		if (na >= 3 && nbk >= 3) {
			r->sigma_change = (s_b - s_a) / s;
			if (fabs(r->sigma_change) > 0.2 && fabs(s_b - s_a) > 3 * hypot(u_a, u_b))
				whisker_warn(&r->warn, WHISKER_W10, 0,
				             "sigma changes by %.0f %% along the record (nonlinear damping?): do not trust the fit",
				             100 * r->sigma_change);
		}
	} else {
		r->amp = p[EA]; r->u_amp = SE(EA);
		r->sigma = p[ES]; r->u_sigma = SE(ES);
		r->offset = p[EC]; r->u_offset = SE(EC);
		r->drift = P.drift ? p[ED] : 0;
		r->u_drift = P.drift ? SE(ED) : 0;
		r->cov_sw[0] = cov[ES * np + ES];
		r->peaks = 0;
		r->cycles = 0;
		whisker_warn(&r->warn, WHISKER_W03, 1,
		             "the record does not oscillate: exponential decay fitted (sigma = %.4g 1/s); overdamped or unresolved, so fd, zeta, B and the log decrement are not determined",
		             r->sigma);
	}
	/* settling: eq 8 convention t_s = 8J/B = 4/sigma, and ln(1/eps)/sigma */
	r->ts = 4 / r->sigma;
	r->u_ts = 4 * r->u_sigma / (r->sigma * r->sigma);
	r->ts_eps = log(1 / (o->settle > 0 && o->settle < 1 ? o->settle : 0.02)) / r->sigma;
#undef SE

	/* warnings (MODEL.md section 7) */
	if (oscillating) {
		if (r->zeta >= M_SQRT1_2)
			whisker_warn(&r->warn, WHISKER_W03, 0,
			             "zeta = %.3g >= 1/sqrt 2: no resonance peak (f_r undefined); report fn and fd",
			             r->zeta);
		else if (r->zeta < 1e-3)
			whisker_warn(&r->warn, WHISKER_W03, 0,
			             "zeta = %.3g < 1e-3: settling time very long (%.3g s)",
			             r->zeta, r->ts);
	}
	{
		char buf[400];
		size_t k = 0;
		buf[0] = '\0';
#define ADDW(...) do { int q_ = snprintf(buf + k, sizeof buf - k, __VA_ARGS__); if (q_ > 0 && (size_t)q_ < sizeof buf - k) k += (size_t)q_; } while (0)
		if (r->r2 < 0.99)
			ADDW("%sR^2 = %.4f < 0.99", k ? "; " : "", r->r2);
		if (oscillating && r->peaks < 5)
			ADDW("%sonly %d ring-down peak%s above the noise (< 5)", k ? "; " : "",
			     r->peaks, r->peaks == 1 ? "" : "s");
		if (oscillating && r->fs < 20 * r->fd)
			ADDW("%ssampling %.4g Hz is below 20 fd = %.4g Hz", k ? "; " : "", r->fs, 20 * r->fd);
		if (k) {
			if (r->warn.mask & (1u << WHISKER_W10))
				ADDW("; %s", r->warn.text[WHISKER_W10]);
			whisker_warn(&r->warn, WHISKER_W10, 0, "%s: do not trust the fit", buf);
		}
#undef ADDW
	}
	if (isfinite(o->J) && (o->J_from_geometry || !o->medium_known))
		whisker_warn(&r->warn, WHISKER_W12, 0,
		             o->J_from_geometry ?
		             "J = %.4g kg m2 taken from the default geometry: B = 2 J sigma is only as good as J" :
		             "ring-down medium unknown: J = %.4g kg m2 may lack or wrongly include added mass",
		             o->J);
	free(clip);
	return WHISKER_OK;
}
