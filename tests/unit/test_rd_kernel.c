/* test_rd_kernel.c - the ring-down fit's evaluation pass: on uniform
 * grids the recurrence against the direct form (exp/cos/sin per sample)
 * and against a long-double evaluation written here, over records of
 * 1e3 .. 1e6 samples (slow decay, fd near a quarter of the sampling rate,
 * decay into underflow, exponential model, no drift, clipped samples,
 * every q-th sample); non-uniform records take the direct form.
 *
 * Tolerance 1e-12, relative to the natural scale of each quantity: F
 * itself; g_j against sqrt(2 F H_jj), the Cauchy-Schwarz bound of
 * |sum r dm_j|; H_jk against sqrt(H_jj H_kk).  The records come from the
 * seeded generator (tests/gen/synth.h) with power-of-two sampling rates,
 * so that t = k dt exactly and both forms see the same times. */
#include "whisker.h"
#include "tap.h"
#include "../gen/synth.h"
#include "rd_kernel.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

#define TOL 1e-12

/* The pass in long double, straight from the definitions (osc layout
 * [a, b, sigma, w, c, d]; exponential [A, sigma, c, d]). */
static long double ref_pass(const rd_span *S, const double *p, long double *g, long double *H)
{
	int np = S->np, ex = S->expo;
	long double a = p[0], b = ex ? 0 : p[1], sg = ex ? p[1] : p[2], w = ex ? 0 : p[3];
	long double c = ex ? p[2] : p[4], d = S->drift ? p[np - 1] : 0, F = 0;
	memset(g, 0, sizeof(long double) * (size_t)np);
	memset(H, 0, sizeof(long double) * (size_t)(np * np));
	for (size_t i = S->i0; i < S->i1; i += S->q) {
		if (S->clip && S->clip[i])
			continue;
		long double tau = (long double)S->t[i] - S->t0, e = expl(-sg * tau);
		long double u = e * cosl(w * tau), v = e * sinl(w * tau), m = a * u + b * v;
		long double r = S->y[i] - (m + c + d * tau), dm[6];
		int k = 0;
		dm[k++] = u;
		if (!ex)
			dm[k++] = v;
		dm[k++] = -tau * m;
		if (!ex)
			dm[k++] = tau * (b * u - a * v);
		dm[k++] = 1;
		if (S->drift)
			dm[k++] = tau;
		F += r * r;
		for (int j = 0; j < np; j++) {
			g[j] -= r * dm[j];
			for (int l = 0; l < np; l++)
				H[j * np + l] += dm[j] * dm[l];
		}
	}
	return F / 2;
}

/* Largest scaled difference of (F, g, H) between two passes; the scales
 * from the second. */
static void diffs(int np, double F1, const double *g1, const double *H1,
                  long double F2, const long double *g2, const long double *H2,
                  double *eF, double *eg, double *eH)
{
	*eF = fabsl(F1 - F2) / F2;
	*eg = *eH = 0;
	for (int j = 0; j < np; j++) {
		double sg = (double)sqrtl(2 * F2 * H2[j * np + j]);
		*eg = fmax(*eg, fabsl(g1[j] - g2[j]) / sg);
		for (int k = 0; k < np; k++) {
			double sh = (double)sqrtl(H2[j * np + j] * H2[k * np + k]);
			*eH = fmax(*eH, fabsl(H1[j * np + k] - H2[j * np + k]) / sh);
		}
	}
}

typedef struct {
	const char *what;
	size_t n;
	int log2fs;            /* fs = 2^log2fs Hz                     */
	double fn, zeta;
	int expo, drift;       /* model                                */
	size_t i0, q;          /* first sample, stride                 */
	int clip;              /* exclude every 97th sample            */
} kcase;

