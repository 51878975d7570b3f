#!/bin/sh
# whisker-calib CLI tests (TAP): the shipped synthetic logs against their
# truth (data/synthetic-truth.txt), the calibration record read back by
# apply and report, exact inversion of what tow fitted, whisker(7) eq 21
# and 12, plots, and bad input for every log kind.
. "$WHISKER_TOP/tests/cli/lib.sh"
C="$WHISKER_BIN/whisker-calib"
G="$WHISKER_BIN/whisker-gen"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1
# |got - want| <= k u: within_u GOT WANT U K DESCRIPTION
within_u() {
	awk -v g="$1" -v w="$2" -v u="$3" -v k="$4" 'BEGIN { d = g - w; if (d < 0) d = -d; exit !(g != "" && u > 0 && d <= k * u) }'
	ok $? "$5: $1 +- $4 x $3 contains $2"
}

# --- bench --------------------------------------------------------------
"$C" bench --preset EF10 "$DATA/bench-ef10.csv" >b.csv 2>e
ok $? "bench on the shipped EF10 log"
within_u "$(csv_get b.csv C)" 25 "$(csv_get b.csv u_C)" 2.004 "bench C (95 %, t 55 dof)"
# the 0.5 mV unloading loop lifts the line by its mean, 3 x 0.5 mV x sum sin(pi j/9)/57
v0b=$(awk 'BEGIN { s = 0; for (j = 0; j <= 8; j++) s += sin(3.141592653589793 * j / 9); printf "%.17g", 0.1 + 3 * 0.5e-3 * s / 57 }')
within_u "$(csv_get b.csv v0_bench)" "$v0b" "$(csv_get b.csv u_v0_bench)" 2.004 "bench v0 (95 %, with the loop's mean)"
is_eq "$(csv_get b.csv sweeps)" 3 "three sweeps"
is_eq "$(csv_get b.csv angle_max)" 0.27 "angle range to 0.27 rad"
# the same log in degrees and millivolts: the same C
awk -F, '/^#/ { print; next } /^angle/ { print "angle (deg),v[mV],phase,sweep"; next }
	{ printf "%.17g,%.17g,%s,%s\n", $1 * 45 / atan2(1, 1), $2 * 1000, $3, $4 }' "$DATA/bench-ef10.csv" >deg.csv
"$C" bench --follicle-length 18mm deg.csv >bd.csv 2>/dev/null
is_rel "$(csv_get bd.csv C)" "$(csv_get b.csv C)" 1e-9 "angle in deg and v in mV: the same C"
# branches from the angle sequence: without the phase and sweep columns
cut -d, -f1,2 "$DATA/bench-ef10.csv" >nophase.csv
"$C" bench --preset EF10 nophase.csv >bn.csv 2>/dev/null
is_eq "$(csv_get bn.csv sweeps)" 3 "sweeps found from the angle sequence"
is_rel "$(csv_get bn.csv hysteresis)" "$(csv_get b.csv hysteresis)" 1e-12 "same hysteresis without the phase column"

