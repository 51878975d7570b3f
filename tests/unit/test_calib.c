/* test_calib.c - the calibration library (whisker(7) eq 2, 12, 21 and
 * CALIBRATION) against closed forms, the model's reference values and
 * seeded synthetic logs with known truth (tests/gen/synth_calib.h, which
 * does not use libwhisker).  Tolerances are stated with each check; the
 * interval coverage over 200 realisations must lie in 93-97 %. */
#include "whisker.h"
#include "tap.h"
#include "../gen/synth_calib.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define ELL 0.018
#define NREAL 200

static int has(const whisker_warnings *w, int code) { return (w->mask >> code) & 1; }

/* independent least squares (test side) for the linearity reference */
static void ols_ref(const double *x, const double *y, size_t n, double *m, double *c)
{
	double sx = 0, sy = 0, sxx = 0, sxy = 0;
	for (size_t i = 0; i < n; i++) {
		sx += x[i]; sy += y[i]; sxx += x[i] * x[i]; sxy += x[i] * y[i];
	}
	double d = (double)n * sxx - sx * sx;
	*m = ((double)n * sxy - sx * sy) / d;
	*c = (sy - *m * sx) / (double)n;
}

static void test_t_quantile(void)
{
	/* two-sided 95 % (and one 99 %) t factors from standard tables */
	is_rel(whisker_t_quantile(0.95, 1), 12.706204736174707, 1e-10, "t(0.95, 1)");
	is_rel(whisker_t_quantile(0.95, 2), 4.302652729749464, 1e-10, "t(0.95, 2)");
	is_rel(whisker_t_quantile(0.95, 10), 2.2281388519862744, 1e-10, "t(0.95, 10)");
	is_rel(whisker_t_quantile(0.95, 30), 2.0422724563012373, 1e-10, "t(0.95, 30)");
	is_rel(whisker_t_quantile(0.99, 5), 4.032142983557536, 1e-10, "t(0.99, 5)");
	is_rel(whisker_t_quantile(0.95, INFINITY), 1.959963984540054, 1e-10, "normal 97.5 % quantile");
	ok(isnan(whisker_t_quantile(1.5, 3)) && isnan(whisker_t_quantile(0.9, 0)), "bad arguments give NAN");
}

static void test_bench(void)
{
	enum { MAXR = 2000 };
	static double th[MAXR], v[MAXR];
	static int ph[MAXR];
	static long sw[MAXR];
	whisker_bench_opts o;
	whisker_bench_fit b;
	whisker_error e;

	whisker_bench_defaults(&o);
	o.ell = ELL;
	/* coverage of the 95 % intervals of C and v0 */
	{
		int inC = 0, inV = 0, fails = 0;
		for (int s = 1; s <= NREAL; s++) {
			synth_bench_p p = { 25, ELL, 0.1, 0, 0, 0.27, 10, 3, 1e-4, (uint64_t)(1000 + s) };
			size_t n = synth_bench(&p, th, v, ph, sw);
			if (whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e)) {
				fails++;
				continue;
			}
			inC += fabs(b.C - p.C) <= b.k95 * b.u_C;
			inV += fabs(b.v0 - p.v0) <= b.k95 * b.u_v0;
		}
		ok(fails == 0, "bench fits run on %d logs", NREAL);
		ok(inC >= 186 && inC <= 194, "bench C: 95 %% interval covers the truth in %.1f %% of %d logs (93-97)", 100.0 * inC / NREAL, NREAL);
		ok(inV >= 186 && inV <= 194, "bench v0: 95 %% interval covers the truth in %.1f %% of %d logs (93-97)", 100.0 * inV / NREAL, NREAL);
	}
	/* one clean log: recovery inside its interval, branches, sweeps */
	{
		synth_bench_p p = { 25, ELL, 0.1, 0, 0, 0.27, 10, 3, 1e-4, 7 };
		size_t n = synth_bench(&p, th, v, ph, sw);
		ok(whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e) == WHISKER_OK, "bench fit runs");
		ok(fabs(b.C - 25) <= b.k95 * b.u_C, "C = %.6g +- %.3g (k95 %.3f) contains 25 V/m", b.C, b.u_C, b.k95);
		ok(b.nsweeps == 3 && b.n_load == 30 && b.n_unload == 27,
		   "3 sweeps and the branches found from the angle sequence (%zu, %zu load, %zu unload)", b.nsweeps, b.n_load, b.n_unload);
		is_abs(b.angle_min, 0, 0, "angle range from 0");
		is_abs(b.angle_max, 0.27, 1e-15, "angle range to 0.27 rad");
		is_rel(b.fso, fabs(b.slope) * 0.27, 1e-15, "full-scale output = |slope| x span");
		is_rel(b.u_C, b.u_slope / ELL, 1e-15, "u_C = u_slope/l");
		ok(b.r2 > 0.9999 && !has(&b.warn, WHISKER_W10), "R^2 = %.7f, no W10", b.r2);
		whisker_bench_fit b2;
		whisker_fit_bench(th, v, ph, sw, n, &o, &b2, &e);
		ok(b2.C == b.C && b2.nsweeps == 3 && b2.n_load == b.n_load, "given phase and sweep columns: the same fit");
		ok(isfinite(b.C_sweep_sd) && b.C_sweep_sd < 5 * b.u_C * sqrt(3.0), "sweep-to-sweep SD of C %.3g V/m consistent with noise", b.C_sweep_sd);
	}
	/* linearity: the largest deviation from the least-squares line, % FSO,
	 * against an independent least-squares fit of the noise-free log */
	{
		synth_bench_p p = { 25, ELL, 0.1, 0.05, 0, 0.27, 11, 2, 0, 3 };
		size_t n = synth_bench(&p, th, v, ph, sw);
		double m, c, rmax = 0;
		ols_ref(th, v, n, &m, &c);
		for (size_t i = 0; i < n; i++)
			rmax = fmax(rmax, fabs(v[i] - c - m * th[i]));
		whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e);
		is_rel(b.lin_pct, 100 * rmax / (m * 0.27), 1e-9, "linearity % FSO (quadratic term)");
		is_rel(b.lin_pct, 100 * (0.05 * 0.27 * 0.27 / 6) / (m * 0.27), 0.15, "near the continuous value quad theta_max^2/6 / FSO");
	}
	/* hysteresis: unloading excess hyst sin(pi theta/theta_max), peak at
	 * theta_max/2 (a grid point with 11 points per branch) */
	{
		synth_bench_p p = { 25, ELL, 0.1, 0, 0.002, 0.27, 11, 2, 0, 3 };
		size_t n = synth_bench(&p, th, v, ph, sw);
		whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e);
		is_rel(b.hyst_pct, 100 * 0.002 / b.fso, 1e-9, "hysteresis % FSO (loop peak 2 mV)");
		is_abs(b.rep_pct, 0, 1e-9, "identical sweeps: repeatability 0 % FSO");
	}
	/* repeatability: a 1 mV offset between two noise-free sweeps */
	{
		synth_bench_p p = { 25, ELL, 0.1, 0, 0, 0.27, 11, 2, 0, 3 };
		size_t n = synth_bench(&p, th, v, ph, sw);
		for (size_t i = 0; i < n; i++)
			if (sw[i] == 2)
				v[i] += 1e-3;
		whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e);
		is_rel(b.rep_pct, 100 * 1e-3 / b.fso, 1e-9, "repeatability % FSO (1 mV between sweeps)");
		/* large hysteresis gives W10 */
		synth_bench_p q = { 25, ELL, 0.1, 0, 0.02, 0.27, 11, 2, 0, 3 };
		n = synth_bench(&q, th, v, ph, sw);
		whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e);
		ok(has(&b.warn, WHISKER_W10), "W10 for %.3g %% hysteresis: %s", b.hyst_pct, b.warn.text[WHISKER_W10]);
	}
	/* refusals */
	{
		synth_bench_p p = { 25, ELL, 0.1, 0, 0, 0.27, 10, 1, 1e-4, 9 };
		size_t n = synth_bench(&p, th, v, ph, sw);
		double th0[20];
		for (int i = 0; i < 20; i++)
			th0[i] = 0.1;
		ok(whisker_fit_bench(th0, v, NULL, NULL, 20, &o, &b, &e) == WHISKER_EDATA && strstr(e.msg, "does not vary"),
		   "constant angle refused: %s", e.msg);
		ok(whisker_fit_bench(th, v, NULL, NULL, 4, &o, &b, &e) == WHISKER_EDATA && strstr(e.msg, "at least"),
		   "too few points refused: %s", e.msg);
		whisker_bench_opts o2 = o;
		o2.ell = NAN;
		ok(whisker_fit_bench(th, v, NULL, NULL, n, &o2, &b, &e) == WHISKER_EUSAGE, "no follicle length: usage error: %s", e.msg);
		double vc[19];
		for (int i = 0; i < 19; i++)
			vc[i] = 0.5;
		ok(whisker_fit_bench(th, vc, NULL, NULL, 19, &o, &b, &e) == WHISKER_ENOSOLUTION, "constant voltage: no solution: %s", e.msg);
		v[4] = NAN;
		ok(whisker_fit_bench(th, v, NULL, NULL, n, &o, &b, &e) == WHISKER_EDATA && e.line == 5, "NaN sample named by its index");
	}
}

