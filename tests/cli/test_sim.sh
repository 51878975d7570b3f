#!/bin/sh
# whisker-sim CLI tests (TAP): the whisker(7) REFERENCE VALUES vectors (full precision, 10
# digits) through the CLI to 1e-6 relative, --check over the presets,
# records (shipped, non-uniform == uniform, reversing), --design batches,
# the frequency response with shards and threads, contact, and bad input
# (tests/bad/sim/README) and absurd parameters.
. "$WHISKER_TOP/tests/cli/lib.sh"
S="$WHISKER_BIN/whisker-sim"
G="$WHISKER_BIN/whisker-gen"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1
q="--warnings none"

# --- whisker(7) REFERENCE VALUES: impulse, step, sine ----------------------
# impulse as theta'(0) = 1 rad/s, and as an angular impulse P = J (N m s)
"$S" --preset EF10 $q --omega0 1 --rate 1kHz --duration 20ms >imp.csv
ok $? "free response from omega0 = 1 rad/s"
is_rel "$(csv_get imp.csv theta 2)" 9.4834847188e-4 1e-6 "impulse theta(1 ms)"
is_rel "$(csv_get imp.csv theta 6)" 1.9404712957e-3 1e-6 "impulse theta(5 ms)"
is_rel "$(csv_get imp.csv theta 21)" 1.4259927142e-3 1e-6 "impulse theta(20 ms)"
"$S" --preset EF10 $q --impulse 2.170353655e-5 --rate 1kHz --duration 20ms --method bdf >impb.csv
is_rel "$(csv_get impb.csv theta 6)" 1.9404712957e-3 1e-6 "impulse P = J, bdf: theta(5 ms)"
is_rel "$(csv_get impb.csv omega 1)" 1 1e-9 "impulse: omega(0) = P/J"
"$S" --preset EF10 $q --step 1N --rate 1kHz --duration 3 >step.csv
is_rel "$(csv_get step.csv theta 6)" 3.1714848900e-2 1e-6 "step theta(5 ms)"
is_rel "$(csv_get step.csv theta 21)" 2.6630071444e-2 1e-6 "step theta(20 ms)"
is_rel "$(csv_get step.csv theta 3001)" 2.3610898613e-2 1e-6 "step theta_ss (3 s)"
is_rel "$(csv_get step.csv M 2)" 0.085 1e-12 "step: M = (L/2) F"
"$S" --preset EF10 $q --freq-response 10:200:2 >fr.csv 2>fr.err
is_rel "$(csv_get fr.csv theta_amp 1)" 2.4181871577e-2 1e-9 "sine 10 Hz |theta| (closed form)"
is_rel "$(csv_get fr.csv lag 1)" 0.0196639847 1e-8 "sine 10 Hz lag"
is_rel "$(csv_get fr.csv theta_amp 2)" 2.7683734185e-3 1e-9 "sine 200 Hz |theta|"
is_rel "$(csv_get fr.csv lag 2)" 3.0965571410 1e-9 "sine 200 Hz lag"
grep -q 'peak: f = 64.5684160' fr.err; ok $? "peak on standard error: $(cat fr.err)"
"$S" --preset EF10 $q --peak 10:200 >pk.csv 2>/dev/null
is_rel "$(csv_get pk.csv f)" 64.56841603 1e-9 "peak row: f_r"
is_rel "$(csv_get pk.csv theta_amp)" 1.9009934672e-1 1e-9 "peak row: |theta| at f_r"
is_rel "$(csv_get pk.csv lag)" 1.5084130344 1e-8 "peak row: lag at f_r"
# simulated steady states (a contact that never touches takes that path)
"$S" --preset EF10 $q --contact --max-angle 10 --freq-response 10:200:2 >frs.csv 2>/dev/null
is_eq "$(csv_get frs.csv simulated 1)" 1 "simulated steady state"
is_rel "$(csv_get frs.csv theta_amp 1)" 2.4181871577e-2 1e-6 "simulated 10 Hz |theta|"
is_rel "$(csv_get frs.csv theta_amp 2)" 2.7683734185e-3 1e-6 "simulated 200 Hz |theta|"
is_rel "$(csv_get frs.csv v_amp 2)" 4.983072153e-5 1e-6 "simulated 200 Hz |v| = C l |theta|"
"$S" --preset EF10 $q --sine 1N:64.56841603Hz --duration 0.8 --rate 5kHz --check >/dev/null 2>chk.err
ok $? "sine from rest at f_r, 0.8 s: --check passes ($(cat chk.err))"

