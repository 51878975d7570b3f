/* synth_flow.h - seeded synthetic flow records (t, U) for the simulation's
 * tests, benchmarks and the shipped example; independent of libwhisker.
 *
 * U(t) = U0 c(t) + Ua sin(2 pi fa t) + noise, with c(t) = 1, or, for a
 * reversing record, c(t) = cos(2 pi t / T) where T is the record's span
 * (the mean flow runs forward, reverses through zero at T/4 and back at
 * 3T/4).  The fluctuation at fa stands for the wake of an upstream
 * cylinder (fa = St U0/D_cyl).  Noise is Gaussian with standard deviation
 * noise (m/s).  Jitter moves each timestamp by up to +-jitter/2 sample
 * periods (non-uniform time, still increasing for jitter < 1).  The
 * closed form synth_flow_u() gives U at any t without noise. */
#ifndef WHISKER_SYNTH_FLOW_H
#define WHISKER_SYNTH_FLOW_H

#include "synth.h"

typedef struct {
	double fs;       /* sampling rate, Hz                 */
	size_t n;        /* samples                           */
	double U0;       /* mean flow, m/s                    */
	double Ua, fa;   /* fluctuation amplitude m/s, Hz     */
	int reverse;     /* mean flow reverses over the span  */
	double noise;    /* Gaussian noise, m/s (0: none)     */
	double jitter;   /* timestamp jitter in sample periods (< 1) */
	uint64_t seed;
} synth_flow_p;

static double synth_flow_span(const synth_flow_p *p)
{
	return (double)(p->n - 1) / p->fs;
}

static double synth_flow_u(const synth_flow_p *p, double t)
{
	double c = p->reverse ? cos(2 * M_PI * t / synth_flow_span(p)) : 1;
	return p->U0 * c + p->Ua * sin(2 * M_PI * p->fa * t);
}

/* n samples; the first at t = 0 and the last at the span exactly */
__attribute__((unused)) static void synth_flow(const synth_flow_p *p, double *t, double *u)
{
	synth_rng rng;
	synth_seed(&rng, p->seed);
	for (size_t i = 0; i < p->n; i++) {
		double ti = (double)i / p->fs;
		if (p->jitter > 0 && i > 0 && i + 1 < p->n)
			ti += (synth_uniform(&rng) - 0.5) * p->jitter / p->fs;
		t[i] = ti;
		u[i] = synth_flow_u(p, ti) + (p->noise > 0 ? p->noise * synth_gauss(&rng) : 0);
	}
}
#endif