static void test_tow(void)
{
	enum { MAXR = 400 };
	static double U[MAXR], v[MAXR], res[MAXR];
	static long run[MAXR];
	whisker_tow_opts o;
	whisker_tow_fit t;
	whisker_error e;

	whisker_tow_defaults(&o);
	/* coverage: constant scatter with repeats, single runs, and scatter
	 * growing with the signal (the repeatability weights at work) */
	for (int c = 0; c < 3; c++) {
		int ina = 0, inv = 0, fails = 0, weighted = 0;
		size_t rep = c == 1 ? 1 : 3;
		double nrel = c == 2 ? 0.02 : 0;
		/* the weighted case has Satterthwaite intervals with about 4
		 * degrees of freedom for v0: 1000 realisations keep the 93-97 %
		 * band well outside its sampling error (SD 0.7 %) */
		int nreal = c == 2 ? 5 * NREAL : NREAL;
		for (int s = 1; s <= nreal; s++) {
			synth_tow_p p = { 2.5e-3, 0.05, 0.1, 1.0, c == 1 ? 12 : 8, rep, 0, c == 2 ? 2e-6 : 2e-5, nrel, (uint64_t)(5000 + 1000 * c + s) };
			size_t n = synth_tow(&p, U, v, run);
			if (whisker_fit_tow(U, v, NULL, n, &o, &t, NULL, &e)) {
				fails++;
				continue;
			}
			weighted += t.weighted;
			ina += fabs(t.a - p.a) <= t.k95_a * t.u_a;
			inv += fabs(t.v0 - p.v0) <= t.k95_v0 * t.u_v0;
		}
		const char *what = c == 0 ? "constant scatter, 3 repeats" : c == 1 ? "single runs" : "scatter 2 % of a U^2, 3 repeats";
		ok(fails == 0 && (c == 2 ? weighted >= 0.9 * nreal : weighted == 0),
		   "tow fits run (%s; weighted in %d of %d)", what, weighted, nreal);
		ok(ina >= 0.93 * nreal && ina <= 0.97 * nreal, "tow a (%s): 95 %% interval covers the truth in %.1f %% of %d (93-97)", what, 100.0 * ina / nreal, nreal);
		ok(inv >= 0.93 * nreal && inv <= 0.97 * nreal, "tow v0 (%s): 95 %% interval covers the truth in %.1f %% of %d (93-97)", what, 100.0 * inv / nreal, nreal);
	}
	/* both flow directions, shuffled, repeats; residuals per row */
	{
		synth_tow_p p = { 2.5e-3, 0.05, 0.1, 1.0, 6, 2, 1, 2e-5, 0, 11 };
		size_t n = synth_tow(&p, U, v, run);
		ok(whisker_fit_tow(U, v, run, n, &o, &t, res, &e) == WHISKER_OK, "tow fit with reverse flow runs");
		ok(fabs(t.a - p.a) <= t.k95_a * t.u_a && fabs(t.v0 - p.v0) <= t.k95_v0 * t.u_v0,
		   "a = %.6g +- %.2g, v0 = %.6g +- %.2g contain the truth", t.a, t.u_a, t.v0, t.u_v0);
		ok(t.n_speeds == 12 && t.n_repeated == 12 && t.n_runs == 24, "12 set points (+-), each repeated");
		is_abs(t.U_lo, -1.0, 1e-12, "lowest speed -1 m/s");
		is_rel(res[3], v[3] - t.v0 - t.a * U[3] * fabs(U[3]), 1e-12, "row residual v - v0 - a U|U|");
		is_rel(t.k95, whisker_t_quantile(0.95, 22), 1e-15, "k95 at runs - 2 degrees of freedom");
	}
	/* lack of fit: a sensor linear in U, towed with repeats; and none on
	 * the model's own data (the reverse-flow log above) */
	{
		ok(t.lof_p > 1e-3 && !has(&t.warn, WHISKER_W10), "no lack of fit on v0 + a U|U| data (p = %.3g)", t.lof_p);
		synth_tow_p p = { 2.5e-3, 0.05, 0.1, 1.0, 8, 3, 0, 2e-5, 0, 12 };
		size_t n = synth_tow(&p, U, v, run);
		for (size_t i = 0; i < n; i++)
			v[i] += 4e-4 * U[i];      /* a linear part the model lacks */
		whisker_fit_tow(U, v, NULL, n, &o, &t, NULL, &e);
		ok(t.lof_p < 1e-3 && has(&t.warn, WHISKER_W10), "lack of fit found (p = %.3g): %s", t.lof_p, t.warn.text[WHISKER_W10]);
	}
	/* run ids: rows of one run are averaged into one run */
	{
		double Ur[6] = { 0.2, 0.2, 0.5, 0.5, 0.8, 0.8 }, vr[6];
		long id[6] = { 7, 7, 3, 3, 9, 9 };
		for (int i = 0; i < 6; i++)
			vr[i] = 0.01 + 2e-3 * Ur[i] * Ur[i] + (i % 2 ? 1e-6 : -1e-6);
		vr[5] += 3e-6;
		ok(whisker_fit_tow(Ur, vr, id, 6, &o, &t, NULL, &e) == WHISKER_OK && t.n_runs == 3 && t.n_rows == 6,
		   "6 rows with 3 run ids are 3 runs");
	}
	/* refusals: one speed, too close, no dof, insignificant a */
	{
		double U1[5] = { 0.5, 0.5, 0.5004, 0.5, 0.5 }, v1[5] = { 1, 1.1, 1.05, 1.02, 1.01 };
		ok(whisker_fit_tow(U1, v1, NULL, 5, &o, &t, NULL, &e) == WHISKER_ENOSOLUTION && strstr(e.msg, "single speed"),
		   "a single speed: no solution: %s", e.msg);
		double U2[4] = { 1.0, 1.0000001, 1.0, 1.0000001 }, v2[4] = { 1, 1.1, 1.05, 1.02 };
		whisker_tow_opts o2 = o;
		o2.group_abs = 1e-12;
		o2.group_rel = 0;
		ok(whisker_fit_tow(U2, v2, NULL, 4, &o2, &t, NULL, &e) == WHISKER_ENOSOLUTION && strstr(e.msg, "too close"),
		   "speeds too close: ill-conditioned: %s", e.msg);
		double U3[2] = { 0.2, 0.8 }, v3[2] = { 0.1, 0.2 };
		ok(whisker_fit_tow(U3, v3, NULL, 2, &o, &t, NULL, &e) == WHISKER_ENOSOLUTION && strstr(e.msg, "degree of freedom"),
		   "two runs: no degree of freedom: %s", e.msg);
		double U4[6] = { 0.50, 0.52, 0.50, 0.52, 0.50, 0.52 }, v4[6] = { 1.0, 0.9, 1.1, 1.0, 0.95, 1.02 };
		ok(whisker_fit_tow(U4, v4, NULL, 6, &o, &t, NULL, &e) == WHISKER_ENOSOLUTION && strstr(e.msg, "does not follow"),
		   "noise only: a not significant: %s", e.msg);
		U4[2] = INFINITY;
		ok(whisker_fit_tow(U4, v4, NULL, 6, &o, &t, NULL, &e) == WHISKER_EDATA && e.line == 3, "infinite speed refused with its index");
	}
}

