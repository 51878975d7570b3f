/* test_rd_noise.c - ring-down fits where the noise is not white, and
 * records that hold no ring-down at all.
 *  - Correlated noise (first-order autoregressive, lag-1 correlation
 *    rho, the marginal sd of the corner's SNR; added here to the closed
 *    forms of tests/stat/rd_coverage.h with the generator's own random
 *    numbers, independent of the library): 300 records at 2 kHz, zeta
 *    0.05, 30 dB, rho 0.5: the 95 % intervals of sigma and fd cover the
 *    truth within the binomial band 95 % +- 3 sd (before the errors
 *    followed the noise's spectral density at fd: 75.9 % and 79.2 %,
 *    rms z 1.8); rho 0.9: at least 88 % (before 48 % and 51 %).
 *  - A baseline step in white noise (the level jumps once, nothing
 *    rings), 36 records at 200 Hz, 2 kHz and 20 kHz: every one refused
 *    (before, 3 of 24 came back oscillating, one with zeta 0.62 +- 0.02).
 *  - A random walk (Brownian noise), 36 records: refused, or returned
 *    only with W10 saying the residuals are correlated and by how much
 *    the errors were widened for it (before: W10 on R^2 alone, with
 *    errors for white noise: u_sigma 8 % of sigma where 4 to 14 times
 *    that is due). */
#include "tap.h"
#include "../stat/rd_coverage.h"

#include <string.h>

/* corner c with noise of lag-1 correlation rho at snr dB: coverage */
static void colored(double fs, double zeta, double snr, double rho, int n, double lo_min,
                    double *t, double *y, size_t nmax)
{
	rdc_corner c = { fs, zeta, INFINITY, 0, 0, 0 };
	synth_rng g;
	synth_seed(&g, 777);
	int fits = 0, cs = 0, cw = 0, other = 0;
	for (int k = 0; k < n; k++) {
		synth_ringdown_p p;
		size_t m = rdc_record(&c, k, t, y, nmax, &p);
		double sn = p.A / sqrt(2.0) / pow(10, snr / 20), e = sn * synth_gauss(&g);
		for (size_t i = 0; i < m; i++) {
			y[i] += e;
			e = rho * e + sn * sqrt(1 - rho * rho) * synth_gauss(&g);
		}
		whisker_rd_opts o;
		whisker_rd_fit r;
		whisker_error er;
		whisker_rd_defaults(&o);
		whisker_error_clear(&er);
		whisker_status st = whisker_fit_ringdown(t, y, m, &o, &r, &er);
		if (st == WHISKER_ENOSOLUTION || (!st && r.model != WHISKER_RD_OSCILLATING))
			continue;
		if (st) {
			other++;
			continue;
		}
		fits++;
		cs += fabs(r.sigma - synth_sigma(&p)) <= 1.959964 * r.u_sigma;
		cw += fabs(r.fd - synth_wd(&p) / (2 * M_PI)) <= 1.959964 * r.u_fd;
	}
	double sd = sqrt(0.95 * 0.05 / (fits ? fits : 1)), lo = lo_min > 0 ? lo_min : 0.95 - 3 * sd;
	double hi = 0.95 + 3 * sd, fsg = (double)cs / fits, fw = (double)cw / fits;
	ok(other == 0 && fits >= n / 2 && fsg >= lo && fsg <= hi && fw >= lo && fw <= hi,
	   "%g Hz, zeta %g, %g dB, noise lag-1 correlation %g: sigma covered %.1f %%, fd %.1f %% in %.1f..%.1f %% (%d of %d fits, %d other statuses)",
	   fs, zeta, snr, rho, 100 * fsg, 100 * fw, 100 * lo, 100 * hi, fits, n, other);
}

int main(void)
{
	size_t nmax = 1u << 20;
	double *t = malloc(nmax * sizeof *t), *y = malloc(nmax * sizeof *y);
	if (!t || !y)
		return 1;
	colored(2000, 0.05, 30, 0.5, 300, 0, t, y, nmax);
	colored(2000, 0.05, 30, 0.9, 300, 0.88, t, y, nmax);

	static const double fsv[] = { 200, 2000, 20000 };
	for (int kind = 0; kind < 2; kind++) {
		int bad = 0, back = 0, n = 0;
		char worst[600] = "";
		for (int seed = 1; seed <= 12; seed++)
			for (int a = 0; a < 3; a++) {
				synth_rng g;
				synth_seed(&g, 4242 + (uint64_t)seed * 31 + (uint64_t)a);
				double fs = fsv[a];
				size_t m = (size_t)(fs / 2) + (size_t)seed * 137;
				double ts = (0.2 + 0.6 * synth_uniform(&g)) * (double)(m - 1) / fs, w = 0;
				for (size_t i = 0; i < m; i++) {
					t[i] = (double)i / fs;
					if (kind == 0) {
						y[i] = 1e-3 * synth_gauss(&g) + (t[i] > ts ? 5e-3 : 0);
					} else {
						w += 1e-4 * synth_gauss(&g);
						y[i] = w;
					}
				}
				whisker_rd_opts o;
				whisker_rd_fit r;
				whisker_error er;
				whisker_rd_defaults(&o);
				whisker_error_clear(&er);
				whisker_status st = whisker_fit_ringdown(t, y, m, &o, &r, &er);
				n++;
				if (st == WHISKER_ENOSOLUTION)
					continue;
				back++;
				int fine = kind == 1 && !st && (r.warn.mask & (1u << WHISKER_W10)) &&
				           strstr(r.warn.text[WHISKER_W10], "residuals correlated");
				if (!fine) {
					bad++;
					snprintf(worst, sizeof worst, "seed %d, %g Hz: status %d, sigma %.4g +- %.3g, W10: %s", seed,
					         fs, (int)st, r.sigma, r.u_sigma,
					         r.warn.mask & (1u << WHISKER_W10) ? r.warn.text[WHISKER_W10] : "none");
				}
			}
		ok(bad == 0, "%s, %d records: %d returned, %d of them untrusted or without W10's correlation clause%s%s",
		   kind == 0 ? "baseline step in white noise" : "random walk", n, back, bad,
		   bad ? ": " : "", worst);
	}
	free(t);
	free(y);
	return tap_done();
}
