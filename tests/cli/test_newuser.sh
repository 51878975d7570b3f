#!/bin/sh
# What a new lab engineer feeds the programs: logs saved by a spreadsheet
# (tab- or semicolon-separated, decimal commas, CRLF, BOM), options typed
# with one dash or a decimal comma.  Each either reads to the same numbers
# as the comma-separated original or fails with one line naming file:line.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
F="$WHISKER_BIN/whisker-fit"
C="$WHISKER_BIN/whisker-calib"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

# --- tab-separated logs -------------------------------------------------
# The shipped ring-down, its comment header (which holds commas) kept and
# its body tab-separated: the same fit, number for number.
"$F" impulse --medium water "$DATA/impulse-ef10.csv" 2>/dev/null | cut -d, -f2- >ref.out
awk '/^#/ { print; next } { gsub(/,/, "\t"); print }' "$DATA/impulse-ef10.csv" >imp.tsv
"$F" impulse --medium water imp.tsv >tsv.out 2>/dev/null
ok $? "a tab-separated ring-down log is read"
cut -d, -f2- tsv.out | cmp -s - ref.out
ok $? "and fits to the same numbers as the comma-separated log"
fd=$(csv_get tsv.out fd)
is_rel "$fd" 64.67 0.001 "fd of the tab-separated log"
# CRLF line ends and a BOM on the tab-separated file
{ printf '\357\273\277'; sed 's/$/\r/' imp.tsv; } >imp-crlf.tsv
"$F" impulse --medium water imp-crlf.tsv 2>/dev/null | cut -d, -f2- | cmp -s - ref.out
ok $? "a tab-separated log with a BOM and CRLF gives the same fit"
# a quoted header cell sends the line through libcsv: tabs still separate
grep -v '^#' "$DATA/impulse-ef10.csv" |
	awk 'NR == 1 { print "\"t[s]\"\t\"theta[rad]\""; next } { gsub(/,/, "\t"); print }' >quoted.tsv
"$F" impulse --medium water quoted.tsv 2>/dev/null | cut -d, -f2- | cmp -s - ref.out
ok $? "quoted tab-separated header cells"
# an empty first cell stays a cell: an error, not a shifted row
printf 't[s]\ttheta[rad]\n0\t0.001\n\t0.002\n' >gap.tsv
expect_fail 65 'gap.tsv:3: column "t": empty cell' "an empty first cell of a TSV row is an empty cell" \
	-- "$F" impulse gap.tsv

# --- semicolon-separated (decimal-comma locales) --------------------------
"$F" scale --preset EF10 "$DATA/scale-ef10.csv" 2>/dev/null | cut -d, -f2- >sref.out
grep -v '^#' "$DATA/scale-ef10.csv" | tr ',' ';' >scale-semi.csv
"$F" scale --preset EF10 scale-semi.csv 2>/dev/null | cut -d, -f2- | cmp -s - sref.out
ok $? "a semicolon-separated scale log with decimal points gives the same fit"
grep -v '^#' "$DATA/scale-ef10.csv" | tr ',.' ';,' >scale-euro.csv
expect_fail 65 'scale-euro.csv:2: column "angle": not a number: "0,000000" (a decimal comma? write a point)' \
	"decimal commas are refused with the cell, its line and a hint" -- "$F" scale scale-euro.csv
printf 'length[mm];modulus[kPa]\n120,5;20\n' >d-euro.csv
expect_fail 65 'd-euro.csv:2: column "length": not a number: "120,5" (a decimal comma' \
	"a decimal comma in a design batch file" -- "$D" --preset EF10 d-euro.csv
# a comma-separated log keeps commas as the separator even when a cell is "12,5"
printf 'angle[rad],load[g]\n0,0\n0.01,"12,5"\n' >quoted-comma.csv
expect_fail 65 'quoted-comma.csv:3: column "load": not a number: "12,5" (a decimal comma' \
	"a quoted decimal comma in a comma-separated log" -- "$F" scale quoted-comma.csv

# --- design batch files and calibration records in TSV --------------------
"$D" --preset EF10 "$WHISKER_TOP/examples/designs.csv" >dref.out 2>/dev/null
tr ',' '\t' <"$WHISKER_TOP/examples/designs.csv" >designs.tsv
"$D" --preset EF10 designs.tsv >d.out 2>/dev/null
ok $? "a tab-separated design batch file is read"
cmp -s d.out dref.out
ok $? "and gives the comma-separated file's predictions"
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" -o cal.csv 2>/dev/null &&
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" --format tsv -o cal.tsv 2>/dev/null
ok $? "calibration records in CSV and TSV"
"$C" apply cal.csv "$DATA/stream-ef10.csv" >u-csv.out 2>/dev/null
"$C" apply cal.tsv "$DATA/stream-ef10.csv" >u-tsv.out 2>/dev/null
ok $? "whisker-calib apply reads a --format tsv calibration record"
cmp -s u-csv.out u-tsv.out
ok $? "and converts the stream as the CSV record does"

