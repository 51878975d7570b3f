#!/bin/sh
# whisker-fit scale on few points and with --no-intercept: every column
# follows the model fitted, checked against the closed-form OLS sums
# computed here in awk; a through-origin fit that the intercept test
# rejects, and logs too short for a line plus its uncertainty, are refused.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
cd "$T" || exit 1

# ols FILE MODE: K u_K T0 u_T0 (- through the origin) r2 of the rows of a deg,N m log (MODE 0:
# through the origin, 1: with intercept), from the textbook sums
ols() {
	awk -F, -v mode="$2" 'NR > 1 { x[++m] = $1 * atan2(0, -1) / 180; y[m] = $2 }
	END {
		for (i = 1; i <= m; i++) { sx += x[i]; sy += y[i]; sxx0 += x[i] * x[i]; sxy0 += x[i] * y[i] }
		xm = sx / m; ym = sy / m
		for (i = 1; i <= m; i++) { sxx += (x[i] - xm)^2; sxy += (x[i] - xm) * (y[i] - ym); syy += (y[i] - ym)^2 }
		if (mode == 0) { K = sxy0 / sxx0; T0 = 0 } else { K = sxy / sxx; T0 = ym - K * xm }
		for (i = 1; i <= m; i++) ssr += (y[i] - K * x[i] - T0)^2
		if (mode == 0) { uK = sqrt(ssr / (m - 1) / sxx0); uT0 = "-" }
		else { s2 = ssr / (m - 2); uK = sqrt(s2 / sxx); uT0 = sprintf("%.17g", sqrt(s2 * (1 / m + xm * xm / sxx))) }
		printf "%.17g %.17g %.17g %s %.17g\n", K, uK, T0, uT0, 1 - ssr / syy }' "$1"
}

printf 'angle[deg],torque[N m]\n1,0.001\n2,0.002\n3,0.0031\n' >three.csv
"$F" scale --no-intercept three.csv >o.csv 2>e; rc=$?
ok $rc "--no-intercept on 3 points that go through the origin: exit 0"
set -- $(ols three.csv 0)
is_rel "$(csv_get o.csv K)" "$1" 1e-12 "through-origin K = sum(theta T)/sum(theta^2)"
is_rel "$(csv_get o.csv u_K)" "$2" 1e-12 "through-origin u_K with N - 1 degrees of freedom"
is_eq "$(csv_get o.csv T0)" 0 "T0 = 0 by construction"
is_eq "$(csv_get o.csv u_T0)" "" "u_T0 empty: T0 is not estimated"
is_eq "$(csv_get o.csv t_T0)" "" "t_T0 empty"
is_rel "$(csv_get o.csv r2)" "$5" 1e-12 "r2 = 1 - SSR/Syy of the through-origin residuals"
# the same log with the intercept: every column from the line with T0
"$F" scale three.csv >w.csv 2>/dev/null; ok $? "3 points with the intercept: exit 0"
set -- $(ols three.csv 1)
is_rel "$(csv_get w.csv K)" "$1" 1e-12 "3 points: OLS slope"
is_rel "$(csv_get w.csv u_K)" "$2" 1e-9 "3 points: u_K with 1 degree of freedom"
is_rel "$(csv_get w.csv T0)" "$3" 1e-9 "3 points: T0"
is_rel "$(csv_get w.csv u_T0)" "$4" 1e-9 "3 points: u_T0"
is_rel "$(csv_get w.csv r2)" "$5" 1e-12 "3 points: r2"

