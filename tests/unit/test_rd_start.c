/* test_rd_start.c - where a heavily damped ring-down at a poor SNR starts
 * (tests/stat/rd_coverage.h records: a pre-trigger stretch of baseline,
 * then a kick from rest).  When the backward scan reaches the record's
 * first sample without finding the kick, the kick is not told from the
 * noise before it, and a fit that starts in that baseline bends the
 * model to it (sigma drawn low).  Over 500 seeded realisations each at
 * 2 kHz, zeta 0.5 and 0.3, and 200 Hz, zeta 0.3, all 10 dB: at most 1 %
 * of the fits start at the record's first sample with the kick 2 or more
 * samples later (before: 7.5 %, those fits covering sigma in 71 %).  At
 * 2 kHz, zeta 0.5, 10 dB over 2000 realisations sigma is covered in
 * 93..97 % (before: 90.2 %).  A few samples before the kick, anywhere in
 * the record: at 200 Hz, zeta 0.2 and 0.3, 10 dB (1000 realisations
 * each) at most 4.5 % of the fits start before the kick (before the
 * change point between baseline and decay: 5.4 %, those fits covering
 * sigma in 77 %). */
#include "tap.h"
#include "../stat/rd_coverage.h"

int main(void)
{
	static const rdc_corner cv[] = {
		{ 2000, 0.5, 10, 0, 0, 0 }, { 2000, 0.3, 10, 0, 0, 0 }, { 200, 0.3, 10, 0, 0, 0 },
	};
	size_t nmax = 1u << 20;
	double *t = malloc(nmax * sizeof *t), *y = malloc(nmax * sizeof *y);
	if (!t || !y)
		return 1;
	int fits = 0, early = 0;
	for (size_t c = 0; c < sizeof cv / sizeof *cv; c++)
		for (int k = 0; k < 500; k++) {
			synth_ringdown_p p;
			size_t m = rdc_record(&cv[c], k, t, y, nmax, &p);
			whisker_rd_opts o;
			whisker_rd_fit r;
			whisker_rd_defaults(&o);
			if (whisker_fit_ringdown(t, y, m, &o, &r, NULL) || r.model != WHISKER_RD_OSCILLATING)
				continue;
			fits++;
			size_t kick = (size_t)ceil(p.t_pre * p.fs);
			early += r.i0 == 0 && kick >= 2;
		}
	ok(fits >= 600 && early <= fits / 100,
	   "10 dB, zeta 0.3..0.5: %d of %d fits start at the record's first sample, 2 or more samples before the kick (<= 1 %%)",
	   early, fits);
	{
		static const rdc_corner ce[] = { { 200, 0.2, 10, 0, 0, 0 }, { 200, 0.3, 10, 0, 0, 0 } };
		rdc_stats s = rdc_pool(ce, 2, 1000, t, y, nmax);
		ok(s.fits >= 1000 && s.early <= 0.045 * s.fits,
		   "200 Hz, zeta 0.2..0.3, 10 dB: %d of %d fits start before the kick (<= 4.5 %%)", s.early, s.fits);
	}
	rdc_corner c = { 2000, 0.5, 10, 0, 0, 0 };
	rdc_stats s = rdc_run(&c, 2000, t, y, nmax, 0);
	double fs = (double)s.cs / s.fits;
	ok(s.fits >= 150 && fs >= 0.93 && fs <= 0.97,
	   "2 kHz, zeta 0.5, 10 dB (2000 realisations): sigma covered %.1f %% in 93..97 %% (%d fits)",
	   100 * fs, s.fits);
	free(t);
	free(y);
	return tap_done();
}
