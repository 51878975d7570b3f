#!/bin/sh
# Messages for bad input that a new user meets: each is one line that says
# what is wrong and what to try (a nearest name, the cell's file:line and
# column), with the sysexits code.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
S="$WHISKER_BIN/whisker-sim"
F="$WHISKER_BIN/whisker-fit"
C="$WHISKER_BIN/whisker-calib"
cd "$T" || exit 1

# --- --sweep NAME typos get the nearest name, as options do ------------
expect_fail 64 'did you mean --sweep length=0.1:0.2:3?' "--sweep lenght= suggests length" -- \
	"$D" --sweep lenght=0.1:0.2:3
expect_fail 64 'did you mean --sweep modulus=' "--sweep modulsu= suggests modulus" -- \
	"$D" --sweep modulsu=1e5:2e5:3
expect_fail 64 'did you mean --sweep target-fr=' "whisker-design --sweep target-fx= suggests target-fr" -- \
	"$D" --sweep target-fx=1:2:3
expect_fail 64 'did you mean --sweep length=' "whisker-sim --sweep lenght= suggests length" -- \
	"$S" --sweep lenght=0.1:0.2:3 --step 1
expect_fail 64 'unknown parameter "zzzzzz"' "a name near nothing gets no suggestion" -- \
	"$D" --sweep zzzzzz=1:2:3
grep -q 'did you mean' err
ok $((! $?)) "and says no \"did you mean\""

# --- flow and force records: absurd cells and time axes -----------------
P="--preset ef10 --medium water"
awk 'BEGIN { print "t,U"; for (i = 0; i <= 200; i++) printf "%g,%g\n", i * 0.005, 0.3 + 0.1 * sin(i * 0.1) }' >flow.csv
awk -F, 'NR == 50 { $2 = "1e300" } 1' OFS=, flow.csv >big.csv
expect_fail 65 'big.csv:50: column "U": 1e+300 m/s is out of range for U' "a 1e300 flow cell is refused at its file:line and column" -- \
	"$S" $P --flow big.csv
awk -F, 'NR == 50 { $2 = "-2000" } 1' OFS=, flow.csv >fast.csv
expect_fail 65 'fast.csv:50: column "U"' "a flow of -2000 m/s is refused at its line" -- \
	"$S" $P --flow fast.csv
awk -F, 'NR == 1 { print "t,F"; next } NR == 30 { $2 = "3e7" } 1' OFS=, flow.csv >force.csv
expect_fail 65 'force.csv:30: column "F": 30000000 N is out of range' "a 3e7 N force cell is refused at its line" -- \
	"$S" $P --force-record force.csv
# a 999 m/s cell is within the bound: the reader lets it through
awk -F, 'NR == 50 { $2 = "999" } 1' OFS=, flow.csv >b999.csv
"$S" $P --flow b999.csv >/dev/null 2>&1
ok $? "a 999 m/s cell is within the bound and simulates"
# the time column in ms with no unit: W16 suggests t[ms]; with t[ms] no W16
awk -F, 'NR == 1 { print; next } { printf "%g,%s\n", $1 * 1000, $2 }' flow.csv >ms.csv
"$S" $P --duration 0.01 --flow ms.csv >/dev/null 2>err
grep -q 'W16: record time step 5 s = .*if ms, write t\[ms\]' err
ok $? "a time column in ms without a unit gets W16 suggesting t[ms]"
sed '1s/^t,/t[ms],/' ms.csv >ms-unit.csv
"$S" $P --duration 0.01 --flow ms-unit.csv >/dev/null 2>err
grep -q 'W16: record time' err
ok $((! $?)) "the same record with t[ms] gets no time-axis W16"
"$S" $P --flow flow.csv >/dev/null 2>err
grep -q 'W16: record time' err
ok $((! $?)) "a record sampled at 200 Hz gets no time-axis W16"
sed '1s/^t,/t[s],/' ms.csv >ms-s.csv
"$S" $P --duration 0.01 --flow ms-s.csv >/dev/null 2>err
grep -q "W16: record time step 5 s.*check the time column's unit" err
ok $? "with t[s] written, W16 says to check the time column's unit"
# a CVODE failure says what to try
printf 't,F\n0,0\n1e8,1\n' >long.csv
"$S" $P --force-record long.csv --rate 1e-6 >/dev/null 2>err; rc=$?
is_eq "$rc" 1 "a run CVODE cannot finish exits 1"
grep -v ': warning: ' err | grep -q 'CV_TOO_MUCH_WORK.*is the record.s time column in ms (write t\[ms\] in its header)'
ok $? "and its message says what to try (t[ms], --duration, --method bdf)"

# --- ring-down and scale logs: an absurd cell at its own line ------------
DATA="$WHISKER_TOP/data"
# the 40th data row of the shipped ring-down: its file line
l40=$(awk '!/^#/ && ++n == 41 { print NR; exit }' "$DATA/impulse-ef10.csv")
awk -F, '!/^#/ && ++n == 41 { $2 = "1e300" } 1' OFS=, "$DATA/impulse-ef10.csv" >rd.csv
expect_fail 65 "rd.csv:$l40: column \"theta\": 1e+300 rad is out of range" "a 1e300 ring-down cell is refused at its line, column named" -- \
	"$F" impulse --medium water rd.csv
