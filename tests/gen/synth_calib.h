/* synth_calib.h - seeded synthetic calibration logs from closed forms, for
 * the tests and the shipped examples.  Independent of libwhisker on
 * purpose (needs synth.h for the PRNG only): the truth is the formulas here.
 *
 * Bench (flex-sensor calibration): nsweeps sweeps 0 -> theta_max -> 0 of
 * npts points per branch; v = v0 + C l theta + quad theta^2
 * + hyst sin(pi theta/theta_max) on unloading + N(0, noise^2).
 *
 * Tow (steady runs): nspeeds speeds evenly spaced in [U_lo, U_hi] (and
 * their negatives with reverse = 1), each towed `repeats` times, in a
 * shuffled order; v = v0 + a U|U| + N(0, noise^2 + (noise_rel a U^2)^2)
 * (an electronic floor and a flow-induced part, independent).
 *
 * Raw tow record t, U, v at fs: rest, then per speed a ramp at accel,
 * a hold of `hold` s, a ramp down and a rest of `rest` s; U carries
 * N(0, noise_U^2); v = v0 + a U|U| + N(0, noise^2) (quasi-static sensor).
 *
 * Voltage stream t, v at fs: U(t) = U0 + U1 sin(2 pi f t), v = v0 + a U|U|
 * + N(0, noise^2); the true U is returned beside it. */
#ifndef WHISKER_SYNTH_CALIB_H
#define WHISKER_SYNTH_CALIB_H

#include "synth.h"

#include <stdlib.h>

typedef struct {
	double C, ell, v0;   /* V/m, m, V                         */
	double quad;         /* V/rad^2 (nonlinearity)           */
	double hyst;         /* V, peak of the unloading excess  */
	double theta_max;    /* rad                              */
	size_t npts;         /* points per branch (>= 2)         */
	size_t nsweeps;
	double noise;        /* V                                */
	uint64_t seed;
} synth_bench_p;

__attribute__((unused)) static size_t synth_bench_rows(const synth_bench_p *p)
{
	return p->nsweeps * (2 * p->npts - 1);
}

/* rows: theta (rad), v (V), phase (+1 load, -1 unload), sweep (1-based) */
__attribute__((unused)) static size_t synth_bench(const synth_bench_p *p, double *theta, double *v,
                                                  int *phase, long *sweep)
{
	synth_rng rng;
	size_t k = 0;
	synth_seed(&rng, p->seed);
	for (size_t s = 0; s < p->nsweeps; s++)
		for (size_t i = 0; i < 2 * p->npts - 1; i++, k++) {
			int up = i < p->npts;
			size_t j = up ? i : 2 * p->npts - 2 - i;
			double th = p->theta_max * (double)j / (double)(p->npts - 1);
			double y = p->v0 + p->C * p->ell * th + p->quad * th * th;
			if (!up)
				y += p->hyst * sin(M_PI * th / p->theta_max);
			theta[k] = th;
			v[k] = y + p->noise * synth_gauss(&rng);
			phase[k] = up ? 1 : -1;
			sweep[k] = (long)s + 1;
		}
	return k;
}

typedef struct {
	double a, v0;        /* V s^2/m^2, V                     */
	double U_lo, U_hi;   /* m/s                              */
	size_t nspeeds, repeats;
	int reverse;         /* also tow at -U                    */
	double noise;        /* V per run                        */
	double noise_rel;    /* extra noise, fraction of a U^2   */
	uint64_t seed;
} synth_tow_p;

__attribute__((unused)) static size_t synth_tow_rows(const synth_tow_p *p)
{
	return p->nspeeds * p->repeats * (p->reverse ? 2 : 1);
}

