#!/bin/sh
# whisker-fit CLI tests (TAP): shipped synthetic logs against their truth
# (data/synthetic-truth.txt), Table I, --plot, --skip-bad-rows, and bad
# input per log type (tests/bad/README, tests/bad/fit/README).
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

# --- the shipped logs against their truth ---------------------------------
"$F" impulse --preset EF10 --medium water "$DATA/impulse-ef10.csv" >i.csv 2>e
ok $? "impulse on the shipped EF10 log"
is_rel "$(csv_get i.csv sigma)" 25.340717 0.01 "EF10 sigma (1 %)"
is_rel "$(csv_get i.csv fd)" 64.694409 0.001 "EF10 fd (0.1 %)"
is_rel "$(csv_get i.csv B)" 1.0999664e-3 0.01 "EF10 B = 2 J sigma (1 %)"
is_eq "$(csv_get i.csv model)" oscillating "EF10 model column"
"$F" impulse --medium water "$DATA/impulse-ef30.csv" >i30.csv 2>/dev/null
is_rel "$(csv_get i30.csv sigma)" 8.29311 0.02 "EF30 sigma (2 %)"
is_rel "$(csv_get i30.csv fd)" 92.2906 0.002 "EF30 fd (0.2 %)"
"$F" impulse --medium air "$DATA/impulse-ef10-air.csv" >ia.csv 2>/dev/null
is_rel "$(csv_get ia.csv sigma)" 46.4183 0.02 "non-uniform time: sigma (2 %)"
is_rel "$(csv_get ia.csv fd)" 87.4284 0.002 "non-uniform time: fd (0.2 %)"
"$F" impulse --format json "$DATA/impulse-ef10.csv" "$DATA/impulse-ef30.csv" >j 2>/dev/null
[ "$(wc -l <j)" -eq 2 ] && grep -q '"file"' j; ok $? "two files give two JSON rows with a file key"
"$F" scale --preset EF10 "$DATA/scale-ef10.csv" >s.csv 2>/dev/null
ok $? "scale on the shipped EF10 log"
is_rel "$(csv_get s.csv K)" 3.6000324 0.01 "EF10 K (1 %)"
"$F" scale "$DATA/scale-ef30.csv" >s30.csv 2>/dev/null
is_rel "$(csv_get s30.csv K)" 7.3000324 0.01 "EF30 K (1 %)"
"$F" module --preset EF10 --medium water --scale "$DATA/scale-ef10.csv" --impulse "$DATA/impulse-ef10.csv" >m.csv 2>/dev/null
ok $? "module"
is_rel "$(csv_get m.csv J_ratio)" 1 0.02 "J_eff/J_geometry = 1 (2 %)"
"$F" n --membrane-diameter 12mm --membrane-thickness 5mm "$DATA/table1.csv" >n.csv 2>n.err
ok $? "n of Table I"
is_rel "$(awk -F, '$1=="pooled"{print $2}' n.csv)" 895.9 1e-4 "pooled n = 895.9 (whisker(7), TABLE I)"
"$F" impulse --strict "$DATA/impulse-ef10.csv" >o 2>e; rc=$?
[ $rc -eq 1 ] && [ ! -s o ]; ok $? "--strict turns W12 into exit 1 with empty stdout"

# --- W08 with several modules: every row named, not only the last ----------
is_eq "$(grep -c 'warning: W08' n.err)" 1 "one W08 line"
grep -q 'W08: .* in 2 of 3 rows .*rows 2 (-34 %), 3 (+51 %)' n.err; ok $? "W08 names rows 2 and 3: $(grep W08 n.err)"
is_eq "$(awk -F, '{print $1 ":" $NF}' n.csv | tr '\n' ' ')" "module:warnings EF10: EF30:W08 MM30:W08 pooled:W07;W08 " "per-row W08 column"

# --- --skip-bad-rows ---------------------------------------------------------
awk 'NR == 10 { sub(/,[0-9]+,/, ",,") } NR == 15 { sub(/,[0-9]+,/, ",\"12,5g\",") } { print }' \
	"$DATA/scale-ef10.csv" >badrows.csv