# an offset the origin line cannot absorb: refused with the reason
printf 'angle[deg],torque[N m]\n1,0.011\n2,0.012\n3,0.0131\n4,0.014\n' >offset.csv
expect_fail 1 "through the origin does not fit" "--no-intercept with a significant intercept: exit 1" -- "$F" scale --no-intercept offset.csv
grep -q 'T0 = 0.01 N m, t = ' "$T/err"; ok $? "the refusal names T0 and its t statistic"
"$F" scale offset.csv >wo.csv 2>we; ok $? "the same log with the intercept: exit 0"
grep -q 'W10.*significant intercept' we; ok $? "... with W10 naming the intercept"
# too few rows for the line and its uncertainty, in both models
printf 'angle[deg],torque[N m]\n1,0.001\n2,0.002\n' >two.csv
expect_fail 65 "at least 3 are needed" "2 points with the intercept: exit 65" -- "$F" scale two.csv
expect_fail 65 "at least 3 are needed" "2 points through the origin: exit 65" -- "$F" scale --no-intercept two.csv
# exact data: T0 and u_T0 are rounding; no intercept warning, no refusal
printf 'angle[rad],torque[N m]\n0.01,0.036\n0.02,0.072\n0.03,0.108\n0.04,0.144\n' >exact.csv
"$F" scale --no-intercept exact.csv >x.csv 2>xe; ok $? "exact through-origin data, --no-intercept: exit 0"
is_rel "$(csv_get x.csv K)" 3.6 1e-12 "exact data: K = 3.6"
"$F" scale exact.csv >x1.csv 2>xe1; ok $? "exact data with the intercept: exit 0"
! grep -q 'intercept' xe1; ok $? "exact data: rounding is not a significant intercept"

# branches follow the model too: loading 1..5 deg, unloading 5..1 deg
{
	echo 'angle[deg],torque[N m],phase'
	for a in 1 2 3 4 5; do awk -v a="$a" 'BEGIN { printf "%s,%.6f,load\n", a, a * 0.001 + (a % 2) * 2e-6 }'; done
	for a in 5 4 3 2 1; do awk -v a="$a" 'BEGIN { printf "%s,%.6f,unload\n", a, a * 0.00102 + (a % 2) * 2e-6 }'; done
} >br.csv
"$F" scale --no-intercept br.csv >b.csv 2>/dev/null; ok $? "branches with --no-intercept: exit 0"
grep ',load$' br.csv | sed '1i h' >load.csv
grep ',unload$' br.csv | sed '1i h' >unload.csv
set -- $(ols load.csv 0); is_rel "$(csv_get b.csv K_load)" "$1" 1e-12 "K_load through the origin"
is_rel "$(csv_get b.csv u_K_load)" "$2" 1e-9 "u_K_load through the origin"
set -- $(ols unload.csv 0); is_rel "$(csv_get b.csv K_unload)" "$1" 1e-12 "K_unload through the origin"
"$F" scale br.csv >b1.csv 2>/dev/null
set -- $(ols load.csv 1); is_rel "$(csv_get b1.csv K_load)" "$1" 1e-12 "K_load with the intercept"
# angles in degrees or mrad without a unit were read as radians: K 57 x
# or 1000 x too small, exit 0, no warning; now W16 (severe) names the
# unit to write, and a log past the linear range or max-angle gets W04
S="$WHISKER_TOP/data/scale-ef10.csv"
"$F" scale --columns K "$S" >k0.csv 2>/dev/null
awk -F, 'NR <= 4 || /^#/ { next } NR == 5 { print "angle,load[g],phase"; next } { printf "%.6f,%s,%s\n", $1 * 180 / 3.141592653589793, $2, $3 }' "$S" >deg.csv
"$F" scale --columns K,warnings deg.csv >kd.csv 2>kd.err
ok $? "degrees without a unit: still fitted (exit 0)"
grep -q 'W16 (severe): angle up to 15.47 rad is implausible .*is the angle column in deg? write angle\[deg\]' kd.err
ok $? "  W16 (severe) names angle[deg]: $(head -c 200 kd.err)"
sed '1s/^angle,/angle[deg],/' deg.csv >deg2.csv
"$F" scale --columns K,warnings deg2.csv >kd2.csv 2>kd2.err
is_rel "$(csv_get kd2.csv K)" "$(csv_get k0.csv K)" 1e-5 "angle[deg]: K as the radian log's (6-digit cells)"
[ ! -s kd2.err ]; ok $? "  angle[deg]: no warning ($(head -c 120 kd2.err))"
awk -F, 'NR <= 5 || /^#/ { next } { printf "%.3f,%s,%s\n", $1 * 1000, $2, $3 }' "$S" | sed '1i angle,load[g],phase' >mrad.csv
"$F" scale --strict mrad.csv >/dev/null 2>km.err
[ $? -eq 1 ] && grep -q 'is the angle column in mrad? write angle\[mrad\]' km.err
ok $? "mrad without a unit: --strict refuses, W16 names angle[mrad]: $(head -c 160 km.err)"
sed '1s/^angle,/angle[rad],/' mrad.csv >mrad2.csv
"$F" scale mrad2.csv >/dev/null 2>km2.err
grep -q "check the angle column's unit" km2.err && ! grep -q 'write angle' km2.err
ok $? "  with the unit rad written: check the unit ($(head -c 160 km2.err))"
awk -F, 'NR <= 5 || /^#/ { next } { printf "%.6f,%s,%s\n", $1 * 0.6 / 0.27, $2, $3 }' "$S" | sed '1i angle[rad],load[g],phase' >wide.csv
"$F" scale wide.csv >/dev/null 2>kw.err
grep -q 'W04 (severe): angle = 0.6 rad in the scale log exceeds max-angle 0.27 rad' kw.err
ok $? "a log to 0.6 rad: W04 beyond max-angle ($(head -c 160 kw.err))"
"$F" scale --max-angle 1 wide.csv >/dev/null 2>kw2.err
grep -q 'W04: angle = 0.6 rad in the scale log beyond the tested linear range' kw2.err
ok $? "  with --max-angle 1: W04 beyond the linear range ($(head -c 160 kw2.err))"
"$F" scale "$S" >/dev/null 2>k0.err
[ ! -s k0.err ]; ok $? "the shipped log (to 0.27 rad): no warning"

