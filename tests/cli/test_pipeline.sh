#!/bin/sh
# The lab pipeline's joints (TAP): whisker-fit rows fed to whisker-design
# and whisker-sim --design, and every program's header naming each column
# once.  Numbers are checked against closed forms (eq 5, the step and
# impulse responses of J theta'' + B theta' + K theta = M) computed here.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
D="$WHISKER_BIN/whisker-design"
S="$WHISKER_BIN/whisker-sim"
C="$WHISKER_BIN/whisker-calib"
G="$WHISKER_BIN/whisker-gen"
DATA="$WHISKER_TOP/data"
q="--warnings none"
cd "$T" || exit 1

# names_unique FILE DESCRIPTION: the header's names (units stripped) once each
names_unique() {
	d=$(head -1 "$1" | tr "$3" '\n' | sed 's/\[.*//' | sort | uniq -d | tr '\n' ' ')
	is_eq "$d" "" "$2: no name twice in the header"
}

# --- whisker-fit module | whisker-design - ------------------------------------
"$F" module --preset EF10 --medium water $q --scale "$DATA/scale-ef10.csv" \
	--impulse "$DATA/impulse-ef10.csv" >fit.csv
ok $? "whisker-fit module on the shipped EF10 logs"
"$D" --preset EF10 --medium water - <fit.csv >des.csv 2>des.err
ok $? "whisker-design on the fit's row (standard input)"
names_unique des.csv "design batch of a fit row" ,
for col in K k1 b1 n B J fn warnings J_eff z_K u_k1; do
	is_eq "$(head -1 des.csv | tr , '\n' | grep -cx "$col")" 1 "column $col written once"
done
# the design uses the fitted k1: its K is the fit's K (K = k1 + k2 l^2)
is_rel "$(csv_get des.csv K)" "$(csv_get fit.csv K)" 1e-12 "design K = fitted K"
is_rel "$(csv_get des.csv k1)" "$(csv_get fit.csv k1)" 1e-15 "k1 written is the fitted k1"
is_rel "$(csv_get des.csv n)" "$(csv_get fit.csv n)" 1e-12 "design n = fit's implied n"
is_rel "$(csv_get des.csv J_eff)" "$(csv_get fit.csv J_eff)" 1e-15 "an input-only column (J_eff) is echoed"
# fd: the fit's is measured (J_eff), the design's predicted (model J): warned
grep -q "warning: input column fd = $(csv_get fit.csv fd) differs from the computed fd" des.err
ok $? "the measured fd differing from the model's is a warning"
grep -q "input column K =" des.err
ok $((! $?)) "no warning for K (equal to rounding)"
# --columns naming input-only and computed columns: once each, computed K
"$D" --preset EF10 --medium water $q --columns J_eff,K,fd,k1,z_K,u_K fit.csv >sel.csv
names_unique sel.csv "--columns J_eff,K,fd,k1,z_K,u_K" ,
is_eq "$(head -1 sel.csv)" "J_eff,K,fd,k1,z_K,u_K" "--columns picks the computed K, fd, k1"
is_rel "$(csv_get sel.csv fd)" "$(csv_get des.csv fd)" 1e-15 "fd written is the computed one"
"$D" --preset EF10 --medium water $q --units fit.csv >un.csv
names_unique un.csv "--units" ,

# an inconsistent fd (a computed column only, e.g. a fit's measured fd):
# warned, the computed value written; --strict fails
printf 'k1,fd\n3.6,5\n3.6,64.69425973361828\n3.6,5.0\n' >bad-f.csv
"$D" --preset EF10 bad-f.csv >bf.csv 2>bf.err
ok $? "a row whose fd disagrees with its k1 still runs"
is_eq "$(grep -c 'input column fd = 5 differs from the computed fd = 64.69425973 in 2 rows' bf.err)" 1 \
	"one warning line for the 2 rows whose fd differs (first: line 2)"
grep -q "bad-f.csv:2: warning: input column fd" bf.err
ok $? "the warning names the first such row"
is_rel "$(csv_get bf.csv fd)" 64.69425973361828 1e-12 "the computed fd is written"
"$D" --preset EF10 $q bad-f.csv >/dev/null 2>bfq.err
is_eq "$(grep -c 'input column' bfq.err)" 0 "--warnings none: no such line"
expect_fail 1 "bad-f.csv:2: column \"fd\": --strict: the input value 5 differs from the computed fd" \
	"--strict: an input value differing from the computed one fails" -- "$D" --preset EF10 --strict bad-f.csv
