/* rd_kernel.c - one evaluation pass of the ring-down model (whisker-fit(1),
 * Numerics):
 *
 *   m(tau) = a u + b v + c + d tau,   u + i v = z = e^((-sigma + i w) tau),
 *
 * the exponential model m = A u + c + d tau (w = 0, v = 0).  One pass
 * gives F = 1/2 sum r^2 (r = y - m), its gradient and J^T J from the
 * Jacobian row [u, v, -tau (a u + b v), tau (b u - a v), 1, tau].
 *
 * On a uniform grid tau_k = k h and z_(k+8) = z_k e^(8 (-sigma + i w) h):
 * no exp, cos or sin per sample.  Eight interleaved lanes each step by
 * that factor (one complex multiply per sample, two samples per SIMD
 * operation; the lanes are independent, so the multiplies overlap).  The
 * lanes start every RD_CHUNK samples from z at the block's anchor times
 * exact powers of e^((-sigma + i w) h), and the anchor is computed anew
 * every RD_ANCHOR samples with its phase carried to twice the precision:
 * a lane runs 32 steps, and the rounding neither accumulates along the
 * record nor grows with the phase (a few 1e-14 of each sum's scale in the
 * tests).  J^T J comes from weighted sums of u u, u v, v v, u, v, 1 times
 * 1, tau, tau^2, which do not depend on a and b.  Sums are kept per lane
 * and per block and added in a fixed order, so the result does not depend
 * on the compiler or the instruction set.  Non-uniform times take the
 * direct form (exp, cos and sin per sample). */
#include "rd_kernel.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* Is every t[i], i0 <= i < i1, within tol of t[i0] + (i - i0) h?  In
 * chunks, branch-free inside; kd = i - i0 exactly. */
static int grid_within(const double *t, size_t i0, size_t i1, double h, double tol)
{
	double kd = 0, t0 = t[i0];
	for (size_t c0 = i0; c0 < i1; c0 += 1024) {
		size_t c1 = c0 + 1024 < i1 ? c0 + 1024 : i1;
		int bad = 0;
		for (size_t i = c0; i < c1; i++, kd++)
			bad |= fabs(t[i] - (t0 + kd * h)) > tol;
		if (bad)
			return 0;
	}
	return 1;
}

int whisker_rd_uniform_grid_(const double *t, size_t i0, size_t i1, double *dt)
{
	double h = i1 - i0 > 1 ? whisker_rd_grid_step_(t, i0, i1) : 0;

	*dt = h;
	return grid_within(t, i0, i1, h, RD_UNIFORM_TOL * h);
}

int whisker_rd_uniform_margin_(const double *t, size_t i0, size_t i1)
{
	if (i1 - i0 < 2)
		return 0;
	double h = whisker_rd_grid_step_(t, i0, i1), tol = RD_UNIFORM_TOL / 8 * h;
	/* the check's own rounding: t0 + k dt to a few ulps of the largest |t| */
	if (!(4 * DBL_EPSILON * fmax(fabs(t[i0]), fabs(t[i1 - 1])) <= tol))
		return 0;
	return grid_within(t, i0, i1, h, tol);
}

/* ------------------------------------------------------------------ */
/* Gradient and J^T J from the sums                                    */
/* ------------------------------------------------------------------ */

/* The sums of one pass: sum of r^2, r u, r v, r tau u, r tau v, r, r tau. */
enum { S_F, S_U, S_V, S_TU, S_TV, S_R, S_RT, S_N };

/* H: lower triangle of the 6 x 6 J^T J of [u, v, ds, dw, 1, tau],
 * row-major (entry (j, k), k <= j, at j (j + 1) / 2 + k). */
#define RD_NH 21

static void finish(const rd_span *S, const double *p, const double *s,
                   const double *h6, double *g, double *H)
{
	const int np = S->np;
	double a = S->expo ? p[EA] : p[PA], b = S->expo ? 0 : p[PB];

	if (g) {
		if (!S->expo) {
			g[PA] = -s[S_U]; g[PB] = -s[S_V];
			g[PS] = a * s[S_TU] + b * s[S_TV];
			g[PW] = a * s[S_TV] - b * s[S_TU];
			g[PC] = -s[S_R];
		} else {
			g[EA] = -s[S_U]; g[ES] = a * s[S_TU]; g[EC] = -s[S_R];
		}
		if (S->drift)
			g[np - 1] = -s[S_RT];
	}
	if (H) {
		/* columns of the 6 x 6 matrix that the model's parameters use */
		static const int osc[6] = { 0, 1, 2, 3, 4, 5 }, ex[4] = { 0, 2, 4, 5 };
		int col[6];
		for (int j = 0; j < np; j++)
			col[j] = S->expo ? ex[j] : osc[j];
		if (S->drift)
			col[np - 1] = 5;
		for (int j = 0; j < np; j++)
			for (int k = 0; k <= j; k++) {
				int x = col[j], y = col[k];
				double v = x >= y ? h6[x * (x + 1) / 2 + y] : h6[y * (y + 1) / 2 + x];
				H[j * np + k] = H[k * np + j] = v;
			}
	}
}

