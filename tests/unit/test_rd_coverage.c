/* test_rd_coverage.c - the fast part of the ring-down coverage study
 * (tests/stat/rd_coverage.h; the full table is make coverage): in four
 * corners, 200 seeded realisations each, the 95 % intervals of sigma, fd
 * and zeta cover the generator's truth within the binomial band
 * 95 % +- 3 sd (sd = sqrt(0.95 0.05 / n)), no fit outside 6 u, and no
 * more than 2 % refused.  Heavy damping (zeta 0.5) at 20 dB, 200 seeded
 * realisations at each of 200 Hz, 2 kHz and 20 kHz pooled: the same band
 * (before the profile-likelihood intervals, sigma covered 91.2 % of 525
 * fits, every miss below the truth: a skewed estimate over 3 periods,
 * which the linearised interval does not follow).  At 200 Hz, zeta 0.2,
 * 10 dB over 1000 realisations, fd in 93..97 %.  At 10 samples a
 * period, zeta 0.2 and 0.3, 40 dB (400 realisations each, pooled): the
 * band, and the rms z of fd within 0.85..1.1.  At 10 dB with heavy
 * damping: 200 Hz, zeta 0.3 over 2000 realisations, fd covered in 93 %
 * or more (92.8 % before the change point between baseline and decay);
 * 2 kHz, zeta 0.2 and 0.3 over 2000 each pooled, zeta in 93..97 %
 * (97.3 % before the window's bootstrap-t alone calibrated the errors
 * there: the profile interval's larger side on top over-covered). */
#include "tap.h"
#include "../stat/rd_coverage.h"