# an inconsistent K (a name that means an input): refused, whatever --strict
printf 'k1,K\n3.6,3.6000324\n3.6,5\n' >bad-k.csv
expect_fail 65 'bad-k.csv:3: column "K": 5 differs from the computed K = 3.6000324' \
	"a K differing from k1 + k2 l^2 is a data error naming the row" -- "$D" --preset EF10 bad-k.csv
# rounding: K written to 4 digits agrees; units in the header are converted
printf 'k1,K[mN m/rad]\n3.6,3600\n' >round.csv
"$D" --preset EF10 round.csv >/dev/null 2>round.err
ok $? "K = 3600 mN m/rad (4 digits) agrees with 3.6000324 N m/rad: exit 0"
is_eq "$(grep -c 'input column' round.err)" 0 "... with no line about it"
printf 'k1,K[mN m/rad]\n3.6,3601\n' >round2.csv
expect_fail 65 'column "K[mN m/rad]": 3601 differs' "K = 3601 mN m/rad (off by 2.8e-4) is refused" -- \
	"$D" --preset EF10 round2.csv
printf 'k1,K[Hz]\n3.6,5\n' >bad-u.csv
expect_fail 65 "bad-u.csv:1: column \"K\": expected a rotational stiffness" "an input K in Hz (wrong dimension) is a data error" -- \
	"$D" --preset EF10 bad-u.csv

# an input header naming a column twice: refused, not echoed twice
printf 'k1,name,name[mm]\n3,a,b\n' >twice.csv
expect_fail 65 'twice.csv:1: two columns named "name" (columns 2 and 3)' "an input header with a name twice is a data error" -- \
	"$D" --preset EF10 $q twice.csv

# --- whisker-sim --design: each row's own design -------------------------------
# a row whose n (boundary_constant), modulus and length differ from the preset:
# step F0 = 1 N at z_cp = L/2, steady theta = (L/2) / (n E1 I/h + k2 l^2), eq 5
printf 'modulus[kPa],boundary_constant,length[mm]\n20,500,150\n20,884.2,170\n' >rows.csv
"$S" --design rows.csv --preset EF10 $q --step 1 --duration 4 --rate 10 >step.csv
ok $? "whisker-sim --design on rows with n, modulus and length"
for r in 1 2; do
	set -- $(awk -F, -v r=$r 'NR == r + 1 { print $1 * 1e3, $2, $3 / 1e3 }' rows.csv)
	want=$(awk -v E="$1" -v n="$2" -v L="$3" 'BEGIN { pi = 3.141592653589793; I = pi * 0.012^4 / 64
		printf "%.17g", (L / 2) / (n * E * I / 0.005 + 0.1 * 0.018^2) }')
	got=$(awk -F, -v line=$((r + 1)) '$1 == line { th = $5 } END { print th }' step.csv)
	is_rel "$got" "$want" 1e-6 "row $r: steady theta from the row's n, E1 and L"
done
# a row with k1 and length: the length moves z_cp = L/2 (it was once ignored)
printf 'k1,length[mm]\n2,120\n' >kl.csv
"$S" --design kl.csv --preset EF10 $q --step 1 --duration 4 --rate 10 >kls.csv
is_rel "$(tail -1 kls.csv | cut -d, -f5)" "$(awk 'BEGIN { printf "%.17g", 0.06 / (2 + 0.1 * 0.018^2) }')" 1e-6 \
	"k1 and length of a row: steady theta = (L/2) / (k1 + k2 l^2)"
# k1, b1 and inertia of a row: the impulse response
# theta = P/(J wd) exp(-s t) sin(wd t), s = B/2J, B = b1 (b2 = 0), K = k1 + k2 l^2
printf 'k1,b1,inertia\n2.5,0.004,3e-5\n' >kb.csv
"$S" --design kb.csv --preset EF10 $q --impulse 1e-3 --duration 0.1 --rate 1kHz >imp.csv
ok $? "whisker-sim --design with k1, b1, inertia"
err=$(awk -F, 'NR > 1 { t = $2; K = 2.5 + 0.1 * 0.018^2; J = 3e-5; s = 0.004 / (2 * J); wd = sqrt(K / J - s * s)
	w = 1e-3 / (J * wd) * exp(-s * t) * sin(wd * t); d = $5 - w; if (d < 0) d = -d; if (d > m) m = d
	a = w < 0 ? -w : w; if (a > A) A = a }
	END { printf "%.3g", m / A }' imp.csv)
