/* test_fit_ringdown.c - ring-down fit against seeded synthetic logs with
 * known truth (tests/gen/synth.h, closed forms; not the library). */
#include "whisker.h"
#include "tap.h"
#include "../gen/synth.h"
#include "../stat/rd_protocols.h" /* rdp_protocol: the seeded protocols */
#include "warnings_internal.h"

#include <stdlib.h>
#include <string.h>

static double *T, *Y;

static synth_ringdown_p ef10(double fs, double dur)
{
	/* reading A EF10 in water: fn = 64.82 Hz, zeta = 0.06222 */
	synth_ringdown_p p = { fs, (size_t)(fs * dur), 0, 0.01, 64.82, 0.06222,
	                       0, 0, 20, 0, 0, 1 };
	return p;
}

static int fit(const synth_ringdown_p *p, whisker_rd_fit *r)
{
	whisker_rd_opts o;
	whisker_error e;
	whisker_rd_defaults(&o);
	synth_ringdown(p, T, Y);
	whisker_status st = whisker_fit_ringdown(T, Y, p->n, &o, r, &e);
	if (st)
		printf("# fit failed: %s\n", e.msg);
	return st;
}

/* Over nseeds realisations: every fit succeeds, errors within 4.5
 * reported standard errors; with strict, also sigma within 2 % and wd
 * within 0.2 % (the accuracy criterion). */
static void check(synth_ringdown_p p, int nseeds, int strict, const char *what)
{
	whisker_rd_fit r;
	double zs = 0, zw = 0, es = 0, ew = 0, us = 0;
	int fails = 0;
	for (int k = 0; k < nseeds; k++) {
		p.seed = p.seed * 7919 + (uint64_t)k + 1;
		if (fit(&p, &r)) {
			fails++;
			continue;
		}
		double ds = r.sigma - synth_sigma(&p), dw = r.wd - synth_wd(&p);
		zs = fmax(zs, fabs(ds) / r.u_sigma);
		zw = fmax(zw, fabs(dw) / r.u_wd);
		es = fmax(es, fabs(ds) / synth_sigma(&p));
		ew = fmax(ew, fabs(dw) / synth_wd(&p));
		us = fmax(us, r.u_sigma / r.sigma);
	}
	int good = !fails && zs <= 4.5 && zw <= 4.5 && (!strict || (es <= 0.02 && ew <= 0.002));
	ok(good, "%s (%d seeds): max |err| sigma %.3g %%, wd %.3g %%; max |z| %.2f, %.2f; u_sigma <= %.3g %%%s",
	   what, nseeds, 100 * es, 100 * ew, zs, zw, 100 * us, strict ? "; need 2 %, 0.2 %" : "");
}

/* Release detection over n seeded protocols at snr dB: the fraction of
 * sigma and wd inside their 95 % intervals, the worst |z|, the release
 * time within the reported stretch [t_release, t0] (+ 3 samples; a
 * clipped release may be seen up to half a period late). */
