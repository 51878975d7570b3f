#!/bin/sh
# Design inputs and outputs: misspelled batch columns are errors naming the
# nearest vocabulary name, while the programs' own output reads back in.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
F="$WHISKER_BIN/whisker-fit"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

# --- misspelled columns -------------------------------------------------
printf 'name,lenght[mm],modulus[kPa]\na,120,20\n' >typo.csv
expect_fail 65 'typo.csv:1: column "lenght": not a parameter; did you mean "length"?' \
	"a transposed name with a unit is an error naming the nearest" -- "$D" --preset EF10 typo.csv
printf 'length,modulsu\n0.12,20e3\n' >typo2.csv
expect_fail 65 'column "modulsu": not a parameter; did you mean "modulus"?' \
	"a near name without a unit is an error" -- "$D" --preset EF10 typo2.csv
printf 'length,whisker_diamter\n0.12,1e-4\n' >typo3.csv
expect_fail 65 'did you mean "whisker_diameter"?' "two edits away from a long name" -- "$D" --preset EF10 typo3.csv
printf 'length,u_lenght\n0.12,1e-3\n' >typo4.csv
expect_fail 65 'column "u_lenght": not a parameter; did you mean "u_length"?' \
	"a misspelled uncertainty column" -- "$D" --preset EF10 typo4.csv
printf 'length,width[mm]\n0.12,3\n' >unit.csv
expect_fail 65 'column "width": not a parameter; did you mean' \
	"an unknown column carrying a unit is an error" -- "$D" --preset EF10 unit.csv
printf 'name,note,label,length\na,first,x,0.12\n' >text.csv
"$D" --preset EF10 text.csv >text.out 2>/dev/null
ok $? "plain text columns (name, note, label) pass"
is_eq "$(csv_get text.out note)" first "a text column is echoed"
"$D" --preset EF10 "$WHISKER_TOP/examples/designs.csv" >ex.csv 2>/dev/null
ok $? "the example batch file still runs"

# --- the programs' own output pipes back in -------------------------------
roundtrip() { # roundtrip DESCRIPTION FILE: FILE read as design rows
	"$D" --preset EF10 "$2" >rt.out 2>rt.err; rc=$?
	ok $rc "$1 reads back in ($(grep -v ': warning: ' rt.err | head -1))"
}
"$D" --preset EF10 ex.csv >/dev/null 2>&1
for u in "" --units; do
	"$D" --preset EF10 $u "$WHISKER_TOP/examples/designs.csv" >d1.csv 2>/dev/null
	roundtrip "whisker-design batch output $u" d1.csv
	"$D" --preset EF10 $u --speed 0.1 --frequency 2 --u-modulus 2kPa --sweep length=0.1:0.2:3 >d2.csv 2>/dev/null
	roundtrip "whisker-design sweep output with u_ columns $u" d2.csv
	"$D" --preset EF10 $u --target-fn 60 --solve length --sweep modulus=10e3:20e3:2 >d3.csv 2>/dev/null
	roundtrip "whisker-design target output $u" d3.csv
	"$F" impulse --preset EF10 $u "$DATA/impulse-ef10.csv" >f1.csv 2>/dev/null
	roundtrip "whisker-fit impulse output $u" f1.csv
	"$F" scale --preset EF10 $u "$DATA/scale-ef10.csv" >f2.csv 2>/dev/null
	roundtrip "whisker-fit scale output $u" f2.csv
done
# the round trip keeps the numbers: lengths read back give the same fn
"$D" --preset EF10 --units --sweep length=0.1:0.2:3 >d4.csv 2>/dev/null
"$D" --preset EF10 d4.csv >d5.csv 2>/dev/null
is_rel "$(csv_get d5.csv fn 2)" "$(csv_get d4.csv "fn[Hz]" 2)" 1e-9 "fn of a design read back from --units output"