static void run_case(const kcase *K)
{
	double fs = ldexp(1, K->log2fs);
	synth_ringdown_p sp = { fs, K->n, 0, 0.01, K->fn, K->zeta, 0.002, 0.001, 30, 0, 0,
	                        (uint64_t)K->n + (uint64_t)K->log2fs };
	double *t = malloc(K->n * sizeof *t), *y = malloc(K->n * sizeof *y);
	unsigned char *cl = K->clip ? calloc(K->n, 1) : NULL;
	if (!t || !y || (K->clip && !cl)) {
		ok(0, "%s: out of memory", K->what);
		free(t); free(y); free(cl);
		return;
	}
	synth_ringdown(&sp, t, y);
	for (size_t i = 0; cl && i < K->n; i += 97)
		cl[i] = 1;

	rd_span S = { t, y, cl, K->i0, K->n, K->q, t[K->i0], 0, 0, K->expo, K->drift, 0 };
	S.np = (K->expo ? 3 : 5) + (K->drift != 0);
	S.uniform = whisker_rd_uniform_grid_(t, S.i0, S.i1, &S.dt);
	ok(S.uniform && S.dt == 1 / fs, "%s: uniform grid detected, dt = 2^-%d exactly",
	   K->what, K->log2fs);

	/* the truth, in the model's coordinates at t0 (A sin(wd (tau + t0))) */
	double sg = sp.zeta * 2 * M_PI * sp.fn, wd = 2 * M_PI * sp.fn * sqrt(1 - sp.zeta * sp.zeta);
	double t0 = S.t0, e0 = sp.A * exp(-sg * t0), p[2][6];
	double c0 = sp.offset + sp.drift * t0;
	if (K->expo) {
		double q0[6] = { e0, sg, c0, sp.drift, 0, 0 };
		memcpy(p[0], q0, sizeof q0);
	} else {
		double q0[6] = { e0 * sin(wd * t0), e0 * cos(wd * t0), sg, wd, c0, sp.drift };
		memcpy(p[0], q0, sizeof q0);
	}
	/* and a point away from the optimum: the gradient matters there */
	memcpy(p[1], p[0], sizeof p[0]);
	p[1][K->expo ? 1 : 2] *= 1.05;
	if (!K->expo)
		p[1][3] *= 1 + 2e-5;
	p[1][0] += 0.001;

	int ldbl = LDBL_MANT_DIG >= 64;
	for (int k = 0; k < 2; k++) {
		double g1[6], H1[36], g2[6], H2[36], eF, eg, eH;
		long double g2l[6], H2l[36], gr[6], Hr[36];
		double F1 = whisker_rd_pass_(&S, p[k], g1, H1);
		double F2 = whisker_rd_pass_direct_(&S, p[k], g2, H2);
		for (int j = 0; j < 36; j++) {
			H2l[j] = H2[j];
			if (j < 6)
				g2l[j] = g2[j];
		}
		diffs(S.np, F1, g1, H1, F2, g2l, H2l, &eF, &eg, &eH);
		ok(eF <= TOL && eg <= TOL && eH <= TOL,
		   "%s, %s: recurrence = direct form (F %.1e, g %.1e, J^T J %.1e <= %g)",
		   K->what, k ? "off the optimum" : "at the truth", eF, eg, eH, TOL);
		if (!ldbl) {
			ok(1, "# SKIP long double has only %d bits", LDBL_MANT_DIG);
			continue;
		}
		long double Fr = ref_pass(&S, p[k], gr, Hr);
		diffs(S.np, F1, g1, H1, Fr, gr, Hr, &eF, &eg, &eH);
		ok(eF <= TOL && eg <= TOL && eH <= TOL,
		   "%s, %s: recurrence = long-double evaluation (F %.1e, g %.1e, J^T J %.1e)",
		   K->what, k ? "off the optimum" : "at the truth", eF, eg, eH);
	}
	free(t);
	free(y);
	free(cl);
}