static void test_cd_eff(void)
{
	whisker_design d;
	whisker_prediction p;
	whisker_cd_eff c;
	whisker_error e;

	whisker_design_defaults(&d);
	whisker_preset_apply(&d, "EF10", &e);
	d.sens.C = 25;
	whisker_predict(&d, &p, &e);
	/* a module whose true cd is 0.8: a = 0.8 a_eq2(cd = 1) */
	double a = 0.8 * p.a / d.fluid.cd;
	ok(whisker_tow_cd_eff(&d, a, 0.01 * a, 25, 0.02 * 25, &c, &e) == WHISKER_OK, "cd_eff runs");
	/* whisker(7) eq 26: cd_eff = 4 K a/(C l L rho A), A = L d (uniform) */
	double A = d.geom.L * d.geom.d;
	is_rel(c.cd_eff, 4 * p.K * a / (25 * d.geom.ell * d.geom.L * d.fluid.rho * A), 1e-12, "cd_eff = 4 K a/(C l L rho A)");
	is_rel(c.ratio, 0.8, 1e-12, "ratio to the eq 2 prediction (cd = 1)");
	is_rel(c.u_cd_eff, 0.8 * sqrt(0.01 * 0.01 + 0.02 * 0.02), 1e-12, "u_cd_eff from u_a and u_C");
	is_rel(c.z_cp, d.geom.L / 2, 1e-12, "centre of pressure L/2 of a uniform shaft");
	/* a tapered shaft: centre of pressure and area of the geometry */
	d.geom.d_tip = 0;
	whisker_tow_cd_eff(&d, a, 0, 25, NAN, &c, &e);
	is_rel(c.z_cp, d.geom.L / 3, 1e-12, "cone: centre of pressure L/3 (whisker(7) eq 1)");
	is_rel(c.A, d.geom.L * d.geom.d / 2, 1e-12, "cone: projected area L d/2");
	is_rel(c.cd_eff, 2 * c.K * a / (25 * d.geom.ell * d.fluid.rho * c.A * c.z_cp), 1e-12, "cd_eff = 2 K a/(C l rho A z_cp)");
}

