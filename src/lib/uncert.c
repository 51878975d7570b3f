/* uncert.c - uncertainty of a prediction: first-order propagation (GUM,
 * JCGM 100:2008 eq 10, uncorrelated inputs) with central differences, and
 * a Monte Carlo check (JCGM 101) with a seeded xoshiro256** generator. */

#include "whisker.h"
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* default relative step of the central differences: near the optimum
 * eps^(1/3) ~ 6e-6 for smooth functions, so truncation and rounding
 * errors are both ~1e-10 relative */
#define GUM_STEP_DEFAULT 1e-5

/* ------------------------------------------------------------------ */
/* PRNG: xoshiro256** 1.0 (Blackman and Vigna, 2018), seeded by         */
/* splitmix64 so any 64-bit seed gives a good state.                    */

static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

static uint64_t splitmix64(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

void whisker_rng_seed(whisker_rng *r, uint64_t seed)
{
	uint64_t x = seed;
	for (int i = 0; i < 4; i++)
		r->s[i] = splitmix64(&x);
	r->has_spare = 0;
	r->spare = 0;
}

uint64_t whisker_rng_next(whisker_rng *r)
{
	uint64_t *s = r->s;
	uint64_t result = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;

	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return result;
}

double whisker_rng_uniform(whisker_rng *r)
{
	return (double)(whisker_rng_next(r) >> 11) * 0x1.0p-53;
}

/* Marsaglia's polar method: two normals per accepted pair */
double whisker_rng_normal(whisker_rng *r)
{
	double u, v, s;

	if (r->has_spare) {
		r->has_spare = 0;
		return r->spare;
	}
	do {
		u = 2 * whisker_rng_uniform(r) - 1;
		v = 2 * whisker_rng_uniform(r) - 1;
		s = u * u + v * v;
	} while (s >= 1 || s == 0);
	s = sqrt(-2 * log(s) / s);
	r->spare = v * s;
	r->has_spare = 1;
	return u * s;
}

/* ------------------------------------------------------------------ */

static int has_u(const double *u, size_t i)
{
	return isfinite(u[i]) && u[i] > 0;
}

/* "u-modulus": the option spelling of parameter i's uncertainty */
static const char *u_name(size_t i, char *buf, size_t size)
{
	snprintf(buf, size, "u-%s", whisker_param_get(i)->name);
	return buf;
}

static whisker_status check_u(const whisker_design *dsg, const double *u,
                              whisker_error *err)
{
	size_t np = whisker_param_count();
	char nm[80];

	for (size_t i = 0; i < np; i++) {
		const whisker_param_info *pi = whisker_param_get(i);
		if (u[i] < 0 || isinf(u[i]))
			return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
			                          "must be a finite standard uncertainty >= 0");
		if (has_u(u, i) && !isfinite(whisker_param_value(dsg, i)))
			return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
			                          "is given but %s has no value", pi->name);
	}
	return WHISKER_OK;
}

whisker_status whisker_uncertainty_check(const whisker_design *dsg, const double *u,
                                         whisker_error *err)
{
	return check_u(dsg, u, err);
}

whisker_status whisker_uncertainty_relative(const whisker_design *dsg, const double *rel,
                                            double *u, whisker_error *err)
{
	char nm[64];

	for (size_t i = 0; rel && i < whisker_param_count(); i++) {
		double x;
		if (!isfinite(rel[i]))
			continue;
		if (rel[i] < 0)
			return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
			                          "a relative uncertainty must not be negative");
		x = whisker_param_value(dsg, i);
		if (!isfinite(x))
			return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
			                          "is relative but %s has no value", whisker_param_get(i)->name);
		u[i] = rel[i] * fabs(x);
	}
	return WHISKER_OK;
}

/* "1e+300 Pa" */
static void show(double v, const char *si_unit, char *buf, size_t size)
{
	char num[WHISKER_NUMBUF];
	int unit = strcmp(si_unit, "1") != 0;

	whisker_format_double(v, 0, num);
	snprintf(buf, size, "%s%s%s", num, unit ? " " : "", unit ? si_unit : "");
}

/* outputs of d into y (NAN where undefined); 0 if the model rejects d */
static int outputs(const whisker_design *d, double *y, size_t no)
{
	whisker_prediction p;
	whisker_error e;

	if (whisker_predict(d, &p, &e) != WHISKER_OK)
		return 0;
	for (size_t j = 0; j < no; j++)
		y[j] = whisker_output_value(&p, j);
	return 1;
}

