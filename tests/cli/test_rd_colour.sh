#!/bin/sh
# Ring-down errors under correlated (first-order autoregressive) noise in
# a window not much longer than the noise's correlation time.  The fit
# takes up the slow part of such noise, so the residuals' variance and
# lag-1 autocorrelation read low (rho 0.9 read as 0.5..0.85 in windows of
# 100..450 samples), and so did the errors: over 100 seeded records of a
# 50 Hz mode at 5 kHz, zeta 0.3, 40 dB, rho 0.9 (records of 674 samples,
# the kick at 250) the 95 % intervals held sigma in 82 % and fd in 85 %.  The rho
# and variance of the noise are now those whose expected residual
# moments match the observed ones; coverage must lie in 90..99 % (the
# binomial sd over 100 records is 2.2 points; the seeds are fixed).  At
# zeta 0.1 (windows of about 800 samples) coverage stays in band.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

# zruns K ARGS...: K seeded whisker-gen impulse records with ARGS; z.txt
# gets "z_sigma z_fd" per fit, "refused" per refusal; sets fits, cs, cf
# (fits, and fits with sigma and fd inside +-1.96 u)
zruns() {
	k=$1
	shift
	: >z.txt
	for seed in $(seq 1 "$k"); do
		"$G" impulse "$@" seed="$seed" >r.csv
		s=$(gen_truth r.csv sigma); f=$(gen_truth r.csv fd)
		"$F" impulse --medium air --warnings none r.csv >o.csv 2>/dev/null || { echo refused >>z.txt; continue; }
		awk -F, -v s="$s" -v f="$f" 'NR == 2 { print ($3 - s) / $4, ($5 - f) / $6 }' o.csv >>z.txt
	done
	fits=$(grep -vc refused z.txt)
	cs=$(awk '$1 != "refused" && $1 >= -1.96 && $1 <= 1.96' z.txt | wc -l)
	cf=$(awk '$1 != "refused" && $2 >= -1.96 && $2 <= 1.96' z.txt | wc -l)
}

while read -r zeta n; do
	zruns 100 fs=5000 n="$n" fn=50 zeta="$zeta" snr=40 rho=0.9 offset=0.001 drift=0.002
	[ "$fits" -ge 95 ]
	ok $? "zeta $zeta, rho 0.9: $fits of 100 records fitted"
	awk -v c="$cs" -v n="$fits" 'BEGIN { exit !(c >= 0.90 * n && c <= 0.99 * n) }'
	ok $? "  sigma covered in $cs of $fits (90..99 %)"
	awk -v c="$cf" -v n="$fits" 'BEGIN { exit !(c >= 0.90 * n && c <= 0.99 * n) }'
	ok $? "  fd covered in $cf of $fits (90..99 %)"
done <<'LIST'
0.3 674
0.1 1523
LIST

# A kick followed by a long stretch of such noise: the noise estimated
# from second differences reads 0.26 x its sd, and the slow swings of the
# noise after the decay passed for held lobes, so the first start fell
# late in the record and the fit was refused (64.7 Hz at 5 kHz, 20 dB,
# rho 0.9: of 40 seeded records of 1.2 s, 5 fitted; of 0.4 s, 10).  The
# lobes must now stand above the noise over one period: 26 and 28 fit.
# At least 20 of 40 must fit, and their intervals cover sigma and fd in
# 85 % of them or more (95 % expected; 85 % is 2.3 binomial sd below).
for n in 6000 2000; do
	zruns 40 n="$n" snr=20 rho=0.9
	[ "$fits" -ge 20 ]
	ok $? "kick, then $n samples of rho 0.9 noise: $fits of 40 records fitted (20 or more)"
	awk -v c="$cs" -v d="$cf" -v n="$fits" 'BEGIN { exit !(n > 0 && c >= 0.85 * n && d >= 0.85 * n) }'
	ok $? "  sigma covered in $cs, fd in $cf of $fits (85 % or more)"
done

# the same kick in white noise of that length: fitted, from the kick
"$G" impulse n=6000 snr=20 seed=5 >w.csv
"$F" impulse --medium air --warnings none --columns t_from w.csv >o.csv 2>e.txt
ok $? "white noise, 6000 samples: fits ($(head -c 120 e.txt))"
awk -F, 'NR == 2 { exit !($1 >= 0.05 && $1 < 0.06) }' o.csv
ok $? "  from the kick at 0.05 s (t_from $(awk -F, 'NR == 2 { print $1 }' o.csv))"

# white noise is not affected: no correlated-residual factor, no W10 on it
"$G" impulse fs=5000 n=674 fn=50 zeta=0.3 snr=40 seed=3 >w.csv
"$F" impulse --medium air w.csv >o.csv 2>e.txt
ok $? "white noise: fits"
! grep -q "residuals correlated" e.txt
ok $? "  no correlated-residual W10 ($(head -c 120 e.txt))"
done_testing