# --- tow: runs, the calibration record ----------------------------------
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" -o cal.csv 2>e
ok $? "tow with the bench log writes the calibration record"
within_u "$(csv_get cal.csv a)" 3e-3 "$(csv_get cal.csv u_a)" 2.05 "tow a (95 %)"
within_u "$(csv_get cal.csv v0)" 0.05 "$(csv_get cal.csv u_v0)" 2.05 "tow v0 (95 %)"
within_u "$(csv_get cal.csv cd_eff)" 1.1998353 "$(csv_get cal.csv u_cd_eff)" 2.05 "cd_eff = 4 K a/(C l L rho A) (truth 1.1998)"
is_rel "$(csv_get cal.csv a_pred)" "$(awk -v c="$(csv_get cal.csv C)" 'BEGIN { printf "%.17g", 1.0001372685408e-4 * c }')" 1e-9 "a_pred = eq 2 with the bench C"
is_eq "$(csv_get cal.csv C)" "$(csv_get b.csv C)" "the record carries the bench C"
# the record pipes into whisker-design: its C column is the calibration
# (it was ignored: a from the default C = 1 V/m, 25 x too small)
"$WHISKER_BIN/whisker-design" --preset EF10 --columns a --warnings none cal.csv >da.csv 2>/dev/null
"$WHISKER_BIN/whisker-design" --preset EF10 --calibration "$(csv_get cal.csv C)" --columns a --warnings none >db.csv 2>/dev/null
is_rel "$(csv_get da.csv a)" "$(csv_get db.csv a)" 1e-12 "whisker-design reads the record's C: a = $(csv_get da.csv a)"
is_eq "$(csv_get cal.csv speeds)" 10 "10 speeds, 30 runs: $(csv_get cal.csv runs)"
# a bench record made with another l: cd_eff depends on the slope C l only
"$C" bench --preset EF10 --follicle-length 20mm "$DATA/bench-ef10.csv" -o b20.csv 2>/dev/null
"$C" tow --preset EF10 --calibration-file b20.csv --columns cd_eff "$DATA/tow-ef10.csv" >cf.csv 2>/dev/null
is_rel "$(sed -n 2p cf.csv)" "$(csv_get cal.csv cd_eff)" 1e-5 "--calibration-file: cd_eff from the record's C l (l = 20 mm there)"
# reversed flow: negative speeds are U|U| < 0
"$G" tow a=3e-3 v0=0.05 nspeeds=6 repeats=2 reverse=1 seed=3 >rev.csv
"$C" tow rev.csv >rv.csv 2>/dev/null
ok $? "tow with negative (reversed) speeds"
within_u "$(csv_get rv.csv a)" 3e-3 "$(csv_get rv.csv u_a)" 2.1 "a from both directions"
is_eq "$(csv_get rv.csv speed_lo)" -1 "lowest speed -1 m/s"
# raw record t, U, v: split into steady runs
"$C" tow --calibration 25 --preset EF10 "$DATA/tow-raw-ef10.csv" >raw.csv 2>/dev/null
ok $? "tow on the raw record"
is_eq "$(csv_get raw.csv runs)" 11 "11 steady runs (6 rests, 5 speeds)"
within_u "$(csv_get raw.csv a)" 3e-3 "$(csv_get raw.csv u_a)" 2.3 "raw record a (95 %)"
is_rel "$(csv_get raw.csv noise)" 1e-4 0.05 "reading noise from within the runs"
is_eq "$(csv_get raw.csv window)" 0.5 "the steady-run rule is in the record"
# JSON record
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" --format json "$DATA/tow-ef10.csv" -o cal.json 2>/dev/null
ok $? "tow --format json"