# --- options as people type them -----------------------------------------
expect_fail 64 '--length: "0,17": not a number (a decimal comma? write a point)' \
	"a decimal comma in an option value is not a unit \",17\"" -- "$D" --preset EF10 --length 0,17
expect_fail 64 'unknown option -length; did you mean --length?' \
	"a long option with one dash is named whole, with the nearest option" -- "$D" --preset EF10 -length 0.1
expect_fail 64 'unknown option -arm; did you mean --arm?' \
	"the same in whisker-fit" -- "$F" scale -arm 0.17 "$DATA/scale-ef10.csv"
expect_fail 64 'unknown option -x ' "an unknown short option is still named alone" -- "$D" -x

# --- units in headers: mega for milli, wrong case ------------------------
grep -v '^#' "$DATA/bench-ef10.csv" | sed '1s/v\[V\]/v[MV]/' >bench-MV.csv
expect_fail 65 'bench-MV.csv:1: column "v": unit "MV" is mega (10^6 V), not milli: write mV' \
	"v[MV] in a bench log is refused, not read as megavolts" -- "$C" bench --preset EF10 bench-MV.csv
grep -v '^#' "$DATA/impulse-ef10.csv" | sed '1s/t\[s\]/t[Ms]/' >imp-Ms.csv
expect_fail 65 'imp-Ms.csv:1: column "t": unit "Ms" is mega (10^6 s), not milli: write ms' \
	"t[Ms] in a ring-down log is refused" -- "$F" impulse imp-Ms.csv
grep -v '^#' "$DATA/bench-ef10.csv" | sed '1s/v\[V\]/v[mv]/' >bench-mv.csv
expect_fail 65 'bench-mv.csv:1: column "v": unknown unit "mv"; did you mean "mV"?' \
	"v[mv] is unknown, with the spelling" -- "$C" bench --preset EF10 bench-mv.csv
expect_fail 64 '--modulus: 3kpa: unknown unit "kpa"; did you mean "kPa"?' \
	"an option's unit in the wrong case" -- "$D" --preset EF10 --modulus 3kpa
grep -v '^#' "$DATA/bench-ef10.csv" | sed '1s/v\[V\]/v[mV]/' >bench-mV.csv
c_V=$("$C" bench --preset EF10 --columns C "$DATA/bench-ef10.csv" 2>/dev/null | tail -1)
c_mV=$("$C" bench --preset EF10 --columns C bench-mV.csv 2>/dev/null | tail -1)
is_rel "$c_mV" "$(awk -v c="$c_V" 'BEGIN { printf "%.17g", c / 1000 }')" 1e-12 "v[mV] still reads as millivolts: C"

# --- a unit written into a column name --------------------------------------
grep -v '^#' "$DATA/impulse-ef10.csv" | sed '1s/.*/t_ms,theta/' >imp-tms.csv
expect_fail 65 'imp-tms.csv:1: no column "t" (or "time"); for "t_ms" put the unit in brackets: t[ms]' \
	"t_ms is not read as t; the message shows t[ms]" -- "$F" impulse imp-tms.csv
printf 'angle_deg,load_g\n0,0\n1,20\n' >scale-names.csv
expect_fail 65 'no column "angle" (or "theta"); for "angle_deg" put the unit in brackets: angle[deg]' \
	"angle_deg likewise" -- "$F" scale scale-names.csv
grep -v '^#' "$DATA/impulse-ef10.csv" | sed '1s/.*/t_release,theta/' >imp-trel.csv
"$F" impulse imp-trel.csv 2>err.txt >/dev/null
grep -q 'no column "t" (or "time")$' err.txt
ok $? "no hint for a column whose suffix is no unit (t_release): $(cat err.txt)"

# --- --help: an option's unit follows its text, not a wrapped line's middle
"$F" --help >help.txt
awk '/^ *--from /{ b = $0; while ((getline nxt) > 0 && nxt !~ /^ *-/) b = b "|" nxt; print b; exit }' help.txt >from.txt
grep -q '(default: the free|' from.txt && grep -q 'is refused) \[s\]$' from.txt &&
	! grep -q '\[s\]|' from.txt
ok $? "whisker-fit --help: --from's unit [s] ends its wrapped help ($(cat from.txt))"
for p in whisker-design whisker-fit whisker-sim whisker-calib; do
	# a line of option text ending in a unit, and the text going on below
	"$WHISKER_BIN/$p" --help | awk 'prev && /^                             [^ ]/ { bad = 1; print last }
		{ prev = /^  .*--.* \[[^]=]+\]$/; last = $0 } END { exit bad }' >mid.txt
	ok $? "$p --help: no option's unit in the middle of its text $(head -1 mid.txt)"
done

done_testing