# --- an uncertainty on a preset's value -----------------------------------
# EF10: k1 3.6 N m/rad beside E 20 kPa; k1 is proportional to E at the
# implied n (eq 5), so u_E 2 kPa gives u_k1 = 0.36, and u_n = 0
"$D" --preset EF10 --u-modulus 2kPa >um.csv 2>/dev/null
is_rel "$(csv_get um.csv u_k1)" 0.36 1e-6 "--u-modulus on the preset's modulus reaches k1"
is_rel "$(csv_get um.csv u_n)" 0 0 "and not the implied n"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "u_fn") k = i } NR == 2 { exit !($k > 0) }' um.csv
ok $? "u_fn > 0 from the preset's modulus"
"$D" --preset EF10 --u-modulus 2kPa --mc 20000 >umc.csv 2>/dev/null
is_rel "$(csv_get umc.csv u_k1)" 0.36 0.02 "Monte Carlo: u_k1 from the preset's modulus (2 %, N = 20000)"
# u 200 %: about 31 % of the normal draws have a negative modulus; they
# were left out silently, the u_ columns those of a truncated distribution
expect_fail 65 "give no valid design" "Monte Carlo with 31 % invalid draws: refused" -- \
	"$D" --preset EF10 --u-modulus 200% --mc 2000
"$D" --preset EF10 --u-viscosity 0.6 >uv.csv 2>/dev/null
is_rel "$(csv_get uv.csv u_b1)" "$(awk -v b="$(csv_get uv.csv b1)" 'BEGIN { print b / 10 }')" 1e-6 "--u-viscosity reaches the preset's b1 (u_b1 = b1 u_mu/mu, mu = 6 Pa s)"
printf 'length,u_modulus\n0.17,2e3\n' >urow.csv
"$D" --preset EF10 urow.csv >urow.out 2>/dev/null
is_rel "$(csv_get urow.out u_k1)" 0.36 1e-6 "a u_modulus column reaches the preset's k1"
"$D" --preset EF10 --k1 3.6 --u-modulus 2kPa >uk.csv 2>/dev/null
is_rel "$(csv_get uk.csv u_k1)" 0 0 "a k1 given by an option stays as given"

# --- time stamps out of range: a unit slip, or a logger's clock ---------
printf 't,theta\n1700000000,0.1\n1700000000.001,0.2\n' >epoch.csv
expect_fail 65 "subtract the first" "clock time stamps (s since 1970): the hint to subtract the first" -- \
	"$F" impulse epoch.csv
printf 't,theta\n2000000000000,0.1\n2000000000001,0.2\n' >big.csv
expect_fail 65 "slip of a digit or of the column's unit" "t of 2e12 s: out of range" -- "$F" impulse big.csv

# --- whisker-fit: --help and W12 agree on the medium ---------------------
"$F" --help >fh.txt
grep -A1 -e '--medium M' fh.txt | grep -q W12
ok $? "whisker-fit --help: --medium not given means W12"
if grep -e '--medium M' fh.txt | grep -q '(default)'; then ok 1 "whisker-fit --help does not call water a silent default"; else ok 0 "whisker-fit --help does not call water a silent default"; fi
"$F" impulse --preset EF10 "$DATA/impulse-ef10.csv" >w0.csv 2>w0.err
grep -q 'W12' w0.err; ok $? "no --medium: W12 on standard error"
"$F" impulse --preset EF10 --medium water "$DATA/impulse-ef10.csv" >w1.csv 2>w1.err
if grep -q 'W12' w1.err; then ok 1 "--medium water: no W12"; else ok 0 "--medium water: no W12"; fi
is_rel "$(csv_get w0.csv J)" "$(csv_get w1.csv J)" 1e-12 "no --medium: J is water's"
"$F" impulse --preset EF10 --medium air "$DATA/impulse-ef10-air.csv" >w2.csv 2>/dev/null
awk -v a="$(csv_get w2.csv J)" -v w="$(csv_get w1.csv J)" 'BEGIN { exit !(a < w) }'
ok $? "--medium air: J without added mass is smaller"
"$WHISKER_BIN/whisker-design" --help | grep -e '--medium M' | grep -q 'water (default)'
ok $? "whisker-design --help keeps water as the default"

