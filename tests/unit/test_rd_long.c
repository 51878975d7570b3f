/* test_rd_long.c - a ring-down in a record much longer than it (a long
 * log, most of it baseline after the decay).  Over the whole window the
 * noise of the baseline drowns the decay's spectral peak, and the first
 * estimate of wd was a noise peak: the fit was refused ("no identifiable
 * ring-down") although the decay stands well above the noise.
 *  - 2 kHz, fn 20 Hz, zeta 0.3, 15 dB, kick at 0.1 s, 10 s records
 *    (20000 samples, the decay over in 0.1 s), 40 seeds: every record
 *    fits (before: 30 of 40), and the 95 % intervals of sigma and fd
 *    hold the truth in at least 36 of 40 each (expected 38; a binomial
 *    sd of 1.4).
 *  - 100 s records (200000 samples) of the same decay, 5 seeds: each
 *    fits, sigma and fd within 3.29 u of the truth (99.9 %; before: the
 *    strided estimates missed the decay, 2 of 5 refused).
 *  - tests/stat/rd_coverage.h records 50 x their length (tail 50), 2 kHz,
 *    zeta 0.5, 20 dB, 50 realisations: at most 10 refused or fitted as
 *    exponential (before: 19; now 6, as in records of the usual length),
 *    and sigma, fd and zeta covered in at least 85 % of the fits (a
 *    binomial sd of 3.4 % over ~44 fits). */
#include "tap.h"
#include "../stat/rd_coverage.h"

#include <string.h>

/* A 2 kHz log of n samples: a 20 Hz, zeta 0.3 kick at 0.1 s, 15 dB; its
 * oscillating fit's intervals at k u hold sigma (*cs) and fd (*cw)?
 * Returns 0 when the fit is refused or not oscillating. */
static int long_fit(size_t n, uint64_t seed, double offset, double drift, double k,
                    double *t, double *y, int *cs, int *cw)
{
	synth_ringdown_p p;
	memset(&p, 0, sizeof p);
	p.fs = 2000; p.n = n; p.fn = 20; p.zeta = 0.3; p.snr_db = 15;
	p.t_pre = 0.1; p.A = 0.01; p.offset = offset; p.drift = drift;
	p.seed = seed;
	synth_ringdown(&p, t, y);
	whisker_rd_opts o;
	whisker_rd_fit r;
	whisker_rd_defaults(&o);
	if (whisker_fit_ringdown(t, y, p.n, &o, &r, NULL) || r.model != WHISKER_RD_OSCILLATING)
		return 0;
	*cs = fabs(r.sigma - synth_sigma(&p)) <= k * r.u_sigma;
	*cw = fabs(r.fd - synth_wd(&p) / (2 * M_PI)) <= k * r.u_fd;
	return 1;
}

int main(void)
{
	size_t nmax = 1u << 20;
	double *t = malloc(nmax * sizeof *t), *y = malloc(nmax * sizeof *y);
	if (!t || !y)
		return 1;
	{
		int fits = 0, cs = 0, cw = 0;
		for (int k = 0; k < 40; k++) {
			int a, b;
			if (!long_fit(20000, 0x10c0ULL + (uint64_t)k, 0.002, 1e-5, 1.959964, t, y, &a, &b))
				continue;
			fits++;
			cs += a;
			cw += b;
		}
		ok(fits == 40, "10 s records of a 0.1 s decay (2 kHz, 20 Hz, zeta 0.3, 15 dB): %d of 40 fit", fits);
		ok(cs >= 36 && cw >= 36, "  95 %% intervals hold sigma in %d, fd in %d of 40 (>= 36)", cs, cw);
	}
	{
		int fits = 0, in = 0;
		for (int k = 0; k < 5; k++) {
			int a, b;
			if (!long_fit(200000, 0x20c0ULL + (uint64_t)k, -0.003, 2e-6, 3.29, t, y, &a, &b))
				continue;
			fits++;
			in += a && b;
		}
		ok(fits == 5 && in == 5, "100 s records of the same decay: %d of 5 fit, %d within 3.29 u", fits, in);
	}
	{
		rdc_corner c = { 2000, 0.5, 20, 0, 50, 0 };
		rdc_stats s = rdc_run(&c, 50, t, y, nmax, 0);
		ok(s.other == 0 && s.refused + s.expo <= 10,
		   "tail x50, 2 kHz, zeta 0.5, 20 dB: %d refused and %d exponential of 50 (<= 10)",
		   s.refused, s.expo);
		double cs = rdc_pct(s.cs, s.fits), cw = rdc_pct(s.cw, s.fits), cz = rdc_pct(s.cz, s.fits);
		ok(cs >= 85 && cw >= 85 && cz >= 85,
		   "  sigma, fd, zeta covered in %.1f, %.1f, %.1f %% of %d fits (>= 85)", cs, cw, cz, s.fits);
	}
	free(t);
	free(y);
	return tap_done();
}