static void test_split(void)
{
	static const double sp[5] = { 0.2, 0.4, -0.3, 0.6, 0.8 };
	synth_towraw_p p = { 2.5e-3, 0.05, sp, 5, 100, 0.5, 6, 4, 1e-4, 1e-3, 21 };
	size_t n = synth_towraw_rows(&p);
	double *t = malloc(n * sizeof *t), *U = malloc(n * sizeof *U), *v = malloc(n * sizeof *v);
	whisker_split_opts o;
	whisker_tow_run *runs;
	size_t nr;
	double noise;
	whisker_error e;

	synth_towraw(&p, t, U, v);
	whisker_split_defaults(&o);
	ok(whisker_tow_split(t, U, v, n, &o, &runs, &nr, &noise, &e) == WHISKER_OK, "raw record split (%zu samples)", n);
	/* expected: 6 rests (U = 0) and the 5 holds, in time order */
	ok(nr == 11, "11 steady runs (6 rests, 5 speeds): %zu", nr);
	int good = 1;
	size_t k = 0;
	for (size_t i = 0; i < nr; i++) {
		long seg, seg1;
		synth_towraw_U(&p, runs[i].t0, &seg);
		synth_towraw_U(&p, runs[i].t1, &seg1);
		if (fabs(runs[i].U) > 0.05) {
			if (k >= 5 || seg != (long)k || seg1 != (long)k || fabs(runs[i].U - sp[k]) > 2e-3)
				good = 0;
			k++;
		} else if (seg != -1 || fabs(runs[i].U) > 2e-3) {
			good = 0;
		}
	}
	ok(good && k == 5, "every averaged stretch lies inside a true hold or rest, at its speed within 2 mm/s");
	is_rel(noise, 1e-4, 0.05, "pooled within-run noise (1e-4 V)");
	{
		double ru[20], rv[20];
		whisker_tow_fit f;
		whisker_tow_opts to;
		whisker_tow_defaults(&to);
		for (size_t i = 0; i < nr; i++) {
			ru[i] = runs[i].U;
			rv[i] = runs[i].v;
		}
		whisker_status fst = whisker_fit_tow(ru, rv, NULL, nr, &to, &f, NULL, &e);
		ok(fst == WHISKER_OK && fabs(f.a - p.a) <= f.k95_a * f.u_a && fabs(f.v0 - p.v0) <= f.k95_v0 * f.u_v0,
		   "tow fit of the split runs: a = %.6g +- %.2g contains %.6g", f.a, f.u_a, p.a);
	}
	free(runs);
	/* the same through whisker_fit_tow_raw: runs, residuals, noise */
	{
		whisker_tow_fit f;
		whisker_tow_opts to;
		double *res, nz;
		whisker_tow_defaults(&to);
		ok(whisker_fit_tow_raw(t, U, v, n, &o, &to, &f, &runs, &nr, &res, &nz, &e) == WHISKER_OK && nr == 11,
		   "raw record fitted in one call");
		is_rel(res[3], runs[3].v - f.v0 - f.a * runs[3].U * fabs(runs[3].U), 1e-12, "run residual");
		is_rel(nz, noise, 1e-15, "its noise");
		free(runs);
		free(res);
	}
	/* no steady run; time not increasing */
	{
		double tt[50], uu[50], vv[50];
		for (int i = 0; i < 50; i++) {
			tt[i] = 0.01 * i;
			uu[i] = 0.5 * tt[i];
			vv[i] = 0;
		}
		ok(whisker_tow_split(tt, uu, vv, 50, &o, &runs, &nr, NULL, &e) == WHISKER_ENOSOLUTION, "a ramp only: no steady run: %s", e.msg);
		tt[10] = tt[9];
		ok(whisker_tow_split(tt, uu, vv, 50, &o, &runs, &nr, NULL, &e) == WHISKER_EDATA && e.line == 11, "time not increasing named by index");
	}
	free(t);
	free(U);
	free(v);
}

