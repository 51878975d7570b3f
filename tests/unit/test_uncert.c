/* test_uncert.c - GUM propagation against closed forms (1e-6: central
 * differences), GUM against Monte Carlo on a near-linear case (5 % on the
 * standard deviation with N = 20000: its sampling error is ~0.5 %), and
 * the PRNG (deterministic for a seed; moments within 5 sigma). */
#include "whisker.h"
#include "tap.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define NP 64
#define NO 64

static whisker_design ef10(void)
{
	whisker_design d;
	whisker_error err;
	whisker_design_defaults(&d);
	whisker_preset_apply(&d, "EF10", &err);
	return d;
}

static size_t out(const char *name)
{
	for (size_t j = 0; j < whisker_output_count(); j++)
		if (!strcmp(whisker_output_get(j)->name, name))
			return j;
	return (size_t)-1;
}

static size_t par(const char *name) { return (size_t)whisker_param_lookup(name); }

int main(void)
{
	double u[NP], uo[NO], mean[NO], sd[NO];
	size_t cnt[NO], rej;
	unsigned char unused[NP];
	whisker_prediction p;
	whisker_error err;
	whisker_design d;
	size_t fn = out("fn"), K = out("K"), J = out("J"), zeta = out("zeta"), a = out("a");

	ok(whisker_param_count() <= NP && whisker_output_count() <= NO, "array sizes");

	/* PRNG */
	{
		whisker_rng r1, r2;
		int same = 1;
		double s = 0, s2 = 0, su = 0;
		const int n = 200000;
		whisker_rng_seed(&r1, 42);
		whisker_rng_seed(&r2, 42);
		for (int i = 0; i < 1000; i++)
			same &= whisker_rng_next(&r1) == whisker_rng_next(&r2);
		ok(same, "same seed, same sequence");
		whisker_rng_seed(&r2, 43);
		ok(whisker_rng_next(&r1) != whisker_rng_next(&r2), "another seed, another sequence");
		whisker_rng_seed(&r1, 7);
		for (int i = 0; i < n; i++) {
			double x = whisker_rng_normal(&r1), v = whisker_rng_uniform(&r1);
			s += x;
			s2 += x * x;
			su += v;
			if (v < 0 || v >= 1) {
				ok(0, "uniform in [0, 1)");
				break;
			}
		}
		is_abs(s / n, 0, 5 / sqrt(n), "normal mean");
		is_abs(s2 / n, 1, 5 * sqrt(2.0 / n), "normal variance");
		is_abs(su / n, 0.5, 5 * sqrt(1 / 12.0 / n), "uniform mean");
	}

	/* GUM, closed form: only k1 varies (k1 given by the preset) */
	d = ef10();
	memset(u, 0, sizeof u);
	u[par("k1")] = 0.036;   /* 1 % */
	ok(whisker_gum(&d, u, 0, &p, uo, unused, &err) == WHISKER_OK, "GUM runs");
	is_rel(uo[K], 0.036, 1e-9, "u_K = u_k1");
	is_rel(uo[fn] / p.fn, 0.5 * 0.036 / p.K, 1e-6, "u_fn/fn = 0.5 u_K/K");
	is_rel(uo[a] / p.a, 0.036 / p.K, 1e-6, "u_a/a = u_K/K");
	is_abs(uo[J], 0, 1e-30, "u_J = 0");
	ok(!unused[par("k1")], "k1 used");
	/* only b1: u_zeta/zeta = u_b1/B (b2 = 0) */
	memset(u, 0, sizeof u);
	u[par("b1")] = 1.1e-4;
	whisker_gum(&d, u, 0, &p, uo, NULL, &err);
	is_rel(uo[zeta] / p.zeta, 0.1, 1e-6, "u_zeta/zeta = u_b1/B");
	/* the preset's b1 is given beside its viscosity: b1 follows the
	 * viscosity by eq 5 at the n it implies, u_b1/b1 = u_mu/mu */
	memset(u, 0, sizeof u);
	u[par("viscosity")] = 0.6;
	whisker_gum(&d, u, 0, &p, uo, unused, &err);
	ok(!unused[par("viscosity")], "u-viscosity acts on the preset's b1");
	is_rel(uo[out("b1")] / p.b1, 0.6 / whisker_param_value(&d, par("viscosity")), 1e-6,
	       "u_b1/b1 = u_mu/mu for the preset's viscosity");
	/* a b1 given by an option stays: the viscosity does not act */
	{
		whisker_design dg = d;
		whisker_param_set(&dg, par("b1"), p.b1, WHISKER_SRC_USER);
		whisker_gum(&dg, u, 0, &p, uo, unused, &err);
		ok(unused[par("viscosity")], "u-viscosity flagged unused while an option gives b1");
	}
	/* a parameter without a value */
	memset(u, 0, sizeof u);
	u[par("resolution")] = 1e-3;
	ok(whisker_gum(&d, u, 0, &p, uo, NULL, &err) == WHISKER_EUSAGE, "u on an unset parameter: %s", err.msg);
	/* one-sided difference at a boundary: sensor damping 0 */
	memset(u, 0, sizeof u);
	u[par("sensor-damping")] = 1e-3;
	{
		whisker_status st = whisker_gum(&d, u, 0, &p, uo, NULL, &err);
		/* d zeta/d b2 = l^2/(2 sqrt(K J)) */
		ok(st == WHISKER_OK, "b2 = 0 with u: one-sided difference");
		is_rel(uo[zeta], 1e-3 * 0.018 * 0.018 / (2 * sqrt(p.K * p.J)), 1e-6, "u_zeta from u_b2");
	}

	/* GUM vs Monte Carlo: modulus given by the user (k1 from eq 5), 1 % */
	d = ef10();
	whisker_param_set(&d, par("modulus"), 20e3, WHISKER_SRC_USER);
	memset(u, 0, sizeof u);
	u[par("modulus")] = 200;
	ok(whisker_gum(&d, u, 0, &p, uo, unused, &err) == WHISKER_OK, "GUM (modulus)");
	ok(!unused[par("modulus")], "modulus used");
	is_rel(uo[fn] / p.fn, 0.5 * 0.01 * p.k1 / p.K, 1e-6, "u_fn/fn = 0.5 (u_E1/E1) k1/K");
	ok(whisker_monte_carlo(&d, u, 20000, 12345, mean, sd, cnt, &rej, &err) == WHISKER_OK, "MC runs");
	ok(rej == 0 && cnt[fn] == 20000, "MC: no rejected samples");
	is_rel(sd[fn], uo[fn], 0.05, "MC sd(fn) vs GUM u_fn (5 %)");
	is_rel(sd[K], uo[K], 0.05, "MC sd(K) vs GUM u_K (5 %)");
	is_rel(sd[zeta], uo[zeta], 0.05, "MC sd(zeta) vs GUM u_zeta (5 %)");
	is_rel(mean[fn], p.fn, 1e-3, "MC mean(fn) near the central value");
	{
		double sd2[NO];
		whisker_monte_carlo(&d, u, 1000, 12345, NULL, sd2, NULL, NULL, &err);
		double a1 = sd2[fn];
		whisker_monte_carlo(&d, u, 1000, 12345, NULL, sd2, NULL, NULL, &err);
		ok(a1 == sd2[fn], "MC deterministic for a seed");
	}
	/* wide input: some samples have negative modulus and are rejected */
	u[par("modulus")] = 20e3;
	ok(whisker_monte_carlo(&d, u, 2000, 1, mean, sd, cnt, &rej, &err) == WHISKER_OK, "MC wide");
	ok(rej > 0 && cnt[fn] == 2000 - rej, "MC rejects invalid samples (%zu)", rej);
	ok(whisker_monte_carlo(&d, u, 1, 1, mean, sd, cnt, &rej, &err) == WHISKER_EUSAGE, "MC N < 2 refused");
	return tap_done();
}
