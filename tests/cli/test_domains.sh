#!/bin/sh
# Impossible values are refused, not turned into numbers: every parameter's
# domain (positive, non-negative, at most another parameter, dimensionless
# and not an angle) in one message form, overflow as a status naming the
# input, and no message ever printing nan.  Options exit 64, batch rows 65,
# with one message line and nothing on standard output.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
cd "$T" || exit 1

# no_nan DESCRIPTION: the last expect_fail's message prints no nan or inf
no_nan() {
	if grep -qiw -e nan -e inf -e -nan "$T/err"; then ok 1 "$1: $(head -1 "$T/err")"; else ok 0 "$1"; fi
}

# --- options (exit 64) ---
expect_fail 64 "--boundary-constant: must be positive, got -1" "negative n with a given k1" -- \
	"$D" --preset MM30 --k1 1 --boundary-constant -1
expect_fail 64 "--wetted-length: must not exceed length (0.17 m), got 10 m" "wetted length beyond the shaft" -- \
	"$D" --preset EF10 --wetted-length 10m
expect_fail 64 "--added-mass: 15deg: expected a dimensionless number (a plain number or %), got an angle (deg)" \
	"an angle for a dimensionless parameter" -- "$D" --preset EF10 --added-mass 15deg
expect_fail 64 "--strouhal: 2 rad: expected a dimensionless number" "rad for the Strouhal number" -- \
	"$D" --preset EF10 --strouhal "2 rad"
expect_fail 64 "--settling-fraction: must lie strictly between 0 and 1, got 1" "settling fraction 1" -- \
	"$D" --preset EF10 --settling-fraction 1
expect_fail 64 "--speed-min: must not exceed speed-max (2 m/s), got 3 m/s" "speed-min above speed-max" -- \
	"$D" --preset EF10 --speed-min 3
expect_fail 64 "--sensor-damping: must not be negative, got -1 N s/m" "negative sensor damping" -- \
	"$D" --preset EF10 --sensor-damping -1
expect_fail 64 "--modulus: 1e+308 Pa is out of the model's range (k1 is not finite)" "modulus 1e308 overflows k1" -- \
	"$D" --preset EF10 --modulus 1e308
no_nan "modulus 1e308"
expect_fail 64 "--length: 1e-300 m is out of the model's range" "length 1e-300 underflows J" -- \
	"$D" --preset EF10 --length 1e-300
no_nan "length 1e-300"
expect_fail 64 "--u-modulus: 1e+300 Pa is too large for first-order propagation" "u-modulus 1e300" -- \
	"$D" --preset EF10 --u-modulus 1e300
expect_fail 64 "--target-fr: 1e+300 Hz is out of the model's range" "target fr 1e300 Hz" -- \
	"$D" --preset EF10 --target-fr 1e300
no_nan "target fr 1e300"

# accepted: percent for a dimensionless parameter, the limits themselves
"$D" --preset EF10 --settling-fraction 2% >pc.csv 2>/dev/null
"$D" --preset EF10 --settling-fraction 0.02 >fr.csv 2>/dev/null
is_eq "$(csv_get pc.csv ts_eps)" "$(csv_get fr.csv ts_eps)" "settling-fraction 2% = 0.02"
"$D" --preset EF10 --wetted-length 0.17 >/dev/null 2>&1
ok $? "wetted-length = length is accepted"

# --- batch rows (exit 65, file:line and the column) ---
printf 'length[mm]\n170\n1e300\n' >big.csv
expect_fail 65 'big.csv:3: column "length": 1e+297 m is out of the model'"'"'s range (J is not finite)' \
	"length[mm] = 1e300 in a row" -- "$D" --preset EF10 big.csv
no_nan "length 1e300 mm in a row"
printf 'k1,boundary_constant\n1,1.7\n1,-1\n' >n.csv
expect_fail 65 'n.csv:3: column "boundary_constant": must be positive, got -1' "negative n in a row" -- \
	"$D" --preset MM30 n.csv
printf 'wetted_length\n0.1\n10\n' >wet.csv
expect_fail 65 'wet.csv:3: column "wetted_length": must not exceed length (0.17 m), got 10 m' \
	"wetted length beyond the shaft in a row" -- "$D" --preset EF10 wet.csv
printf 'added_mass[deg]\n15\n' >deg.csv
expect_fail 65 "deg.csv:1" "an angle unit on a dimensionless column" -- "$D" --preset EF10 deg.csv
printf 'modulus\n1e308\n' >mod.csv
expect_fail 65 'mod.csv:2: column "modulus": 1e+308 Pa is out of the model' "modulus 1e308 in a row" -- \
	"$D" --preset EF10 mod.csv
no_nan "modulus 1e308 in a row"

# --- a swept k1 is reported as given ---
"$D" --preset EF10 --sensor-stiffness 3 --sweep k1=log:1e-4:3.7:9 >sw.csv 2>/dev/null
ok $? "k1 sweep with a stiff sensor runs"
is_eq "$(head -1 sw.csv | cut -d, -f1-2)" "k1,b1" "a swept k1 is one column, not k1,k1 (the k1 used is the k1 swept)"

# --- test hooks are not exported from the shared library ---
if command -v nm >/dev/null 2>&1; then
	nm -D --defined-only "$WHISKER_BIN/../libwhisker.so" | awk '{ print $NF }' >syms
	is_eq "$(grep -c '_$' syms)" 0 "no internal (trailing _) symbol exported: $(grep '_$' syms | tr '\n' ' ')"
	is_eq "$(grep -vc '^whisker_' syms)" 0 "every exported symbol has the whisker_ prefix"
fi
done_testing
