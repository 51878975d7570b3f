#!/bin/sh
# whisker-design batch columns named like a computed column that also
# means an input (n, J, K, B): a differing value is refused (exit 65)
# naming the column, the row and the column that sets it; the programs'
# own output (plain, --units, --precision 3, an inversion) reads back in.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
cd "$T" || exit 1

printf 'name,length[mm],n\na,60,1.2\n' >n.csv
expect_fail 65 'n.csv:2: column "n": 1.2 differs from the computed n = 884.19' \
	"n = 1.2 beside the preset's k1: refused, not silently replaced" -- "$D" --preset EF10 n.csv
grep -q 'use boundary_constant to set n' "$T/err"; ok $? "the message names boundary_constant"
printf 'name,length[mm],J\na,60,1e-6\n' >j.csv
expect_fail 65 'j.csv:2: column "J": 1e-6 differs from the computed J' \
	"J = 1e-6 (3 % from the computed 9.676e-7, within its 1-digit rounding): refused" -- "$D" --preset EF10 j.csv
grep -q 'use inertia to set J' "$T/err"; ok $? "the message names inertia"
printf 'k1,K\n3.6,3.6000324\n3.6,3\n' >k.csv
expect_fail 65 'k.csv:3: column "K": 3 differs from the computed K = 3.6000324' \
	"K differing in the second row: refused naming line 3" -- "$D" --preset EF10 k.csv
grep -q 'use k1 (K = k1 + k2 l^2) to set K' "$T/err"; ok $? "the message says how K is set"
printf 'b1,B[mN m s/rad]\n0.0011,2\n' >bb.csv
expect_fail 65 'column "B[mN m s/rad]": 2 differs from the computed B = 0.0011' \
	"B in mN m s/rad differing: refused (units converted)" -- "$D" --preset EF10 bb.csv
expect_fail 65 'column "n": 1.2 differs' "--warnings none does not hide it" -- "$D" --preset EF10 --warnings none n.csv
# the value that means an input, set by its own column: consistent, runs
printf 'name,boundary_constant,n\na,1.2,1.2\n' >bc.csv
"$D" --preset EF10 bc.csv >bc.out 2>bc.err; ok $? "boundary_constant 1.2 with n 1.2: exit 0"
is_rel "$(csv_get bc.out n)" 1.2 1e-12 "n written is the boundary constant given"
# k1 = n E1 I/h (eq 5) with E1 = 20 kPa, D = 12 mm, h = 5 mm of EF10
is_rel "$(csv_get bc.out k1)" "$(awk 'BEGIN { pi = atan2(0, -1); printf "%.17g", 1.2 * 20e3 * pi * 0.012^4 / 64 / 0.005 }')" 1e-9 \
	"k1 from n = 1.2 by eq 5"
! grep -q 'differs' bc.err; ok $? "no line about n"

# --- the programs' own output reads back in, n J K B agreeing ---------------
for opts in "" "--units" "--precision 3" "--target-fn 60 --solve length" "--target-fr 50 --solve modulus"; do
	# shellcheck disable=SC2086
	"$D" --preset EF10 $opts --sweep length=0.05:0.2:4 >own.csv 2>/dev/null
	"$D" --preset EF10 own.csv >back.csv 2>back.err; rc=$?
	ok $rc "own output ($opts) reads back in ($(grep -v ': warning: W' back.err | head -1))"
	! grep -q 'input column' back.err; ok $? "own output ($opts): no column differs"
done
# an inversion read back: the solved length is the design's (J agrees)
"$D" --preset EF10 --target-fn 60 --solve length --sweep modulus=10e3:20e3:2 >inv.csv 2>/dev/null
"$D" --preset EF10 inv.csv >invb.csv 2>/dev/null; ok $? "inversion output reads back"
is_rel "$(csv_get invb.csv fn 2)" 60 1e-9 "read back with the solved length: fn = the target 60 Hz"
is_rel "$(csv_get invb.csv J 2)" "$(csv_get inv.csv J 2)" 1e-12 "and J of the solved design"
printf 'length,solved,solved_value\n0.1,width,3\n' >sv.csv
expect_fail 65 'column "solved": expected modulus, length or thickness' "a bad solved cell" -- "$D" --preset EF10 sv.csv

# --- whisker-sim --design reads n the same way ----------------------------
S="$WHISKER_BIN/whisker-sim"
expect_fail 65 'n.csv:2: column "n": 1.2 differs from the row' "whisker-sim --design: n = 1.2 beside the preset's k1 is refused" -- \
	"$S" --design n.csv --preset EF10 --step 1 --duration 0.01
grep -q 'use boundary_constant to set n' "$T/err"; ok $? "whisker-sim names boundary_constant"
"$S" --design bc.csv --preset EF10 --step 1 --duration 0.01 >/dev/null 2>&1; ok $? "whisker-sim --design: boundary_constant and n agreeing"
"$D" --preset EF10 --sweep length=0.05:0.2:3 >sw.csv 2>/dev/null
"$S" --design sw.csv --preset EF10 --step 1 --duration 0.01 >/dev/null 2>&1; ok $? "whisker-sim --design on whisker-design output"
done_testing
