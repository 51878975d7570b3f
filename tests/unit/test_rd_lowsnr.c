/* test_rd_lowsnr.c - ring-down fits at 10 dB, where the release and the
 * oscillation are hard to see: a fit is either returned within its
 * errors or refused (WHISKER_ENOSOLUTION with a reason), never another
 * status for a valid record, never an exponential whose sigma its error
 * does not cover.
 *  - 160 seeded bench protocols (tests/stat/rd_protocols.h): no status
 *    but OK or ENOSOLUTION (clipping within the noise once gave EDATA,
 *    exit 65, "free decay has 0 samples"); no exponential fit (the truth
 *    oscillates); fits returned beyond 6 u at most 1 in 160 (before:
 *    44 of 130, fits through two or three contacts, |z| up to 2810);
 *  - heavy damping (zeta 0.5), 200 seeded ring-downs per corner
 *    (tests/stat/rd_coverage.h): at 20 kHz and 10 dB no exponential fit
 *    returned (before: 10 %, sigma off by up to 3 x with a 20 % error)
 *    and no fit beyond 8 u (before 29.6); at 2 kHz and 20 dB none
 *    beyond 6 u (before 23.1); at 2 kHz and 40 dB the 95 % intervals
 *    cover within the binomial band 95 % +- 3 sd (before fd 88.5 %);
 *  - protocol 213 of make protocols at 10 dB (1 kHz, zeta 0.03, released
 *    moving after 3 contacts): the window took in the last contact, whose
 *    ramp changed only the phase and amplitude, and the fit came back
 *    9.4 u off with exit 0; now refused or within 4.5 u;
 *  - the split test behind it (head and tail of the window fitted apart)
 *    refuses no clean single decay at 10 dB: 200 seeded ring-downs at
 *    2 kHz, zeta 0.005 and 0.05, at most 1 % refused each. */
#include "tap.h"
#include "../stat/rd_protocols.h"
#include "../stat/rd_coverage.h"