static void test_inverse(void)
{
	enum { NS = 2000 };
	static double U[NS], v[NS], run_v[64];
	static long run[64];
	double ru[64];
	whisker_tow_opts o;
	whisker_tow_fit f;
	whisker_calibration cal;
	whisker_inverse inv;
	whisker_error e;

	/* fit a synthetic tow log, then invert exactly that fit */
	synth_tow_p p = { 2.5e-3, 0.05, 0.1, 1.0, 8, 3, 1, 2e-5, 0, 31 };
	size_t n = synth_tow(&p, ru, run_v, run);
	whisker_tow_defaults(&o);
	whisker_fit_tow(ru, run_v, NULL, n, &o, &f, NULL, &e);
	whisker_calibration_init(&cal);
	whisker_calibration_from_tow(&cal, &f);
	cal.C = 25;
	cal.follicle_length = ELL;
	ok(whisker_calibration_inverse(&cal, 0, NAN, &inv, &e) == WHISKER_OK, "inverse of the tow fit");
	/* round trip on a noise-free stream made with the fitted a, v0 */
	{
		synth_stream_p sp = { f.a, f.v0, 0.3, 1.2, 0.5, 100, NS, 0, 1 };
		double t[NS], worst = 0, th;
		synth_stream(&sp, t, v, U);
		int neg = 0;
		for (size_t i = 0; i < NS; i++) {
			double Ug;
			whisker_calib_invert(&inv, v[i], &th, &Ug, NULL);
			if (fabs(U[i]) > 0.05)
				worst = fmax(worst, fabs(Ug - U[i]) / fabs(U[i]));
			neg += U[i] < 0 && Ug < 0;
		}
		ok(worst <= 1e-9 && neg > 100, "apply inverts what tow fitted: max relative error %.3g over %d samples (%d reversed)", worst, NS, neg);
		double Ug;
		whisker_calib_invert(&inv, f.v0 + 0.027 * 25 * ELL, &th, &Ug, NULL);
		is_rel(th, 0.027, 1e-12, "theta = (v - v0)/(C l)");
	}
	/* threshold flag in both directions */
	{
		double Ug;
		inv.U_min = 0.3;
		ok(whisker_calib_invert(&inv, f.v0 + f.a * 0.04, NULL, &Ug, NULL) == 1 &&
		   whisker_calib_invert(&inv, f.v0 - f.a * 0.04, NULL, &Ug, NULL) == 1 &&
		   whisker_calib_invert(&inv, f.v0 + f.a * 0.16, NULL, &Ug, NULL) == 0,
		   "|U| = 0.2 flagged below U_min = 0.3 either way, 0.4 not");
		inv.U_min = NAN;
	}
	/* inverse-prediction uncertainty against Monte Carlo over the fit's
	 * covariance and the reading noise (test-side sampler): U +- 2 u_U,
	 * u_U from each sample's own reading, holds the true U in 95.45 % of
	 * the samples (the k = 2 interval g(x +- 2 u_x) of a Gaussian x) at
	 * speed and at U = 0; at speed u_U is the SD (first order). */
	{
		double noise = 2e-5, Ug, uU, Uref[4] = { 0.3, 0.6, -0.9, 0 };
		inv.noise = noise;
		synth_rng r;
		synth_seed(&r, 99);
		double sa = sqrt(inv.var_a), sv = sqrt(inv.var_v0), rho = inv.cov_a_v0 / (sa * sv);
		int good = 1, covers = 1;
		for (int k = 0; k < 4; k++) {
			double vt = p.v0 + p.a * Uref[k] * fabs(Uref[k]), s1 = 0, s2 = 0;
			whisker_calib_invert(&inv, vt, NULL, &Ug, &uU);
			int N = 40000, in = 0;
			for (int i = 0; i < N; i++) {
				double z1 = synth_gauss(&r), z2 = synth_gauss(&r), z3 = synth_gauss(&r);
				double aa = inv.a + sa * z1, vv0 = inv.v0 + sv * (rho * z1 + sqrt(1 - rho * rho) * z2);
				double x = (vt + noise * z3 - vv0) / aa, Ux = x < 0 ? -sqrt(-x) : sqrt(x), Ui, ui;
				s1 += Ux;
				s2 += Ux * Ux;
				whisker_calib_invert(&inv, vt + noise * z3, NULL, &Ui, &ui);
				in += fabs(Ui - Uref[k]) <= 2 * ui;
			}
			double m = s1 / N, sd = sqrt(s2 / N - m * m), frac = (double)in / N;
			/* curvature: u_U exceeds the SD by about u_x/(2|x|) (4.5 % at 0.3 m/s) */
			if (fabs(Uref[k]) >= 0.5 && fabs(uU / sd - 1) > 0.03)
				good = 0;
			/* 95.45 % less 3 binomial SDs (0.1 %), and not inflated */
			if (!(frac >= 0.951 && frac <= 0.975))
				covers = 0;
			printf("# U = %g: u_U = %.4g, Monte Carlo SD = %.4g, within 2 u_U: %.4f\n", Uref[k], uU, sd, frac);
		}
		ok(good, "u_U within 3 %% of the Monte Carlo SD at 0.6 and -0.9 m/s");
		ok(covers, "U +- 2 u_U holds the true U in 95.1 %% to 97.5 %% of the samples at 0.3, 0.6, -0.9 and 0 m/s");
		/* at U = 0 the square root: u_U = sqrt(2 u_x)/2 stays finite */
		whisker_calib_invert(&inv, inv.v0, NULL, &Ug, &uU);
		ok(Ug == 0 && isfinite(uU) && uU > 0, "finite u_U at U = 0 (%.3g m/s)", uU);
	}
}

