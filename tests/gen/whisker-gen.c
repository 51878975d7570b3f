/* whisker-gen.c - seeded synthetic lab logs for tests, benchmarks and the
 * shipped examples (closed forms in synth.h; independent of libwhisker).
 *
 *   whisker-gen impulse [key=value ...]   t[s],theta[rad] ring-down
 *   whisker-gen scale   [key=value ...]   angle[rad],load[g],phase
 *   whisker-gen protocol [key=value ...]  t[s],SIGNAL ramp-hold-release
 *   whisker-gen bench   [key=value ...]   angle[rad],v[V],phase,sweep
 *   whisker-gen tow     [key=value ...]   run,U[m/s],v[V] (steady runs)
 *   whisker-gen towraw  [key=value ...]   t[s],U[m/s],v[V] (raw record)
 *   whisker-gen stream  [key=value ...]   t[s],v[V],U_true[m/s]
 *   whisker-gen flow    [key=value ...]   t[s],U[m/s] flow record
 *
 * impulse keys: fs n t_pre A fn zeta offset drift snr clip jitter rho seed
 * scale keys:   K T0 hyst arm theta_max npts quant_g noise_g seed
 * protocol keys (synth_protocols.h): fs n fn zeta offset drift snr clip
 *   contacts t_start t_ramp t_hold hold prev gap moving kick seed, and
 *   unit=rad|deg|mm|V|mV (theta[rad], theta[deg], x[mm] of a 18 mm lever,
 *   v[V] or v[mV] of a 10 V/rad sensor)
 * bench keys:   C ell v0 quad hyst theta_max npts nsweeps noise seed
 * tow keys:     a v0 U_lo U_hi nspeeds repeats reverse noise noise_rel seed
 * towraw keys:  a v0 speeds=u1,u2,... fs accel hold rest noise noise_U seed
 * stream keys:  a v0 U0 U1 f fs n noise seed (closed forms: synth_calib.h)
 * flow keys:    fs n U0 Ua fa reverse noise jitter seed (synth_flow.h)
 * The comment header records the command and the true parameters. */
#include "synth.h"
#include "synth_protocols.h"
#include "synth_calib.h"
#include "synth_flow.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int set(const char *kv, const char *key, double *v)
{
	size_t n = strlen(key);
	if (strncmp(kv, key, n) || kv[n] != '=')
		return 0;
	char *end;
	*v = strtod(kv + n + 1, &end);
	if (*end) {
		fprintf(stderr, "whisker-gen: bad number in %s\n", kv);
		exit(64);
	}
	return 1;
}

static void banner(int argc, char **argv)
{
	printf("# SYNTHETIC log made by tests/gen/whisker-gen (closed form, seeded), not a measurement\n# command: whisker-gen");
	for (int i = 1; i < argc; i++)
		printf(" %s", argv[i]);
	printf("\n");
}

/* Ramp-hold-release protocols (synth_protocols.h); nothing is written
 * before the keys are read. */
