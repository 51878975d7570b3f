#!/bin/sh
# Option messages: a bad option value names its option and gets the usual
# "(try 'PROG --help')"; an option followed by another option has no
# value; an option error names no file line; --skip-bad-rows says where
# the rows were; a CVODE failure's hint fits the run.
. "$WHISKER_TOP/tests/cli/lib.sh"
S="$WHISKER_BIN/whisker-sim"
D="$WHISKER_BIN/whisker-design"
C="$WHISKER_BIN/whisker-calib"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1
P="--preset EF10 --warnings none"

# --- the option and the help hint --------------------------------------
expect_fail 64 "--sine: \"1N:0\": the frequency must be positive (try 'whisker-sim --help')" \
	"whisker-sim --sine 1N:0 names the option" -- "$S" $P --sine 1N:0
expect_fail 64 "--pulse: \"1N:0\": the width must be positive (try 'whisker-sim --help')" \
	"whisker-sim --pulse 1N:0 names the option" -- "$S" $P --pulse 1N:0
expect_fail 64 "--chirp: \"1:5:0\": the stop frequency must be positive" \
	"whisker-sim --chirp 1:5:0 names the option" -- "$S" $P --chirp 1:5:0
expect_fail 64 "--k1: the total stiffness K = k1 + k2 l^2 must be positive, got 0 N m/rad with sensor-stiffness k2 = 0 N/m (try 'whisker-sim --help')" \
	"K = 0 names --k1 and sensor-stiffness" -- "$S" $P --k1 0 --sensor-stiffness 0 --step 1
expect_fail 64 "--target-fr: must be positive, got 0 Hz (try 'whisker-design --help')" \
	"whisker-design --target-fr 0 has the help hint" -- "$D" --preset EF10 --target-fr 0
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" -o cal.csv 2>/dev/null
expect_fail 64 "--noise must be positive in report (the resolution is --coverage times it), not 0 (try 'whisker-calib --help')" \
	"report --noise 0 says it must be positive" -- "$C" report --noise 0 cal.csv

# --- an option is not a value --------------------------------------------
expect_fail 64 "option --step needs a value (\"--duration\" is an option) (try 'whisker-sim --help')" \
	"--step --duration 1: --step has no value" -- "$S" $P --step --duration 1
expect_fail 64 "option --lowpass needs a value" "whisker-calib: the same rule" -- \
	"$C" apply --lowpass --causal cal.csv "$DATA/stream-ef10.csv"
expect_fail 64 "option --length needs a value" "whisker-design: the same rule" -- "$D" --length -x
# -inf and -nan are numbers the parser refuses, not options
expect_fail 64 "--length: \"-inf\": not a number" "--length -inf: refused as a number" -- "$D" --length -inf
expect_fail 64 "--theta0: \"-NaN\": not a number" "--theta0 -NaN: refused as a number" -- "$S" $P --step 1 --theta0 -NaN --duration 0.01
# negative numbers and "-" (standard input) are values
"$S" $P --step 1 --theta0 -0.01 --duration 0.01 --rate 100 >neg.csv 2>/dev/null
is_eq "$(csv_get neg.csv theta)" -0.01 "--theta0 -0.01 is a value"
"$C" report --noise 2e-5 --at -0.3,0.5 cal.csv >at.csv 2>/dev/null
is_eq "$(csv_get at.csv speed)" -0.3 "--at -0.3,0.5 is a value"
"$S" $P --step=-1 --duration 0.01 --rate 100 >eq.csv 2>/dev/null
is_eq "$(csv_get eq.csv F)" -1 "--step=-1 is a value"
printf 't,F\n0,1\n0.01,1\n' | "$S" $P --force-record - --rate 100 >stdin.csv 2>/dev/null
is_eq "$(csv_get stdin.csv F)" 1 "--force-record - reads standard input"

# --- an option error names no file line ----------------------------------
printf 't,v\n0,0.05\n0.01,0.051\n' >x.csv
expect_fail 64 "--lowpass with --sample-rate: low-pass cut-off 60 Hz must lie between 0 and half the sampling rate (50 Hz)" \
	"apply --lowpass 60 --sample-rate 100 names the options" -- "$C" apply --lowpass 60 --sample-rate 100 cal.csv x.csv
grep -q 'x.csv' err
ok $((! $?)) "and no file"

# --- --skip-bad-rows: the file and the first lines -------------------------
awk -F, 'NR == 15 || NR == 19 || NR == 22 || NR == 40 || NR == 60 { $2 = "x" } 1' OFS=, "$DATA/stream-ef10.csv" >bad5.csv
awk -F, 'NR == 7 { $2 = "" } 1' OFS=, "$DATA/stream-ef10.csv" >bad1.csv
"$C" apply --skip-bad-rows --warnings none cal.csv bad5.csv "$DATA/stream-ef10.csv" bad1.csv >/dev/null 2>sk.err
ok $? "apply --skip-bad-rows over three files"
is_eq "$(cat sk.err)" "whisker-calib: skipped 6 bad rows: bad5.csv lines 15, 19, 22 and 2 more; bad1.csv line 7" \
	"the note names each file, its first lines and the rest's count"
printf 'length\n0.17\n-1\n0.2\n' >neg.csv
"$D" --preset EF10 --skip-bad-rows --warnings none neg.csv >/dev/null 2>dk.err
is_eq "$(cat dk.err)" "whisker-design: skipped 1 bad row: neg.csv line 3" "whisker-design: a batch row at its line"

# --- CVODE's too-much-work hint fits the run -------------------------------
"$S" $P --step 1N --rate 0.5 --duration 4 --max-step 1e-6 -o cv.csv 2>cv.err; rc=$?
is_eq "$rc" 1 "a --max-step too small for the run exits 1"
ok "$([ ! -e cv.csv ]; echo $?)" "and writes no -o file"
grep -q 'CV_TOO_MUCH_WORK.*a larger --max-step (1e-06 s given)' cv.err
ok $? "the hint names the --max-step given: $(cat cv.err)"
grep -q 'time column' cv.err
ok $((! $?)) "and no record's time unit without a record"
printf 't,F\n0,0\n5,1\n10,1\n' >rec.csv
"$S" $P --force-record rec.csv --rate 0.1 --max-step 1e-6 >/dev/null 2>cvr.err
grep -q "CV_TOO_MUCH_WORK.*is the record's time column in ms (write t\[ms\] in its header)?.*a larger --max-step" cvr.err
ok $? "with a record: its time unit and the --max-step"

done_testing