static void test_lowpass(void)
{
	whisker_lowpass lp;
	whisker_error e;
	double fsr[3] = { 0.005, 0.1, 0.3 };
	int good = 1;

	/* |H| = 1/sqrt(1 + (tan(pi f/fs)/tan(pi fc/fs))^(2N)), the Butterworth
	 * magnitude under the bilinear transform, and unit DC gain */
	for (int N = 1; N <= 8; N++)
		for (int k = 0; k < 3; k++) {
			double fs = 1000, fc = fsr[k] * fs;
			if (whisker_lowpass_design(&lp, N, fc, fs, &e)) {
				good = 0;
				continue;
			}
			for (int j = 0; j <= 20; j++) {
				double f = 0.49 * fs * j / 20, mag;
				whisker_lowpass_response(&lp, f, &mag, NULL);
				double q = tan(M_PI * f / fs) / tan(M_PI * fc / fs);
				double want = 1 / sqrt(1 + pow(q, 2 * N));
				if (fabs(mag - want) > 1e-9 * fmax(want, 1e-3)) {
					good = 0;
					printf("# N %d fc %g f %g: %.12g want %.12g\n", N, fc, f, mag, want);
				}
			}
			double m0;
			whisker_lowpass_response(&lp, 0, &m0, NULL);
			if (fabs(m0 - 1) > 1e-13)
				good = 0;
		}
	ok(good, "orders 1-8, fc/fs 0.005-0.3: magnitude = analytic Butterworth to 1e-9, DC gain 1 to 1e-13");
	/* a measured sine through the causal filter, after the transient */
	{
		double fs = 1000, fc = 20, f = 30, mag, ph, y = 0, amax = 0;
		whisker_lowpass_design(&lp, 4, fc, fs, &e);
		whisker_lowpass_response(&lp, f, &mag, &ph);
		for (int i = 0; i < 5000; i++) {
			y = whisker_lowpass_step(&lp, sin(2 * M_PI * f * i / fs));
			if (i > 3000)
				amax = fmax(amax, fabs(y));
		}
		is_rel(amax, mag, 2e-3, "causal: steady sine amplitude = |H(30 Hz)| (order 4, fc 20 Hz)");
	}
	/* zero phase: forward-backward has |H|^2 and no lag */
	{
		enum { M = 4000 };
		static double x[M], y[M];
		double fs = 1000, fc = 20, f = 15, mag;
		whisker_lowpass_design(&lp, 2, fc, fs, &e);
		whisker_lowpass_response(&lp, f, &mag, NULL);
		for (int i = 0; i < M; i++)
			x[i] = 0.3 + cos(2 * M_PI * f * i / fs);
		ok(whisker_lowpass_filtfilt(&lp, x, y, M, &e) == WHISKER_OK, "filtfilt runs");
		double num = 0, den = 0;
		for (int i = 1000; i < 3000; i++) {
			num += (y[i] - 0.3) * sin(2 * M_PI * f * i / fs);
			den += (y[i] - 0.3) * cos(2 * M_PI * f * i / fs);
		}
		ok(fabs(atan2(num, den)) < 1e-6, "zero phase lag (%.2g rad)", atan2(num, den));
		is_rel(2 * den / 2000, mag * mag, 1e-6, "zero-phase gain = |H|^2");
		for (int i = 0; i < M; i++)
			x[i] = 0.7;
		whisker_lowpass_filtfilt(&lp, x, y, M, &e);
		double w = 0;
		for (int i = 0; i < M; i++)
			w = fmax(w, fabs(y[i] - 0.7));
		ok(w < 1e-12, "a constant passes unchanged, ends included (%.2g)", w);
		whisker_lowpass_reset(&lp);
		w = 0;
		for (int i = 0; i < 100; i++)
			w = fmax(w, fabs(whisker_lowpass_step(&lp, 0.7) - 0.7));
		ok(w < 1e-12, "causal filter starts in steady state (no start-up step)");
	}
	/* a timed stream: the rate of the first step, the first sample as is,
	 * then exactly the causal filter; a changed step refused */
	{
		whisker_lowpass_stream S;
		double y, want, worst = 0;
		whisker_lowpass_design(&lp, 3, 10, 200, &e);
		whisker_lowpass_reset(&lp);
		ok(whisker_lowpass_stream_init(&S, 3, 10, NAN, &e) == WHISKER_OK, "stream low-pass without a rate");
		for (int i = 0; i < 500; i++) {
			double x = sin(0.05 * i) + 0.3;
			whisker_lowpass_feed(&S, 1.5 + i / 200.0, x, &y, &e);
			want = whisker_lowpass_step(&lp, x);
			worst = fmax(worst, fabs(y - want));
		}
		ok(worst < 1e-12 && fabs(S.fs - 200) < 1e-9, "timed stream = causal filter at the first step's rate (%.2g)", worst);
		ok(whisker_lowpass_feed(&S, 1.5 + 500 / 200.0 + 0.02, 0, &y, &e) == WHISKER_EDATA, "a step off by 400 %% refused: %s", e.msg);
		double tt[201], fs;
		for (int i = 0; i < 201; i++)
			tt[i] = 0.01 * i + (i >= 150 ? 0.01 : 0);
		ok(whisker_sample_rate(tt, 150, 0, &fs, &e) == WHISKER_OK && fabs(fs - 100) < 1e-9, "uniform record: 100 Hz");
		{
			double xx[150], y1[150], y2[150];
			for (int i = 0; i < 150; i++)
				xx[i] = cos(0.3 * i);
			whisker_lowpass_design(&lp, 2, 10, 100, &e);
			whisker_lowpass_filtfilt(&lp, xx, y1, 150, &e);
			ok(whisker_lowpass_record(2, 10, NAN, tt, xx, y2, 150, &e) == WHISKER_OK && !memcmp(y1, y2, sizeof y1),
			   "a timed record: the rate from its times, then filtfilt");
			ok(whisker_lowpass_record(2, 10, NAN, NULL, xx, y2, 150, &e) == WHISKER_EDATA, "no times and no rate refused");
		}

		ok(whisker_sample_rate(tt, 201, 0, &fs, &e) == WHISKER_EDATA && e.line == 151, "a missing sample named by its index");
	}
	ok(whisker_lowpass_design(&lp, 0, 10, 100, &e) == WHISKER_EUSAGE &&
	   whisker_lowpass_design(&lp, 2, 50, 100, &e) == WHISKER_EUSAGE &&
	   whisker_lowpass_design(&lp, 2, 10, 0, &e) == WHISKER_EUSAGE, "bad order, cut-off at Nyquist, zero rate refused");
}