int main(void)
{
	static const kcase cases[] = {
		{ "1e3 samples, EF10 at 1 kHz", 1000, 10, 64.82, 0.06222, 0, 1, 0, 1, 0 },
		{ "1e4 samples, fd near fs/4", 10000, 14, 0.24 * 16384, 1e-3, 0, 1, 0, 1, 0 },
		{ "1e5 samples, slow decay (zeta 1e-4)", 100000, 17, 20, 1e-4, 0, 1, 0, 1, 0 },
		{ "1e6 samples, fd near fs/4, zeta 1e-5", 1000000, 20, 0.24 * 1048576, 1e-5, 0, 1, 0, 1, 0 },
		{ "1e6 samples, EF10, from sample 12345", 1000000, 20, 64.82, 0.06222, 0, 1, 12345, 1, 0 },
		{ "1e6 samples, decay into underflow", 1000000, 20, 200, 0.9, 0, 1, 0, 1, 0 },
		{ "1e5 samples, clipped, every 3rd", 100000, 16, 64.82, 0.06222, 0, 1, 777, 3, 1 },
		{ "1e4 samples, no drift, every 7th", 10000, 13, 300, 0.02, 0, 0, 100, 7, 0 },
		{ "1e5 samples, exponential model", 100000, 16, 3, 0.9, 1, 1, 0, 1, 0 },
		{ "1e4 samples, exponential, no drift, clipped", 10000, 12, 5, 0.9, 1, 0, 5, 1, 1 },
	};
	for (size_t k = 0; k < sizeof cases / sizeof *cases; k++)
		run_case(&cases[k]);

	/* uniform-grid detection: RD_UNIFORM_TOL of a step */
	{
		size_t n = 5000;
		double *t = malloc(n * sizeof *t), dt;
		for (size_t i = 0; i < n; i++)
			t[i] = 0.125 + (double)i / 4096;
		ok(whisker_rd_uniform_grid_(t, 0, n, &dt) && dt == 1.0 / 4096,
		   "exact grid: uniform, dt = 1/4096");
		t[2500] += 0.5 * RD_UNIFORM_TOL / 4096;
		ok(whisker_rd_uniform_grid_(t, 0, n, &dt), "one sample off by half the tolerance: uniform");
		t[2500] += 2 * RD_UNIFORM_TOL / 4096;
		ok(!whisker_rd_uniform_grid_(t, 0, n, &dt), "one sample off by 2.5 x the tolerance: not uniform");
		ok(whisker_rd_uniform_grid_(t, 2501, n, &dt), "the stretch after it: uniform");
		free(t);
	}
	/* a window uniform with the margin: every stretch of it uniform
	 * (the fit then takes that without looking).  Grids jittered by
	 * uniform noise of 0.05 .. 2 x tol/8 steps, with offsets up to 1e3 s,
	 * and every stretch [a, b) of a seeded sample of 2000 checked */
	{
		size_t n = 3000;
		double *t = malloc(n * sizeof *t), dt;
		synth_rng g;
		synth_seed(&g, 77);
		int margins = 0, refused = 0, bad = 0, off_ok = 1;
		const double jit[] = { 0.05, 0.5, 0.9, 1.5, 2 }, t0s[] = { 0, 0.125, 37.5, 1000 };
		for (size_t a = 0; a < sizeof jit / sizeof *jit; a++)
			for (size_t b = 0; b < sizeof t0s / sizeof *t0s; b++) {
				double h = 1.0 / 20000;
				for (size_t i = 0; i < n; i++)
					t[i] = t0s[b] + (double)i * h +
					       (2 * synth_uniform(&g) - 1) * jit[a] * RD_UNIFORM_TOL / 8 * h;
				if (!whisker_rd_uniform_margin_(t, 0, n)) {
					refused++;
					continue;
				}
				margins++;
				for (int k = 0; k < 2000; k++) {
					size_t i0 = (size_t)(synth_uniform(&g) * (double)(n - 2));
					size_t i1 = i0 + 2 + (size_t)(synth_uniform(&g) * (double)(n - i0 - 2));
					bad += !whisker_rd_uniform_grid_(t, i0, i1, &dt);
				}
			}
		/* an exact grid far from t = 0: the rounding of t0 + k dt (4 eps
		 * 1e9 s against tol/8 of a 50 us step) leaves no margin */
		for (size_t i = 0; i < n; i++)
			t[i] = 1e9 + (double)i / 20000;
		off_ok = !whisker_rd_uniform_margin_(t, 0, n);
		ok(margins >= 8 && refused >= 4 && bad == 0,
		   "uniform with the margin (%d grids, %d refused): every stretch uniform (%d not)",
		   margins, refused, bad);
		ok(off_ok, "t ~ 1e9 s at 20 kHz: the rounding of t0 + k dt leaves no margin");
		free(t);
	}
	/* a jittered record takes the direct form, bit for bit */
	{
		synth_ringdown_p sp = { 5000, 5000, 0, 0.01, 64.82, 0.06222, 0.002, 0.001, 30, 0, 0.5, 3 };
		double *t = malloc(sp.n * sizeof *t), *y = malloc(sp.n * sizeof *y);
		synth_ringdown(&sp, t, y);
		rd_span S = { t, y, NULL, 1, sp.n, 1, t[1], 0, 0, 0, 1, 6 };
		S.uniform = whisker_rd_uniform_grid_(t, S.i0, S.i1, &S.dt);
		ok(!S.uniform, "jittered timestamps: not uniform");
		double p[6] = { 0.001, 0.01, 25, 406, 0.002, 0.001 }, g1[6], H1[36], g2[6], H2[36];
		double F1 = whisker_rd_pass_(&S, p, g1, H1), F2 = whisker_rd_pass_direct_(&S, p, g2, H2);
		ok(F1 == F2 && !memcmp(g1, g2, sizeof g1) && !memcmp(H1, H2, sizeof H1),
		   "jittered timestamps: the pass is the direct form");
		/* growth beyond e^600 over the span: refused by both forms */
		double pg[6] = { 0.001, 0.01, -700, 406, 0.002, 0.001 };
		S.uniform = 1;
		S.dt = 1.0 / 5000;
		ok(whisker_rd_pass_(&S, pg, g1, NULL) == HUGE_VAL &&
		   whisker_rd_pass_direct_(&S, pg, g1, NULL) == HUGE_VAL,
		   "growth e^(700 x 1 s): HUGE_VAL from both forms");
		/* a decay by e^-1000 per sample: only the first sample sees the
		 * oscillation, in both forms */
		double ps[6] = { 0.001, 0.01, 1000 * 5000, 406, 0.002, 0.001 };
		for (size_t i = 0; i < sp.n; i++)
			t[i] = (double)i / 4096;
		S.t0 = t[1];
		S.uniform = whisker_rd_uniform_grid_(t, S.i0, S.i1, &S.dt);
		ps[2] = 1000 / S.dt;
		F1 = whisker_rd_pass_(&S, ps, g1, H1);
		F2 = whisker_rd_pass_direct_(&S, ps, g2, H2);
		ok(S.uniform && fabs(F1 - F2) <= TOL * F2 && fabs(g1[0] - g2[0]) <= TOL * fabs(g2[0]) &&
		   H1[0] == 1 && H2[0] == 1,
		   "decay e^-1000 per sample: the first sample alone oscillates (F %.3g, %.3g; J^T J_aa %g, %g)",
		   F1, F2, H1[0], H2[0]);
		free(t);
		free(y);
	}
	return tap_done();
}
