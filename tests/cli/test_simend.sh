#!/bin/sh
# whisker-sim: the last row is the state at t = --duration, also when
# --rate does not divide the duration (it fell short: --duration 0.001
# --rate 1 wrote t = 0 only), checked against the closed-form step
# response theta(t) = (M/K) [1 - e^(-zeta wn t) (cos wd t + zeta wn/wd sin wd t)]
# and the whisker(7) REFERENCE VALUES.
. "$WHISKER_TOP/tests/cli/lib.sh"
S="$WHISKER_BIN/whisker-sim"
D="$WHISKER_BIN/whisker-design"
cd "$T" || exit 1
q="--preset EF10 --warnings none"

"$D" $q --columns K,B,J >kbj.csv
K=$(csv_get kbj.csv K); B=$(csv_get kbj.csv B); J=$(csv_get kbj.csv J)
step() { # step T: theta(T) of a 1 N step at L/2 = 0.085 m
	awk -v K="$K" -v B="$B" -v J="$J" -v t="$1" 'BEGIN { wn = sqrt(K / J); z = B / (2 * sqrt(K * J)); wd = wn * sqrt(1 - z * z)
		printf "%.17g", 0.085 / K * (1 - exp(-z * wn * t) * (cos(wd * t) + z * wn / wd * sin(wd * t))) }'
}
for m in adams bdf exact; do
	"$S" $q --step 1N --duration 0.001 --rate 1 --method $m >a.csv
	is_eq "$(awk -F, 'NR > 1 { printf "%s ", $1 }' a.csv)" "0 0.001 " "$m: --duration 0.001 --rate 1 writes t = 0 and t = 0.001"
	is_rel "$(csv_get a.csv theta 2)" "$(step 0.001)" 1e-8 "$m: theta(1 ms) = the closed form"
done
# 5 ms at 300 Hz: 0, 3.33 ms, then 5 ms (the reference step vector)
"$S" $q --step 1N --duration 5ms --rate 300 >b.csv
is_eq "$(awk -F, 'NR > 1 { n++; t = $1 } END { print n, t }' b.csv)" "3 0.005" "3 rows, the last at 5 ms"
is_rel "$(csv_get b.csv theta 3)" 3.1714848900e-2 1e-6 "theta(5 ms) = the reference step value"
is_rel "$(csv_get b.csv theta 2)" "$(step 0.0033333333333333333)" 1e-8 "theta(1/300 s) on the clock, as before"
# a rate that divides the duration: no extra row
"$S" $q --step 1N --duration 20ms --rate 1kHz >c.csv
is_eq "$(awk -F, 'NR > 1 { n++; t = $1 } END { print n, t }' c.csv)" "21 0.02" "20 ms at 1 kHz: 21 rows, none added"
is_rel "$(csv_get c.csv theta 21)" 2.6630071444e-2 1e-6 "theta(20 ms) = the reference step value"
# the default run ends at 80 J/B
"$S" $q --step 1N >d.csv
is_rel "$(tail -n 1 d.csv | cut -d, -f1)" "$(awk -v B="$B" -v J="$J" 'BEGIN { printf "%.17g", 80 * J / B }')" 1e-12 "the default run's last row is at 80 J/B"
# a force record shorter than the run: held, and the run's end written
printf 't,F\n0,1\n0.002,1\n' >rec.csv
"$S" $q --force-record rec.csv --duration 5ms >e.csv
is_eq "$(awk -F, 'NR > 1 { printf "%s ", $1 }' e.csv)" "0 0.002 0.005 " "record times, then the end of the run"
is_rel "$(csv_get e.csv theta 3)" 3.1714848900e-2 1e-6 "theta(5 ms) of the held 1 N record"
done_testing