int main(void)
{
	static const rdc_corner cv[] = {
		{ 200, 0.05, 10, 0, 0, 0 },
		{ 2000, 0.05, 20, 0, 0, 0 },
		{ 2000, 0.2, 20, 0, 0, 0 }, /* once started in the pre-trigger: |z| 17.6 */
		{ 20000, 0.005, 20, 0, 0, 0 },
	};
	size_t nmax = 1u << 20;
	double *t = malloc(nmax * sizeof *t), *y = malloc(nmax * sizeof *y);
	if (!t || !y)
		return 1;
	for (size_t k = 0; k < sizeof cv / sizeof *cv; k++) {
		const rdc_corner *c = &cv[k];
		int n = 200;
		rdc_stats s = rdc_run(c, n, t, y, nmax, 0);
		double sd = sqrt(0.95 * 0.05 / s.fits), lo = 0.95 - 3 * sd, hi = 0.95 + 3 * sd;
		double fs = (double)s.cs / s.fits, fw = (double)s.cw / s.fits, fz = (double)s.cz / s.fits;
		ok(s.other == 0 && s.refused + s.expo <= n / 50,
		   "fs %g Hz, zeta %g, %g dB: %d of %d fitted oscillating (%d refused, %d exponential)",
		   c->fs, c->zeta, c->snr, s.fits, n, s.refused, s.expo);
		ok(fs >= lo && fs <= hi && fw >= lo && fw <= hi && fz >= lo && fz <= hi,
		   "fs %g Hz, zeta %g, %g dB: coverage sigma %.1f %%, fd %.1f %%, zeta %.1f %% in %.1f..%.1f %%",
		   c->fs, c->zeta, c->snr, 100 * fs, 100 * fw, 100 * fz, 100 * lo, 100 * hi);
		ok(s.zs_max <= 6 && s.zw_max <= 6 && s.zz_max <= 6,
		   "fs %g Hz, zeta %g, %g dB: worst |z| sigma %.2f, fd %.2f, zeta %.2f <= 6",
		   c->fs, c->zeta, c->snr, s.zs_max, s.zw_max, s.zz_max);
	}
	{
		/* a poor SNR over a few periods: the linearised u_fd, taken at
		 * the estimate, is small where sigma is drawn low, and
		 * error / u spread wider than the normal's (1000 realisations:
		 * fd covered 92.6 %, rms z 1.09, before the bootstrap-t
		 * calibration of the intervals) */
		rdc_corner c = { 200, 0.2, 10, 0, 0, 0 };
		rdc_stats s = rdc_run(&c, 1000, t, y, nmax, 0);
		double fw = (double)s.cw / s.fits, zw = sqrt(s.zw2 / s.fits);
		ok(s.fits >= 750 && fw >= 0.93 && fw <= 0.97 && zw <= 1.07,
		   "fs 200 Hz, zeta 0.2, 10 dB (1000 realisations): fd covered %.1f %% in 93..97 %%, rms z %.3f <= 1.07 (%d fits)",
		   100 * fw, zw, s.fits);
	}
	{
		rdc_corner c = { 200, 0.3, 10, 0, 0, 0 };
		rdc_stats s = rdc_run(&c, 2000, t, y, nmax, 0);
		double fw = (double)s.cw / s.fits;
		ok(s.fits >= 800 && fw >= 0.93 && fw <= 0.97,
		   "fs 200 Hz, zeta 0.3, 10 dB (2000 realisations): fd covered %.1f %% in 93..97 %% (%d fits)",
		   100 * fw, s.fits);
	}
	{
		static const rdc_corner cz2[] = { { 2000, 0.2, 10, 0, 0, 0 }, { 2000, 0.3, 10, 0, 0, 0 } };
		rdc_stats s = rdc_pool(cz2, 2, 2000, t, y, nmax);
		double fz = (double)s.cz / s.fits;
		ok(s.fits >= 2400 && fz >= 0.93 && fz <= 0.97,
		   "fs 2 kHz, zeta 0.2..0.3, 10 dB: zeta covered %.1f %% in 93..97 %% (%d fits)", 100 * fz, s.fits);
	}
	{
		static const rdc_corner ch[] = { { 200, 0.5, 20, 0, 0, 0 }, { 2000, 0.5, 20, 0, 0, 0 }, { 20000, 0.5, 20, 0, 0, 0 } };
		rdc_stats s = rdc_pool(ch, 3, 200, t, y, nmax);
		int fits = s.fits;
		double sd = sqrt(0.95 * 0.05 / fits), lo = 0.95 - 3 * sd, hi = 0.95 + 3 * sd;
		double fs = (double)s.cs / fits, fw = (double)s.cw / fits, fz = (double)s.cz / fits;
		ok(fits >= 450 && fs >= lo && fs <= hi && fw >= lo && fw <= hi && fz >= lo && fz <= hi,
		   "zeta 0.5, 20 dB, 200 Hz..20 kHz: coverage sigma %.1f %%, fd %.1f %%, zeta %.1f %% in %.1f..%.1f %% (%d fits)",
		   100 * fs, 100 * fw, 100 * fz, 100 * lo, 100 * hi, fits);
	}
	{
		/* coarse sampling, 10 samples a period (rdc_corner spp): the
		 * start, found to a sample, moves sigma and fd by more than a
		 * fixed window's errors; the errors from replicates of the
		 * whole fit must cover (400 realisations each at 2 kHz, zeta
		 * 0.3 and 20 kHz, zeta 0.2, 40 dB pooled: before, fd covered
		 * 87.5 % and 88.7 %, rms z 1.27 and 1.22) */
		static const rdc_corner cc[] = { { 2000, 0.3, 40, 10, 0, 0 }, { 20000, 0.2, 40, 10, 0, 0 } };
		rdc_stats s = rdc_pool(cc, 2, 400, t, y, nmax);
		int fits = s.fits;
		double sd = sqrt(0.95 * 0.05 / fits), lo = 0.95 - 3 * sd, hi = 0.95 + 3 * sd;
		double fs = (double)s.cs / fits, fw = (double)s.cw / fits, fz = (double)s.cz / fits;
		double zw = sqrt(s.zw2 / fits);
		ok(fits >= 740 && fs >= lo && fs <= hi && fw >= lo && fw <= hi && fz >= lo && fz <= hi,
		   "10 samples a period, zeta 0.2..0.3, 40 dB: coverage sigma %.1f %%, fd %.1f %%, zeta %.1f %% in %.1f..%.1f %% (%d fits)",
		   100 * fs, 100 * fw, 100 * fz, 100 * lo, 100 * hi, fits);
		ok(zw >= 0.85 && zw <= 1.1,
		   "10 samples a period, zeta 0.2..0.3, 40 dB: rms z of fd %.3f in 0.85..1.1", zw);
	}
	free(t);
	free(y);
	return tap_done();
}