# --- u_ means only "standard uncertainty of" ------------------------------
# every output column a program's --help lists ("  name  help" rows after an
# "Output columns" heading, or a "heading: a, b, c" list): a name starting
# u_ is an uncertainty (its help says so, or u_X with X in the same list)
for prog in "$WHISKER_BIN"/whisker-*; do
	case $prog in */whisker-gen) continue ;; esac
	"$prog" --help >h.txt 2>/dev/null
	bad=$(awk '
		/^Output columns/ { inside = 1; n = 0; delete seen
			if (index($0, ": ") > 0) { list = substr($0, index($0, ": ") + 2); k = split(list, a, /, */)
				for (i = 1; i <= k; i++) seen[a[i]] = 1
				for (i = 1; i <= k; i++) if (a[i] ~ /^u_/ && !((substr(a[i], 3)) in seen)) print a[i] }
			next }
		/^[^ ]/ { inside = 0 }
		inside && /^  [^ ]/ { name = $1; if (name ~ /^u_/ && name != "u_..." && $0 !~ /uncertainty/) print name }
	' h.txt | tr '\n' ' ')
	is_eq "$bad" "" "$(basename "$prog") --help: every u_ column is an uncertainty"
done
"$D" --preset EF10 --speed 1 --u-modulus 2kPa 2>/dev/null | head -1 | tr ',' '\n' >cols.txt
grep -q '^U_viv_cf$' cols.txt && grep -q '^u_U_viv_il$' cols.txt
ok $? "the lock-in speeds are U_viv_cf, U_viv_il; their uncertainties u_U_viv_*"

# --- round sweep grids print round ------------------------------------------
"$D" --preset EF10 --sweep length=0.1:0.2:3 --columns length 2>/dev/null >sw.csv
is_eq "$(tr '\n' ' ' <sw.csv)" "length 0.1 0.15 0.2 " "--sweep length=0.1:0.2:3 prints 0.15"
"$D" --preset EF10 --sweep length=0.1:0.3:11 --columns length 2>/dev/null >sw2.csv
is_eq "$(tail -n +2 sw2.csv | tr '\n' ' ')" "0.1 0.12 0.14 0.16 0.18 0.2 0.22 0.24 0.26 0.28 0.3 " "0.1:0.3:11 prints 0.12, 0.14, ..."
"$D" --preset EF10 --sweep speed=-1:1:5 --columns speed 2>/dev/null >sw3.csv
is_eq "$(tail -n +2 sw3.csv | tr '\n' ' ')" "-1 -0.5 0 0.5 1 " "a grid through zero is symmetric"
# a grid with no round points keeps its values: a + (b - a) i/(n - 1) to 4e-16
"$D" --preset EF10 --sweep modulus=10e3:20e3:7 --columns modulus 2>/dev/null >sw4.csv
bad=$(awk -F, 'NR > 1 { i = NR - 2; w = 10e3 + 10e3 * i / 6; d = $1 - w; if (d < 0) d = -d; if (d > 4e-16 * w) print i ": " $1 " vs " w }' sw4.csv)
is_eq "$bad" "" "10e3:20e3:7: every point within 4e-16 of the exact grid"
is_eq "$(sed -n 2p sw4.csv),$(sed -n 8p sw4.csv)" "10000,20000" "exact end points"
# sharded and threaded sweeps give the same points
"$D" --preset EF10 --sweep length=0.1:0.2:7 --columns length --shard 2/2 2>/dev/null >sh2.csv
"$D" --preset EF10 --sweep length=0.1:0.2:7 --columns length --jobs 3 2>/dev/null >j3.csv
is_eq "$(tail -n +5 j3.csv | tr '\n' ' ')" "$(tr '\n' ' ' <sh2.csv)" "a shard has the same grid points as the whole"

done_testing
