/* whisker-gen.c - seeded synthetic lab logs for tests, benchmarks and the
 * shipped examples (closed forms in synth.h; independent of libwhisker).
 *
 *   whisker-gen impulse [key=value ...]   t[s],theta[rad] ring-down
 *   whisker-gen scale   [key=value ...]   angle[rad],load[g],phase
 *   whisker-gen flow    [key=value ...]   t[s],U[m/s] flow record
 *
 * impulse keys: fs n t_pre A fn zeta offset drift snr clip jitter seed
 * scale keys:   K T0 hyst arm theta_max npts quant_g noise_g seed
 * flow keys:    fs n U0 Ua fa reverse noise jitter seed (synth_flow.h)
 * The comment header records the command and the true parameters. */
#include "synth.h"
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
	if (argc < 2 || (strcmp(argv[1], "impulse") && strcmp(argv[1], "scale") && strcmp(argv[1], "flow"))) {
		fprintf(stderr, "usage: whisker-gen impulse|scale|flow [key=value ...]\n");
		return 64;
	}
	printf("# SYNTHETIC log made by tests/gen/whisker-gen (closed form, seeded), not a measurement\n# command: whisker-gen");
	for (int i = 1; i < argc; i++)
		printf(" %s", argv[i]);
	printf("\n");
	if (!strcmp(argv[1], "flow"))
		return gen_flow(argc, argv);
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