# --- --check over presets, media, forcings and methods ---------------------
fails=0
for p in EF10 EF30 MM30; do for m in water air; do for f in "--impulse 1e-5" "--step 1" "--pulse 1:20ms:3ms" "--sine 1:90Hz"; do
	for meth in adams bdf exact; do
		"$S" --preset $p --medium $m $q $f --method $meth --duration 1 --check >/dev/null 2>c.err || { fails=$((fails + 1)); cat c.err; }
	done
done; done; done
ok $fails "--check within 1e-6 for 3 presets x 2 media x 4 forcings x 3 methods ($fails failures)"
"$S" --preset EF10 $q --step 1 --rtol 1e-3 --check -o loose.csv 2>loose.err
rc=$?
[ "$rc" -eq 1 ] && [ ! -e loose.csv ] && grep -q 'check failed' loose.err
ok $? "--check above the tolerance: exit 1, no -o file ($(tail -1 loose.err))"

# --- records -----------------------------------------------------------------
"$S" --preset EF10 $q --flow "$DATA/flow-cylinder.csv" --stats >cyl.csv 2>cyl.err
ok $? "shipped flow record"
is_eq "$(head -1 cyl.csv)" "t,F,M,theta,omega,v,U" "flow columns (U added)"
is_eq "$(($(wc -l <cyl.csv) - 1))" 2001 "one row per record sample (the record's own times)"
grep -q 'stats: method adams.*steps [0-9]' cyl.err; ok $? "--stats: $(cut -c1-120 cyl.err)"
# whole periods of the 3 Hz wake, after the start-up transient (e^-8)
mean=$(awk -F, 'NR > 1 && $1 >= 1 / 3 { s += $4; n++ } END { printf "%.9g", s / n }' cyl.csv)
is_rel "$mean" 5.28e-4 0.01 "mean angle behind the cylinder: 0.5 rho cd A z_cp (U0^2 + Ua^2/2)/K (1 %)"
"$S" --preset EF10 $q --flow "$DATA/flow-reversing.csv" >rev.csv
th=$(awk -F, '$1 == 2 { print $4 }' rev.csv)
is_rel "$th" -1.3889e-3 0.01 "reversed flow at t = 2 s: theta = -0.5 rho cd A z_cp U^2/K (1 %)"
# the same piecewise-linear flow with extra samples on its segments
"$G" flow fs=1000 n=1001 U0=0.4 Ua=0.2 fa=7 reverse=1 >uni.csv
awk -F, '/^#/ || /^t/ { print; next } { if (pt != "") printf "%.17g,%.17g\n", pt + (($1 - pt) * 0.37), pu + (($2 - pu) * 0.37); print; pt = $1; pu = $2 }' uni.csv >non.csv
for meth in adams exact; do
	"$S" --preset EF10 $q --flow uni.csv --rate 500 --method $meth >a.csv
	"$S" --preset EF10 $q --flow non.csv --rate 500 --method $meth >b.csv
	d=$(paste -d, a.csv b.csv | awk -F, 'NR > 1 { e = $4 - $11; if (e < 0) e = -e; if (e > m) m = e; a = $4 < 0 ? -$4 : $4; if (a > mx) mx = a } END { printf "%.3g", m / mx }')
	awk -v d="$d" 'BEGIN { exit !(d < 1e-8) }'; ok $? "non-uniform record == uniform, same flow ($meth): rel. difference $d < 1e-8"
done
# jittered timestamps of the same closed form: equal within the interpolation error
"$G" flow fs=1000 n=1001 U0=0.4 Ua=0.2 fa=7 reverse=1 jitter=0.6 >jit.csv
"$S" --preset EF10 $q --flow uni.csv --rate 500 >a.csv
"$S" --preset EF10 $q --flow jit.csv --rate 500 >b.csv
d=$(paste -d, a.csv b.csv | awk -F, 'NR > 1 { e = $4 - $11; if (e < 0) e = -e; if (e > m) m = e; a = $4 < 0 ? -$4 : $4; if (a > mx) mx = a } END { printf "%.3g", m / mx }')
awk -v d="$d" 'BEGIN { exit !(d < 1e-3) }'; ok $? "jittered timestamps == uniform within 1e-3 (linear interpolation): $d"
min=$(awk -F, 'NR > 1 && $4 < m { m = $4 } END { print m }' a.csv)
awk -v m="$min" 'BEGIN { exit !(m < 0) }'; ok $? "reversing flow gives a negative angle ($min rad)"
# a force record: exact and adams agree; M = z_cp F
printf '# force record\nTime[ms],force[N]\n0,0\n3,1\n4.5,-0.5\n10,0.2\n30,0\n' >frc.csv
"$S" --preset EF10 $q --force-record frc.csv --rate 2kHz --method exact >fe.csv
"$S" --preset EF10 $q --force-record frc.csv --rate 2kHz >fa.csv
d=$(paste -d, fe.csv fa.csv | awk -F, 'NR > 1 { e = $4 - $10; if (e < 0) e = -e; if (e > m) m = e; a = $4 < 0 ? -$4 : $4; if (a > mx) mx = a } END { printf "%.3g", m / mx }')
awk -v d="$d" 'BEGIN { exit !(d < 1e-7) }'; ok $? "force record: exact == adams within $d < 1e-7"
is_rel "$(awk -F, '$1 == 0.003 { print $3 }' fe.csv)" 0.085 1e-12 "force record in ms and N: M = z_cp F at 3 ms"
# a 10 ms pulse in a 10 s run
"$S" --preset EF10 $q --pulse 1N:10ms:5s --duration 10 --rate 1kHz --max-step 0 --check >/dev/null 2>p.err
ok $? "a 10 ms pulse in a 10 s run is found and matches its closed form ($(cat p.err))"