/* whisker(7) eq 12 and 21, REFERENCE VALUES */
static void test_report(void)
{
	static const struct { const char *m; double umax; } mods[3] = {
		{ "EF10", 6.971 }, { "EF30", 9.927 }, { "MM30", 14.04 } };
	whisker_error e;

	for (int k = 0; k < 3; k++) {
		whisker_design d;
		whisker_prediction p;
		whisker_design_defaults(&d);
		whisker_preset_apply(&d, mods[k].m, &e);
		double dv = 1e-3 * d.sens.C * d.geom.ell; /* dtheta = 1e-3 rad */
		d.sens.dv = dv;
		whisker_predict(&d, &p, &e);
		/* the calibration a module of the paper would give */
		whisker_calibration c;
		whisker_calibration_init(&c);
		c.a = p.a;
		c.v0 = 0.02;
		c.u_a = 0.01 * p.a;
		c.C = d.sens.C;
		c.follicle_length = d.geom.ell;
		whisker_report_opts o;
		whisker_report r;
		whisker_report_speed s05, s2;
		whisker_report_defaults(&o);
		o.dv = dv;
		o.theta_max = d.sens.theta_max;
		char what[96];
		ok(whisker_calib_report(&c, &o, &r, &e) == WHISKER_OK, "%s report runs", mods[k].m);
		whisker_calib_report_at(&r, 0.5, &s05);
		whisker_calib_report_at(&r, 2, &s2);
		snprintf(what, sizeof what, "%s U_max/U_min (eq 21, dtheta = 1e-3 rad)", mods[k].m);
		is_rel(r.range, 16.43, 5e-4, what);
		snprintf(what, sizeof what, "%s range = sqrt(C l theta_max/dv)", mods[k].m);
		is_rel(r.range, sqrt(d.sens.C * d.geom.ell * d.sens.theta_max / dv), 1e-12, what);
		is_rel(r.range_check, r.range, 1e-12, "range check column");
		snprintf(what, sizeof what, "%s U_max at 0.27 rad (whisker(7) REFERENCE VALUES)", mods[k].m);
		is_rel(r.umax, mods[k].umax, 5e-4, what);
		snprintf(what, sizeof what, "%s U_min = the design's umin", mods[k].m);
		is_rel(r.umin, p.umin, 1e-12, what);
		is_rel(r.span, r.umax - r.umin, 1e-15, "span = U_max - U_min");
		is_rel(s2.S, 2 * p.a * 2, 1e-15, "sensitivity 2 a U at 2 m/s");
		is_rel(s2.u_S, 2 * 2 * c.u_a, 1e-15, "u of the sensitivity 2 U u_a");
		is_rel(s05.dU, dv / (2 * p.a * 0.5), 1e-15, "resolution dv/(2 a U) at 0.5 m/s");
		is_rel(s2.theta, p.a * 4 / (d.sens.C * d.geom.ell), 1e-12, "theta at 2 m/s = a U^2/(C l)");
		ok(isfinite(s05.u_U) && s05.u_U > 0, "u_U at 0.5 m/s %.3g m/s", s05.u_U);
		is_rel(r.u_umin, r.umin * 0.005, 1e-12, "u(U_min) = U_min u_a/(2a)");
		ok(r.umax_by == 1, "the angle limits U_max");
	}
	/* the paper's factor 40 needs dtheta <= 1.6875e-4 rad (eq 21); a voltage
	 * limit below the angle's; the noise of a still-water record */
	{
		whisker_calibration c;
		whisker_report_opts o;
		whisker_report r;
		whisker_calibration_init(&c);
		c.a = 1e-4; c.v0 = 0.02; c.C = 1; c.follicle_length = 0.018;
		whisker_report_defaults(&o);
		o.theta_max = 0.27;
		o.dv = 1.6875e-4 * 0.018;
		whisker_calib_report(&c, &o, &r, &e);
		is_rel(r.range, 40, 1e-12, "dtheta = 1.6875e-4 rad: U_max/U_min = 40");
		o.v_sat = 0.02 + 1e-4 * 4;
		whisker_calib_report(&c, &o, &r, &e);
		ok(r.umax_by == 2, "saturation voltage limits first");
		is_rel(r.umax, 2, 1e-12, "U_max = sqrt((v_sat - v0)/a)");
		double still[1000], mean, sd;
		synth_rng g;
		synth_seed(&g, 5);
		for (int i = 0; i < 1000; i++)
			still[i] = 0.02 + 1e-5 * synth_gauss(&g);
		ok(whisker_noise_sd(still, 1000, &mean, &sd, &e) == WHISKER_OK, "still-water noise");
		is_rel(sd, 1e-5, 0.06, "still-water SD 1e-5 V");
		whisker_report_defaults(&o);
		o.noise = sd;
		whisker_calib_report(&c, &o, &r, &e);
		is_rel(r.dv, 2 * sd, 1e-15, "resolution = 2 x noise SD (k = 2)");
		is_rel(r.umin, sqrt(2 * sd / 1e-4), 1e-12, "threshold from the noise");
		whisker_report_defaults(&o);
		ok(whisker_calib_report(&c, &o, &r, &e) == WHISKER_EUSAGE, "no resolution and no noise: usage error");
	}
	/* whisker_predict uses the same home for its limits */
	{
		whisker_design d;
		whisker_prediction p;
		double lo, hi;
		whisker_design_defaults(&d);
		whisker_preset_apply(&d, "EF10", &e);
		d.sens.dv = 1e-5;
		whisker_predict(&d, &p, &e);
		whisker_speed_limits(p.a, 0, p.a, d.sens.C * d.geom.ell, d.sens.theta_max, NAN, 1e-5, &lo, &hi);
		is_rel(p.umax, hi, 1e-12, "predicted umax = sqrt(C l theta_max/a)");
		is_rel(p.umin, lo, 1e-15, "predicted umin = sqrt(dv/a)");
	}
}

static void test_labels(void)
{
	const char *lab[6] = { "r2", "r1", "r2", "x", "r1", "" };
	long id[6];
	double ph;
	whisker_error e;
	ok(whisker_calib_text_ids(lab, 6, id) == 4 && id[0] == 0 && id[1] == 1 && id[2] == 0 && id[3] == 2 &&
	   id[4] == 1 && id[5] == 3, "labels to ids in order of first appearance");
	ok(whisker_phase_cell("Unloading", &ph, &e) == WHISKER_OK && ph == WHISKER_PHASE_UNLOAD &&
	   whisker_phase_cell("LOAD", &ph, &e) == WHISKER_OK && ph == WHISKER_PHASE_LOAD &&
	   whisker_phase_cell("up", &ph, &e) == WHISKER_EDATA, "phase cells");
}