static int protocol(int argc, char **argv)
{
	static const struct { const char *unit, *col; double scale; } units[] = {
		{ "rad", "theta[rad]", 1 }, { "deg", "theta[deg]", 180 / M_PI },
		{ "mm", "x[mm]", 18 }, { "V", "v[V]", 10 }, { "mV", "v[mV]", 1e4 },
	};
	double fs = 5000, n = 10000, fn = 18, zeta = 0.02, off = 0, drift = 0, snr = 40, clip = 0,
	       nc = 1, t_start = 0.1, t_ramp = 0.3, t_hold = 0.4, hold = 0.05, prev = 1.5, gap = 0.5,
	       moving = 0, kick = 0, seed = 1;
	int u = 0;
	for (int i = 2; i < argc; i++) {
		if (!strncmp(argv[i], "unit=", 5)) {
			size_t k = 0;
			while (k < sizeof units / sizeof *units && strcmp(argv[i] + 5, units[k].unit))
				k++;
			if (k == sizeof units / sizeof *units) {
				fprintf(stderr, "whisker-gen: unknown unit %s\n", argv[i]);
				return 64;
			}
			u = (int)k;
			continue;
		}
		if (!(set(argv[i], "fs", &fs) || set(argv[i], "n", &n) || set(argv[i], "fn", &fn) ||
		      set(argv[i], "zeta", &zeta) || set(argv[i], "offset", &off) ||
		      set(argv[i], "drift", &drift) || set(argv[i], "snr", &snr) ||
		      set(argv[i], "clip", &clip) || set(argv[i], "contacts", &nc) ||
		      set(argv[i], "t_start", &t_start) || set(argv[i], "t_ramp", &t_ramp) ||
		      set(argv[i], "t_hold", &t_hold) || set(argv[i], "hold", &hold) ||
		      set(argv[i], "prev", &prev) || set(argv[i], "gap", &gap) ||
		      set(argv[i], "moving", &moving) || set(argv[i], "kick", &kick) ||
		      set(argv[i], "seed", &seed))) {
			fprintf(stderr, "whisker-gen: unknown key %s\n", argv[i]);
			return 64;
		}
	}
	synth_protocol_p p = { fs, (size_t)n, fn, zeta, off, drift, snr, clip, (int)nc, t_start,
	                       t_ramp, t_hold, hold, prev, gap, moving != 0, units[u].scale,
	                       (uint64_t)seed, kick != 0 };
	double *t = malloc(p.n * sizeof *t), *y = malloc(p.n * sizeof *y);
	if (!t || !y)
		return 71;
	synth_protocol_truth tr = synth_protocol(&p, t, y);
	banner(argc, argv);
	if (p.kick)
		printf("# truth: %d contact(s), the last a tap at t = %.17g s (the earlier ramped in %g s%s)\n",
		       p.ncontact, tr.t_release, t_ramp, p.moving ? " and let go moving" : ", held, let go at rest");
	else
		printf("# truth: %d contact(s), each ramped in %g s%s; the last released at t = %.17g s\n",
		       p.ncontact, t_ramp, p.moving ? " and let go moving" : ", held, let go at rest", tr.t_release);
	printf("# truth: free decay from x0 = %.17g rad, v0 = %.17g rad/s about offset + drift t\n",
	       tr.x0, tr.v0);
	printf("# truth: fn = %.17g Hz, zeta = %.17g, sigma = %.17g 1/s, wd = %.17g rad/s, fd = %.17g Hz\n",
	       fn, zeta, tr.sigma, tr.wd, tr.wd / (2 * M_PI));
	printf("# truth: offset = %.17g rad, drift = %.17g rad/s, SNR = %g dB (RMS of hold), clip = %g, signal x %.17g\n",
	       off, drift, snr, clip, units[u].scale);
	printf("t[s],%s\n", units[u].col);
	for (size_t i = 0; i < p.n; i++)
		printf("%.9g,%.9g\n", t[i], y[i]);
	free(t);
	free(y);
	return ferror(stdout) || fflush(stdout) ? 74 : 0;
}

static void unknown(const char *kv)
{
	fprintf(stderr, "whisker-gen: unknown key %s\n", kv);
	exit(64);
}

/* the calibration logs (synth_calib.h); nothing is written before the
 * keys are read */