static void check_protocols(int n, double snr)
{
	synth_rng g;
	int fits = 0, refused = 0, in_s = 0, in_w = 0, in_t = 0, nt = 0, bad1 = 0;
	double zs_max = 0, zw_max = 0, z1_max = 0, terr_max = 0;
	synth_seed(&g, 12345);
	for (int k = 0; k < n; k++) {
		synth_protocol_p p = rdp_protocol(k, snr, &g);
		synth_protocol_truth tr = synth_protocol(&p, T, Y);
		whisker_rd_fit r;
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		whisker_status st = whisker_fit_ringdown(T, Y, p.n, &o, &r, &e);
		if (st == WHISKER_ENOSOLUTION) {
			refused++;
			continue;
		}
		if (st || r.model != WHISKER_RD_OSCILLATING) {
			bad1++;
			printf("# protocol %d: status %d model %d\n", k, st, r.model);
			continue;
		}
		fits++;
		double zs = (r.sigma - tr.sigma) / r.u_sigma, zw = (r.wd - tr.wd) / r.u_wd;
		in_s += fabs(zs) <= 1.959964;
		in_w += fabs(zw) <= 1.959964;
		zs_max = fmax(zs_max, fabs(zs));
		zw_max = fmax(zw_max, fabs(zw));
		if (p.ncontact == 1)
			z1_max = fmax(z1_max, fmax(fabs(zs), fabs(zw)));
		double terr = r.t_release - tr.t_release, tol = r.t0 - r.t_release + 3 / p.fs;
		int t_ok = fabs(terr) <= tol || (p.clip > 0 && terr > 0 && terr <= tol + 0.5 / p.fn);
		in_t += t_ok;
		nt++;
		terr_max = fmax(terr_max, fabs(terr) * p.fn);
		if (fabs(zs) > 4 || fabs(zw) > 4 || !t_ok)
			printf("# protocol %d (fs %g, fn %.3g, zeta %.3g, hold %.2g s, %s, %d contacts, clip %g): z %.2f %.2f, t_release %.5f (truth %.5f, window from %.5f)\n",
			       k, p.fs, p.fn, p.zeta, p.t_hold, p.moving ? "moving" : "at rest", p.ncontact,
			       p.clip, zs, zw, r.t_release, tr.t_release, r.t0);
	}
	printf("# %g dB, %d protocols: %d fitted, %d refused (exit 1); sigma in its 95 %% interval %d/%d (%.1f %%), wd %d/%d (%.1f %%); worst |z| sigma %.2f, wd %.2f (single contact %.2f); t_release within the reported stretch %d/%d, worst %.3g periods\n",
	       snr, n, fits, refused, in_s, fits, 100.0 * in_s / fits, in_w, fits, 100.0 * in_w / fits,
	       zs_max, zw_max, z1_max, in_t, nt, terr_max);
	ok(bad1 == 0, "%g dB protocols: every record fits oscillating or is refused (%d other)", snr, bad1);
	ok(refused <= n / 50, "%g dB protocols: at most 2 %% refused (%d/%d)", snr, refused, n);
	ok(in_s >= 0.9 * fits && in_w >= 0.9 * fits,
	   "%g dB protocols: sigma and wd inside their 95 %% intervals in >= 90 %% (%.1f %%, %.1f %%)",
	   snr, 100.0 * in_s / fits, 100.0 * in_w / fits);
	ok(z1_max <= 4.5, "%g dB protocols, one contact: worst |z| %.2f <= 4.5", snr, z1_max);
	/* several contacts too: a second contact that barely shows (released
	 * while moving, about as large as the free swing it interrupts) once
	 * gave sigma 10 u off with the release at the first contact */
	ok(fmax(zs_max, zw_max) <= 4.5, "%g dB protocols, any contacts: worst |z| %.2f <= 4.5",
	   snr, fmax(zs_max, zw_max));
	ok(in_t >= 0.85 * nt, "%g dB protocols: t_release within [t_release, t0] + 3 samples of the truth in %d/%d",
	   snr, in_t, nt);
}