/* rows in shuffled order: U (m/s), v (V), run id (1-based, tow order) */
__attribute__((unused)) static size_t synth_tow(const synth_tow_p *p, double *U, double *v, long *run)
{
	synth_rng rng;
	size_t n = synth_tow_rows(p), k = 0;
	synth_seed(&rng, p->seed);
	for (size_t r = 0; r < p->repeats; r++)
		for (int sg = 0; sg < (p->reverse ? 2 : 1); sg++)
			for (size_t i = 0; i < p->nspeeds; i++) {
				double u = p->nspeeds > 1
					? p->U_lo + (p->U_hi - p->U_lo) * (double)i / (double)(p->nspeeds - 1)
					: p->U_lo;
				U[k++] = sg ? -u : u;
			}
	/* Fisher-Yates */
	for (size_t i = n; i > 1; i--) {
		size_t j = (size_t)(synth_uniform(&rng) * (double)i);
		if (j >= i)
			j = i - 1;
		double t = U[i - 1];
		U[i - 1] = U[j];
		U[j] = t;
	}
	for (size_t i = 0; i < n; i++) {
		double sr = p->noise_rel * p->a * U[i] * U[i], sd = sqrt(p->noise * p->noise + sr * sr);
		v[i] = p->v0 + p->a * U[i] * fabs(U[i]) + sd * synth_gauss(&rng);
		run[i] = (long)i + 1;
	}
	return n;
}

typedef struct {
	double a, v0;
	const double *speeds; size_t nspeeds;
	double fs, accel, hold, rest; /* Hz, m/s^2, s, s      */
	double noise, noise_U;        /* V, m/s per sample   */
	uint64_t seed;
} synth_towraw_p;

/* the U profile (no noise) at time t; *seg = index of the speed held, or
 * -1 while at rest or ramping */
static double synth_towraw_U(const synth_towraw_p *p, double t, long *seg)
{
	double t0 = p->rest;
	*seg = -1;
	if (t < t0)
		return 0;
	for (size_t i = 0; i < p->nspeeds; i++) {
		double u = p->speeds[i], tr = fabs(u) / p->accel;
		double s = u < 0 ? -1 : 1;
		if (t < t0 + tr)
			return s * p->accel * (t - t0);
		if (t < t0 + tr + p->hold) {
			*seg = (long)i;
			return u;
		}
		if (t < t0 + 2 * tr + p->hold)
			return u - s * p->accel * (t - t0 - tr - p->hold);
		t0 += 2 * tr + p->hold + p->rest;
		if (t < t0)
			return 0;
	}
	return 0;
}

static double synth_towraw_duration(const synth_towraw_p *p)
{
	double d = p->rest;
	for (size_t i = 0; i < p->nspeeds; i++)
		d += 2 * fabs(p->speeds[i]) / p->accel + p->hold + p->rest;
	return d;
}

__attribute__((unused)) static size_t synth_towraw_rows(const synth_towraw_p *p)
{
	return (size_t)floor(synth_towraw_duration(p) * p->fs);
}

__attribute__((unused)) static size_t synth_towraw(const synth_towraw_p *p, double *t, double *U, double *v)
{
	synth_rng rng;
	size_t n = synth_towraw_rows(p);
	long seg;
	synth_seed(&rng, p->seed);
	for (size_t i = 0; i < n; i++) {
		double ti = (double)i / p->fs, u = synth_towraw_U(p, ti, &seg);
		t[i] = ti;
		U[i] = u + p->noise_U * synth_gauss(&rng);
		v[i] = p->v0 + p->a * u * fabs(u) + p->noise * synth_gauss(&rng);
	}
	return n;
}

typedef struct {
	double a, v0;
	double U0, U1, f;    /* m/s, m/s, Hz  */
	double fs;           /* Hz            */
	size_t n;
	double noise;        /* V             */
	uint64_t seed;
} synth_stream_p;

__attribute__((unused)) static void synth_stream(const synth_stream_p *p, double *t, double *v, double *U)
{
	synth_rng rng;
	synth_seed(&rng, p->seed);
	for (size_t i = 0; i < p->n; i++) {
		double ti = (double)i / p->fs, u = p->U0 + p->U1 * sin(2 * M_PI * p->f * ti);
		t[i] = ti;
		U[i] = u;
		v[i] = p->v0 + p->a * u * fabs(u) + p->noise * synth_gauss(&rng);
	}
}
#endif
