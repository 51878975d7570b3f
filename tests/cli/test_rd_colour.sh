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
# zeta 0.1 (windows of about 800 samples) coverage stays in band.  (A
# kick followed by a second or more of such noise is refused: the noise,
# estimated from second differences, reads low, and its slow swings pass
# for held lobes; see whisker-fit(1).)
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

while read -r zeta n; do
	: >z.txt
	for seed in $(seq 1 100); do
		"$G" impulse fs=5000 n="$n" fn=50 zeta="$zeta" snr=40 rho=0.9 offset=0.001 drift=0.002 seed="$seed" >r.csv
		s=$(gen_truth r.csv sigma); f=$(gen_truth r.csv fd)
		"$F" impulse --medium air --warnings none r.csv >o.csv 2>/dev/null || { echo refused >>z.txt; continue; }
		awk -F, -v s="$s" -v f="$f" 'NR == 2 { print ($3 - s) / $4, ($5 - f) / $6 }' o.csv >>z.txt
	done
	fits=$(grep -vc refused z.txt)
	[ "$fits" -ge 95 ]
	ok $? "zeta $zeta, rho 0.9: $fits of 100 records fitted"
	cs=$(awk '$1 != "refused" && $1 >= -1.96 && $1 <= 1.96' z.txt | wc -l)
	cf=$(awk '$1 != "refused" && $2 >= -1.96 && $2 <= 1.96' z.txt | wc -l)
	awk -v c="$cs" -v n="$fits" 'BEGIN { exit !(c >= 0.90 * n && c <= 0.99 * n) }'
	ok $? "  sigma covered in $cs of $fits (90..99 %)"
	awk -v c="$cf" -v n="$fits" 'BEGIN { exit !(c >= 0.90 * n && c <= 0.99 * n) }'
	ok $? "  fd covered in $cf of $fits (90..99 %)"
done <<'LIST'
0.3 674
0.1 1523
LIST

# white noise is not affected: no correlated-residual factor, no W10 on it
"$G" impulse fs=5000 n=674 fn=50 zeta=0.3 snr=40 seed=3 >w.csv
"$F" impulse --medium air w.csv >o.csv 2>e.txt
ok $? "white noise: fits"
! grep -q "residuals correlated" e.txt
ok $? "  no correlated-residual W10 ($(head -c 120 e.txt))"
done_testing