int main(void)
{
	size_t nmax = 1100000;
	T = malloc(nmax * sizeof *T);
	Y = malloc(nmax * sizeof *Y);
	whisker_rd_fit r;

	/* 1. clean EF10 record: exact recovery */
	{
		synth_ringdown_p p = ef10(5000, 1.0);
		p.snr_db = INFINITY;
		ok(fit(&p, &r) == 0, "clean EF10 ring-down fits");
		is_rel(r.sigma, synth_sigma(&p), 1e-6, "clean sigma");
		is_rel(r.wd, synth_wd(&p), 1e-8, "clean wd");
		is_rel(r.zeta, p.zeta, 1e-6, "clean zeta");
		is_rel(r.fn, p.fn, 1e-8, "clean fn");
		is_rel(r.ts, 4 / synth_sigma(&p), 1e-6, "clean ts = 4/sigma (eq 8)");
		is_rel(r.logdec, 2 * M_PI * synth_sigma(&p) / synth_wd(&p), 1e-6, "clean log decrement");
		ok(r.model == WHISKER_RD_OSCILLATING && r.uniform, "oscillating model, uniform recurrence");
	}
	/* 2. bias and coverage over 200 realisations at 20 dB */
	{
		int N = 200, cs = 0, cw = 0;
		double ss = 0, ss2 = 0, sw = 0, sw2 = 0, us = 0, uw = 0;
		synth_ringdown_p p = ef10(5000, 0.6);
		double s0 = synth_sigma(&p), w0 = synth_wd(&p);
		int fails = 0;
		for (int k = 0; k < N; k++) {
			p.seed = 1000 + (uint64_t)k;
			p.offset = 0.002; p.drift = 0.001;
			if (fit(&p, &r)) {
				fails++;
				continue;
			}
			double ds = r.sigma - s0, dw = r.wd - w0;
			ss += ds; ss2 += ds * ds; sw += dw; sw2 += dw * dw;
			us += r.u_sigma; uw += r.u_wd;
			cs += fabs(ds) <= 1.959964 * r.u_sigma;
			cw += fabs(dw) <= 1.959964 * r.u_wd;
		}
		int m = N - fails;
		ok(fails == 0, "200 realisations all fit (%d failed)", fails);
		double ms = ss / m, sds = sqrt(ss2 / m - ms * ms), mw = sw / m, sdw = sqrt(sw2 / m - mw * mw);
		double sems = sds / sqrt(m), semw = sdw / sqrt(m);
		printf("# sigma: mean bias %.4g 1/s (%.3g %%), SEM %.4g, scatter %.4g, mean u %.4g\n",
		       ms, 100 * ms / s0, sems, sds, us / m);
		printf("# wd: mean bias %.4g rad/s (%.3g %%), SEM %.4g, scatter %.4g, mean u %.4g\n",
		       mw, 100 * mw / w0, semw, sdw, uw / m);
		ok(fabs(ms) <= 2 * sems, "sigma unbiased: |bias| %.3g <= 2 SEM %.3g", fabs(ms), 2 * sems);
		ok(fabs(mw) <= 2 * semw, "wd unbiased: |bias| %.3g <= 2 SEM %.3g", fabs(mw), 2 * semw);
		ok(cs >= 0.90 * m && cs <= 0.98 * m, "sigma 95 %% interval covers truth in %d/%d", cs, m);
		ok(cw >= 0.90 * m && cw <= 0.98 * m, "wd 95 %% interval covers truth in %d/%d", cw, m);
		ok(fabs(sds / (us / m) - 1) < 0.15, "sigma scatter %.3g matches reported u %.3g", sds, us / m);
	}
	/* 3. offset, drift, pre-trigger stretch and one clipped peak at 20 dB */
	{
		/* EF30 in water (fn 92.3 Hz, zeta 0.0143) logged at 20 kHz for 1 s */
		synth_ringdown_p p = ef10(20000, 1.0);
		p.fn = 92.30; p.zeta = 0.01430;
		p.t_pre = 0.15; p.offset = 0.004; p.drift = -0.003; p.clip = 0.9; p.seed = 7;
		check(p, 20, 1, "EF30, 20 dB, offset+drift+pretrigger+clipped peak");
		/* EF10 (zeta 0.062) at 20 kHz: fewer cycles, u_sigma ~ 1 % */
		synth_ringdown_p p10 = ef10(20000, 1.0);
		p10.t_pre = 0.15; p10.offset = 0.004; p10.drift = -0.003; p10.clip = 0.9; p10.seed = 8;
		check(p10, 20, 0, "EF10, 20 dB, offset+drift+pretrigger+clipped peak");
		whisker_rd_fit q;
		fit(&p, &q);
		ok(q.n_clipped > 0 || q.t0 > p.t_pre, "clipped samples excluded (%zu) and free decay after the kick (t0 = %.4f s)",
		   q.n_clipped, q.t0);
		is_rel(q.offset + q.drift * (0 - q.t0), p.offset, 0.2, "offset at t = 0");
	}
	/* 4. sampling 200 Hz .. 20 kHz (fn 8 Hz at 200 Hz) */
	{
		double fsv[] = { 200, 1000, 5000, 20000 };
		for (int k = 0; k < 4; k++) {
			synth_ringdown_p p = ef10(fsv[k], 1.0);
			if (fsv[k] < 1000)
				p.fn = 8, p.n = (size_t)(fsv[k] * 6);
			p.t_pre = 0.05; p.offset = 0.003; p.drift = 0.002; p.seed = 11 + (uint64_t)k;
			char what[64];
			snprintf(what, sizeof what, "fs = %g Hz, fn = %g Hz", fsv[k], p.fn);
			check(p, 5, 0, what);
		}
	}
	/* 5. zeta 0.005 .. 0.5 */
	{
		double zv[] = { 0.005, 0.02, 0.1, 0.3, 0.5 };
		for (int k = 0; k < 5; k++) {
			synth_ringdown_p p = ef10(5000, 1.0);
			p.zeta = zv[k];
			if (zv[k] < 0.01)
				p.n = 5000 * 4;
			p.t_pre = 0.05; p.offset = 0.003; p.drift = 0.002; p.seed = 21 + (uint64_t)k;
			char what[64];
			snprintf(what, sizeof what, "zeta = %g", zv[k]);
			check(p, 5, 0, what);
		}
	}
	/* 6. non-uniform timestamps */
	{
		synth_ringdown_p p = ef10(5000, 1.0);
		p.jitter = 0.5; p.t_pre = 0.05; p.seed = 31;
		check(p, 5, 0, "jittered timestamps");
		fit(&p, &r);
		ok(!r.uniform, "non-uniform time detected (direct evaluation)");
	}
	/* 7. with J and K: B, K_dyn, J_eff */
	{
		synth_ringdown_p p = ef10(5000, 1.0);
		p.snr_db = INFINITY;
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		o.J = 2.170353655e-5; o.u_J = 0;
		o.K = 3.6000324; o.u_K = 0;
		o.b2ell2 = 0;
		synth_ringdown(&p, T, Y);
		ok(whisker_fit_ringdown(T, Y, p.n, &o, &r, &e) == 0, "fit with J and K");
		double wn = 2 * M_PI * p.fn;
		is_rel(r.B, 2 * o.J * p.zeta * wn, 1e-6, "B = 2 J sigma");
		is_rel(r.K_dyn, o.J * wn * wn, 1e-8, "K_dyn = J wn^2");
		is_rel(r.J_eff, o.K / (wn * wn), 1e-8, "J_eff = K/wn^2");
		is_rel(r.B_K, 2 * o.K / (wn * wn) * p.zeta * wn, 1e-6, "B from K");
		o.J_from_geometry = 1;
		whisker_fit_ringdown(T, Y, p.n, &o, &r, &e);
		ok(r.warn.mask & (1u << WHISKER_W12), "W12 when J comes from the default geometry");
	}
	/* 8. overdamped: exponential model, said so (W03 severe) */
	{
		size_t n = 4000;
		synth_rng g;
		synth_seed(&g, 5);
		for (size_t i = 0; i < n; i++) {
			T[i] = i / 2000.0;
			double s1 = 10, s2 = 200; /* overdamped: two real roots */
			Y[i] = 0.01 * (exp(-s1 * T[i]) - 0.2 * exp(-s2 * T[i])) + 1e-5 * synth_gauss(&g);
		}
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		int st = whisker_fit_ringdown(T, Y, n, &o, &r, &e);
		ok(st == 0 && r.model == WHISKER_RD_EXPONENTIAL && (r.warn.severe & (1u << WHISKER_W03)),
		   "overdamped record: exponential model with severe W03 (sigma %.4g)", r.sigma);
		ok(!isfinite(r.zeta) && !isfinite(r.B), "no zeta or B from an exponential fit");
		o.allow_exponential = 0;
		st = whisker_fit_ringdown(T, Y, n, &o, &r, &e);
		ok(st == WHISKER_ENOSOLUTION && e.msg[0], "strict: no solution with a reason (%s)", e.msg);
	}
	/* 9. bad input */
	{
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		double t3[20], y3[20];
		for (int i = 0; i < 20; i++) { t3[i] = i; y3[i] = 1; }
		ok(whisker_fit_ringdown(t3, y3, 20, &o, &r, &e) == WHISKER_ENOSOLUTION, "constant signal: no solution (%s)", e.msg);
		t3[5] = t3[4];
		ok(whisker_fit_ringdown(t3, y3, 20, &o, &r, &e) == WHISKER_EDATA, "repeated time: data error (%s)", e.msg);
		ok(whisker_fit_ringdown(t3, y3, 5, &o, &r, &e) == WHISKER_EDATA, "too short: data error");
	}
	/* 10. 1e6 samples: fast path agrees with truth */
	{
		synth_ringdown_p p = ef10(1e6, 1.0);
		p.t_pre = 0.01; p.offset = 0.001; p.drift = 0.001; p.seed = 99;
		check(p, 1, 1, "1e6 samples");
	}
	/* 11. held, ramped and released (issue: the free decay starts at the
	 * release, not at the largest excursion) */
	{
		/* the records: sigma 5 at 2 kHz, 40 dB and 25 dB, 18 Hz */
		double snrs[] = { 40, 25 };
		for (int j = 0; j < 2; j++) {
			double zs = 0, zw = 0;
			int fails = 0;
			for (int k = 0; k < 10; k++) {
				synth_protocol_p p = { 2000, 6000, 18, 5 / (2 * M_PI * 18), 0.01, 0.002,
				                       snrs[j], 0, 1, 0.2, 0.25, 0.5, 0.05, 1.5, 0.3, 0, 1,
				                       (uint64_t)(40 + k), 0 };
				synth_protocol_truth tr = synth_protocol(&p, T, Y);
				whisker_rd_opts o;
				whisker_error e;
				whisker_rd_defaults(&o);
				if (whisker_fit_ringdown(T, Y, p.n, &o, &r, &e)) {
					fails++;
					continue;
				}
				zs = fmax(zs, fabs(r.sigma - tr.sigma) / r.u_sigma);
				zw = fmax(zw, fabs(r.wd - tr.wd) / r.u_wd);
			}
			ok(!fails && zs <= 4 && zw <= 4,
			   "ramp, hold 0.5 s, release at rest, %g dB, sigma 5/s: 10 seeds within 4 u (max |z| %.2f, %.2f)",
			   snrs[j], zs, zw);
		}
		check_protocols(160, 40);
		check_protocols(160, 25);
		/* --from given: no release detected */
		synth_protocol_p p = rdp_protocol(0, 40, &(synth_rng){ { 1, 2, 3, 4 }, 0, 0 });
		synth_protocol_truth tr = synth_protocol(&p, T, Y);
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		o.t_from = tr.t_release + 0.01;
		ok(whisker_fit_ringdown(T, Y, p.n, &o, &r, &e) == 0 && isnan(r.t_release) &&
		   r.t0 >= o.t_from, "with --from: the window starts there, t_release not detected");
	}
	/* 12. records without an identifiable ring-down are refused */
	{
		double fsv[] = { 200, 1000, 5000, 20000 };
		int refused = 0, tot = 0;
		for (int k = 0; k < 4; k++)
			for (uint64_t sd = 1; sd <= 5; sd++) {
				synth_rng g;
				synth_seed(&g, sd * 31 + (uint64_t)k);
				size_t n = (size_t)fsv[k];
				for (size_t i = 0; i < n; i++) {
					T[i] = (double)i / fsv[k];
					Y[i] = 0.003 + 1e-3 * synth_gauss(&g);
				}
				whisker_rd_opts o;
				whisker_error e;
				whisker_rd_defaults(&o);
				tot++;
				whisker_status st = whisker_fit_ringdown(T, Y, n, &o, &r, &e);
				refused += st == WHISKER_ENOSOLUTION;
				if (st != WHISKER_ENOSOLUTION)
					printf("# noise at %g Hz, seed %d: status %d, model %d, sigma %g, fd %g +- %g, r2 %g\n",
					       fsv[k], (int)sd, st, r.model, r.sigma, r.fd, r.u_fd, r.r2);
			}
		ok(refused == tot, "pure noise, 200 Hz .. 20 kHz: refused in %d/%d", refused, tot);
		/* the 10 dB record of a 600 Hz, zeta 0.2 mode at 20 kHz:
		 * fit within the errors or refuse */
		int fitted = 0, wrong = 0, said = 0;
		for (int k = 0; k < 40; k++) {
			synth_ringdown_p p = { 20000, 20000, 0.05, 0.01, 600, 0.2, 0.001, 0.002, 10, 0, 0,
			                       (uint64_t)(500 + k) };
			synth_ringdown(&p, T, Y);
			whisker_rd_opts o;
			whisker_error e;
			whisker_rd_defaults(&o);
			whisker_status st = whisker_fit_ringdown(T, Y, p.n, &o, &r, &e);
			if (st == WHISKER_ENOSOLUTION) {
				said += strstr(e.msg, "no identifiable ring-down") != NULL;
				continue;
			}
			fitted++;
			printf("# 600 Hz seed %d: status %d model %d sigma %g +- %g (%g), wd %g +- %g (%g)\n", k, st, r.model,
			       r.sigma, r.u_sigma, synth_sigma(&p), r.wd, r.u_wd, synth_wd(&p));
			if (st || r.model != WHISKER_RD_OSCILLATING ||
			    fabs(r.sigma - synth_sigma(&p)) > 4 * r.u_sigma ||
			    fabs(r.wd - synth_wd(&p)) > 4 * r.u_wd)
				wrong++;
		}
		ok(wrong == 0, "600 Hz, zeta 0.2, 10 dB at 20 kHz: %d of 40 fitted, %d outside 4 u (the rest refused, %d as no identifiable ring-down)",
		   fitted, wrong, said);
		synth_rng g;
		synth_seed(&g, 3);
		for (size_t i = 0; i < 20000; i++) {
			T[i] = i / 20000.0;
			Y[i] = 1e-3 * synth_gauss(&g);
		}
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		whisker_status st = whisker_fit_ringdown(T, Y, 20000, &o, &r, &e);
		ok(st == WHISKER_ENOSOLUTION && e.msg[0],
		   "pure noise at 20 kHz: no solution with a reason (%s)", e.msg);
	}
	/* 13. warning texts */
	{
		/* amplitude-dependent damping (sigma from 40 to 10 1/s along the
		 * record) at a poor SNR: W10 for both reasons, said once */
		synth_rng g;
		synth_seed(&g, 17);
		size_t n = 560;
		for (size_t i = 0; i < n; i++) {
			/* sampled at 500 Hz < 20 fd; sigma from 8 to 0.3 1/s */
			double t = i / 500.0, tau = t - 0.02, ph = 8 * tau - 3.5 * tau * tau;
			T[i] = t;
			Y[i] = (tau >= 0 ? 0.01 * exp(-ph) * sin(2 * M_PI * 40 * tau) : 0) +
			       1e-5 * synth_gauss(&g);
		}
		whisker_rd_opts o;
		whisker_error e;
		whisker_rd_defaults(&o);
		whisker_status st = whisker_fit_ringdown(T, Y, n, &o, &r, &e);
		const char *w10 = r.warn.text[WHISKER_W10], *q = w10;
		int nsay = 0;
		while ((q = strstr(q, "do not trust the fit")))
			nsay++, q++;
		printf("# W10: %s\n", w10);
		ok(st == 0 && (r.warn.mask & (1u << WHISKER_W10)) && nsay == 1 &&
		   strstr(w10, "sigma changes") && strstr(w10, "sampling"),
		   "W10 names both reasons and says \"do not trust the fit\" once");
		/* W03 on a very light damping: the same text as a design's */
		synth_ringdown_p p = ef10(5000, 4.0);
		p.zeta = 0.0008;
		p.snr_db = 40;
		fit(&p, &r);
		whisker_warnings wm = { 0 };
		whisker_warn_zeta_(&wm, r.zeta, r.ts);
		ok((r.warn.mask & (1u << WHISKER_W03)) && !strcmp(r.warn.text[WHISKER_W03], wm.text[WHISKER_W03]),
		   "W03 (zeta %.3g): %s", r.zeta, r.warn.text[WHISKER_W03]);
	}
	free(T);
	free(Y);
	return tap_done();
}
