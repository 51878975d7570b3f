/* whisker-gen.c - seeded synthetic lab logs for tests, benchmarks and the
 * shipped examples (closed forms in synth.h; independent of libwhisker).
 *
 *   whisker-gen impulse [key=value ...]   t[s],theta[rad] ring-down
 *   whisker-gen scale   [key=value ...]   angle[rad],load[g],phase
 *   whisker-gen protocol [key=value ...]  t[s],SIGNAL ramp-hold-release
 *
 * impulse keys: fs n t_pre A fn zeta offset drift snr clip jitter seed
 * scale keys:   K T0 hyst arm theta_max npts quant_g noise_g seed
 * protocol keys (synth_protocols.h): fs n fn zeta offset drift snr clip
 *   contacts t_start t_ramp t_hold hold prev gap moving seed, and
 *   unit=rad|deg|mm|V|mV (theta[rad], theta[deg], x[mm] of a 18 mm lever,
 *   v[V] or v[mV] of a 10 V/rad sensor)
 * The comment header records the command and the true parameters. */
#include "synth.h"
#include "synth_protocols.h"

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
	       moving = 0, seed = 1;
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
		      set(argv[i], "moving", &moving) || set(argv[i], "seed", &seed))) {
			fprintf(stderr, "whisker-gen: unknown key %s\n", argv[i]);
			return 64;
		}
	}
	synth_protocol_p p = { fs, (size_t)n, fn, zeta, off, drift, snr, clip, (int)nc, t_start,
	                       t_ramp, t_hold, hold, prev, gap, moving != 0, units[u].scale,
	                       (uint64_t)seed };
	double *t = malloc(p.n * sizeof *t), *y = malloc(p.n * sizeof *y);
	if (!t || !y)
		return 71;
	synth_protocol_truth tr = synth_protocol(&p, t, y);
	banner(argc, argv);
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

int main(int argc, char **argv)
{
	if (argc < 2 || (strcmp(argv[1], "impulse") && strcmp(argv[1], "scale") &&
	                 strcmp(argv[1], "protocol"))) {
		fprintf(stderr, "usage: whisker-gen impulse|scale|protocol [key=value ...]\n");
		return 64;
	}
	if (!strcmp(argv[1], "protocol"))
		return protocol(argc, argv);
	banner(argc, argv);
	if (!strcmp(argv[1], "impulse")) {
		double fs = 5000, n = 5000, t_pre = 0.05, A = 0.01, fn = 64.82, zeta = 0.06222,
		       off = 0, drift = 0, snr = 40, clip = 0, jit = 0, seed = 1;
		for (int i = 2; i < argc; i++)
			if (!(set(argv[i], "fs", &fs) || set(argv[i], "n", &n) || set(argv[i], "t_pre", &t_pre) ||
			      set(argv[i], "A", &A) || set(argv[i], "fn", &fn) || set(argv[i], "zeta", &zeta) ||
			      set(argv[i], "offset", &off) || set(argv[i], "drift", &drift) ||
			      set(argv[i], "snr", &snr) || set(argv[i], "clip", &clip) ||
			      set(argv[i], "jitter", &jit) || set(argv[i], "seed", &seed))) {
				fprintf(stderr, "whisker-gen: unknown key %s\n", argv[i]);
				return 64;
			}
		synth_ringdown_p p = { fs, (size_t)n, t_pre, A, fn, zeta, off, drift, snr, clip, jit, (uint64_t)seed };
		double *t = malloc(p.n * sizeof *t), *y = malloc(p.n * sizeof *y);
		if (!t || !y)
			return 71;
		synth_ringdown(&p, t, y);
		printf("# truth: kick at t = %.17g s; theta = offset + drift t + A e^(-sigma tau) sin(wd tau), tau = t - t_pre\n", t_pre);
		printf("# truth: fn = %.17g Hz, zeta = %.17g, sigma = %.17g 1/s, wd = %.17g rad/s, fd = %.17g Hz\n",
		       fn, zeta, synth_sigma(&p), synth_wd(&p), synth_wd(&p) / (2 * M_PI));
		printf("# truth: A = %.17g rad, offset = %.17g rad, drift = %.17g rad/s, SNR = %g dB (RMS), clip = %g, jitter = %g\n",
		       A, off, drift, snr, clip, jit);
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