/* k1 and b1 given beside the values eq 5 makes them from (a preset's
 * Table I row: k1 and the modulus, b1 and the viscosity, with the membrane
 * geometry and n) are used as given, so moving the modulus alone would
 * leave k1 where it is and an uncertainty on it would go only into the
 * implied n.  When an input of eq 5 moves (from dsg to d) and k1 (b1)
 * comes from no more specific a source than that input, k1 (b1) moves
 * with it as eq 5 says at the implied n:
 * k1' = k1 (n'/n) (E'/E) (D'/D)^4 (h/h')   (whisker(7), eq 5).
 * A k1 given more specifically (an option over a preset's modulus) stays. */
static void eq5_follow(const whisker_design *dsg, whisker_design *d)
{
	static const struct { size_t id; int power; int which; } in[] = {
		{ WHISKER_P_BOUNDARY_CONSTANT, 1, 3 }, { WHISKER_P_MEMBRANE_DIAMETER, 4, 3 },
		{ WHISKER_P_MEMBRANE_THICKNESS, -1, 3 }, { WHISKER_P_MODULUS, 1, 1 },
		{ WHISKER_P_VISCOSITY, 1, 2 }
	};
	static const size_t out[2] = { WHISKER_P_K1, WHISKER_P_B1 };

	for (size_t k = 0; k < 2; k++) {
		double v = whisker_param_value(dsg, out[k]), f = 1;
		if (!isfinite(v))
			continue;
		for (size_t i = 0; i < sizeof in / sizeof in[0]; i++) {
			double x0 = whisker_param_value(dsg, in[i].id), x1 = whisker_param_value(d, in[i].id);
			if (!(in[i].which & (1 << k)) || dsg->src[out[k]] > dsg->src[in[i].id] ||
			    !isfinite(x0) || !isfinite(x1) || x0 == x1 || x0 == 0)
				continue;
			f *= in[i].power == 4 ? pow(x1 / x0, 4) : in[i].power == -1 ? x0 / x1 : x1 / x0;
		}
		if (f != 1 && isfinite(f))
			whisker_param_set(d, out[k], v * f, dsg->src[out[k]]);
	}
}

whisker_status whisker_gum(const whisker_design *dsg, const double *u,
                           double step_rel, whisker_prediction *p,
                           double *u_out, unsigned char *unused,
                           whisker_error *err)
{
	size_t np = whisker_param_count(), no = whisker_output_count();
	whisker_prediction p0;
	whisker_status st;
	double *y0, *yp, *ym, *var;
	unsigned char *undef;

	if (!(step_rel > 0))
		step_rel = GUM_STEP_DEFAULT;
	st = check_u(dsg, u, err);
	if (st != WHISKER_OK)
		return st;
	st = whisker_predict(dsg, &p0, err);
	if (st != WHISKER_OK)
		return st;
	if (p)
		*p = p0;
	y0 = malloc(4 * no * sizeof *y0);
	undef = calloc(no, 1);
	if (!y0 || !undef) {
		free(y0);
		free(undef);
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	}
	yp = y0 + no;
	ym = yp + no;
	var = ym + no;
	for (size_t j = 0; j < no; j++) {
		y0[j] = whisker_output_value(&p0, j);
		var[j] = 0;
		undef[j] = !isfinite(y0[j]);
	}
	for (size_t i = 0; i < np; i++) {
		double x, h;
		int okp, okm, changed = 0;
		whisker_design d;

		if (unused)
			unused[i] = 0;
		if (!has_u(u, i))
			continue;
		x = whisker_param_value(dsg, i);
		h = step_rel * fmax(fabs(x), u[i]);
		/* a difference step beyond the value itself is no derivative at
		 * x: the uncertainty is too large for a first-order result */
		if (x != 0 && !(h < fabs(x))) {
			char nm[80], us[WHISKER_NUMBUF + 32], xs[WHISKER_NUMBUF + 32];
			const whisker_param_info *pi = whisker_param_get(i);
			free(y0);
			free(undef);
			show(u[i], pi->si_unit, us, sizeof us);
			show(x, pi->si_unit, xs, sizeof xs);
			return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
			                          "%s is too large for first-order propagation at %s = %s (use Monte Carlo)",
			                          us, pi->name, xs);
		}
		d = *dsg;
		whisker_param_set(&d, i, x + h, dsg->src[i]);
		eq5_follow(dsg, &d);
		okp = outputs(&d, yp, no);
		d = *dsg;
		whisker_param_set(&d, i, x - h, dsg->src[i]);
		eq5_follow(dsg, &d);
		okm = outputs(&d, ym, no);
		if (!okp && !okm) {
			char nm[80], hs[WHISKER_NUMBUF + 32];
			const whisker_param_info *pi = whisker_param_get(i);
			free(y0);
			free(undef);
			show(h, pi->si_unit, hs, sizeof hs);
			return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
			                          "cannot propagate: the model rejects %s +- %s",
			                          pi->name, hs);
		}
		for (size_t j = 0; j < no; j++) {
			/* central where both sides are valid, else one-sided
			 * (e.g. sensor-damping = 0 cannot go negative) */
			double dy = okp && okm ? (yp[j] - ym[j]) / (2 * h)
			          : okp ? (yp[j] - y0[j]) / h : (y0[j] - ym[j]) / h;
			if (undef[j])
				continue;
			if (!isfinite(dy)) {
				undef[j] = 1;
				continue;
			}
			if (dy != 0)
				changed = 1;
			/* GUM eq 10; where dy^2 underflows (a tiny sensitivity
			 * with a huge u) the term is formed as (c_i u_i)^2 */
			{
				double term = dy * dy * u[i] * u[i];
				if (term == 0 && dy != 0)
					term = (dy * u[i]) * (dy * u[i]);
				var[j] += term;
			}
			if (!isfinite(var[j])) {
				char nm[80];
				free(y0);
				free(undef);
				return whisker_fail_param(err, WHISKER_EUSAGE, u_name(i, nm, sizeof nm),
				                          "is out of range: the uncertainty of %s is not finite",
				                          whisker_output_get(j)->name);
			}
		}
		if (unused)
			unused[i] = !changed;
	}
	for (size_t j = 0; j < no; j++)
		u_out[j] = undef[j] ? NAN : sqrt(var[j]);
	free(y0);
	free(undef);
	return WHISKER_OK;
}

