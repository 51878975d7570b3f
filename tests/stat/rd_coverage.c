/* rd_coverage.c - the full coverage study of the ring-down fit (make
 * coverage; minutes, so not in make check): 2000 seeded realisations per
 * corner (-n), sampling 200 Hz, 2 kHz, 20 kHz x zeta 0.005, 0.05, 0.1,
 * 0.2, 0.3, 0.5 x SNR 10, 20, 40 dB (tests/stat/rd_coverage.h).  Prints one table
 * row per corner: coverage of the 95 % intervals of sigma, fd and zeta
 * among the oscillating fits, the binomial sd of a coverage of 95 % over
 * that many fits, refused and exponential fits in % of all, the rms of
 * z = error/u and the worst |z|, and the fits whose window starts before
 * the kick (early%, of the fits; those hold baseline the model bends to,
 * sigma drawn low) with their own coverage.  A corner is marked "out" when a
 * coverage lies outside 93..97 %, and "beyond" when also more than 3
 * binomial sd from 95 %.  Over 200 realisations the sd is 1.5 %: an
 * estimator whose intervals cover exactly 95 % leaves a given coverage
 * outside 93..97 % in 14 % of corners, so the band means something only
 * over some 2000 (sd 0.49 %, the band +-4 sd).
 *
 * usage: rd_coverage [-n N] [-c FS,ZETA,SNR] [-p SPP] [-l TAIL] [-b PRE] [-v] [-d K]
 * -d K writes realisation K of the corner -c as a lab log (t, theta).
 * -p SPP draws fn within 10 % of fs/SPP in every corner (coarse sampling:
 * at 8 to 12 samples a period and zeta 0.3, fd was covered in 88 to 91 %
 * even at 40 dB when this option was added: the backward scan takes a
 * late first fit's misfit of the first free samples for a contact; since
 * the errors there come from replicates of the whole fit, start choice
 * included, `-n 2000 -p 10` holds every 40 dB corner within 93.9..97.4 %,
 * 20 dB to zeta 0.3 within 93.0..96.5 %; 10 dB above zeta 0.005 and
 * zeta 0.5 at 20 dB stay short).
 * -l TAIL makes each record after the kick TAIL times as long as drawn:
 * a decay followed by baseline, as in a long lab log (at -l 50 the
 * spectrum of the whole window once missed the decay's peak: 2 kHz,
 * zeta 0.3, 20 dB refused 11 % of 200 records, zeta 0.5 refused 23 % and
 * fitted 9.5 % as exponential; now 4 % and 12 %, as at the usual length).
 * -b PRE puts PRE times the decay's drawn length of baseline more before
 * the kick (a tap late in a long log).
 * exits 1 when a corner's coverage lies outside 93..97 % (-n >= 200). */
#include "rd_coverage.h"

#include <string.h>

