/* rd_coverage.h - coverage of the ring-down fit's 95 % intervals over
 * seeded synthetic ring-downs (tests/gen/synth.h: closed forms, independent
 * of the library), one corner = sampling rate x zeta x SNR.
 *
 * Realisation k of a corner draws, from its own seed:
 *  - fn log-uniform in the corner's band (200 Hz: 4..10 Hz, 2 kHz:
 *    10..100 Hz, 20 kHz: 20..1000 Hz; 20 to 1000 samples per period),
 *    or, with spp > 0, within 10 % of fs/spp (coarse sampling);
 *  - the record: a pre-trigger stretch of 0..0.3 of the decay's length,
 *    then L/sigma with L uniform in 3..8 time constants (at most 50..400
 *    periods for light damping, at least 3 periods for heavy damping);
 *    (with tail > 1, tail x that long: a decay followed by baseline;
 *    with pre > 0, pre x the decay's length more baseline before it);
 *  - amplitude, offset (up to +-1 amplitude) and drift (up to +-0.3
 *    amplitude over the record).
 * The fit runs with the library's defaults.  A result counts as covering
 * when |estimate - truth| <= 1.96 u; refusals (WHISKER_ENOSOLUTION) and
 * exponential fits (no fd, zeta) are counted apart. */
#ifndef WHISKER_RD_COVERAGE_H
#define WHISKER_RD_COVERAGE_H

#include "whisker.h"
#include "../gen/synth.h"

#include <stdio.h>
#include <stdlib.h>

typedef struct {
	double fs, zeta, snr;
	double spp; /* > 0: fn within 10 % of fs/spp (samples per period)
	             * instead of the sampling rate's band                 */
	double tail; /* > 1: the record after the kick lasts tail x the
	              * decay's drawn length (baseline after the decay)    */
	double pre;  /* > 0: pre x the decay's drawn length of baseline
	              * more before the kick                               */
} rdc_corner;

typedef struct {
	int n, fits, expo, refused, other;
	int cs, cw, cz;               /* covered: sigma, fd, zeta           */
	int early, ecs, ecw, ecz;     /* fits whose window starts before the
	                               * kick (it holds baseline the model
	                               * bends to), and their covered ones  */
	double zs2, zw2, zz2;         /* sums of z^2 (z = error / u)        */
	double zs_max, zw_max, zz_max;
	int worst;                    /* realisation of the worst |z|       */
} rdc_stats;

static void rdc_band(double fs, double *lo, double *hi)
{
	if (fs <= 500) {
		*lo = 4; *hi = 10;
	} else if (fs <= 5000) {
		*lo = 10; *hi = 100;
	} else {
		*lo = 20; *hi = 1000;
	}
}

/* The record of realisation k; returns its length (<= nmax) or 0. */
static size_t rdc_record(const rdc_corner *c, int k, double *t, double *y, size_t nmax,
                         synth_ringdown_p *out)
{
	synth_rng g;
	double lo, hi;
	synth_seed(&g, 0x5eed0000ULL + (uint64_t)k * 7919 +
	           (uint64_t)(c->fs * 13 + c->zeta * 1e5 + c->snr * 101 + c->spp * 7 +
	                      (c->tail > 1 ? c->tail * 17 : 0) + (c->pre > 0 ? c->pre * 19 : 0)));
	rdc_band(c->fs, &lo, &hi);
	if (c->spp > 0) {
		lo = c->fs / c->spp / 1.1;
		hi = c->fs / c->spp * 1.1;
	}
	synth_ringdown_p p;
	p.fs = c->fs;
	p.fn = exp(log(lo) + (log(hi) - log(lo)) * synth_uniform(&g));
	p.zeta = c->zeta;
	double sg = p.zeta * 2 * M_PI * p.fn, per = 1 / p.fn;
	double L = 3 + 5 * synth_uniform(&g), dur = L / sg;
	double pmax = 50 + 350 * synth_uniform(&g);
	if (dur > pmax * per)
		dur = pmax * per;
	if (dur < 3 * per)
		dur = 3 * per;
	p.t_pre = 0.3 * synth_uniform(&g) * dur;
	if (c->pre > 0)
		p.t_pre += c->pre * dur;
	if (c->tail > 1)
		dur *= c->tail;
	p.A = 0.01 * (0.5 + synth_uniform(&g));
	p.offset = (synth_uniform(&g) - 0.5) * 2 * p.A;
	p.drift = (synth_uniform(&g) - 0.5) * 0.6 * p.A / (dur + p.t_pre);
	p.snr_db = c->snr;
	p.clip = 0;
	p.jitter = 0;
	p.seed = synth_next(&g);
	p.n = (size_t)((p.t_pre + dur) * p.fs);
	if (p.n > nmax)
		p.n = nmax;
	synth_ringdown(&p, t, y);
	*out = p;
	return p.n;
}