static int gen_calib(int kind, int argc, char **argv)
{
	if (kind == 2) {
		double C = 25, ell = 0.018, v0 = 0.1, quad = 0, hyst = 0, tmax = 0.27, npts = 10, nsw = 3,
		       noise = 1e-4, seed = 1;
		for (int i = 2; i < argc; i++)
			if (!(set(argv[i], "C", &C) || set(argv[i], "ell", &ell) || set(argv[i], "v0", &v0) ||
			      set(argv[i], "quad", &quad) || set(argv[i], "hyst", &hyst) ||
			      set(argv[i], "theta_max", &tmax) || set(argv[i], "npts", &npts) ||
			      set(argv[i], "nsweeps", &nsw) || set(argv[i], "noise", &noise) || set(argv[i], "seed", &seed)))
				unknown(argv[i]);
		if (npts < 2 || nsw < 1) {
			fprintf(stderr, "whisker-gen: bench needs npts >= 2 and nsweeps >= 1\n");
			return 64;
		}
		synth_bench_p p = { C, ell, v0, quad, hyst, tmax, (size_t)npts, (size_t)nsw, noise, (uint64_t)seed };
		size_t m = synth_bench_rows(&p);
		double *th = malloc(m * sizeof *th), *v = malloc(m * sizeof *v);
		int *ph = malloc(m * sizeof *ph);
		long *sw = malloc(m * sizeof *sw);
		if (!th || !v || !ph || !sw)
			return 71;
		synth_bench(&p, th, v, ph, sw);
		banner(argc, argv);
		printf("# truth: v = v0 + C l angle + quad angle^2 (+ hyst sin(pi angle/theta_max) unloading) + N(0, noise^2)\n");
		printf("# truth: C = %.17g V/m, l = %.17g m (slope C l = %.17g V/rad), v0 = %.17g V, quad = %.17g V/rad2, hyst = %.17g V, noise = %g V\n",
		       C, ell, C * ell, v0, quad, hyst, noise);
		printf("angle[rad],v[V],phase,sweep\n");
		for (size_t i = 0; i < m; i++)
			printf("%.9g,%.12g,%s,%ld\n", th[i], v[i], ph[i] > 0 ? "load" : "unload", sw[i]);
		free(th); free(v); free(ph); free(sw);
	} else if (kind == 3) {
		double a = 3e-3, v0 = 0.05, lo = 0.1, hi = 1.0, ns = 10, rep = 3, rev = 0, noise = 2e-5, nrel = 0, seed = 1;
		for (int i = 2; i < argc; i++)
			if (!(set(argv[i], "a", &a) || set(argv[i], "v0", &v0) || set(argv[i], "U_lo", &lo) ||
			      set(argv[i], "U_hi", &hi) || set(argv[i], "nspeeds", &ns) || set(argv[i], "repeats", &rep) ||
			      set(argv[i], "reverse", &rev) || set(argv[i], "noise", &noise) ||
			      set(argv[i], "noise_rel", &nrel) || set(argv[i], "seed", &seed)))
				unknown(argv[i]);
		if (ns < 1 || rep < 1) {
			fprintf(stderr, "whisker-gen: tow needs nspeeds >= 1 and repeats >= 1\n");
			return 64;
		}
		synth_tow_p p = { a, v0, lo, hi, (size_t)ns, (size_t)rep, rev != 0, noise, nrel, (uint64_t)seed };
		size_t m = synth_tow_rows(&p);
		double *U = malloc(m * sizeof *U), *v = malloc(m * sizeof *v);
		long *run = malloc(m * sizeof *run);
		if (!U || !v || !run)
			return 71;
		synth_tow(&p, U, v, run);
		banner(argc, argv);
		printf("# truth: v = v0 + a U|U| + N(0, noise^2 + (noise_rel a U^2)^2), one row per steady run, shuffled\n");
		printf("# truth: a = %.17g V s2/m2, v0 = %.17g V, noise = %g V, noise_rel = %g\n", a, v0, noise, nrel);
		printf("run,U[m/s],v[V]\n");
		for (size_t i = 0; i < m; i++)
			printf("%ld,%.9g,%.12g\n", run[i], U[i], v[i]);
		free(U); free(v); free(run);
	} else if (kind == 4) {
		double a = 3e-3, v0 = 0.05, fs = 50, acc = 0.5, hold = 8, rest = 5, noise = 1e-4, nu = 1e-3, seed = 1;
		double sp[64] = { 0.2, 0.4, 0.6, 0.8, 1.0 };
		size_t nsp = 5;
		for (int i = 2; i < argc; i++) {
			if (!strncmp(argv[i], "speeds=", 7)) {
				char *q = argv[i] + 7, *e;
				nsp = 0;
				while (*q && nsp < 64) {
					sp[nsp++] = strtod(q, &e);
					if (e == q || (*e && *e != ',')) {
						fprintf(stderr, "whisker-gen: bad speeds list %s\n", argv[i]);
						return 64;
					}
					q = *e ? e + 1 : e;
				}
				continue;
			}
			if (!(set(argv[i], "a", &a) || set(argv[i], "v0", &v0) || set(argv[i], "fs", &fs) ||
			      set(argv[i], "accel", &acc) || set(argv[i], "hold", &hold) || set(argv[i], "rest", &rest) ||
			      set(argv[i], "noise", &noise) || set(argv[i], "noise_U", &nu) || set(argv[i], "seed", &seed)))
				unknown(argv[i]);
		}
		synth_towraw_p p = { a, v0, sp, nsp, fs, acc, hold, rest, noise, nu, (uint64_t)seed };
		size_t m = synth_towraw_rows(&p);
		double *t = malloc(m * sizeof *t), *U = malloc(m * sizeof *U), *v = malloc(m * sizeof *v);
		if (!t || !U || !v)
			return 71;
		synth_towraw(&p, t, U, v);
		banner(argc, argv);
		printf("# truth: rest %g s, then per speed a ramp at %g m/s2, a hold of %g s, a ramp down, a rest of %g s\n", rest, acc, hold, rest);
		printf("# truth: v = v0 + a U|U| + N(0, noise^2) (U without its noise); a = %.17g V s2/m2, v0 = %.17g V, noise = %g V, noise_U = %g m/s\n",
		       a, v0, noise, nu);
		printf("# truth: speeds");
		for (size_t i = 0; i < nsp; i++)
			printf(" %g", sp[i]);
		printf(" m/s\nt[s],U[m/s],v[V]\n");
		for (size_t i = 0; i < m; i++)
			printf("%.9g,%.9g,%.12g\n", t[i], U[i], v[i]);
		free(t); free(U); free(v);
	} else {
		double a = 3e-3, v0 = 0.05, U0 = 0.3, U1 = 0.5, f = 0.2, fs = 100, n = 2000, noise = 0, seed = 1;
		for (int i = 2; i < argc; i++)
			if (!(set(argv[i], "a", &a) || set(argv[i], "v0", &v0) || set(argv[i], "U0", &U0) ||
			      set(argv[i], "U1", &U1) || set(argv[i], "f", &f) || set(argv[i], "fs", &fs) ||
			      set(argv[i], "n", &n) || set(argv[i], "noise", &noise) || set(argv[i], "seed", &seed)))
				unknown(argv[i]);
		synth_stream_p p = { a, v0, U0, U1, f, fs, (size_t)n, noise, (uint64_t)seed };
		double *t = malloc(p.n * sizeof *t), *U = malloc(p.n * sizeof *U), *v = malloc(p.n * sizeof *v);
		if (!t || !U || !v)
			return 71;
		synth_stream(&p, t, v, U);
		banner(argc, argv);
		printf("# truth: U(t) = U0 + U1 sin(2 pi f t), v = v0 + a U|U| + N(0, noise^2)\n");
		printf("# truth: a = %.17g V s2/m2, v0 = %.17g V, U0 = %g m/s, U1 = %g m/s, f = %g Hz, noise = %g V\n",
		       a, v0, U0, U1, f, noise);
		printf("t[s],v[V],U_true[m/s]\n");
		for (size_t i = 0; i < p.n; i++)
			printf("%.9g,%.17g,%.17g\n", t[i], v[i], U[i]);
		free(t); free(U); free(v);
	}
	return ferror(stdout) || fflush(stdout) ? 74 : 0;
}