# u_K of a short log has few degrees of freedom: +-1.96 u_K covered K in
# 73..89 % of logs of 3..8 points; W10 gives the t factor (Student t,
# 97.5 % quantile: 3.182 at 3 degrees of freedom, 2.306 at 8)
awk 'NR <= 10' "$S" >s5.csv
"$F" scale s5.csv >/dev/null 2>s5.err
grep -q 'W10: only 5 points (3 degrees of freedom): the 95 % interval of K is +-3.18 u_K' s5.err
ok $? "5 points: W10 gives +-3.18 u_K ($(head -c 150 s5.err))"
awk 'NR <= 15' "$S" >s10.csv
"$F" scale s10.csv >/dev/null 2>s10.err
grep -q 'only 10 points (8 degrees of freedom): the 95 % interval of K is +-2.31 u_K' s10.err
ok $? "10 points: +-2.31 u_K"
awk 'NR <= 17' "$S" >s12.csv
"$F" scale s12.csv >/dev/null 2>s12.err
! grep -q 'degrees of freedom' s12.err
ok $? "12 points (10 degrees of freedom): no such W10"

# an arm column (the moment arm of each row) was dropped as unused and
# --arm (0.17 m) taken instead: 42 % high for a scale at 120 mm
awk -F, '/^#/ { next } NR == 5 { print $0 ",arm[mm]"; next } { print $0 ",170" }' "$S" >arm170.csv
"$F" scale --columns K arm170.csv >ka.csv 2>/dev/null
is_rel "$(csv_get ka.csv K)" "$(csv_get k0.csv K)" 1e-12 "arm column of 170 mm: K as with --arm 0.17"
# rows at 120 mm carry 17/12 the load for the same torque (loads not rounded)
awk -F, '/^#/ { next } NR == 5 { print $0 ",arm[mm]"; next } NR % 2 { printf "%s,%.10g,%s,120\n", $1, $2 * 17 / 12, $3; next } { print $0 ",170" }' "$S" >armmix.csv
"$F" scale --columns K armmix.csv >km.csv 2>/dev/null
is_rel "$(csv_get km.csv K)" "$(csv_get k0.csv K)" 1e-9 "arm column of 120 and 170 mm by row: K as the single-arm log's (loads to 10 digits)"
expect_fail 64 "has an arm column and --arm is given: keep one" "arm column and --arm: usage error" -- "$F" scale --arm 0.12 arm170.csv
awk -F, 'NR == 8 { sub(/,170$/, ",0") } { print }' arm170.csv >arm0.csv
expect_fail 65 "arm0.csv:8: column \"arm\": the moment arm must be positive, got 0 m" "an arm of 0: the line named" -- "$F" scale arm0.csv

done_testing