/* One corner over n realisations; verbose prints each fit. */
__attribute__((unused)) static rdc_stats rdc_run(const rdc_corner *c, int n, double *t, double *y, size_t nmax,
                         int verbose)
{
	rdc_stats s = { 0 };
	s.worst = -1;
	for (int k = 0; k < n; k++) {
		synth_ringdown_p p;
		size_t m = rdc_record(c, k, t, y, nmax, &p);
		whisker_rd_opts o;
		whisker_rd_fit r;
		whisker_error e;
		whisker_rd_defaults(&o);
		whisker_error_clear(&e);
		s.n++;
		whisker_status st = whisker_fit_ringdown(t, y, m, &o, &r, &e);
		if (st == WHISKER_ENOSOLUTION) {
			s.refused++;
			if (verbose)
				printf("# %d: fn %.4g, n %zu: refused: %s\n", k, p.fn, m, e.msg);
			continue;
		}
		if (st) {
			s.other++;
			if (verbose)
				printf("# %d: status %d: %s\n", k, st, e.msg);
			continue;
		}
		if (r.model != WHISKER_RD_OSCILLATING) {
			s.expo++;
			if (verbose)
				printf("# %d: fn %.4g, n %zu: exponential, sigma %.4g +- %.3g (truth %.4g)\n",
				       k, p.fn, m, r.sigma, r.u_sigma, synth_sigma(&p));
			continue;
		}
		s.fits++;
		double zs = (r.sigma - synth_sigma(&p)) / r.u_sigma;
		double zw = (r.fd - synth_wd(&p) / (2 * M_PI)) / r.u_fd;
		double zz = (r.zeta - p.zeta) / r.u_zeta;
		if (!isfinite(zs)) zs = HUGE_VAL;
		if (!isfinite(zw)) zw = HUGE_VAL;
		if (!isfinite(zz)) zz = HUGE_VAL;
		s.cs += fabs(zs) <= 1.959964;
		s.cw += fabs(zw) <= 1.959964;
		s.cz += fabs(zz) <= 1.959964;
		if (r.i0 < (size_t)(p.t_pre * p.fs)) {
			s.early++;
			s.ecs += fabs(zs) <= 1.959964;
			s.ecw += fabs(zw) <= 1.959964;
			s.ecz += fabs(zz) <= 1.959964;
		}
		s.zs2 += zs * zs; s.zw2 += zw * zw; s.zz2 += zz * zz;
		double zm = fmax(fabs(zs), fmax(fabs(zw), fabs(zz)));
		if (zm > fmax(s.zs_max, fmax(s.zw_max, s.zz_max)))
			s.worst = k;
		s.zs_max = fmax(s.zs_max, fabs(zs));
		s.zw_max = fmax(s.zw_max, fabs(zw));
		s.zz_max = fmax(s.zz_max, fabs(zz));
		if (verbose)
			printf("# %d: fn %.4g, n %zu, window %zu..%zu (kick at %zu): z sigma %.2f, fd %.2f, zeta %.2f; u_sigma/sigma %.3g, peaks %d%s\n",
			       k, p.fn, m, r.i0, r.i1, (size_t)(p.t_pre * p.fs), zs, zw, zz,
			       r.u_sigma / r.sigma, r.peaks, r.warn.mask ? " (warnings)" : "");
	}
	return s;
}

/* nc corners of n realisations each, pooled: counts and sums of z^2
 * added up, the worst |z| the largest. */
__attribute__((unused)) static rdc_stats rdc_pool(const rdc_corner *c, int nc, int n, double *t,
                                                  double *y, size_t nmax)
{
	rdc_stats a = { 0 };
	a.worst = -1;
	for (int k = 0; k < nc; k++) {
		rdc_stats s = rdc_run(&c[k], n, t, y, nmax, 0);
		a.n += s.n; a.fits += s.fits; a.expo += s.expo; a.refused += s.refused; a.other += s.other;
		a.cs += s.cs; a.cw += s.cw; a.cz += s.cz;
		a.early += s.early; a.ecs += s.ecs; a.ecw += s.ecw; a.ecz += s.ecz;
		a.zs2 += s.zs2; a.zw2 += s.zw2; a.zz2 += s.zz2;
		a.zs_max = fmax(a.zs_max, s.zs_max);
		a.zw_max = fmax(a.zw_max, s.zw_max);
		a.zz_max = fmax(a.zz_max, s.zz_max);
	}
	return a;
}

__attribute__((unused)) static double rdc_pct(int a, int b)
{
	return b ? 100.0 * a / b : NAN;
}
#endif
