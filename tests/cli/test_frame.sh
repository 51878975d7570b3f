#!/bin/sh
# The program frame shared by every program: options from tables,
# --columns, --units, --warnings, the sweep preflight, e-notation counts.
. "$WHISKER_TOP/tests/cli/lib.sh"
cd "$T" || exit 1
D=$WHISKER_BIN/whisker-design
F=$WHISKER_BIN/whisker-fit
DATA=$WHISKER_TOP/data

# --- options -----------------------------------------------------------------
expect_fail 64 "unknown option --lenght; did you mean --length?" "a typo names the nearest option" -- "$D" --lenght 0.2
expect_fail 64 "unknown option --presett; did you mean --preset?" "an extra letter" -- "$D" --presett EF10
expect_fail 64 "option --pre is ambiguous: --precision, --preset" "an ambiguous abbreviation lists the candidates" -- "$D" --pre EF10
expect_fail 64 "unknown option --zzzzzz (try" "nothing near: no suggestion" -- "$D" --zzzzzz
expect_fail 64 'unknown subcommand "impuls"; did you mean impulse?' "a subcommand typo" -- "$F" impuls x.csv
expect_fail 64 "option --length needs a value" "a missing value" -- "$D" --length
"$D" -h >h.txt && "$D" --help | cmp -s - h.txt; ok $? "-h is --help"
"$D" -V | grep -q '^whisker-design (whisker toolkit) '; ok $? "-V is --version"
"$D" --help >/dev/full 2>err.txt; rc=$?
[ $rc -eq 74 ] && grep -q "standard output" err.txt; ok $? "--help into a full disk exits 74 (got $rc)"
"$F" --version >/dev/full 2>/dev/null; rc=$?
[ $rc -eq 74 ]; ok $? "--version into a full disk exits 74 (got $rc)"
# counts in e-notation when they are exact whole numbers
"$D" --preset EF10 --modulus 20kPa --u-modulus 2kPa --mc 1e3 --seed 1 >mc.csv 2>/dev/null; ok $? "--mc 1e3 is accepted"
"$D" --preset EF10 --sweep length=0.1:0.2:1e1 2>/dev/null | wc -l | grep -qx 11; ok $? "a sweep COUNT of 1e1 is 10 rows"
expect_fail 64 "--mc" "--mc 1.5e3 is not a whole number... (1500 is)" -- "$D" --preset EF10 --u-modulus 2kPa --mc 1.5e0

# --- --columns -------------------------------------------------------------------
"$D" --preset EF10 --columns fr,fn,zeta >c.csv 2>/dev/null; ok $? "--columns"
is_eq "$(head -1 c.csv)" "fr,fn,zeta" "--columns chooses and orders the columns"
is_rel "$(csv_get c.csv fn)" 64.81985911862081 1e-15 "--columns values are the same numbers"
expect_fail 64 'no output column "frr"; did you mean "fr"?' "an unknown column names the nearest" -- "$D" --preset EF10 --columns fn,frr
expect_fail 64 '"fn" is listed twice' "a column listed twice" -- "$D" --preset EF10 --columns fn,fn
"$D" --preset EF10 --columns name,length,fr "$WHISKER_TOP/examples/designs.csv" >b.csv 2>/dev/null
is_eq "$(head -1 b.csv)" "name,length[mm],fr" "--columns may name a batch file's input columns"
"$F" impulse --preset EF10 --medium water --columns fd,u_fd,file "$DATA/impulse-ef10.csv" >f.csv 2>/dev/null
is_eq "$(head -1 f.csv)" "fd,u_fd,file" "--columns in whisker-fit"

# --- --units: written, and read back ------------------------------------------------
"$D" --preset EF10 --units --columns fn,zeta,J >u.csv 2>/dev/null
is_eq "$(head -1 u.csv)" "fn[Hz],zeta,J[kg m2]" "--units puts SI units in the header (none for dimensionless)"
"$D" --preset EF10 --sweep length=120mm:220mm:3 --units --columns length 2>/dev/null >s.csv
is_eq "$(head -1 s.csv)" "length[m]" "--units on a swept column"
"$D" --preset EF10 --columns fn s.csv 2>/dev/null >back.csv
"$D" --preset EF10 --sweep length=120mm:220mm:3 --columns fn 2>/dev/null >orig.csv
cmp -s back.csv orig.csv; ok $? "a --units output reads back as input (length[m] converted: the same fn)"

# --- --warnings ------------------------------------------------------------------------
"$D" --preset EF10 --sweep length=0.1:0.2:5 --warnings none >/dev/null 2>w.txt
[ ! -s w.txt ]; ok $? "--warnings none prints no warning"
"$D" --preset EF10 --sweep length=0.1:0.2:5 >/dev/null 2>w.txt
grep -q 'warning: W01 in 5 sweep rows' w.txt; ok $? "--warnings summary (default): one line per code with its count"
n=$("$D" --preset EF10 --sweep length=0.1:0.2:5 --warnings full 2>&1 >/dev/null | grep -c 'sweep row [0-9]*: warning: W01')
is_eq "$n" 5 "--warnings full: every row's W01"
"$D" --preset EF10 --sweep length=0.1:0.2:5 --warnings none | cut -d, -f1 >/dev/null
"$D" --preset EF10 --warnings none --columns warnings | tail -1 | grep -q W01; ok $? "the warnings column stays with --warnings none"
expect_fail 64 'expected full, summary or none' "a bad --warnings mode" -- "$D" --preset EF10 --warnings loud

# --- sweeps are checked before the first byte ---------------------------------------------
"$D" --preset EF10 --sweep length=0.3:-0.1:5000 >out.csv 2>err.txt; rc=$?
[ $rc -eq 64 ] && [ ! -s out.csv ] && grep -q -- "--sweep length: must be positive, got -0.1 m" err.txt
ok $? "a sweep leaving the parameter's domain fails before writing (exit $rc, $(wc -c <out.csv) bytes)"
for k in 1 2; do
	"$D" --preset EF10 --sweep length=0.3:-0.1:5000 --shard $k/2 >out.csv 2>/dev/null; rc=$?
	[ $rc -eq 64 ] && [ ! -s out.csv ]; ok $? "shard $k/2 of it fails the same way, writing nothing"
done
done_testing