# --- contact, every step, formats --------------------------------------------
"$S" --preset EF10 $q --step 23 --contact --duration 0.3 --rate 20kHz >ct.csv
ok $? "contact run"
is_eq "$(head -1 ct.csv)" "t,F,M,theta,omega,v,contact" "contact column"
mx=$(awk -F, 'NR > 1 { a = $4 < 0 ? -$4 : $4; if (a > m) m = a } END { printf "%.9g", m }' ct.csv)
awk -v m="$mx" 'BEGIN { exit !(m <= 0.27 * 1.001) }'; ok $? "contact keeps |theta| = $mx within 0.1 % of max-angle 0.27"
grep -q ',1$' ct.csv; ok $? "contact flagged"
"$S" --preset EF10 $q --step 1 --duration 0.05 --every-step --stats >es.csv 2>es.err
steps=$(sed -n 's/.*steps \([0-9]*\),.*/\1/p' es.err)
is_eq "$(($(wc -l <es.csv) - 2))" "$steps" "--every-step: one row per CVODE step"
awk -F, 'NR > 2 && $1 <= p { exit 1 } { p = $1 }' es.csv; ok $? "--every-step: times increase"
"$S" --preset EF10 $q --step 1 --duration 0.01 --rate 1kHz --format json >j
[ "$(wc -l <j)" -eq 11 ] && grep -q '"theta":' j; ok $? "JSON rows"
"$S" --preset EF10 $q --chirp 1N:10Hz:200Hz:log --duration 1 --rate 2kHz >ch1.csv
"$S" --preset EF10 $q --chirp 1N:10Hz:200Hz:log --duration 1 --rate 2kHz --method bdf >ch2.csv
d=$(paste -d, ch1.csv ch2.csv | awk -F, 'NR > 1 { e = $4 - $10; if (e < 0) e = -e; if (e > m) m = e; a = $4 < 0 ? -$4 : $4; if (a > mx) mx = a } END { printf "%.3g", m / mx }')
awk -v d="$d" 'BEGIN { exit !(d < 1e-7) }'; ok $? "log chirp: adams == bdf within $d"

# --- --design: one run per row ------------------------------------------------
"$WHISKER_BIN/whisker-design" --preset EF10 $q --sweep k1=1:4:3 >d.csv
"$S" --preset EF10 $q --design d.csv --step 1 --duration 2 --rate 1 >ds.csv
ok $? "--design on a whisker-design sweep"
is_eq "$(cut -d, -f1 ds.csv | sort -u | tr '\n' ' ')" "2 3 4 line " "one run per design row (line column)"
is_rel "$(awk -F, '$1 == 2 && $2 == 2 { print $5 }' ds.csv)" "$(awk 'BEGIN { printf "%.12g", 0.085 / 1.0000324 }')" 1e-6 "row k1 = 1: theta_ss = z_cp F/K"
is_rel "$(awk -F, '$1 == 4 && $2 == 2 { print $5 }' ds.csv)" "$(awk 'BEGIN { printf "%.12g", 0.085 / 4.0000324 }')" 1e-6 "row k1 = 4: theta_ss = z_cp F/K"
"$WHISKER_BIN/whisker-fit" impulse --preset EF10 $q "$DATA/impulse-ef10.csv" >fit.csv
"$S" --preset EF10 $q --design fit.csv --omega0 1 --duration 0.005 --rate 1kHz >dfit.csv
ok $? "--design on a whisker-fit impulse row (B, J)"
printf 'K,B,J_eff\n3.6,0.0011,2.170353655e-5\n-1,0.001,2e-5\n' >bad-d.csv
expect_fail 65 "bad-d.csv:3: stiffness K must be positive" "--design row with K < 0" -- "$S" --preset EF10 $q --design bad-d.csv --step 1 --duration 0.01

