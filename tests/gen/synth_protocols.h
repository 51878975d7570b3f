/* synth_protocols.h - seeded bench protocols with known truth: the shaft
 * is taken by a pin (or a hand), ramped, held and let go, once or several
 * times, and rings down freely after the last release.  Closed forms only
 * (independent of libwhisker, like synth.h, whose random numbers it uses).
 *
 * Motion x(t) about the baseline offset + drift t:
 *  - free (before the first contact and between contacts): the damped
 *    oscillator of eq 1 from the state (x0, v0) at the last release,
 *      x = e^(-sigma tau) (x0 cos wd tau + (v0 + sigma x0)/wd sin wd tau),
 *    sigma = zeta wn, wd = wn sqrt(1 - zeta^2), tau = t - t_release;
 *  - contact k (k = 0 .. ncontact-1, starting at t_c(k)): the pin takes
 *    the shaft where it is and moves it at constant speed to the level
 *    H_k in t_ramp, then (at rest) holds it there for t_hold and lets go
 *    with v0 = 0; or (moving) lets go at the end of the ramp with the
 *    ramp's speed.  The last contact has H = hold; earlier ones have
 *    H = prev * hold, alternating in sign.  Contact k + 1 starts gap
 *    seconds after release k.  With kick, the last contact is a tap
 *    instead: at its start the velocity jumps by hold wn (alone, a ring
 *    of amplitude about hold) on the whisker as it moves (still ringing
 *    from the contact before when gap is short against the decay), and
 *    the free decay starts there.
 * The record before the first contact is the baseline.  Noise is Gaussian
 * with standard deviation (|hold|/sqrt 2)/10^(snr/20).  clip > 0
 * saturates the signal at offset +- clip |hold| (a sensor's range).  The
 * signal is written in rad and multiplied by scale (the generator's unit
 * conversion: deg, mm of a lever, V or mV of a sensor). */
#ifndef WHISKER_SYNTH_PROTOCOLS_H
#define WHISKER_SYNTH_PROTOCOLS_H

#include "synth.h"

typedef struct {
	double fs;        /* sampling rate, Hz                               */
	size_t n;         /* samples                                         */
	double fn, zeta;  /* the mode, Hz and 1 (zeta < 1)                   */
	double offset, drift; /* baseline, rad and rad/s                     */
	double snr_db;    /* SNR of |hold| against the noise (inf: none)     */
	double clip;      /* saturation at offset +- clip |hold| (0: none)   */
	int ncontact;     /* contacts (>= 1)                                 */
	double t_start;   /* start of the first contact, s                   */
	double t_ramp;    /* ramp duration, s (> 0)                          */
	double t_hold;    /* hold duration, s (at rest; >= 0)                */
	double hold;      /* level of the last contact, rad                  */
	double prev;      /* level of earlier contacts, in units of hold     */
	double gap;       /* free time between a release and the next contact */
	int moving;       /* 1: let go at the end of the ramp, moving        */
	double scale;     /* multiplier of the written signal                */
	uint64_t seed;
	int kick;         /* 1: the last contact is a tap (no ramp or hold)  */
} synth_protocol_p;

typedef struct {
	double t_release;   /* the last release, s                          */
	double x0, v0;      /* state at the last release (about the baseline) */
	double sigma, wd;   /* 1/s, rad/s                                   */
} synth_protocol_truth;

/* Free motion from (x0, v0) after tau seconds; position and velocity. */
static void synth_free(double sg, double wd, double x0, double v0, double tau,
                       double *x, double *v)
{
	double e = exp(-sg * tau), c = cos(wd * tau), s = sin(wd * tau);
	double b = (v0 + sg * x0) / wd;
	*x = e * (x0 * c + b * s);
	/* d/dtau of e (x0 c + b s) */
	*v = e * ((b * wd - sg * x0) * c - (x0 * wd + sg * b) * s);
}

__attribute__((unused)) static synth_protocol_truth
synth_protocol(const synth_protocol_p *p, double *t, double *y)
{
	synth_rng rng;
	synth_protocol_truth tr;
	double wn = 2 * M_PI * p->fn;
	double sg = p->zeta * wn, wd = wn * sqrt(1 - p->zeta * p->zeta);
	double sn = isfinite(p->snr_db) ? fabs(p->hold) / sqrt(2.0) / pow(10, p->snr_db / 20) : 0;
	double hi = p->clip * fabs(p->hold);
	/* contact k: start tc, ramp end tr, release tl, level H; state at
	 * the start of each contact from the free motion before it */
	double tc[16], tr_[16], tl[16], H[16], xs[16], xr[16], vr[16];
	int nc = p->ncontact < 1 ? 1 : p->ncontact > 16 ? 16 : p->ncontact;
	double xl = 0, vl = 0, tlast = -INFINITY; /* last release */

	for (int k = 0; k < nc; k++) {
		int last = k == nc - 1;
		double sign = ((nc - 1 - k) % 2) ? -1 : 1;
		H[k] = last ? p->hold : sign * p->prev * p->hold;
		tc[k] = k ? tl[k - 1] + p->gap : p->t_start;
		double vs = 0;
		if (isfinite(tlast))
			synth_free(sg, wd, xl, vl, tc[k] - tlast, &xs[k], &vs);
		else
			xs[k] = 0;
		if (last && p->kick) {
			tr_[k] = tl[k] = tc[k];
			xr[k] = xs[k];
			vr[k] = vs + p->hold * wn;
			xl = xr[k]; vl = vr[k]; tlast = tl[k];
			continue;
		}
		tr_[k] = tc[k] + p->t_ramp;
		tl[k] = p->moving ? tr_[k] : tr_[k] + p->t_hold;
		xr[k] = H[k];
		vr[k] = p->moving ? (H[k] - xs[k]) / p->t_ramp : 0;
		xl = xr[k]; vl = vr[k]; tlast = tl[k];
	}
	tr.t_release = tl[nc - 1];
	tr.x0 = xr[nc - 1];
	tr.v0 = vr[nc - 1];
	tr.sigma = sg;
	tr.wd = wd;

	synth_seed(&rng, p->seed);
	for (size_t i = 0; i < p->n; i++) {
		double ti = (double)i / p->fs, x = 0, v;
		int k = nc - 1;
		while (k >= 0 && ti < tc[k])
			k--;
		if (k < 0) {
			x = 0;
		} else if (ti < tr_[k]) {
			x = xs[k] + (H[k] - xs[k]) * (ti - tc[k]) / p->t_ramp;
		} else if (ti < tl[k]) {
			x = H[k];
		} else {
			synth_free(sg, wd, xr[k], vr[k], ti - tl[k], &x, &v);
		}
		double val = p->offset + p->drift * ti + x + sn * synth_gauss(&rng);
		if (p->clip > 0)
			val = val > p->offset + hi ? p->offset + hi : val < p->offset - hi ? p->offset - hi : val;
		t[i] = ti;
		y[i] = p->scale * val;
	}
	return tr;
}
#endif