# --- apply: exact inversion, negative flow, threshold, streams ------------
a=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "a") k = i } NR == 2 { print $k }' cal.csv)
v0=$(csv_get cal.csv v0)
"$G" stream a="$a" v0="$v0" U0=0.3 U1=0.6 f=0.5 fs=100 n=1000 noise=0 >exact.csv
"$C" apply cal.csv exact.csv >ap.csv 2>e
ok $? "apply the record to a stream made with its a and v0"
worst=$(awk -F, 'NR == FNR { if (FNR > 5) u[FNR - 5] = $3; next } FNR > 1 { t = u[FNR - 1]; if (t * t > 0.0025) { d = ($5 - t) / t; if (d < 0) d = -d; if (d > w) w = d } if ($5 < 0) neg++ }
	END { printf "%g %d", w, neg }' exact.csv ap.csv)
awk -v w="${worst% *}" 'BEGIN { exit !(w <= 1e-9) }'; ok $? "apply inverts tow to 1e-9 relative (worst $worst)"
awk -v n="${worst#* }" 'BEGIN { exit !(n > 100) }'; ok $? "negative flow comes back negative (${worst#* } samples)"
"$C" apply cal.json exact.csv | md5sum >j.md5; md5sum <ap.csv >c.md5
cmp -s j.md5 c.md5; ok $? "a JSON record gives the same stream"
tail -n +5 exact.csv | "$C" apply --line-buffered cal.csv - >ap2.csv 2>/dev/null
cmp -s ap.csv ap2.csv; ok $? "standard input (-) streams the same rows"
"$C" apply --threshold 0.3 --columns U,below_threshold cal.csv exact.csv >th.csv 2>/dev/null
awk -F, 'NR > 1 { u = $1 < 0 ? -$1 : $1; if ((u < 0.3) != ($2 == 1)) bad++ } END { exit bad > 0 }' th.csv
ok $? "below_threshold flags exactly |U| < 0.3 m/s"
"$C" apply --resolution 1.8e-5 --columns below_threshold cal.csv exact.csv | sort -u | tr '\n' ' ' >fl
is_eq "$(cat fl)" "0 1 below_threshold " "--resolution gives the threshold sqrt(dv/a)"
"$C" apply --lowpass 5 cal.csv "$DATA/stream-ef10.csv" >lp.csv 2>/dev/null
ok $? "zero-phase low-pass on a file"
tail -n +5 "$DATA/stream-ef10.csv" | "$C" apply --lowpass 5 cal.csv - >lpc.csv 2>/dev/null
"$C" apply --lowpass 5 --causal cal.csv "$DATA/stream-ef10.csv" >lpc2.csv 2>/dev/null
cmp -s lpc.csv lpc2.csv; ok $? "causal on standard input = --causal on the file"
# zero phase follows the true speed more closely than the causal filter (no lag)
err_of() { awk -F, 'NR == FNR { if (FNR > 5) u[FNR - 5] = $3; next } FNR > 1 { d = $5 - u[FNR - 1]; s += d * d; n++ } END { printf "%.6g", sqrt(s / n) }' "$DATA/stream-ef10.csv" "$1"; }
awk -v z="$(err_of lp.csv)" -v c="$(err_of lpc.csv)" 'BEGIN { exit !(z < c) }'
ok $? "zero-phase error $(err_of lp.csv) m/s < causal $(err_of lpc.csv) m/s against the true U"

# --- report: whisker(7) eq 21 and 12 --------------------------------------
# C l theta_max = 25 V/m 0.018 m 0.27 rad = 0.1215 V; dv = 0.1215/900 gives 30
"$C" report --resolution 1.35e-4 --at 0.5,1 cal.csv >r.csv 2>e
ok $? "report"
Cl=$(awk -v c="$(csv_get cal.csv C)" 'BEGIN { printf "%.17g", c * 0.018 * 0.27 }')
is_rel "$(csv_get r.csv range)" "$(awk -v x="$Cl" 'BEGIN { printf "%.17g", sqrt(x / 1.35e-4) }')" 1e-12 "U_max/U_min = sqrt(C l theta_max/dv) (eq 21)"
is_rel "$(csv_get r.csv umin)" "$(awk -v a="$a" 'BEGIN { printf "%.17g", sqrt(1.35e-4 / a) }')" 1e-12 "threshold sqrt(dv/a) (eq 12)"
is_rel "$(csv_get r.csv sensitivity 2)" "$(awk -v a="$a" 'BEGIN { printf "%.17g", 2 * a }')" 1e-12 "sensitivity 2 a U at 1 m/s"
is_rel "$(csv_get r.csv resolution_speed 1)" "$(awk -v a="$a" 'BEGIN { printf "%.17g", 1.35e-4 / (2 * a * 0.5) }')" 1e-12 "resolution dv/(2 a U) at 0.5 m/s"
is_eq "$(csv_get r.csv umax_by)" angle "max-angle sets U_max"
"$C" report --saturation-voltage 0.053 cal.csv --resolution 1e-4 >rs.csv 2>/dev/null
is_rel "$(csv_get rs.csv umax)" "$(awk -v a="$a" -v v0="$v0" 'BEGIN { printf "%.17g", sqrt((0.053 - v0) / a) }')" 1e-12 "U_max from the saturation voltage"
"$C" report --noise-file "$DATA/still-ef10.csv" cal.csv >rn.csv 2>/dev/null
sd=$(awk -F, '!/^#/ && !/^t/ { n++; s += $2; q += $2 * $2 } END { m = s / n; printf "%.17g", sqrt((q - n * m * m) / (n - 1)) }' "$DATA/still-ef10.csv")
is_rel "$(csv_get rn.csv resolution)" "$(awk -v s="$sd" 'BEGIN { printf "%.17g", 2 * s }')" 1e-6 "resolution = 2 x the still-water SD"
# the bench fit's linearity, hysteresis and repeatability (% FSO) from the record
for k in linearity hysteresis repeatability; do
	is_rel "$(csv_get rn.csv $k)" "$(csv_get cal.csv $k)" 1e-15 "report: $k = the record's ($(csv_get cal.csv $k) %)"
done
# --noise and --noise-file are alternatives (one was silently dropped)
expect_fail 64 "--noise and --noise-file are alternatives: give one" "report: --noise with --noise-file" -- \
	"$C" report --noise 1e-5 --noise-file "$DATA/still-ef10.csv" cal.csv
# --resolution (the threshold) and --noise (u_U) are not: both are used
"$C" report --resolution 1e-4 --noise 1e-5 cal.csv >rb.csv 2>/dev/null
is_eq "$(csv_get rb.csv resolution),$(csv_get rb.csv noise)" "0.0001,1e-05" "report: --resolution sets dv, --noise the noise of u_U"

# --- plots ---------------------------------------------------------------
if command -v gnuplot >/dev/null 2>&1; then
	"$C" bench --preset EF10 --plot b.svg "$DATA/bench-ef10.csv" >/dev/null 2>&1 && grep -q '<svg' b.svg
	ok $? "bench --plot draws an SVG"
	"$C" tow --preset EF10 --calibration 25 --plot t.png "$DATA/tow-ef10.csv" >/dev/null 2>&1 && [ -s t.png ]
	ok $? "tow --plot draws a PNG with the eq 2 prediction"
fi

# --- bad input ------------------------------------------------------------
printf 'angle,v\n0.1,1\n0.1,1.1\n0.1,1.2\n0.1,1.0\n0.1,1.1\n0.1,1.3\n' >const.csv
expect_fail 65 "the angle does not vary" "bench: constant angle" -- "$C" bench --preset EF10 const.csv
printf 'angle,v\n0,1\n0.1,1.1\n' >short.csv
expect_fail 65 "at least 5" "bench: too few rows" -- "$C" bench --preset EF10 short.csv
printf 'angle,voltage_x\n0,1\n' >nov.csv
expect_fail 65 'no column "v"' "bench: missing voltage column" -- "$C" bench --preset EF10 nov.csv
sed 's/^angle\[rad\],v\[V\]/angle[rad],v[m\/s]/' "$DATA/bench-ef10.csv" >mixed.csv
expect_fail 65 "v" "bench: a voltage column in m/s (wrong dimension)" -- "$C" bench --preset EF10 mixed.csv
sed '20s/,load,/,up,/;20s/,unload,/,up,/' "$DATA/bench-ef10.csv" >ph.csv
expect_fail 65 'expected load or unload' "bench: bad phase cell" -- "$C" bench --preset EF10 ph.csv
expect_fail 64 "follicle length" "bench: no follicle length" -- "$C" bench "$DATA/bench-ef10.csv"
expect_fail 64 "follicle length" "tow --calibration: no follicle length" -- "$C" tow --calibration 25 "$DATA/tow-ef10.csv"
expect_fail 64 "follicle length" "tow --bench: no follicle length" -- "$C" tow --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv"
printf 'U,v\n0.5,0.05\n0.5,0.051\n0.5,0.0505\n' >one.csv
expect_fail 1 "single speed" "tow: a single speed" -- "$C" tow one.csv
printf 'U,v\n0.2,0.05\n0.8,0.051\n' >two.csv
expect_fail 1 "degree of freedom" "tow: two runs" -- "$C" tow two.csv
printf 'U,v\n0.50,0.05\n0.52,0.04\n0.50,0.06\n0.52,0.05\n' >flat.csv
expect_fail 1 "does not follow" "tow: the voltage does not follow U|U|" -- "$C" tow flat.csv
printf 'speed_x,v\n0.5,0.05\n' >nou.csv
expect_fail 65 'no column "U"' "tow: missing speed column" -- "$C" tow nou.csv
sed 's/^run,U\[m\/s\],v\[V\]/run,U[V],v[V]/' "$DATA/tow-ef10.csv" >mixu.csv
expect_fail 65 "U" "tow: a speed column in V (mixed units)" -- "$C" tow mixu.csv
expect_fail 64 "--window must be positive" "tow: a negative window" -- "$C" tow --window -1 "$DATA/tow-raw-ef10.csv"
expect_fail 64 "--accel-max must be positive" "tow: a negative acceleration limit" -- "$C" tow --accel-max -0.1 "$DATA/tow-raw-ef10.csv"
awk -F, 'NR == 400 { $1 = $1 - 1 } { print }' OFS=, "$DATA/tow-raw-ef10.csv" >back.csv
expect_fail 65 "time goes backwards" "tow raw: time backwards" -- "$C" tow back.csv
expect_fail 65 "not a calibration" "apply: a tow log is not a calibration" -- "$C" apply "$DATA/tow-ef10.csv" exact.csv
expect_fail 66 "nonexistent" "apply: no calibration file" -- "$C" apply nonexistent.csv exact.csv
# an option of another subcommand is an error, not ignored (they exited 0)
expect_fail 64 "--lowpass does nothing in bench (it applies to apply)" "bench --lowpass" -- "$C" bench --preset EF10 --lowpass 5 "$DATA/bench-ef10.csv"
expect_fail 64 "--at does nothing in tow (it applies to report)" "tow --at" -- "$C" tow --preset EF10 --at 0.3 "$DATA/tow-ef10.csv"
expect_fail 64 "--window does nothing in apply (it applies to tow)" "apply --window" -- "$C" apply --window 3 cal.csv exact.csv
expect_fail 64 "--bench does nothing in report" "report --bench" -- "$C" report --noise 1e-5 --bench "$DATA/bench-ef10.csv" cal.csv
expect_fail 64 "--coverage does nothing in apply" "apply --coverage" -- "$C" apply --coverage 3 cal.csv exact.csv
# options shown as alternatives (a | b) in a SYNOPSIS: both given is an
# error, not one of them silently dropped (tow used the bench C)
for alt in "--bench $DATA/bench-ef10.csv --calibration 25:--bench and --calibration" \
	"--bench $DATA/bench-ef10.csv --calibration-file cal.csv:--bench and --calibration-file" \
	"--calibration-file cal.csv --calibration 25:--calibration-file and --calibration"; do
	expect_fail 64 "${alt#*:} are alternatives: give one" "tow ${alt%%:*}" -- "$C" tow --preset EF10 ${alt%%:*} "$DATA/tow-ef10.csv"
done
expect_fail 64 "--threshold and --resolution are alternatives: give one" "apply --threshold --resolution" -- \
	"$C" apply --threshold 0.3 --resolution 4e-5 cal.csv exact.csv
expect_fail 64 "--noise and --noise-file are alternatives: give one" "apply --noise --noise-file" -- \
	"$C" apply --noise 1e-5 --noise-file "$DATA/still-ef10.csv" cal.csv exact.csv
grep -qF "(try 'whisker-calib --help')" err
ok $? "with the usual help suffix"
# tow with two logs writes two rows; apply and report took the first in silence
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" "$DATA/tow-ef10.csv" -o cal2.csv 2>/dev/null
expect_fail 65 "more than one calibration row" "report: a record of two calibrations" -- "$C" report --noise 1e-5 cal2.csv
expect_fail 65 "more than one calibration row" "apply: a record of two calibrations" -- "$C" apply cal2.csv exact.csv
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" "$DATA/tow-ef10.csv" --format json -o cal2.json 2>/dev/null
expect_fail 65 "cal2.json:2: the record holds more than one calibration object" "report: JSON lines of two calibrations" -- "$C" report --noise 1e-5 cal2.json
expect_fail 64 "calibration record" "apply: no CAL" -- "$C" apply
printf 't,v\n0,0.05\n0.01,0.051\n0.03,0.052\n0.04,0.05\n' >gap.csv
expect_fail 65 "uniform sampling" "apply: low-pass on a non-uniform record" -- "$C" apply --lowpass 5 cal.csv gap.csv
expect_fail 64 "half the sampling rate" "apply: cut-off above Nyquist" -- "$C" apply --lowpass 80 --sample-rate 100 cal.csv exact.csv
expect_fail 65 "not a number" "apply: a bad voltage cell" -- sh -c "printf 't,v\n0,0.05\n0.01,x\n' | '$C' apply cal.csv -"
"$C" apply - exact.csv <cal.json | cmp -s - ap.csv; ok $? "a JSON record on standard input"
"$C" apply - exact.csv <cal.csv | cmp -s - ap.csv; ok $? "a CSV record on standard input"
printf '# a comment\nC,a\n1,x\n' >badcal.csv
expect_fail 65 'badcal.csv:3: column "a": not a number' "a bad cell in a record is named" -- "$C" apply badcal.csv exact.csv
expect_fail 65 '<stdin>:3: column "a": not a number' "... also on standard input" -- sh -c "'$C' apply - exact.csv <badcal.csv"
expect_fail 65 "const.csv:1: the angle does not vary" "tow --bench: a bad bench log is named" -- "$C" tow --preset EF10 --bench const.csv "$DATA/tow-ef10.csv"
printf 't,v\n0,0.05\n' >still1.csv
expect_fail 65 "at least 2 samples" "report: a one-sample still-water record" -- "$C" report --noise-file still1.csv cal.csv
printf 't,U,v\n0,0.1,0.05\n0.1,0.2,0.05\n0.2,0.3,0.05\n0.3,0.4,0.05\n' >ramp.csv
expect_fail 1 "no steady run" "tow: a raw record that never holds a speed" -- "$C" tow ramp.csv
printf 't,v\n0,0.05\n0.01,\n0.02,0.0503\n' >holes.csv
"$C" apply --skip-bad-rows --columns t cal.csv holes.csv >sk.csv 2>sk.err
is_eq "$(tr '\n' ' ' <sk.csv)" "t 0 0.02 " "apply --skip-bad-rows drops the row with an empty v"
grep -q "skipped 1" sk.err; ok $? "... and counts it: $(cat sk.err)"
expect_fail 64 "resolution" "report: no resolution and no noise" -- "$C" report cal.csv
expect_fail 64 "--plot draws bench and tow" "--plot with apply" -- "$C" apply --plot x.png cal.csv exact.csv
# a sensor wired the other way round: the bench's C < 0 was fed to tow as
# if given by --calibration ("--calibration: must be positive", exit 64)
awk -F, 'BEGIN { OFS = "," } /^#/ || /^angle/ { print; next } { $2 = sprintf("%.9f", 0.2 - $2); print }' "$DATA/bench-ef10.csv" >brev.csv
"$C" bench --preset EF10 --columns C brev.csv >crev.csv 2>/dev/null
is_rel "$(csv_get crev.csv C)" -25 0.01 "reversed bench: C = -25 V/m (the sign carried)"
expect_fail 65 "brev.csv: column \"C\": the bench gives C = -2" "tow --bench with C < 0: the bench named, exit 65" -- \
	"$C" tow --preset EF10 --bench brev.csv "$DATA/tow-ef10.csv"
"$C" bench --preset EF10 brev.csv >crec.csv 2>/dev/null
expect_fail 65 "column \"C\": the calibration record gives C = -2" "tow --calibration-file with C < 0: exit 65" -- \
	"$C" tow --preset EF10 --calibration-file crec.csv "$DATA/tow-ef10.csv"
done_testing