/* ------------------------------------------------------------------ */
/* Direct form                                                          */
/* ------------------------------------------------------------------ */

double whisker_rd_pass_direct_(const rd_span *S, const double *p, double *g, double *H)
{
	const int osc = !S->expo;
	const double a = osc ? p[PA] : p[EA], b = osc ? p[PB] : 0;
	const double sg = osc ? p[PS] : p[ES], w = osc ? p[PW] : 0;
	const double c = osc ? p[PC] : p[EC];
	const double d = S->drift ? p[S->np - 1] : 0;
	double s[S_N] = { 0 }, h6[RD_NH] = { 0 };

	/* growth (sigma < 0) over the span must stay finite */
	if (-sg * (S->t[S->i1 - 1] - S->t0) > RD_UNDERFLOW)
		return HUGE_VAL;
	/* partial sums per block of RD_ANCHOR samples bound the rounding of
	 * long records */
	for (size_t k0 = S->i0; k0 < S->i1;) {
		size_t k1 = (S->i1 - k0 + S->q - 1) / S->q > RD_ANCHOR ? k0 + RD_ANCHOR * S->q : S->i1;
		double bs[S_N] = { 0 }, bh[RD_NH] = { 0 };
		for (size_t i = k0; i < k1; i += S->q) {
			if (S->clip && S->clip[i])
				continue;
			double tau = S->t[i] - S->t0, u, v;
			double st = sg * tau;
			if (st > RD_UNDERFLOW) {
				u = v = 0;
			} else {
				double e = exp(-st);
				u = osc ? e * cos(w * tau) : e;
				v = osc ? e * sin(w * tau) : 0;
			}
			double osv = a * u + b * v;
			double r = S->y[i] - (osv + c + d * tau);
			bs[S_F] += r * r;
			bs[S_U] += r * u; bs[S_V] += r * v; bs[S_TU] += r * tau * u;
			bs[S_TV] += r * tau * v; bs[S_R] += r; bs[S_RT] += r * tau;
			if (H) {
				double dm[6] = { u, v, -tau * osv, tau * (b * u - a * v), 1, tau };
				for (int j = 0, x = 0; j < 6; j++)
					for (int k = 0; k <= j; k++)
						bh[x++] += dm[j] * dm[k];
			}
		}
		for (int j = 0; j < S_N; j++)
			s[j] += bs[j];
		for (int j = 0; H && j < RD_NH; j++)
			h6[j] += bh[j];
		k0 = k1;
	}
	finish(S, p, s, h6, g, H);
	return isfinite(s[S_F]) ? 0.5 * s[S_F] : HUGE_VAL;
}

/* ------------------------------------------------------------------ */
/* Recurrence on a uniform grid                                         */
/* ------------------------------------------------------------------ */

#if defined(__GNUC__)
#define RD_HAVE_REC 1

/* Two samples side by side (GCC and clang vector extension; elementwise
 * IEEE arithmetic, so the result is the same with any instruction set). */
typedef double rd_v2 __attribute__((vector_size(16)));

#define RD_CHUNK 256  /* samples per buffer fill                         */
#define RD_LANES 8    /* recurrence lanes: z_(k+8) = z_k e^(8 (-sigma + i w) h) */
_Static_assert(RD_ANCHOR % RD_CHUNK == 0 && RD_CHUNK % RD_LANES == 0,
               "blocks hold whole chunks, chunks whole lane rounds");

/* J^T J from weighted basis sums: with ds = -tau (a u + b v) and
 * dw = tau (b u - a v) every entry is a combination of the sums of
 * u u, u v, v v, u, v times 1, tau, tau^2 (those of 1, tau, tau^2 too),
 * which do not depend on a and b. */