expect_fail 65 'badrows.csv:10: column "load": empty cell' "a bad row is an error by default" -- "$F" scale badrows.csv
"$F" scale --skip-bad-rows badrows.csv >sk.csv 2>sk.err
ok $? "--skip-bad-rows fits the good rows"
is_eq "$(grep -c 'skipped 2 bad rows' sk.err)" 1 "--skip-bad-rows counts them on stderr"
is_rel "$(csv_get sk.csv K)" 3.6000324 0.01 "K from the remaining rows (1 %)"
{ sed -n '1,8p' "$DATA/impulse-ef10.csv"; echo '0.0014,nan'; sed -n '9,$p' "$DATA/impulse-ef10.csv"; } >badimp.csv
"$F" impulse --skip-bad-rows badimp.csv >ski.csv 2>ski.err
ok $? "--skip-bad-rows on a ring-down"
grep -q 'skipped 1 bad row: badimp.csv line 9$' ski.err; ok $? "ring-down: one row skipped, at its line"
is_rel "$(csv_get ski.csv fd)" 64.694409 0.001 "ring-down fd with a row skipped"
printf 'angle,load\nx,1\n,2\n' >allbad.csv
expect_fail 65 "allbad.csv:1: no data rows" "all rows skipped: no data rows" -- "$F" scale --skip-bad-rows allbad.csv