awk -v e="$err" 'BEGIN { exit !(e != "" && e < 1e-4) }'
ok $? "impulse response against the closed form: max error $err of the amplitude (below 1e-4)"
# the warnings are the row's: W07 with the fitted row's n (884.7), not the preset's (884.2)
"$S" --design fit.csv --preset EF10 --medium water --step 1 --duration 0.01 --rate 1kHz >/dev/null 2>w.err
want_n=$(awk -v n="$(csv_get fit.csv n)" 'BEGIN { printf "%.4g", n }')
grep -q "implied n = $want_n outside" w.err
ok $? "W07 text shows the row's n = $want_n"
grep -q "n = 884.2" w.err
ok $((! $?)) "and not the preset's n = 884.2"
expect_fail 1 "fit.csv:2: --strict: warning W01" "--design --strict: the row's warnings fail at its line" -- \
	"$S" --design fit.csv --preset EF10 --medium water --strict --step 1 --duration 0.01
printf 'modulus,boundary_constant\n20000,-1\n' >badn.csv
expect_fail 65 "badn.csv:2" "a bad parameter in a design row names file:line" -- \
	"$S" --design badn.csv --preset EF10 $q --step 1 --duration 0.01
printf 'lenght\n0.1\n' >typo.csv
expect_fail 65 "did you mean \"length\"" "a misspelt parameter column is refused" -- \
	"$S" --design typo.csv --preset EF10 $q --step 1 --duration 0.01

# --- whisker-calib apply: u_U covers by default --------------------------------
# Theory: at speed U = g(x) = sign(x) sqrt|x| is linear in the reading noise to
# first order, so (U - U_true)/u_U is N(0, 1) when u_U carries the reading
# noise: 95.45 % of the points lie within 2 u_U and 68.3 % within 1 u_U.  Near
# U = 0 (the stream reverses) u_U is defined so that U +- 2 u_U holds the k = 2
# interval g(x +- 2 u_x): there at least 95.45 % (more: the interval is
# lopsided).  The fit's own error is common to a stream's points: several
# calibrations are pooled.
# cover FILE K: the fraction of apply rows (pasted with the stream's t,v,U_true)
# whose U lies within K u_U of U_true; a third argument picks |U_true| >= or < 0.1
cover() {
	awk -F, -v k="$2" -v part="${3:-all}" '$1 != "t" { a = $10 < 0 ? -$10 : $10
		if ((part == "far" && a < 0.1) || (part == "near" && a >= 0.1)) next
		n++; d = $5 - $10; if (d < 0) d = -d; if (d <= k * $6) c++ }
		END { printf "%.4f", n ? c / n : 0 }' "$1"
}
within() { awk -v x="$1" -v lo="$2" -v hi="$3" 'BEGIN { exit !(x != "" && x >= lo && x <= hi) }'; }
: >pool-default.csv
: >pool-still.csv
for s in 1 2 3 4 5 6; do
	"$G" tow a=3e-3 v0=0.05 U_lo=0.1 U_hi=1.0 nspeeds=10 repeats=30 noise=2e-5 seed=$s >tow$s.csv
	"$C" tow tow$s.csv >cal$s.csv 2>/dev/null
	"$G" stream a=3e-3 v0=0.05 U0=0.3 U1=0.5 f=0.2 fs=100 n=4000 noise=2e-5 seed=$((s + 100)) >str$s.csv
	grep -v '^#' str$s.csv >truth$s.csv
	"$C" apply cal$s.csv str$s.csv 2>apply$s.err | paste -d, - truth$s.csv >>pool-default.csv
	if [ "$s" -le 3 ]; then
		"$G" stream a=3e-3 v0=0 U0=0 U1=0 fs=100 n=20000 noise=2e-5 seed=$((s + 200)) >still$s.csv
		"$C" apply --noise-file still$s.csv cal$s.csv str$s.csv | paste -d, - truth$s.csv >>pool-still.csv
	fi