static int gen_flow(int argc, char **argv)
{
	double fs = 1000, n = 2001, U0 = 0.3, Ua = 0.1, fa = 3, rev = 0, noise = 0, jit = 0, seed = 1;
	for (int i = 2; i < argc; i++)
		if (!(set(argv[i], "fs", &fs) || set(argv[i], "n", &n) || set(argv[i], "U0", &U0) ||
		      set(argv[i], "Ua", &Ua) || set(argv[i], "fa", &fa) || set(argv[i], "reverse", &rev) ||
		      set(argv[i], "noise", &noise) || set(argv[i], "jitter", &jit) || set(argv[i], "seed", &seed))) {
			fprintf(stderr, "whisker-gen: unknown key %s\n", argv[i]);
			return 64;
		}
	if (!(fs > 0) || !(n >= 2) || !(jit >= 0 && jit < 1)) {
		fprintf(stderr, "whisker-gen: flow needs fs > 0, n >= 2 and 0 <= jitter < 1\n");
		return 64;
	}
	synth_flow_p p = { fs, (size_t)n, U0, Ua, fa, rev != 0, noise, jit, (uint64_t)seed };
	double *t = malloc(p.n * sizeof *t), *u = malloc(p.n * sizeof *u);
	if (!t || !u)
		return 71;
	synth_flow(&p, t, u);
	banner(argc, argv);
	printf("# truth: U = U0 c(t) + Ua sin(2 pi fa t) + noise, c = %s\n",
	       p.reverse ? "cos(2 pi t/T), T = span (reverses at T/4 and 3T/4)" : "1");
	printf("# truth: U0 = %.17g m/s, Ua = %.17g m/s, fa = %.17g Hz, span T = %.17g s, noise = %g m/s, jitter = %g\n",
	       U0, Ua, fa, synth_flow_span(&p), noise, jit);
	printf("t[s],U[m/s]\n");
	for (size_t i = 0; i < p.n; i++)
		printf("%.9g,%.9g\n", t[i], u[i]);
	free(t);
	free(u);
	return ferror(stdout) || fflush(stdout) ? 74 : 0;
}

