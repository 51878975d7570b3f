/* test_fit_scale.c - scale-log stiffness, n across modules (Table I,
 * whisker(7) TABLE I) and the module combination, against closed forms
 * and seeded synthetic logs (tests/gen/synth.h). */
#include "whisker.h"
#include "tap.h"
#include "../gen/synth.h"

#include <string.h>

#define D_M 0.012
#define H_M 0.005

int main(void)
{
	double th[400], kg[400], T[400];
	int ph[400];
	whisker_scale_fit s;
	whisker_scale_opts o;
	whisker_error e;

	/* 1. K within 1 % with 1 g quantisation over a 0.27 rad sweep
	 * (EF10 reading A: K = 3.6000324, arm 0.17 m, 583 g full scale) */
	{
		int worst = 0;
		double emax = 0;
		for (int seed = 1; seed <= 20; seed++) {
			synth_scale_p p = { 3.6000324, 0, 0, 0.17, 0.27, 28, 1e-3, 0.3, (uint64_t)seed };
			size_t n = synth_scale(&p, th, kg, ph);
			for (size_t i = 0; i < n; i++)
				T[i] = whisker_scale_torque(WHISKER_SCALE_LOAD, kg[i], 0.17);
			whisker_scale_defaults(&o);
			o.k2ell2 = 0.1 * 0.018 * 0.018;
			if (whisker_fit_scale(th, T, NULL, n, &o, &s, &e)) {
				worst = 1;
				continue;
			}
			double er = fabs(s.K / p.K - 1);
			emax = fmax(emax, er);
			if (er > 0.01)
				worst = 1;
		}
		ok(!worst, "K within 1 %% over 20 seeds, 1 g quantisation, 0.27 rad (max error %.3g %%)", 100 * emax);
	}
	/* 2. details on one log: branches detected, k1, hysteresis, intercept */
	{
		synth_scale_p p = { 3.6000324, 0, 0, 0.17, 0.27, 28, 1e-3, 0.3, 5 };
		size_t n = synth_scale(&p, th, kg, ph);
		for (size_t i = 0; i < n; i++)
			T[i] = whisker_scale_torque(WHISKER_SCALE_LOAD, kg[i], 0.17);
		whisker_scale_defaults(&o);
		o.k2ell2 = 3.24e-5; o.E1 = 20e3; o.D = D_M; o.h = H_M;
		ok(whisker_fit_scale(th, T, NULL, n, &o, &s, &e) == 0, "scale fit runs");
		ok(s.has_branches && s.load.n == 28 && s.unload.n == 27,
		   "branches detected from the angle sequence (%zu load, %zu unload)", s.load.n, s.unload.n);
		is_rel(s.k1, s.K - 3.24e-5, 1e-12, "k1 = K - k2 l^2");
		is_abs(s.angle_max, 0.27, 1e-12, "angle range max");
		ok(s.r2 > 0.9999, "R^2 = %.6f", s.r2);
		ok(s.hyst_pct < 1, "no hysteresis (%.3g %%)", s.hyst_pct);
		ok(s.lin_pct < 0.5, "linearity %.3g %% FS", s.lin_pct);
		is_rel(s.n, 884.2, 0.01, "implied n of EF10 (reading A)");
		ok(s.warn.mask & (1u << WHISKER_W07), "W07: n outside [0.1, 10]");
		ok(!(s.warn.mask & (1u << WHISKER_W10)), "no W10 on a clean log");
		/* phase column given: same result */
		whisker_scale_fit s2;
		whisker_fit_scale(th, T, ph, n, &o, &s2, &e);
		is_rel(s2.load.K, s.load.K, 1e-12, "phase column gives the same branches");
	}
	/* 3. hysteresis and offset: W10 */
	{
		synth_scale_p p = { 3.6, 0.02, 0.08, 0.17, 0.27, 28, 1e-3, 0.3, 6 };
		size_t n = synth_scale(&p, th, kg, ph);
		for (size_t i = 0; i < n; i++)
			T[i] = whisker_scale_torque(WHISKER_SCALE_LOAD, kg[i], 0.17);
		whisker_scale_defaults(&o);
		whisker_fit_scale(th, T, NULL, n, &o, &s, &e);
		is_rel(s.hyst_pct, 100 * 0.08 / (3.6 * 0.27 + 0.1), 0.05, "hysteresis % of full scale");
		ok(s.warn.mask & (1u << WHISKER_W10), "W10 for hysteresis and intercept: %s", s.warn.text[WHISKER_W10]);
		ok(fabs(s.t_T0) > 3, "intercept significant (t = %.3g)", s.t_T0);
	}
	/* 3b. through the origin: the seeded log without offset fits with
	 * every column of that model; the offset log of 3. is refused */
	{
		synth_scale_p p = { 3.6000324, 0, 0, 0.17, 0.27, 28, 1e-3, 0.3, 7 };
		size_t n = synth_scale(&p, th, kg, ph);
		for (size_t i = 0; i < n; i++)
			T[i] = whisker_scale_torque(WHISKER_SCALE_LOAD, kg[i], 0.17);
		whisker_scale_defaults(&o);
		o.intercept = 0;
		ok(whisker_fit_scale(th, T, NULL, n, &o, &s, &e) == WHISKER_OK, "through the origin: fits");
		is_rel(s.K, p.K, 0.01, "through the origin: K within 1 %");
		is_rel(s.K, s.pooled.K0, 1e-15, "K is the through-origin slope");
		ok(s.T0 == 0 && isnan(s.u_T0) && isnan(s.t_T0), "T0 = 0, u_T0 and t_T0 not defined");
		is_rel(s.r2, s.pooled.r2_0, 1e-15, "r2 of the through-origin residuals");
		ok(s.has_branches && s.K_load == s.load.K0 && s.K_unload == s.unload.K0,
		   "branch K through the origin too");
		synth_scale_p q = { 3.6, 0.02, 0.08, 0.17, 0.27, 28, 1e-3, 0.3, 6 };
		n = synth_scale(&q, th, kg, ph);
		for (size_t i = 0; i < n; i++)
			T[i] = whisker_scale_torque(WHISKER_SCALE_LOAD, kg[i], 0.17);
		ok(whisker_fit_scale(th, T, NULL, n, &o, &s, &e) == WHISKER_ENOSOLUTION,
		   "offset log through the origin refused: %s", e.msg);
	}
	/* 4. bad input */
	{
		double a[3] = { 0.1, 0.1, 0.1 }, b[3] = { 1, 2, 3 };
		whisker_scale_defaults(&o);
		ok(whisker_fit_scale(a, b, NULL, 3, &o, &s, &e) == WHISKER_EDATA, "constant angle: %s", e.msg);
		ok(whisker_fit_scale(a, b, NULL, 2, &o, &s, &e) == WHISKER_EDATA, "two rows: %s", e.msg);
	}
	/* 5. Table I: pooled n = 895.9 (whisker(7) TABLE I) */
	{
		whisker_n_row rows[3] = {
			{ 20e3, 6, 3.6, NAN, 1.1e-3, NAN, D_M, H_M },
			{ 40e3, 3, 7.3, NAN, 3.6e-4, NAN, D_M, H_M },
			{ 80e3, 2, 14.6, NAN, 5.5e-4, NAN, D_M, H_M },
		};
		double nk[3], nb[3], kv[3];
		whisker_n_fit f;
		f.n_k = nk; f.n_b = nb; f.kv_ratio = kv;
		ok(whisker_fit_n(rows, 3, &f, &e) == 0, "n fit of Table I");
		is_abs(f.n_k_pooled, 895.9, 0.05, "pooled n (SI) = 895.9");
		is_abs(nk[0], 884.2, 0.05, "n_k EF10");
		is_abs(nk[1], 896.5, 0.05, "n_k EF30");
		is_abs(nb[0], 900.6, 0.05, "n_b EF10");
		is_abs(nb[1], 589.5, 0.05, "n_b EF30");
		is_abs(nb[2], 1351, 0.5, "n_b MM30");
		is_rel(kv[1] * 7.5e-5, 4.932e-5, 1e-3, "b1/k1 EF30");
		ok(f.warn.mask & (1u << WHISKER_W08), "W08 (EF30/MM30 b1 transposed): %s", f.warn.text[WHISKER_W08]);
		ok(f.warn.mask & (1u << WHISKER_W07), "W07 (n ~ 900 in SI)");
		ok(f.u_n_k > 0 && f.u_n_k < 10, "u_n = %.3g", f.u_n_k);
		/* swapped b1: one n, Kelvin-Voigt holds within 20 % */
		rows[1].b1 = 5.5e-4; rows[2].b1 = 3.6e-4;
		whisker_fit_n(rows, 3, &f, &e);
		ok(!(f.warn.mask & (1u << WHISKER_W08)), "no W08 after the swap");
		is_abs(nb[1], 900.6, 0.05, "n_b EF30 swapped = 900.6");
	}
	/* 6. module: J_eff = K/wn^2 and the static/dynamic comparison */
	{
		whisker_scale_fit sc;
		whisker_rd_fit rd;
		whisker_module_fit m;
		memset(&sc, 0, sizeof sc);
		memset(&rd, 0, sizeof rd);
		sc.K = 3.6000324; sc.u_K = 0.01; sc.k1 = 3.6; sc.u_k1 = 0.01; sc.n = NAN;
		double J = 2.170353655e-5, B = 1.1e-3 + 0.0;
		double sg = B / (2 * J), wn2 = sc.K / J;
		rd.model = WHISKER_RD_OSCILLATING;
		rd.sigma = sg; rd.wd = sqrt(wn2 - sg * sg);
		rd.u_sigma = 0.01 * sg; rd.u_wd = 1e-4 * rd.wd;
		rd.cov_sw[0] = rd.u_sigma * rd.u_sigma; rd.cov_sw[2] = rd.u_wd * rd.u_wd;
		ok(whisker_fit_module(&sc, &rd, J, 0, 0, &m, &e) == 0, "module combination");
		is_rel(m.J_eff, J, 1e-12, "J_eff = K/(wd^2 + sigma^2)");
		is_rel(m.B, B, 1e-12, "B = 2 J_eff sigma");
		is_rel(m.ratio, 1, 1e-12, "J_eff/J_geom = 1");
		is_rel(m.fr, 64.56841603, 1e-8, "predicted fr (whisker(7) REFERENCE VALUES)");
		ok(m.stiffness_agree && !(m.warn.mask & (1u << WHISKER_W10)), "static and dynamic K agree");
		ok(whisker_fit_module(&sc, &rd, 1.3 * J, 0, 0, &m, &e) == 0 && !m.stiffness_agree &&
		   (m.warn.mask & (1u << WHISKER_W10)), "30 %% J mismatch flagged (z = %.3g)", m.z_K);
	}
	return tap_done();
}