awk -F, '!/^#/ && ++n == 41 { $2 = "-2000" } 1' OFS=, "$DATA/impulse-ef10.csv" >rd2.csv
expect_fail 65 "rd2.csv:$l40: column \"theta\"" "|theta| = 2000 rad is refused at its line" -- \
	"$F" impulse --medium water rd2.csv
awk -F, '!/^#/ && ++n == 41 { $2 = "1e300" } 1' OFS=, "$DATA/impulse-ef10.csv" >rd3.csv
expect_fail 65 "rd3.csv:$l40: column \"theta\": 1e+300 is out of range for signal" "with --signal (any unit) 1e300 is still refused" -- \
	"$F" impulse --medium water --signal theta rd3.csv
s10=$(awk '!/^#/ && ++n == 6 { print NR; exit }' "$DATA/scale-ef10.csv")
awk -F, '!/^#/ && ++n == 6 { $2 = "1e300" } 1' OFS=, "$DATA/scale-ef10.csv" >sc.csv
expect_fail 65 "sc.csv:$s10: column \"load\": 1e+297 kg is out of range for load" "a 1e300 g load is refused at its line (not K = 0)" -- \
	"$F" scale sc.csv
awk -F, '!/^#/ && ++n == 6 { $2 = "2e9" } 1' OFS=, "$DATA/scale-ef10.csv" >sc2.csv
expect_fail 65 "sc2.csv:$s10: column \"load\": 2000000 kg" "a load of 2e6 kg is refused at its line" -- \
	"$F" scale sc2.csv
awk -F, '!/^#/ && ++n == 6 { $1 = "5000" } 1' OFS=, "$DATA/scale-ef10.csv" >sc3.csv
expect_fail 65 "sc3.csv:$s10: column \"angle\": 5000 rad is out of range" "an angle of 5000 rad is refused at its line" -- \
	"$F" scale sc3.csv

# --- a unit of the wrong kind says what it is ----------------------------
printf 't[S],theta\n0,0\n0.001,0.1\n' >siemens.csv
expect_fail 65 'siemens.csv:1: column "t": expected a time (s), got an incompatible unit (S): S is siemens, a conductance; did you mean s?' \
	"t[S] names siemens and suggests s" -- "$F" impulse siemens.csv
printf 't[mS],theta\n0,0\n0.001,0.1\n' >msiemens.csv
expect_fail 65 'mS is millisiemens, a conductance; did you mean ms?' "t[mS] names millisiemens and suggests ms" -- \
	"$F" impulse msiemens.csv
expect_fail 64 '17S: expected a length (m), got an incompatible unit (S): S is siemens, a conductance' \
	"--length 17S names siemens (no s suggested for a length)" -- "$D" --length 17S
grep -q 'did you mean' err
ok $((! $?)) "and suggests no unit of the wrong kind"
printf 't[K],theta\n0,0\n0.001,0.1\n' >kelvin.csv
expect_fail 65 'expected a time (s), got a temperature (K)' "t[K] is named a temperature, once" -- \
	"$F" impulse kelvin.csv
grep -q 'is kelvin' err
ok $((! $?)) "without saying temperature twice"

# --- short names: L is length (not k1), Angle is theta as Time is t -------
printf 'L[mm],preset\n170,ef10\n' >L.csv
expect_fail 65 'L.csv:1: column "L": not a parameter; did you mean "length"?' "a batch column L suggests length" -- \
	"$D" L.csv
printf 'preset,D[mm]\nef10,12\n' >n.csv
expect_fail 65 'column "D": not a parameter; did you mean "membrane_diameter"?' "a batch column D suggests membrane_diameter" -- \
	"$D" n.csv
printf 'preset,l[mm]\nef10,18\n' >l.csv
expect_fail 65 'column "l": not a parameter; did you mean "follicle_length"?' "l (lower case) is the follicle length" -- \
	"$D" l.csv
printf 'lenght[mm],preset\n170,ef10\n' >typo.csv
expect_fail 65 'did you mean "length"?' "a misspelt column still gets its nearest name" -- "$D" typo.csv
"$F" impulse --medium water "$DATA/impulse-ef10.csv" 2>/dev/null | cut -d, -f2- >ref.out
sed 's/^t\[s\],theta\[rad\]$/Time[s],Angle[rad]/' "$DATA/impulse-ef10.csv" >angle.csv
grep -q '^Time\[s\],Angle\[rad\]$' angle.csv
ok $? "the ring-down header reads Time[s],Angle[rad]"
"$F" impulse --medium water angle.csv 2>/dev/null | cut -d, -f2- | cmp -s - ref.out
ok $? "a ring-down with Time and Angle columns fits as t and theta do"
"$F" scale "$DATA/scale-ef10.csv" 2>/dev/null | cut -d, -f2- >sref.out
sed 's/^angle\[rad\],/theta[rad],/' "$DATA/scale-ef10.csv" >stheta.csv
"$F" scale stheta.csv 2>/dev/null | cut -d, -f2- | cmp -s - sref.out
ok $? "a scale log with theta for angle fits the same"
sed 's/^angle\[rad\],/theta[rad],/' "$DATA/bench-ef10.csv" >btheta.csv
"$C" bench --preset ef10 "$DATA/bench-ef10.csv" 2>/dev/null | cut -d, -f2- >bref.out
"$C" bench --preset ef10 btheta.csv 2>/dev/null | cut -d, -f2- | cmp -s - bref.out
ok $? "a bench log with theta for angle calibrates the same"
test -s bref.out
ok $? "(the bench reference is not empty)"

done_testing