enum { B_UU, B_UV, B_VV, B_TUU, B_TUV, B_TVV, B_TTUU, B_TTUV, B_TTVV,
       B_U, B_V, B_TU, B_TV, B_TTU, B_TTV, B_1, B_T, B_TT, B_N };

static void basis_to_h6(double a, double b, const double *B, double *h6)
{
	double ab = a * b;
	h6[0] = B[B_UU];
	h6[1] = B[B_UV];
	h6[2] = B[B_VV];
	h6[3] = -(a * B[B_TUU] + b * B[B_TUV]);
	h6[4] = -(a * B[B_TUV] + b * B[B_TVV]);
	h6[5] = (a * a * B[B_TTUU] + b * b * B[B_TTVV]) + 2 * ab * B[B_TTUV];
	h6[6] = b * B[B_TUU] - a * B[B_TUV];
	h6[7] = b * B[B_TUV] - a * B[B_TVV];
	h6[8] = -(ab * (B[B_TTUU] - B[B_TTVV]) + (b * b - a * a) * B[B_TTUV]);
	h6[9] = (b * b * B[B_TTUU] + a * a * B[B_TTVV]) - 2 * ab * B[B_TTUV];
	h6[10] = B[B_U];
	h6[11] = B[B_V];
	h6[12] = -(a * B[B_TU] + b * B[B_TV]);
	h6[13] = b * B[B_TU] - a * B[B_TV];
	h6[14] = B[B_1];
	h6[15] = B[B_TU];
	h6[16] = B[B_TV];
	h6[17] = -(a * B[B_TTU] + b * B[B_TTV]);
	h6[18] = b * B[B_TTU] - a * B[B_TTV];
	h6[19] = B[B_T];
	h6[20] = B[B_TT];
}

typedef struct {
	const double *y;           /* sample k at y[k * q]                */
	const unsigned char *clip; /* likewise (NULL: none)               */
	size_t q;
	double h;                  /* tau_k = k h                        */
	double a, b, sg, w, c, d;
	double pr[RD_LANES], pi[RD_LANES]; /* e^(l (-sigma + i w) h)      */
	double cr[RD_ANCHOR / RD_CHUNK], ci[RD_ANCHOR / RD_CHUNK]; /* e^(j RD_CHUNK (..) h) */
	double qr, qi;             /* e^(RD_LANES (-sigma + i w) h)       */
} rd_rec;

/* e^((-sigma + i w) k h), the products k h, w k h and sigma k h carried
 * to twice the precision (fma): the anchors are shared by whole blocks
 * of samples, so their rounding must not grow with the phase. */
static void cexp_kh(double sg, double w, double k, double h, double *re, double *im)
{
	double x = k * h, xl = fma(k, h, -x);
	double ph = w * x, pl = fma(w, x, -ph) + w * xl;
	double ea = -sg * x, el = fma(-sg, x, -ea) - sg * xl;
	double e = exp(ea) * (1 + el), c = cos(ph), sn = sin(ph);
	*re = e * (c - sn * pl);
	*im = e * (sn + c * pl);
}

/* One chunk's buffers: basis u + i v, tau, y and weight (0: excluded or
 * past the end), two samples per element. */
typedef struct {
	rd_v2 u[RD_CHUNK / 2], v[RD_CHUNK / 2];
	rd_v2 y[RD_CHUNK / 2], w[RD_CHUNK / 2];
	int ones;                  /* w holds RD_CHUNK ones               */
} rd_buf;

static inline rd_v2 load2(const double *x)
{
	rd_v2 v;
	memcpy(&v, x, sizeof v);
	return v;
}

/* Samples k0 <= k < k1 (at most RD_ANCHOR), the lanes anchored at k0
 * (zero: past the underflow, u = v = 0); adds the sums to s (and the
 * basis sums to B when B is not NULL). */