whisker_status whisker_monte_carlo(const whisker_design *dsg, const double *u,
                                   size_t N, uint64_t seed, double *mean,
                                   double *sd, size_t *count, size_t *rejected,
                                   whisker_error *err)
{
	size_t np = whisker_param_count(), no = whisker_output_count(), rej = 0;
	whisker_rng rng;
	whisker_status st;
	double *y, *m, *m2;
	size_t *c;

	if (N < 2)
		return whisker_fail(err, WHISKER_EUSAGE, NULL, 0, NULL,
		                    "Monte Carlo needs at least 2 samples");
	st = check_u(dsg, u, err);
	if (st != WHISKER_OK)
		return st;
	y = malloc(3 * no * sizeof *y);
	c = calloc(no, sizeof *c);
	if (!y || !c) {
		free(y);
		free(c);
		return whisker_fail(err, WHISKER_ENOMEM, NULL, 0, NULL, "out of memory");
	}
	m = y + no;
	m2 = m + no;
	for (size_t j = 0; j < no; j++)
		m[j] = m2[j] = 0;
	whisker_rng_seed(&rng, seed);
	for (size_t k = 0; k < N; k++) {
		whisker_design d = *dsg;

		/* draws in parameter order: the sequence is fixed by the seed */
		for (size_t i = 0; i < np; i++)
			if (has_u(u, i))
				whisker_param_set(&d, i, whisker_param_value(dsg, i) +
				                  u[i] * whisker_rng_normal(&rng), dsg->src[i]);
		eq5_follow(dsg, &d);
		if (!outputs(&d, y, no)) {
			rej++;
			continue;
		}
		for (size_t j = 0; j < no; j++) {
			double delta;
			if (!isfinite(y[j]))
				continue;
			/* Welford's running mean and sum of squares */
			c[j]++;
			delta = y[j] - m[j];
			m[j] += delta / (double)c[j];
			m2[j] += delta * (y[j] - m[j]);
		}
	}
	for (size_t j = 0; j < no; j++) {
		if (mean)
			mean[j] = c[j] ? m[j] : NAN;
		if (sd)
			sd[j] = c[j] > 1 ? sqrt(m2[j] / (double)(c[j] - 1)) : NAN;
		if (count)
			count[j] = c[j];
	}
	if (rejected)
		*rejected = rej;
	free(y);
	free(c);
	return WHISKER_OK;
}
