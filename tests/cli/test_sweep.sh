#!/bin/sh
# whisker-design sweeps and shards: values, order, Cartesian product, the
# byte-for-byte equality of concatenated shards (also through GNU parallel),
# and bad sweep options.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
cd "$T" || exit 1

"$D" --preset EF10 --sweep length=0.1:0.3:5 >s.csv 2>/dev/null
ok $? "linear sweep runs"
is_eq "$(cut -d, -f1 s.csv | tr '\n' ' ')" "length 0.1 0.15 0.2 0.25 0.3 " "linear sweep values, shortest output"
"$D" --preset EF10 --sweep modulus=log:10kPa:1MPa:3 >l.csv 2>/dev/null
is_eq "$(cut -d, -f1 l.csv | tr '\n' ' ')" "modulus 10000 100000 1000000 " "log sweep values with units"
# the sweep row equals the single design with the same values
"$D" --preset EF10 --length 0.2 2>/dev/null | sed 1d >one.csv
sed -n 4p s.csv | cut -d, -f2- >row.csv
cmp -s one.csv row.csv; ok $? "sweep row = single design"
# product: last sweep fastest
"$D" --preset EF10 --sweep length=0.1:0.2:2 --sweep modulus=1e4:3e4:3 >p.csv 2>/dev/null
is_eq "$(sed 1d p.csv | cut -d, -f1,2 | tr '\n' ' ')" "0.1,10000 0.1,20000 0.1,30000 0.2,10000 0.2,20000 0.2,30000 " "Cartesian product, last sweep fastest"
# shards: concatenation equals the unsharded output byte for byte
"$D" --preset EF10 --sweep length=0.1:0.3:37 --sweep modulus=log:5kPa:500kPa:29 >all.csv 2>/dev/null
for n in 1 2 3 7 2000; do
	: >cat.csv
	k=1
	while [ $k -le $n ]; do
		"$D" --preset EF10 --sweep length=0.1:0.3:37 --sweep modulus=log:5kPa:500kPa:29 --shard $k/$n >>cat.csv 2>/dev/null || break
		k=$((k + 1))
	done
	cmp -s all.csv cat.csv; ok $? "$n shards concatenated = unsharded"
done
"$D" --preset EF10 --sweep length=0.1:0.3:37 --shard 2/3 >s2.csv 2>/dev/null
head -1 s2.csv | grep -q '^length,'; ok $((! $?)) "shard 2 has no header"
if command -v parallel >/dev/null 2>&1; then
	parallel -k "$D" --preset EF10 --sweep length=0.1:0.3:37 --sweep modulus=log:5kPa:500kPa:29 --shard {}/4 ::: 1 2 3 4 >par.csv 2>/dev/null
	cmp -s all.csv par.csv; ok $? "GNU parallel over 4 shards = unsharded"
else
	ok 1 "GNU parallel is installed (make deps)"
fi
# batch files shard too
{ echo length; i=1; while [ $i -le 50 ]; do echo "0.1$i"; i=$((i + 1)); done; } >rows.csv
"$D" --preset EF10 rows.csv >ball.csv 2>/dev/null
: >bcat.csv
for k in 1 2 3; do "$D" --preset EF10 --shard $k/3 rows.csv >>bcat.csv 2>/dev/null; done
cmp -s ball.csv bcat.csv; ok $? "batch file in 3 shards = unsharded"

expect_fail 64 "expected NAME=START:STOP:COUNT" "sweep without =" -- "$D" --preset EF10 --sweep length
expect_fail 64 "unknown parameter" "sweep of an unknown parameter" -- "$D" --preset EF10 --sweep foo=1:2:3
expect_fail 64 "COUNT" "sweep count 0" -- "$D" --preset EF10 --sweep length=1:2:0
expect_fail 64 "COUNT" "sweep count not a number" -- "$D" --preset EF10 --sweep length=1:2:x
expect_fail 64 "expected a length" "sweep value of the wrong dimension" -- "$D" --preset EF10 --sweep length=1s:2s:3
expect_fail 64 "positive" "log sweep through zero" -- "$D" --preset EF10 --sweep modulus=log:0:1e5:3
expect_fail 64 "swept twice" "the same parameter swept twice" -- "$D" --preset EF10 --sweep length=1:2:2 --sweep length=1:2:2
expect_fail 64 "2^53" "too many designs" -- "$D" --preset EF10 --sweep length=1:2:100000000 --sweep modulus=1:2:100000000 --sweep k1=1:2:1000
expect_fail 64 "--shard" "shard 0/3" -- "$D" --preset EF10 --sweep length=1:2:2 --shard 0/3
expect_fail 64 "--shard" "shard 4/3" -- "$D" --preset EF10 --sweep length=1:2:2 --shard 4/3
expect_fail 64 "--shard" "shard without /" -- "$D" --preset EF10 --sweep length=1:2:2 --shard 3
expect_fail 64 "only one design" "shard of a single design" -- "$D" --preset EF10 --shard 1/2
expect_fail 64 "give no FILE" "sweep with a FILE" -- "$D" --preset EF10 --sweep length=1:2:2 rows.csv
expect_fail 64 "standard input" "shard of standard input" -- "$D" --preset EF10 --shard 1/2 -
expect_fail 64 "--sweep length: must be positive, got -1 m" "sweep into invalid values" -- "$D" --preset EF10 --sweep length=-1:1:3
expect_fail 64 "--sweep length: must be positive" "invalid values with --jobs 2" -- "$D" --preset EF10 --sweep length=-1:1:30000 --jobs 2
expect_fail 64 "--sweep length: must be positive, got -1 m" "invalid value late in a threaded sweep" -- "$D" --preset EF10 --sweep length=1:-1:50001 --jobs 2 -o "$T/late.csv"
# a limit between parameters, met at the sweep's first rows and broken at its last: refused before any output
expect_fail 64 "sweep row 50001: " "a cross-parameter limit broken late in a threaded sweep" -- "$D" --preset EF10 --sweep wetted-length=0.1:0.3:50001 --jobs 2 -o "$T/late.csv"
[ ! -e "$T/late.csv" ]; ok $? "no -o file after a failed threaded sweep"
expect_fail 1 "--strict: warning W01" "--strict in a threaded sweep" -- "$D" --preset EF10 --sweep length=0.1:0.2:30000 --jobs 2 --strict
expect_fail 64 "--jobs" "bad --jobs" -- "$D" --preset EF10 --sweep length=0.1:0.2:3 --jobs 0
expect_fail 64 "--jobs applies" "--jobs without a sweep" -- "$D" --preset EF10 --jobs 2
done_testing