static void rec_block(const rd_rec *R, size_t k0, size_t k1, int zero,
                      double *s, double *B, rd_buf *bf)
{
	const rd_v2 A = { R->a, R->a }, Bc = { R->b, R->b }, C = { R->c, R->c };
	const rd_v2 D = { R->d, R->d }, Hs = { R->h, R->h };
	const rd_v2 QR = { R->qr, R->qr }, QI = { R->qi, R->qi };
	const rd_v2 two = { 2, 2 }, kd0 = { (double)k0, (double)k0 + 1 };
	rd_v2 zr[RD_LANES / 2], zi[RD_LANES / 2], kd;
	rd_v2 sF = { 0, 0 }, sU = sF, sV = sF, sTU = sF, sTV = sF, sR = sF, sRT = sF;
	rd_v2 b0[B_N];

	for (int j = 0; j < B_N; j++)
		b0[j] = sF;
	/* the anchor z_k0, directly */
	double ar = 0, ai = 0;
	if (!zero)
		cexp_kh(R->sg, R->w, (double)k0, R->h, &ar, &ai);
	for (size_t c0 = k0; c0 < k1; c0 += RD_CHUNK) {
		size_t n = k1 - c0 < RD_CHUNK ? k1 - c0 : RD_CHUNK;
		size_t nl = (n + RD_LANES - 1) / RD_LANES * RD_LANES; /* lanes filled */
		double *yb = (double *)bf->y, *wb = (double *)bf->w;
		const double *y = R->y + c0 * R->q;
		const unsigned char *cl = R->clip ? R->clip + c0 * R->q : NULL;

		/* the lanes at the chunk's start, z_(c0 + l) = z_k0 e^((c0 - k0 + l)
		 * (-sigma + i w) h) from the exact powers: a lane then runs for
		 * RD_CHUNK / RD_LANES steps only */
		if (zero) {
			for (int l = 0; l < RD_LANES / 2; l++)
				zr[l] = zi[l] = (rd_v2){ 0, 0 };
		} else {
			size_t jc = (c0 - k0) / RD_CHUNK;
			double cr = ar * R->cr[jc] - ai * R->ci[jc], ci = ar * R->ci[jc] + ai * R->cr[jc];
			for (int l = 0; l < RD_LANES; l += 2) {
				zr[l / 2] = (rd_v2){ cr * R->pr[l] - ci * R->pi[l], cr * R->pr[l + 1] - ci * R->pi[l + 1] };
				zi[l / 2] = (rd_v2){ cr * R->pi[l] + ci * R->pr[l], cr * R->pi[l + 1] + ci * R->pr[l + 1] };
			}
		}

		/* the basis by the recurrence (four lane pairs) */
		for (size_t j = 0; j < nl / 2; j += RD_LANES / 2) {
#define RD_STEP(l) do { \
				rd_v2 ur = zr[l], ui = zi[l]; \
				bf->u[j + l] = ur; \
				bf->v[j + l] = ui; \
				zr[l] = ur * QR - ui * QI; \
				zi[l] = ur * QI + ui * QR; \
			} while (0)
			RD_STEP(0); RD_STEP(1); RD_STEP(2); RD_STEP(3);
#undef RD_STEP
		}
		/* the samples (in place when contiguous) and their weights */
		const double *ys = yb;
		if (R->q == 1 && n == nl)
			ys = y;
		else if (R->q == 1)
			memcpy(yb, y, n * sizeof *yb);
		else
			for (size_t j = 0; j < n; j++)
				yb[j] = y[j * R->q];
		if (cl) {
			for (size_t j = 0; j < n; j++)
				wb[j] = cl[j * R->q] ? 0 : 1;
			bf->ones = 0;
		} else if (!bf->ones) {
			for (size_t j = 0; j < RD_CHUNK; j++)
				wb[j] = 1;
			bf->ones = 1;
		}
		if (n < nl) {
			for (size_t j = n; j < nl; j++)
				yb[j] = wb[j] = 0;
			bf->ones = 0;
		}

		/* residuals: F and the gradient's sums; tau = k h */
		const rd_v2 kc = kd0 + (rd_v2){ (double)(c0 - k0), (double)(c0 - k0) };
		kd = kc;
		for (size_t j = 0; j < (n + 1) / 2; j++) {
			rd_v2 u = bf->u[j], v = bf->v[j], t = kd * Hs;
			kd += two;
			rd_v2 osv = A * u + Bc * v;
			rd_v2 r = bf->w[j] * (load2(ys + 2 * j) - (osv + C + D * t));
			rd_v2 ru = r * u, rv = r * v;
			sF += r * r;
			sU += ru;
			sV += rv;
			sTU += t * ru;
			sTV += t * rv;
			sR += r;
			sRT += r * t;
		}
		if (!B)
			continue;
		/* J^T J: the basis sums, in two loops of nine */
		kd = kc;
		for (size_t j = 0; j < (n + 1) / 2; j++) {
			rd_v2 u = bf->u[j], v = bf->v[j], t = kd * Hs, wt = bf->w[j];
			kd += two;
			rd_v2 wu = wt * u, wv = wt * v, tt = t * t;
			rd_v2 uu = wu * u, uv = wu * v, vv = wv * v;
			b0[B_UU] += uu; b0[B_UV] += uv; b0[B_VV] += vv;
			b0[B_TUU] += t * uu; b0[B_TUV] += t * uv; b0[B_TVV] += t * vv;
			b0[B_TTUU] += tt * uu; b0[B_TTUV] += tt * uv; b0[B_TTVV] += tt * vv;
		}
		kd = kc;
		for (size_t j = 0; j < (n + 1) / 2; j++) {
			rd_v2 u = bf->u[j], v = bf->v[j], t = kd * Hs, wt = bf->w[j];
			kd += two;
			rd_v2 wu = wt * u, wv = wt * v, tt = t * t, wtt = wt * t;
			b0[B_U] += wu; b0[B_V] += wv;
			b0[B_TU] += t * wu; b0[B_TV] += t * wv;
			b0[B_TTU] += tt * wu; b0[B_TTV] += tt * wv;
			b0[B_1] += wt; b0[B_T] += wtt; b0[B_TT] += wtt * t;
		}
	}
	s[S_F] += sF[0] + sF[1];
	s[S_U] += sU[0] + sU[1];
	s[S_V] += sV[0] + sV[1];
	s[S_TU] += sTU[0] + sTU[1];
	s[S_TV] += sTV[0] + sTV[1];
	s[S_R] += sR[0] + sR[1];
	s[S_RT] += sRT[0] + sRT[1];
	if (B)
		for (int j = 0; j < B_N; j++)
			B[j] += b0[j][0] + b0[j][1];
}
#endif

