#!/bin/sh
# W16 on a voltage column in mV read as volts (whisker(7), W16): a bench
# log in mV without its unit gave C = 25000 V/m and no warning (inside
# the fitted-C band 1e-4..1e8).  No flex-sensor bridge gives more than
# some tens of volts: beyond 50 V the column is flagged, with the unit to
# write; real logs in volts (the shipped ones, a 12 V bridge) are not.
. "$WHISKER_TOP/tests/cli/lib.sh"
C="$WHISKER_BIN/whisker-calib"
G="$WHISKER_BIN/whisker-gen"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1
# a bench line v = 0.1 + 0.45 theta (V), C = 0.45/0.018 = 25 V/m, written in mV
awk 'BEGIN { print "angle,v"; for (i = 0; i <= 27; i++) { a = i / 100; printf "%g,%.6f\n", a, 1000 * (0.1 + 0.45 * a) + 0.05 * sin(i) } }' >mv.csv
"$C" bench --preset EF10 mv.csv --columns C,warnings >b.csv 2>b.err
ok $? "a bench log in mV without a unit still fits (exit 0)"
grep -q "warning: W16 (severe): v up to 221.5 V is implausible for a flex-sensor output (plausible up to 50 V): is the voltage column in mV? write v\[mV\]" b.err
ok $? "W16 names the column, its largest value and the unit to write: $(cat b.err)"
is_eq "$(csv_get b.csv warnings)" W16:severe "the warnings column carries W16"
expect_fail 1 "--strict: warning W16" "--strict refuses it" -- "$C" bench --preset EF10 --strict mv.csv
# headed v[mV]: the same log is C = 25 V/m and no W16
sed '1s/.*/angle,v[mV]/' mv.csv >mvu.csv
"$C" bench --preset EF10 mvu.csv --columns C >bu.csv 2>bu.err
is_rel "$(csv_get bu.csv C)" 25 1e-3 "with v[mV]: C = 25 V/m"
ok "$([ ! -s bu.err ]; echo $?)" "and no warning"
# headed v[V] with those numbers: the unit was written, check it
sed '1s/.*/angle,v[V]/' mv.csv >mvv.csv
"$C" bench --preset EF10 mvv.csv >/dev/null 2>bv.err
grep -q "W16 (severe): v up to 221.5 V .*: check the voltage column's unit" bv.err
ok $? "headed v[V]: W16 says to check the unit"
# a column named voltage: the hint names it
sed '1s/.*/angle,voltage/' mv.csv >mvn.csv
"$C" bench --preset EF10 mvn.csv >/dev/null 2>bn.err
grep -q "voltage up to 221.5 V .*write voltage\[mV\]" bn.err
ok $? "the hint uses the column's own name"
# real sensors: the shipped bench log (0.1 V) and a 12 V bridge are not flagged
"$C" bench --preset EF10 "$DATA/bench-ef10.csv" >/dev/null 2>s.err
grep -q W16 s.err
ok $((! $?)) "the shipped bench log: no W16"
awk 'BEGIN { print "angle,v"; for (i = 0; i <= 27; i++) { a = i / 100; printf "%g,%.6f\n", a, 10 + 8 * a + 1e-4 * sin(i) } }' >v12.csv
"$C" bench --preset EF10 v12.csv >/dev/null 2>v12.err
grep -q W16 v12.err
ok $((! $?)) "a bridge up to 12.2 V: no W16"
# tow: a table and a raw record in mV
"$G" tow a=3e-3 v0=0.5 U_lo=0.1 U_hi=1.0 nspeeds=5 repeats=2 noise=2e-5 seed=4 >tow.csv
awk -F, '/^#/ { next } /^run/ { print "run,U,v"; next } { printf "%s,%s,%.9g\n", $1, $2, 1000 * $3 }' OFS=, tow.csv >towmv.csv
"$C" tow towmv.csv >t.csv 2>t.err
ok $? "a tow table in mV fits (exit 0)"
grep -q "W16 (severe): v up to 503 V is implausible .*write v\[mV\]" t.err
ok $? "tow table: W16 ($(cat t.err))"
"$C" tow "$DATA/tow-ef10.csv" >/dev/null 2>ts.err
grep -q W16 ts.err
ok $((! $?)) "the shipped tow log: no W16"
awk -F, '/^#/ { next } /^t/ { print "t,U,v"; next } { printf "%s,%s,%.9g\n", $1, $2, 1000 * $3 }' "$DATA/tow-raw-ef10.csv" >rawmv.csv
"$C" tow rawmv.csv >/dev/null 2>r.err
grep -q "W16 (severe): v up to 5[0-9.]* V is implausible" r.err
ok $? "raw tow record in mV: W16 on its samples"
done_testing
