#!/bin/sh
# whisker-calib report: the uncertainty of a still-water record's noise SD
# (relative 1/sqrt(2 (N - 1)) for N normal samples) is u_noise, and
# u_umin = (umin/2) sqrt((u_a/a)^2 + (u_dv/dv)^2) with dv = 2 noise,
# against the closed form on whisker-gen still records of known N; a bare
# --noise has no known uncertainty (u_noise empty, u_umin from u_a alone),
# nor has --resolution (u_umin from u_a alone); and u_noise is the spread
# of the noise over independent records.
. "$WHISKER_TOP/tests/cli/lib.sh"
C="$WHISKER_BIN/whisker-calib"
G="$WHISKER_BIN/whisker-gen"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" -o cal.csv 2>/dev/null
a=$(csv_get cal.csv a); ua=$(csv_get cal.csv u_a)
for n in 20 200 2000; do
	"$G" stream a=3e-3 v0=0.05 U0=0 U1=0 fs=100 n=$n noise=2e-5 seed=$n >still$n.csv
	"$C" report --noise-file still$n.csv cal.csv --columns noise,u_noise,umin,u_umin >r$n.csv 2>/dev/null
	ok $? "report with a $n-sample still-water record"
	sd=$(awk -F, '!/^#/ && !/^t/ { k++; s += $2; q[k] = $2 } END { m = s / k; for (i = 1; i <= k; i++) d += (q[i] - m)^2; printf "%.17g", sqrt(d / (k - 1)) }' still$n.csv)
	is_rel "$(csv_get r$n.csv u_noise)" "$(awk -v s="$sd" -v n=$n 'BEGIN { printf "%.17g", s / sqrt(2 * (n - 1)) }')" 1e-9 \
		"N = $n: u_noise = sd/sqrt(2 (N - 1))"
	is_rel "$(csv_get r$n.csv u_umin)" "$(awk -v s="$sd" -v n=$n -v a="$a" -v ua="$ua" 'BEGIN { u = sqrt(2 * s / a); ra = ua / a; rd = 1 / sqrt(2 * (n - 1))
		printf "%.17g", 0.5 * u * sqrt(ra * ra + rd * rd) }')" 1e-9 "N = $n: u_umin = (umin/2) sqrt((u_a/a)^2 + 1/(2 (N - 1)))"
done
# the noise term dominates at the shipped 1000 samples (it was left out)
"$C" report --noise-file "$DATA/still-ef10.csv" cal.csv --columns umin,u_umin >rs.csv 2>/dev/null
awk -v u="$(csv_get rs.csv u_umin)" -v m="$(csv_get rs.csv umin)" -v a="$a" -v ua="$ua" 'BEGIN { exit !(u > 5 * 0.5 * m * ua / a) }'
ok $? "shipped record: u_umin $(csv_get rs.csv u_umin) over 5 x the u_a term alone"
# no known uncertainty of a bare number
"$C" report --noise 2e-5 cal.csv --columns umin,u_noise,u_umin >rb.csv 2>/dev/null
is_eq "$(csv_get rb.csv u_noise)" "" "--noise 2e-5: u_noise empty (not known)"
is_rel "$(csv_get rb.csv u_umin)" "$(awk -v m="$(csv_get rb.csv umin)" -v a="$a" -v ua="$ua" 'BEGIN { printf "%.17g", 0.5 * m * ua / a }')" 1e-12 \
	"--noise 2e-5: u_umin from u_a alone"
"$C" report --resolution 4e-5 --noise-file still200.csv cal.csv --columns umin,u_umin >rr.csv 2>/dev/null
is_rel "$(csv_get rr.csv u_umin)" "$(awk -v m="$(csv_get rr.csv umin)" -v a="$a" -v ua="$ua" 'BEGIN { printf "%.17g", 0.5 * m * ua / a }')" 1e-12 \
	"--resolution 4e-5 (with a still record for u_U): u_umin from u_a alone"
# u_noise is the spread: the SD of the noise over 200 independent
# 50-sample records against the mean u_noise (SE of an SD from 200 draws: 5 %)
for s in $(seq 1 200); do
	"$G" stream a=3e-3 v0=0.05 U0=0 U1=0 fs=100 n=50 noise=2e-5 seed=$((1000 + s)) >st.csv
	"$C" report --noise-file st.csv cal.csv --columns noise,u_noise 2>/dev/null | sed -n 2p
done >pool.csv
r=$(awk -F, '{ n++; x = $1; s += x; q += x * x; u += $2 } END { m = s / n; printf "%.6g", sqrt((q - n * m * m) / (n - 1)) / (u / n) }' pool.csv)
awk -v r="$r" 'BEGIN { exit !(r > 0.8 && r < 1.2) }'
ok $? "SD of the noise over 200 records / mean reported u = $r (1 within 4 SE)"
done_testing