int main(int argc, char **argv)
{
	static const double fsv[] = { 200, 2000, 20000 }, zv[] = { 0.005, 0.05, 0.1, 0.2, 0.3, 0.5 },
	                    sv[] = { 10, 20, 40 };
	int n = 2000, verbose = 0, one = 0, bad = 0, dump = -1;
	double spp = 0, tail = 0, pre = 0;
	rdc_corner c1 = { 0, 0, 0, 0, 0, 0 };
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "-n") && i + 1 < argc) {
			n = atoi(argv[++i]);
		} else if (!strcmp(argv[i], "-c") && i + 1 < argc) {
			if (sscanf(argv[++i], "%lf,%lf,%lf", &c1.fs, &c1.zeta, &c1.snr) != 3) {
				fprintf(stderr, "rd_coverage: -c FS,ZETA,SNR\n");
				return 64;
			}
			one = 1;
		} else if (!strcmp(argv[i], "-p") && i + 1 < argc) {
			spp = atof(argv[++i]);
			if (!(spp >= 2)) {
				fprintf(stderr, "rd_coverage: -p SPP: at least 2 samples a period\n");
				return 64;
			}
		} else if (!strcmp(argv[i], "-l") && i + 1 < argc) {
			tail = atof(argv[++i]);
			if (!(tail >= 1)) {
				fprintf(stderr, "rd_coverage: -l TAIL: a record at least as long as the decay\n");
				return 64;
			}
		} else if (!strcmp(argv[i], "-b") && i + 1 < argc) {
			pre = atof(argv[++i]);
			if (!(pre >= 0)) {
				fprintf(stderr, "rd_coverage: -b PRE: baseline before the kick, >= 0 decay lengths\n");
				return 64;
			}
		} else if (!strcmp(argv[i], "-d") && i + 1 < argc) {
			dump = atoi(argv[++i]);
		} else if (!strcmp(argv[i], "-v")) {
			verbose = 1;
		} else {
			fprintf(stderr, "usage: rd_coverage [-n N] [-c FS,ZETA,SNR] [-p SPP] [-l TAIL] [-b PRE] [-v] [-d K]\n");
			return 64;
		}
	}
	c1.spp = spp;
	c1.tail = tail;
	c1.pre = pre;
	size_t nmax = 1u << 20;
	double *t = malloc(nmax * sizeof *t), *y = malloc(nmax * sizeof *y);
	if (!t || !y)
		return 71;
	if (dump >= 0) {
		synth_ringdown_p p;
		size_t m = rdc_record(&c1, dump, t, y, nmax, &p);
		printf("# truth: fn = %.17g Hz, zeta = %.17g, sigma = %.17g 1/s, fd = %.17g Hz, kick at %.17g s\n",
		       p.fn, p.zeta, synth_sigma(&p), synth_wd(&p) / (2 * M_PI), p.t_pre);
		printf("t[s],theta[rad]\n");
		for (size_t i = 0; i < m; i++)
			printf("%.17g,%.17g\n", t[i], y[i]);
		free(t);
		free(y);
		return 0;
	}
	printf("%8s %6s %4s %5s | %6s %6s %6s %5s | %6s %6s %5s | %5s %5s %5s | %5s %5s %5s | %6s %17s\n",
	       "fs[Hz]", "zeta", "SNR", "n", "sigma%", "fd%", "zeta%", "sd%", "refus%", "expo%", "other",
	       "zrms_s", "zrms_f", "zrms_z", "zmax_s", "zmax_f", "zmax_z", "early%", "its sigma/fd/zeta%");
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 6; b++)
			for (int s = 0; s < 3; s++) {
				rdc_corner c = { fsv[a], zv[b], sv[s], spp, tail, pre };
				if (one)
					c = c1;
				rdc_stats st = rdc_run(&c, n, t, y, nmax, verbose);
				double cs = rdc_pct(st.cs, st.fits), cw = rdc_pct(st.cw, st.fits),
				       cz = rdc_pct(st.cz, st.fits);
				double sd = st.fits ? 100 * sqrt(0.95 * 0.05 / st.fits) : NAN;
				int out = !(cs >= 93 && cs <= 97 && cw >= 93 && cw <= 97 && cz >= 93 && cz <= 97);
				int beyond = out && !(fabs(cs - 95) <= 3 * sd && fabs(cw - 95) <= 3 * sd &&
				                      fabs(cz - 95) <= 3 * sd);
				printf("%8g %6g %4g %5d | %6.1f %6.1f %6.1f %5.2f | %6.1f %6.1f %5d | %5.2f %5.2f %5.2f | %5.1f %5.1f %5.1f | %6.1f %5.1f %5.1f %5.1f%s%s\n",
				       c.fs, c.zeta, c.snr, st.n, cs, cw, cz, sd, rdc_pct(st.refused, st.n),
				       rdc_pct(st.expo, st.n), st.other,
				       sqrt(st.zs2 / st.fits), sqrt(st.zw2 / st.fits), sqrt(st.zz2 / st.fits),
				       st.zs_max, st.zw_max, st.zz_max, rdc_pct(st.early, st.fits),
				       rdc_pct(st.ecs, st.early), rdc_pct(st.ecw, st.early), rdc_pct(st.ecz, st.early),
				       st.worst >= 0 && fmax(st.zs_max, fmax(st.zw_max, st.zz_max)) > 4 ? " !" : "",
				       beyond ? " beyond" : out ? " out" : "");
				fflush(stdout);
				if (out || st.other)
					bad++;
				if (one)
					goto done;
			}
done:
	free(t);
	free(y);
	return bad && n >= 200 ? 1 : 0;
}