static void test_record(void)
{
	whisker_calibration c, back;
	whisker_error e;
	char path[64], pj[64];
	int good = 1;

	size_t nc;
	const whisker_column *cols = whisker_calib_columns(&nc);
	whisker_calibration_init(&c);
	for (size_t i = 0; i < nc; i++)
		if (cols[i].kind == WHISKER_COL_NUM)
			*(double *)((char *)&c + cols[i].offset) = (i % 7 == 3) ? NAN : 0.1 * (double)i + 1e-3 / 3;
	whisker_warn(&c.warn, WHISKER_W10, 0, "test");
	snprintf(path, sizeof path, "/tmp/test_calib_%d.csv", (int)getpid());
	snprintf(pj, sizeof pj, "/tmp/test_calib_%d.json", (int)getpid());
	for (int fmt = 0; fmt < 2; fmt++) {
		whisker_writer *w;
		const char *names[64];
		for (size_t i = 0; i < nc; i++)
			names[i] = cols[i].name;
		whisker_writer_open(&w, fmt ? pj : path, fmt ? WHISKER_FMT_JSON : WHISKER_FMT_CSV, 0, &e);
		whisker_writer_header(w, nc, names, &e);
		for (size_t i = 0; i < nc; i++)
			whisker_writer_column(w, &cols[i], &c);
		whisker_writer_endrow(w, &e);
		whisker_writer_close(w, 1, &e);
		if (whisker_calibration_read(fmt ? pj : path, &back, &e)) {
			good = 0;
			printf("# %s\n", e.msg);
			continue;
		}
		for (size_t i = 0; i < nc; i++) {
			double x = whisker_column_value(&cols[i], &c), y = whisker_column_value(&cols[i], &back);
			if (cols[i].kind == WHISKER_COL_NUM && !(x == y || (isnan(x) && isnan(y))))
				good = 0;
		}
	}
	ok(good, "calibration record round-trips exactly through CSV and JSON (%zu columns)", nc);
	/* header units are converted; unknown columns ignored */
	{
		FILE *f = fopen(path, "w");
		fprintf(f, "# made by hand\nrun,a[mV s2/m2],v0[mV],C (V/m)\nx,2.5,50,25\n");
		fclose(f);
		ok(whisker_calibration_read(path, &back, &e) == WHISKER_OK, "hand-made record reads");
		is_rel(back.a, 2.5e-3, 1e-15, "a in mV s2/m2 converted");
		is_rel(back.v0, 0.05, 1e-15, "v0 in mV converted");
		ok(isnan(back.u_a), "absent u_a is NAN");
		f = fopen(path, "w");
		fprintf(f, "U,v\n0.5,0.1\n");
		fclose(f);
		ok(whisker_calibration_read(path, &back, &e) == WHISKER_EDATA && strstr(e.msg, "not a calibration"), "a tow log is not a calibration: %s", e.msg);
		f = fopen(pj, "w");
		fprintf(f, "{\"a\": \"x\", \"C\": 1.5}\n");
		fclose(f);
		ok(whisker_calibration_read(pj, &back, &e) == WHISKER_OK && back.C == 1.5 && isnan(back.a), "JSON: text values ignored");
		f = fopen(pj, "w");
		fprintf(f, "{\"a\": \"x\", \"C\": 1.5}\n{\"a\": 3}\n");
		fclose(f);
		ok(whisker_calibration_read(pj, &back, &e) == WHISKER_EDATA && e.line == 2 && strstr(e.msg, "more than one calibration"),
		   "JSON: a second object is an error, not ignored: %s", e.msg);
		f = fopen(pj, "w");
		fprintf(f, "{\"a\": 1.2.3}\n");
		fclose(f);
		ok(whisker_calibration_read(pj, &back, &e) == WHISKER_EDATA && e.line == 1, "JSON: bad number named: %s", e.msg);
		ok(whisker_calibration_read("/nonexistent/cal.csv", &back, &e) == WHISKER_ENOINPUT, "missing file: cannot open");
	}
	unlink(path);
	unlink(pj);
}

/* u of a noise SD against the spread of SDs of seeded normal records:
 * 4000 records of n samples, sd 2e-5; the SD of their SDs must match
 * whisker_noise_sd_u's mean sd/sqrt(2 (n - 1)) within 5 % at n = 50 and
 * 3 % at n = 1000 (the exact sd of an SD, sigma sqrt(1 - c4^2), differs
 * from the first-order value by 0.5 % at n = 50; the spread's own
 * sampling sd over 4000 records is 1.1 %). */
static void test_noise_u(void)
{
	ok(isnan(whisker_noise_sd_u(1, 1)) && isnan(whisker_noise_sd_u(1, 0)), "u of a noise SD: NAN below 2 samples");
	ok(fabs(whisker_noise_sd_u(2e-5, 201) - 1e-6) < 1e-18, "u of a noise SD: sd/sqrt(2 (n - 1)) = 1e-6 at n = 201");
	static const size_t ns[] = { 50, 1000 };
	static const double tol[] = { 0.05, 0.03 };
	for (int k = 0; k < 2; k++) {
		size_t n = ns[k];
		double *v = malloc(n * sizeof *v), s1 = 0, s2 = 0, mean, sd, u = 0;
		whisker_rng g;
		whisker_error e;
		whisker_rng_seed(&g, 17 + (uint64_t)k);
		const int R = 4000;
		for (int r = 0; r < R; r++) {
			for (size_t i = 0; i < n; i++)
				v[i] = 0.1 + 2e-5 * whisker_rng_normal(&g);
			whisker_noise_sd(v, n, &mean, &sd, &e);
			s1 += sd;
			s2 += sd * sd;
			u += whisker_noise_sd_u(sd, n);
		}
		double m = s1 / R, spread = sqrt((s2 - R * m * m) / (R - 1));
		u /= R;
		ok(fabs(spread / u - 1) < tol[k], "u of a noise SD, n = %zu: spread of 4000 SDs %.4g, mean u %.4g (within %g %%)",
		   n, spread, u, 100 * tol[k]);
		free(v);
	}
}

int main(void)
{
	test_noise_u();
	test_t_quantile();
	test_bench();
	test_tow();
	test_cd_eff();
	test_split();
	test_inverse();
	test_lowpass();
	test_report();
	test_labels();
	test_record();
	whisker_units_free();
	return tap_done();
}