double whisker_rd_pass_(const rd_span *S, const double *p, double *g, double *H)
{
#ifdef RD_HAVE_REC
	if (!S->uniform)
		return whisker_rd_pass_direct_(S, p, g, H);

	const int osc = !S->expo;
	rd_rec R;
	rd_buf bf;
	bf.ones = 0;
	double s[S_N] = { 0 }, Bs[B_N] = { 0 }, h6[RD_NH];

	R.a = osc ? p[PA] : p[EA];
	R.b = osc ? p[PB] : 0;
	R.sg = osc ? p[PS] : p[ES];
	R.w = osc ? p[PW] : 0;
	R.c = osc ? p[PC] : p[EC];
	R.d = S->drift ? p[S->np - 1] : 0;
	R.q = S->q;
	R.h = S->dt * (double)S->q;
	R.y = S->y + S->i0;
	R.clip = S->clip ? S->clip + S->i0 : NULL;
	/* growth (sigma < 0) over the span must stay finite */
	if (-R.sg * (S->t[S->i1 - 1] - S->t0) > RD_UNDERFLOW)
		return HUGE_VAL;
	for (int l = 0; l < RD_LANES; l++)
		cexp_kh(R.sg, R.w, l, R.h, &R.pr[l], &R.pi[l]);
	cexp_kh(R.sg, R.w, RD_LANES, R.h, &R.qr, &R.qi);
	for (int j = 0; j < RD_ANCHOR / RD_CHUNK; j++)
		cexp_kh(R.sg, R.w, (double)j * RD_CHUNK, R.h, &R.cr[j], &R.ci[j]);
	size_t K = (S->i1 - S->i0 + S->q - 1) / S->q;
	/* samples k < kzero have sigma k h <= RD_UNDERFLOW (as the direct form) */
	size_t kzero = R.sg > 0 ? (size_t)fmin(floor(RD_UNDERFLOW / (R.sg * R.h)) + 1, 1e18) : (size_t)-1;
	for (size_t k0 = 0; k0 < K;) {
		size_t k1 = k0 + RD_ANCHOR < K ? k0 + RD_ANCHOR : K;
		if (k0 < kzero && k1 > kzero)
			k1 = kzero;
		rec_block(&R, k0, k1, k0 >= kzero, s, H ? Bs : NULL, &bf);
		k0 = k1;
	}
	if (H)
		basis_to_h6(R.a, R.b, Bs, h6);
	finish(S, p, s, h6, g, H);
	return isfinite(s[S_F]) ? 0.5 * s[S_F] : HUGE_VAL;
#else
	return whisker_rd_pass_direct_(S, p, g, H);
#endif
}