# --- --plot ------------------------------------------------------------------
"$F" scale --plot s.png "$DATA/scale-ef10.csv" >ps.csv 2>/dev/null
ok $? "--plot PNG runs"
[ "$(head -c 8 s.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; ok $? "PNG magic bytes"
"$F" scale "$DATA/scale-ef10.csv" >nps.csv 2>/dev/null
cmp -s ps.csv nps.csv; ok $? "CSV output unchanged by --plot"
"$F" impulse --plot 'i plot.SVG' "$DATA/impulse-ef10.csv" >/dev/null 2>&1
ok $? "--plot SVG (a space in the name, upper-case extension)"
head -c 200 'i plot.SVG' | grep -q '^<?xml\|^<svg'; ok $? "SVG starts with <?xml or <svg"
grep -q '</svg>' 'i plot.SVG'; ok $? "SVG is complete"
"$F" module --scale "$DATA/scale-ef10.csv" --impulse "$DATA/impulse-ef10.csv" --plot m.svg >/dev/null 2>&1
ok $? "--plot with module"
grep -q '<svg' m.svg; ok $? "module plot written"
expect_fail 64 "must end in .png or .svg" "--plot with another extension" -- "$F" scale --plot s.pdf "$DATA/scale-ef10.csv"
expect_fail 64 "single quote" "--plot name with a single quote" -- "$F" scale --plot "it's.png" "$DATA/scale-ef10.csv"
expect_fail 64 "one FILE" "--plot with two inputs" -- "$F" scale --plot two.png "$DATA/scale-ef10.csv" "$DATA/scale-ef30.csv"
expect_fail 64 "not n" "--plot with n" -- "$F" n --plot n.png "$DATA/table1.csv"
mkdir nogp
expect_fail 69 "needs gnuplot, which is not on PATH" "gnuplot missing: exit 69" -- env PATH="$T/nogp" "$F" scale -o nogp.csv --plot nogp.png "$DATA/scale-ef10.csv"
[ ! -e nogp.png ] && [ ! -e nogp.csv ]; ok $? "gnuplot missing: no plot and no -o file"
mkdir fakegp
printf '#!/bin/sh\ncat >/dev/null\necho "line 1: bad script" >&2\nexit 1\n' >fakegp/gnuplot
chmod +x fakegp/gnuplot
expect_fail 70 "gnuplot failed (exit 1): line 1: bad script" "gnuplot failing: exit 70 with its message" -- env PATH="$T/fakegp:$PATH" "$F" scale --plot fail.png "$DATA/scale-ef10.csv"
[ ! -e fail.png ]; ok $? "gnuplot failing: no plot file"
expect_fail 73 "cannot create nodir/x.png" "--plot into a missing directory" -- "$F" scale --plot nodir/x.png "$DATA/scale-ef10.csv"
ls -a | grep -qi '^\.[a-z].*\.\(png\|svg\|csv\)\.' ; ok $((! $?)) "no temporary plot file left"

# --- bad input ---------------------------------------------------------------
# bad_case DESC EXPECTED_RC SUBSTRING ARGS...: one line naming FILE:LINE,
# the status, empty stdout, no -o file
bad_case() {
	desc=$1; want=$2; sub=$3; shift 3
	rm -f out.csv
	"$F" "$@" -o out.csv >out 2>err; rc=$?
	lines=$(grep -vc ': warning: ' err)
	if [ "$rc" -eq "$want" ] && [ ! -s out ] && [ "$lines" -eq 1 ] && [ ! -e out.csv ] &&
		grep -q '^whisker-fit: .*:[0-9][0-9]*: ' err && grep -qF -- "$sub" err; then
		ok 0 "$desc: exit $rc: $(grep -v ': warning: ' err | cut -c1-110)"
	else
		ok 1 "$desc: exit $rc (want $want), $lines lines, stdout $(wc -c <out) bytes: $(head -c 300 err)"
	fi
}
# the shared bad files are scale logs (tests/bad/README)
sh "$WHISKER_TOP/tests/bad/make-long-line.sh" "$T/long-line.csv"
grep -v '^#' "$WHISKER_TOP/tests/bad/README" | while IFS='	' read -r file want sub; do
	[ -n "$file" ] || continue
	p="$WHISKER_TOP/tests/bad/$file"
	[ "$file" = long-line.csv ] && p="$T/long-line.csv"
	bad_case "scale: tests/bad/$file" "$want" "$sub" scale --arm 0.17 "$p"
done >bad.tap
cat bad.tap
N=$((N + $(grep -c '^ok' bad.tap) + $(grep -c '^not ok' bad.tap)))
FAILED=$((FAILED + $(grep -c '^not ok' bad.tap)))
rm -f long-line.csv
# each log type's own bad files (tests/bad/fit/README)
grep -v '^#' "$WHISKER_TOP/tests/bad/fit/README" | while IFS='	' read -r file cmd want sub; do
	[ -n "$file" ] || continue
	bad_case "$cmd: tests/bad/fit/$file" "$want" "$sub" "$cmd" --membrane-diameter 12mm \
		--membrane-thickness 5mm "$WHISKER_TOP/tests/bad/fit/$file"
done >badfit.tap
cat badfit.tap
N=$((N + $(grep -c '^ok' badfit.tap) + $(grep -c '^not ok' badfit.tap)))
FAILED=$((FAILED + $(grep -c '^not ok' badfit.tap)))
# every bad file is listed
for f in "$WHISKER_TOP"/tests/bad/fit/*.csv; do
	grep -q "^$(basename "$f")	" "$WHISKER_TOP/tests/bad/fit/README"
	ok $? "tests/bad/fit/README lists $(basename "$f")"
done
expect_fail 66 "cannot open" "missing file -> 66" -- "$F" impulse "$T/missing.csv"
expect_fail 64 "unknown subcommand" "unknown subcommand -> 64" -- "$F" frobnicate
expect_fail 64 "missing subcommand" "no subcommand -> 64" -- "$F"
expect_fail 64 "module needs --scale" "module without --impulse" -- "$F" module --scale "$DATA/scale-ef10.csv"
expect_fail 64 "--scale - and --impulse -: standard input holds one log" "module: both logs from standard input" -- \
	"$F" module --scale - --impulse - </dev/null
# module takes K from the scale log: --stiffness was silently ignored
expect_fail 64 "--stiffness and --u-stiffness do nothing in module" "module --stiffness: usage error" -- \
	"$F" module --preset EF10 --medium water --scale "$DATA/scale-ef10.csv" --impulse "$DATA/impulse-ef10.csv" --stiffness 3
expect_fail 64 "--stiffness and --u-stiffness do nothing in module" "module --stiffness --u-stiffness: usage error" -- \
	"$F" module --preset EF10 --medium water --scale "$DATA/scale-ef10.csv" --impulse "$DATA/impulse-ef10.csv" --stiffness 3 --u-stiffness 5%
expect_fail 64 "--arm" "--arm of the wrong dimension" -- "$F" scale --arm 3s "$DATA/scale-ef10.csv"
expect_fail 64 "unknown option" "unknown option" -- "$F" scale --bogus

# the detected release of the shipped log (kicked at t = 0.05 s, 5 kHz)
"$F" impulse --preset EF10 --medium water --columns t_release,t_from "$WHISKER_TOP/data/impulse-ef10.csv" >rel.csv 2>/dev/null
awk -F, 'NR == 2 { d = $1 - 0.05; if (d < 0) d = -d; exit !(d <= 0.001 && $1 <= $2) }' rel.csv
ok $? "t_release within 1 ms (5 samples) of the true kick at 0.05 s, and not after t_from: $(tail -1 rel.csv)"
"$F" impulse --preset EF10 --medium water --from 0.06 --columns t_release "$WHISKER_TOP/data/impulse-ef10.csv" 2>/dev/null | tail -1 | grep -qx ''
ok $? "t_release is empty with --from"

# --help and the man page agree: tests/cli/test_manpages.sh
"$F" --version | grep -q '^whisker-fit (whisker toolkit) [0-9]'; ok $? "--version"
done_testing