int main(void)
{
	size_t nmax = 2000000;
	double *t = malloc(nmax * sizeof *t), *y = malloc(nmax * sizeof *y);
	if (!t || !y)
		return 1;
	{
		int n = 160, far = 0;
		rdp_stats s = rdp_run(n, 10, t, y, 1);
		/* fits beyond 6 u, counted again (rdp_run keeps the worst only) */
		synth_rng g;
		synth_seed(&g, 12345);
		for (int k = 0; k < n; k++) {
			synth_protocol_p p = rdp_protocol(k, 10, &g);
			synth_protocol_truth tr = synth_protocol(&p, t, y);
			whisker_rd_opts o;
			whisker_rd_fit r;
			whisker_error e;
			whisker_rd_defaults(&o);
			if (whisker_fit_ringdown(t, y, p.n, &o, &r, &e) == WHISKER_OK &&
			    r.model == WHISKER_RD_OSCILLATING &&
			    !(fabs(r.sigma - tr.sigma) <= 6 * r.u_sigma && fabs(r.wd - tr.wd) <= 6 * r.u_wd))
				far++;
		}
		printf("# 10 dB protocols: %d fitted, %d refused, %d exponential, %d other; both in 95 %% %d/%d; worst |z| %.3g; t_release %d/%d\n",
		       s.fits, s.refused, s.expo, s.other, s.both, s.fits, s.zmax, s.t_ok, s.fits);
		ok(s.other == 0, "10 dB protocols: every record fits or is refused (%d other statuses)", s.other);
		ok(s.expo == 0, "10 dB protocols: no exponential fit of an oscillating record (%d)", s.expo);
		ok(far <= 1, "10 dB protocols: at most 1 fit returned beyond 6 u (%d of %d)", far, s.fits);
		ok(s.both >= 0.85 * s.fits, "10 dB protocols: sigma and wd both in their 95 %% intervals in >= 85 %% of the fits (%d/%d)",
		   s.both, s.fits);
	}
	{
		rdc_corner c = { 20000, 0.5, 10, 0, 0, 0 };
		rdc_stats s = rdc_run(&c, 200, t, y, nmax, 0);
		ok(s.expo == 0 && s.other == 0,
		   "zeta 0.5 at 20 kHz, 10 dB: no exponential fit returned (%d of 200; %d refused)", s.expo,
		   s.refused);
		ok(fmax(s.zs_max, fmax(s.zw_max, s.zz_max)) <= 8,
		   "zeta 0.5 at 20 kHz, 10 dB: worst |z| sigma %.2f, fd %.2f, zeta %.2f <= 8", s.zs_max,
		   s.zw_max, s.zz_max);
	}
	{
		/* heavy damping at 20 dB: fits of noise with no peak above it
		 * once came back 23 u off */
		rdc_corner c = { 2000, 0.5, 20, 0, 0, 0 };
		rdc_stats s = rdc_run(&c, 200, t, y, nmax, 0);
		ok(fmax(s.zs_max, fmax(s.zw_max, s.zz_max)) <= 6,
		   "zeta 0.5 at 2 kHz, 20 dB: worst |z| sigma %.2f, fd %.2f, zeta %.2f <= 6 (%d refused)",
		   s.zs_max, s.zw_max, s.zz_max, s.refused);
	}
	{
		/* heavy damping at 40 dB: the data-chosen start once left fd
		 * covered in 88.5 % only (the start-choice spread) */
		rdc_corner c = { 2000, 0.5, 40, 0, 0, 0 };
		rdc_stats s = rdc_run(&c, 200, t, y, nmax, 0);
		double sd = sqrt(0.95 * 0.05 / s.fits), lo = 0.95 - 3 * sd, hi = 0.95 + 3 * sd;
		double fs = (double)s.cs / s.fits, fw = (double)s.cw / s.fits, fz = (double)s.cz / s.fits;
		ok(s.fits >= 196 && fs >= lo && fs <= hi && fw >= lo && fw <= hi && fz >= lo && fz <= hi,
		   "zeta 0.5 at 2 kHz, 40 dB: coverage sigma %.1f %%, fd %.1f %%, zeta %.1f %% in %.1f..%.1f %% (%d fits)",
		   100 * fs, 100 * fw, 100 * fz, 100 * lo, 100 * hi, s.fits);
	}
	{
		/* protocol 213 at 10 dB: the draws of the 213 before it */
		synth_rng g;
		synth_protocol_p p;
		synth_seed(&g, 12345);
		for (int k = 0; k <= 213; k++)
			p = rdp_protocol(k, 10, &g);
		synth_protocol_truth tr = synth_protocol(&p, t, y);
		whisker_rd_opts o;
		whisker_rd_fit r;
		whisker_error e;
		whisker_rd_defaults(&o);
		whisker_error_clear(&e);
		whisker_status st = whisker_fit_ringdown(t, y, p.n, &o, &r, &e);
		double zs = st ? 0 : (r.sigma - tr.sigma) / r.u_sigma, zw = st ? 0 : (r.wd - tr.wd) / r.u_wd;
		printf("# protocol 213 at 10 dB: status %d%s%s\n", st, st ? ": " : "", st ? e.msg : "");
		ok(p.moving && p.ncontact == 3 && (st == WHISKER_ENOSOLUTION ||
		   (st == WHISKER_OK && fabs(zs) <= 4.5 && fabs(zw) <= 4.5)),
		   "10 dB protocol 213 (released moving, 3 contacts): refused or within 4.5 u (status %d, z sigma %.2f, wd %.2f)",
		   st, zs, zw);
	}
	for (int b = 0; b < 2; b++) {
		rdc_corner c = { 2000, b ? 0.05 : 0.005, 10, 0, 0, 0 };
		rdc_stats s = rdc_run(&c, 200, t, y, nmax, 0);
		ok(s.other == 0 && s.refused <= 2,
		   "zeta %g at 2 kHz, 10 dB: a clean single decay is not refused (%d of 200 refused)", c.zeta,
		   s.refused);
	}
	free(t);
	free(y);
	return tap_done();
}