done
# (the reverse flow of these streams against the one-sided tow is W05, not a note)
is_eq "$(cat apply*.err | grep -v ': warning: W05: ')" "" "apply on a tow record: no note (it has a reading noise)"
f2=$(cover pool-default.csv 2); f1=$(cover pool-default.csv 1)
within "$f2" 0.95 0.975
ok $? "default (the tow fit's s_tow): $f2 of 24000 points within 2 u_U (theory 0.9545, at least 0.95)"
within "$f1" 0.65 0.75
ok $? "default: $f1 within 1 u_U (theory 0.683 at speed; u_U not inflated)"
f2=$(cover pool-still.csv 2 far)
within "$f2" 0.945 0.965
ok $? "--noise-file: $f2 of the points at |U| >= 0.1 m/s within 2 u_U (theory 0.9545)"
f2=$(cover pool-still.csv 2 near)
n_near=$(awk -F, '$1 != "t" && $10 < 0.1 && $10 > -0.1' pool-still.csv | wc -l)
within "$f2" 0.94 1
ok $? "--noise-file: $f2 of the $n_near points at |U| < 0.1 m/s within 2 u_U (at least 0.9545 by construction; binomial SD 0.55 %)"
# a raw tow record: its pooled within-run noise, not the run means' s_tow
"$G" towraw a=3e-3 v0=0.05 speeds=0.2,0.4,0.6,0.8,1.0 fs=50 accel=0.5 hold=8 rest=5 noise=2e-5 noise_U=1e-3 seed=7 >raw.csv
"$C" tow raw.csv >calraw.csv 2>/dev/null
"$C" apply calraw.csv str1.csv | paste -d, - truth1.csv >rawcov.csv
f2=$(cover rawcov.csv 2)
within "$f2" 0.94 0.98
ok $? "raw record's noise ($(csv_get calraw.csv noise) V, s_tow $(csv_get calraw.csv s_tow) V): $f2 within 2 u_U"
# the rule, number by number: u_x^2 = (s^2 + u_v0^2 + x^2 u_a^2 + 2 x cov)/a^2,
# u_U = max(g(x + 2u_x) - U, U - g(x - 2u_x))/2, s = the record's noise, else s_tow
for rec in cal1.csv calraw.csv; do
	"$C" apply --columns v,U,u_U "$rec" str1.csv >uu.csv
	worst=$(awk -F, -v rec="$rec" 'function g(x) { return x < 0 ? -sqrt(-x) : sqrt(x) }
		NR == FNR { if (FNR == 1) for (i = 1; i <= NF; i++) h[$i] = i
			else { a = $h["a"]; v0 = $h["v0"]; ua = $h["u_a"]; uv = $h["u_v0"]; cv = $h["cov_a_v0"]
				s = $h["noise"] != "" ? $h["noise"] : $h["s_tow"] }; next }
		FNR > 1 { x = ($1 - v0) / a; u = sqrt((s * s + uv * uv + x * x * ua * ua + 2 * x * cv) / (a * a)); U = g(x)
			p = g(x + 2 * u) - U; m = U - g(x - 2 * u); w = (p > m ? p : m) / 2
			d = ($3 - w) / w; if (d < 0) d = -d; if (d > worst) worst = d }
		END { printf "%.3g", worst }' "$rec" uu.csv)
	awk -v w="$worst" 'BEGIN { exit !(w != "" && w < 1e-9) }'
	ok $? "$rec: u_U by the stated rule to $worst relative"
done
# no noise anywhere (a hand-made record): said, and u_U is the fit's only
printf 'a,u_a,v0,u_v0\n3e-3,1e-5,0.05,5e-6\n' >bare.csv
"$C" apply bare.csv str1.csv >bare.out 2>bare.err
ok $? "apply on a record without noise"
grep -q "bare.csv: u_U is the fit's only" bare.err
ok $? "says that u_U is the fit's only"
"$C" apply --noise 2e-5 bare.csv str1.csv >/dev/null 2>bare2.err
is_eq "$(cat bare2.err)" "" "--noise: no note"
expect_fail 64 "go with apply and report" "--noise-file with tow is a usage error" -- "$C" tow --noise-file still1.csv tow1.csv
expect_fail 64 "go with apply and report" "--noise with bench is a usage error" -- "$C" bench --noise 1e-5 --preset EF10 "$DATA/bench-ef10.csv"
expect_fail 66 "nosuch.csv" "--noise-file that does not exist" -- "$C" apply --noise-file nosuch.csv cal1.csv str1.csv
printf 't,v\n0,0.05\n' >one.csv
expect_fail 65 "one.csv" "--noise-file with one sample" -- "$C" apply --noise-file one.csv cal1.csv str1.csv

# --- every program mode: each header name once -----------------------------------
"$G" tow a=3e-3 v0=0.05 nspeeds=4 repeats=2 seed=5 >tow.csv
"$C" tow --calibration 25V/m --preset EF10 tow.csv >cal.csv 2>/dev/null
# a whisker-fit impulse row has K_dyn, not K: sim took its B and J with
# the preset's K (EF30: 92.2 Hz for a fit of 64.67 Hz); it rings as fitted
"$F" impulse --preset EF10 --medium water "$DATA/impulse-ef10.csv" >fitrow.csv 2>/dev/null
for p in EF10 EF30; do
	"$S" --preset "$p" --design fitrow.csv --impulse 2.17e-8 --rate 5000 --duration 0.3 --columns t,theta 2>/dev/null |
		"$F" impulse --medium water --columns fd,sigma - >refit.csv 2>/dev/null
	is_rel "$(csv_get refit.csv fd)" "$(csv_get fitrow.csv fd)" 1e-6 "sim of a fit row (--preset $p): fd as fitted"
	is_rel "$(csv_get refit.csv sigma)" "$(csv_get fitrow.csv sigma)" 1e-6 "  sigma as fitted"
done
# with --columns leaving the u_ columns out, they are not computed: the
# input's u_ columns were compared with uninitialised memory ("differs
# from the computed u_a = 4.67e-310")
"$C" tow --preset EF10 --bench "$DATA/bench-ef10.csv" "$DATA/tow-ef10.csv" >calb.csv 2>/dev/null
"$D" --preset EF10 calb.csv --columns a,umax >cu.csv 2>cu.err
ok $? "design of a calibration record, --columns a,umax: exit 0"
! grep -q 'input column u_' cu.err
ok $? "  no u_ column compared with one not computed ($(grep -o 'input column u_[^;]*' cu.err | head -1))"
"$D" --preset EF10 $q --sweep k1=1:4:3 >sw.csv
i=0
while IFS='|' read -r desc cmd; do
	i=$((i + 1))
	eval "$cmd" >h$i.csv 2>/dev/null
	rc=$?
	ok $rc "$desc runs"
	names_unique h$i.csv "$desc" ,
done <<EOF
fit scale|"\$F" scale "$DATA/scale-ef10.csv" --preset EF10 $q
fit impulse|"\$F" impulse "$DATA/impulse-ef10.csv" --preset EF10 $q
fit module --units|"\$F" module --preset EF10 $q --units --scale "$DATA/scale-ef10.csv" --impulse "$DATA/impulse-ef10.csv"
design single|"\$D" --preset EF10 $q --u-k1 0.01
design sweep k1|"\$D" --preset EF10 $q --sweep k1=1:4:3 --u-k1 0.01
design sweep target|"\$D" --preset EF10 $q --target-fr 50 --sweep target-fr=40:60:3
design batch of a sweep|"\$D" --preset EF10 $q sw.csv
design batch --units|"\$D" --preset EF10 $q --units sw.csv
design batch target|printf 'k1,target_fr,fr,status\n3,50,1,x\n' | "\$D" --preset EF10 $q -
design materials|"\$D" --preset EF10 $q --target-fr 50 --materials
sim single|"\$S" --preset EF10 $q --step 1 --duration 0.01 --rate 1kHz
sim design of a design batch|"\$S" --preset EF10 $q --design des.csv --step 1 --duration 0.01 --rate 1kHz
sim flow|"\$S" --preset EF10 $q --flow "$DATA/flow-cylinder.csv" --duration 0.1
sim freq-response|"\$S" --preset EF10 $q --freq-response 10:100:3
calib tow|cat cal.csv
calib apply|"\$C" apply cal.csv tow.csv
calib report|"\$C" report --resolution 1e-4 cal.csv
EOF
done_testing
