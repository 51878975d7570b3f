/* synth.h - seeded synthetic lab logs from closed forms, for the tests
 * and the shipped examples.  Independent of libwhisker on purpose: the
 * truth comes from the formulas here, not from the library under test.
 *
 * Ring-down (whisker(7) eq 1 free response after an impulsive kick at
 * t_pre):  y = offset + drift t + A e^(-sigma tau) sin(wd tau) + noise,
 * tau = t - t_pre >= 0, sigma = zeta wn, wd = wn sqrt(1 - zeta^2);
 * before t_pre only offset + drift t + noise (the pre-trigger stretch).
 * Noise is Gaussian with standard deviation (A/sqrt 2)/10^(snr/20): the
 * SNR is the power ratio of the initial oscillation (RMS A/sqrt 2) to the
 * noise.  Clipping saturates the record at
 * offset + clip*(first peak).  Jitter moves each timestamp by up to
 * +-jitter/2 sample periods (non-uniform time).
 *
 * Scale log: theta swept 0 -> theta_max -> 0; torque K theta + T0 (+ hyst
 * on the unloading branch); reading m = T/(g0 arm) in kg, quantised to
 * quant kg, plus Gaussian noise of noise_g grams before quantisation. */
#ifndef WHISKER_SYNTH_H
#define WHISKER_SYNTH_H

#include <math.h>
#include <stdint.h>
#include <stddef.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

typedef struct { uint64_t s[4]; int has_g; double g; } synth_rng;

static uint64_t synth_splitmix(uint64_t *x)
{
	uint64_t z = (*x += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

static void synth_seed(synth_rng *r, uint64_t seed)
{
	for (int i = 0; i < 4; i++)
		r->s[i] = synth_splitmix(&seed);
	r->has_g = 0;
}

/* xoshiro256** */
static uint64_t synth_next(synth_rng *r)
{
	uint64_t *s = r->s, res = ((s[1] * 5) << 7 | (s[1] * 5) >> 57) * 9, t = s[1] << 17;
	s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3];
	s[2] ^= t; s[3] = (s[3] << 45) | (s[3] >> 19);
	return res;
}

/* uniform on (0, 1) */
static double synth_uniform(synth_rng *r)
{
	return ((double)(synth_next(r) >> 11) + 0.5) * 0x1.0p-53;
}

/* standard normal (Marsaglia polar) */
static double synth_gauss(synth_rng *r)
{
	if (r->has_g) {
		r->has_g = 0;
		return r->g;
	}
	double u, v, s;
	do {
		u = 2 * synth_uniform(r) - 1;
		v = 2 * synth_uniform(r) - 1;
		s = u * u + v * v;
	} while (s >= 1 || s == 0);
	double f = sqrt(-2 * log(s) / s);
	r->g = v * f;
	r->has_g = 1;
	return u * f;
}

typedef struct {
	double fs;      /* sampling rate, Hz                  */
	size_t n;       /* samples                            */
	double t_pre;   /* pre-trigger stretch, s             */
	double A;       /* initial envelope                   */
	double fn;      /* natural frequency, Hz              */
	double zeta;    /* damping ratio (< 1)                */
	double offset, drift; /* DC offset, linear drift per s */
	double snr_db;  /* SNR of A against the noise (inf: none) */
	double clip;    /* saturate at offset + clip*(first peak); 0: none */
	double jitter;  /* timestamp jitter in sample periods (< 1) */
	uint64_t seed;
	double rho;     /* lag-1 correlation of the noise (first-order */
	                /* autoregressive, its sd as above); 0: white   */
} synth_ringdown_p;

static double synth_sigma(const synth_ringdown_p *p)
{
	return p->zeta * 2 * M_PI * p->fn;
}

static double synth_wd(const synth_ringdown_p *p)
{
	return 2 * M_PI * p->fn * sqrt(1 - p->zeta * p->zeta);
}

__attribute__((unused)) static void synth_ringdown(const synth_ringdown_p *p, double *t, double *y)
{
	synth_rng rng;
	double sg = synth_sigma(p), wd = synth_wd(p);
	double sn = isfinite(p->snr_db) ? p->A / sqrt(2.0) / pow(10, p->snr_db / 20) : 0;
	/* first peak of e^(-sigma tau) sin(wd tau): tan(wd tau) = wd/sigma */
	double tpk = atan2(wd, sg) / wd;
	double peak = p->A * exp(-sg * tpk) * sin(wd * tpk);
	double hi = p->offset + p->clip * peak;

	double e = 0;
	synth_seed(&rng, p->seed);
	for (size_t i = 0; i < p->n; i++) {
		double ti = (double)i / p->fs;
		if (p->jitter > 0)
			ti += (synth_uniform(&rng) - 0.5) * p->jitter / p->fs;
		double tau = ti - p->t_pre, v = p->offset + p->drift * ti;
		if (tau >= 0)
			v += p->A * exp(-sg * tau) * sin(wd * tau);
		if (p->rho > 0) {
			double g = synth_gauss(&rng);
			e = i ? p->rho * e + sqrt(1 - p->rho * p->rho) * g : g;
			v += sn * e;
		} else {
			v += sn * synth_gauss(&rng);
		}
		if (p->clip > 0 && v > hi)
			v = hi;
		t[i] = ti;
		y[i] = v;
	}
}

typedef struct {
	double K, T0;      /* N m/rad, N m                         */
	double hyst;       /* extra torque on unloading, N m        */
	double arm;        /* moment arm, m                         */
	double theta_max;  /* sweep, rad                            */
	size_t npts;       /* points per branch                     */
	double quant;      /* reading quantum, kg (1e-3: 1 g)       */
	double noise_g;    /* reading noise, g                      */
	uint64_t seed;
} synth_scale_p;

/* 2*npts - 1 rows: theta (rad), reading (kg), phase (+1 load, -1 unload). */
__attribute__((unused)) static size_t synth_scale(const synth_scale_p *p, double *theta, double *kg, int *phase)
{
	synth_rng rng;
	size_t k = 0;
	synth_seed(&rng, p->seed);
	for (size_t i = 0; i < 2 * p->npts - 1; i++, k++) {
		int up = i < p->npts;
		size_t j = up ? i : 2 * p->npts - 2 - i;
		double th = p->theta_max * (double)j / (double)(p->npts - 1);
		double T = p->K * th + p->T0 + (up ? 0 : p->hyst);
		double m = T / (9.80665 * p->arm) + 1e-3 * p->noise_g * synth_gauss(&rng);
		if (p->quant > 0)
			m = p->quant * floor(m / p->quant + 0.5);
		theta[k] = th;
		kg[k] = m;
		phase[k] = up ? 1 : -1;
	}
	return k;
}
#endif