int main(int argc, char **argv)
{
	static const char *const kinds[] = { "impulse", "scale", "bench", "tow", "towraw", "stream", "protocol", "flow", NULL };
	int kind = -1;
	for (int i = 0; argc >= 2 && kinds[i]; i++)
		if (!strcmp(argv[1], kinds[i]))
			kind = i;
	if (kind < 0) {
		fprintf(stderr, "usage: whisker-gen impulse|scale|protocol|bench|tow|towraw|stream|flow [key=value ...]\n");
		return 64;
	}
	if (!strcmp(argv[1], "protocol"))
		return protocol(argc, argv);
	if (!strcmp(argv[1], "flow"))
		return gen_flow(argc, argv);
	if (kind >= 2)
		return gen_calib(kind, argc, argv);
	banner(argc, argv);
	if (!strcmp(argv[1], "impulse")) {
		double fs = 5000, n = 5000, t_pre = 0.05, A = 0.01, fn = 64.82, zeta = 0.06222,
		       off = 0, drift = 0, snr = 40, clip = 0, jit = 0, seed = 1, rho = 0;
		for (int i = 2; i < argc; i++)
			if (!(set(argv[i], "fs", &fs) || set(argv[i], "n", &n) || set(argv[i], "t_pre", &t_pre) ||
			      set(argv[i], "A", &A) || set(argv[i], "fn", &fn) || set(argv[i], "zeta", &zeta) ||
			      set(argv[i], "offset", &off) || set(argv[i], "drift", &drift) ||
			      set(argv[i], "snr", &snr) || set(argv[i], "clip", &clip) ||
			      set(argv[i], "jitter", &jit) || set(argv[i], "seed", &seed) ||
			      set(argv[i], "rho", &rho))) {
				fprintf(stderr, "whisker-gen: unknown key %s\n", argv[i]);
				return 64;
			}
		if (!(rho >= 0 && rho < 1)) {
			fprintf(stderr, "whisker-gen: rho must lie in [0, 1)\n");
			return 64;
		}
		synth_ringdown_p p = { fs, (size_t)n, t_pre, A, fn, zeta, off, drift, snr, clip, jit, (uint64_t)seed, rho };
		double *t = malloc(p.n * sizeof *t), *y = malloc(p.n * sizeof *y);
		if (!t || !y)
			return 71;
		synth_ringdown(&p, t, y);
		printf("# truth: kick at t = %.17g s; theta = offset + drift t + A e^(-sigma tau) sin(wd tau), tau = t - t_pre\n", t_pre);
		printf("# truth: fn = %.17g Hz, zeta = %.17g, sigma = %.17g 1/s, wd = %.17g rad/s, fd = %.17g Hz\n",
		       fn, zeta, synth_sigma(&p), synth_wd(&p), synth_wd(&p) / (2 * M_PI));
		printf("# truth: A = %.17g rad, offset = %.17g rad, drift = %.17g rad/s, SNR = %g dB (RMS), clip = %g, jitter = %g\n",
		       A, off, drift, snr, clip, jit);
		if (rho > 0)
			printf("# truth: the noise is first-order autoregressive, lag-1 correlation rho = %g\n", rho);
		printf("t[s],theta[rad]\n");
		for (size_t i = 0; i < p.n; i++)
			printf("%.9g,%.9g\n", t[i], y[i]);
		free(t);
		free(y);
	} else {
		double K = 3.6000324, T0 = 0, hyst = 0, arm = 0.17, tmax = 0.27, npts = 28, qg = 1,
		       ng = 0.3, seed = 1;
		for (int i = 2; i < argc; i++)
			if (!(set(argv[i], "K", &K) || set(argv[i], "T0", &T0) || set(argv[i], "hyst", &hyst) ||
			      set(argv[i], "arm", &arm) || set(argv[i], "theta_max", &tmax) ||
			      set(argv[i], "npts", &npts) || set(argv[i], "quant_g", &qg) ||
			      set(argv[i], "noise_g", &ng) || set(argv[i], "seed", &seed))) {
				fprintf(stderr, "whisker-gen: unknown key %s\n", argv[i]);
				return 64;
			}
		synth_scale_p p = { K, T0, hyst, arm, tmax, (size_t)npts, qg * 1e-3, ng, (uint64_t)seed };
		size_t m = 2 * p.npts - 1;
		double *th = malloc(m * sizeof *th), *kg = malloc(m * sizeof *kg);
		int *ph = malloc(m * sizeof *ph);
		if (!th || !kg || !ph)
			return 71;
		synth_scale(&p, th, kg, ph);
		printf("# truth: torque = K angle + T0 (+ hyst on unloading); load = torque/(9.80665 arm), quantised to %g g\n", qg);
		printf("# truth: K = %.17g N m/rad, T0 = %.17g N m, hyst = %.17g N m, arm = %.17g m, noise %g g\n",
		       K, T0, hyst, arm, ng);
		printf("angle[rad],load[g],phase\n");
		for (size_t i = 0; i < m; i++)
			printf("%.6f,%.10g,%s\n", th[i], kg[i] * 1e3, ph[i] > 0 ? "load" : "unload");
		free(th);
		free(kg);
		free(ph);
	}
	return ferror(stdout) || fflush(stdout) ? 74 : 0;
}