# --- frequency response: rows through the row engine ------------------------
"$S" --preset EF10 $q --freq-response 10:300:40 >f1.csv 2>/dev/null
"$S" --preset EF10 $q --freq-response 10:300:40 --jobs 2 >f2.csv 2>/dev/null
cmp -s f1.csv f2.csv; ok $? "--jobs 2 == --jobs 1"
for k in 1 2 3; do "$S" --preset EF10 $q --freq-response 10:300:40 --shard $k/3 >s$k.csv 2>/dev/null; done
cat s1.csv s2.csv s3.csv | cmp -s - f1.csv; ok $? "--shard 1/3..3/3 concatenated == unsharded"
is_eq "$(($(wc -l <f1.csv) - 1))" 40 "40 frequencies"
"$S" --preset EF10 $q --freq-response 10:300:3 --sweep k1=1:4:2 >fk.csv
is_eq "$(($(wc -l <fk.csv) - 1))" 6 "--sweep k1 x 3 frequencies"

# --- bad input and absurd parameters ------------------------------------------
B="$WHISKER_TOP/tests/bad/sim"
grep -v '^#' "$B/README" | while IFS='	' read -r f code sub; do
	opt=--flow; case $f in force*) opt=--force-record ;; esac
	expect_fail "$code" "$sub" "bad record $f" -- "$S" --preset EF10 $q $opt "$B/$f"
done >bad.tap
cat bad.tap
N=$((N + $(grep -c '^ok\|^not ok' bad.tap))); FAILED=$((FAILED + $(grep -c '^not ok' bad.tap)))
expect_fail 66 "nothere.csv" "missing record file" -- "$S" --preset EF10 $q --flow nothere.csv
expect_fail 64 "--inertia: must be positive" "--inertia 0" -- "$S" --preset EF10 $q --inertia 0 --step 1
expect_fail 64 "--k1: must not be negative" "k1 < 0" -- "$S" --preset EF10 $q --k1 -1 --step 1
expect_fail 64 "--k1: the total stiffness K = k1 + k2 l^2 must be positive" "K = 0" -- "$S" --preset EF10 $q --k1 0 --sensor-stiffness 0 --step 1
expect_fail 64 "--rtol" "negative rtol" -- "$S" --preset EF10 $q --step 1 --rtol -1e-8
expect_fail 64 "--rate" "rate above 1e8 Hz" -- "$S" --preset EF10 $q --step 1 --rate 2e8
expect_fail 64 "more than 1e+08" "a run of more than 1e8 rows without --force" -- "$S" --preset EF10 $q --step 1 --duration 1e4 --rate 1e5
expect_fail 64 "give one forcing" "two forcings" -- "$S" --preset EF10 $q --step 1 --sine 1:10
expect_fail 64 "nothing to simulate" "no forcing" -- "$S" --preset EF10 $q
expect_fail 64 "--step" "a force with the wrong unit" -- "$S" --preset EF10 $q --step 3m
expect_fail 64 "frequency must be positive" "sine at 0 Hz" -- "$S" --preset EF10 $q --sine 1:0
expect_fail 64 "exact method has no exact discretisation of a chirp" "exact refuses a chirp" -- "$S" --preset EF10 $q --chirp 1:10:20 --method exact --duration 1
expect_fail 64 "closed form" "--check on a record" -- "$S" --preset EF10 $q --flow "$DATA/flow-cylinder.csv" --check
"$S" --preset EF10 $q --step 1 --rtol 1e-16 --atol 1e-30 -o fail.csv 2>cv.err
rc=$?
[ "$rc" -eq 1 ] && [ ! -e fail.csv ] && grep -q 'CVODE CVode failed at t = .*CV_TOO_MUCH_ACC' cv.err
ok $? "CVODE cannot finish: exit 1 with its reason and the time, no -o file ($(cat cv.err))"
"$S" --preset EF10 --flow no-such-record.csv >nr.out 2>nr.err; rc=$?
[ "$rc" -eq 66 ] && [ "$(wc -l <nr.err)" -eq 1 ] && [ ! -s nr.out ]
ok $? "a missing record is the only line on standard error, before any model warning (exit $rc)"
"$S" --preset EF10 $q --contact --max-angle 10 --freq-response 10:200:3 --jobs 2 --rtol 1e-16 --atol 1e-30 -o frfail.csv 2>cv.err
rc=$?
[ "$rc" -eq 1 ] && [ ! -e frfail.csv ] && grep -q 'CV_TOO_MUCH_ACC' cv.err
ok $? "a simulated frequency-response row CVODE cannot finish: exit 1 (not 64), no -o file (exit $rc)"

# a bad --columns is refused before the peak is computed or printed
expect_fail 64 'no output column "nope"' "--freq-response --columns nope: one message, no peak note" -- \
	"$S" --preset EF10 --warnings none --columns nope --freq-response 1Hz:1kHz:3

done_testing
