#!/bin/sh
# whisker-sim's design options say what they do in a simulation: those
# that do nothing there (umin, umax, ts_eps of whisker-design) are refused
# with the reason; those that only feed warnings or one mode say so in
# --help, and each such claim is checked here by running with and without.
. "$WHISKER_TOP/tests/cli/lib.sh"
S="$WHISKER_BIN/whisker-sim"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

for o in resolution:1mV saturation-voltage:0.5 settling-fraction:0.05; do
	n=${o%%:*} v=${o#*:}
	expect_fail 64 "--$n does nothing in whisker-sim: it " "--$n is refused with the reason" -- "$S" --preset EF10 --step 1 --$n "$v"
	expect_fail 64 "--$n does nothing in whisker-sim" "--sweep $n= is refused too" -- "$S" --preset EF10 --step 1 --sweep "$n=1:2:2"
	! "$S" --help | grep -q -- "--$n "; ok $? "--help does not list --$n"
done
# a --design file's columns of them are read as whisker-design reads them
printf 'length[mm],resolution[mV],settling_fraction\n170,1,0.05\n' >d.csv
"$S" --preset EF10 --design d.csv --step 1 --duration 0.01 >d.out 2>/dev/null; ok $? "--design with resolution and settling_fraction columns runs"
"$S" --help >h.txt
for n in speed speed-min speed-max frequency force-amplitude strouhal max-angle shaft-coefficient whisker-modulus kinematic-viscosity; do
	awk -v o="--$n" '$1 == o { on = 1; next } on && $1 ~ /^-/ { on = 0 } on && $1 == "here:" { f = 1 } END { exit !f }' h.txt
	ok $? "--help says what --$n does here"
done

# same RUN OPTS: the same standard output with and without OPTS
same() { "$S" --preset EF10 $1 >a.out 2>/dev/null; "$S" --preset EF10 $1 $2 >b.out 2>/dev/null; cmp -s a.out b.out; }
run="--step 1 --duration 0.02 --rate 2000"
for o in "--speed 0.3" "--speed-min 0.01" "--speed-max 5" "--frequency 20" "--force-amplitude 3" "--strouhal 0.3" \
         "--max-angle 0.1" "--shaft-coefficient 3" "--whisker-modulus 1e9" "--kinematic-viscosity 2e-6"; do
	same "$run" "$o"; ok $? "a step response does not depend on $o"
done
for o in "--speed 0.3" "--frequency 20" "--whisker-modulus 1e9"; do
	same "--freq-response 10:100:3" "$o"; ok $? "a frequency response does not depend on $o"
done
same "--freq-response 10:100:3" "--force-amplitude 3"; ok $((! $?)) "--force-amplitude scales the frequency response"
fl="--flow $DATA/flow-cylinder.csv --duration 0.05"
same "$fl --lift 0.5" "--strouhal 0.3"; ok $((! $?)) "--strouhal changes a flow run with --lift"
same "$run --contact" "--max-angle 0.01"; ok $((! $?)) "--max-angle moves the wall of --contact (step theta 0.024 rad)"
same "$fl" "--speed 0.3"; ok $? "--speed does not change a --flow run"
# and the warnings they feed
"$S" --preset EF10 $run --speed 0.3 2>&1 >/dev/null | grep -q 'W06'; ok $? "--speed 0.3 raises W06 (lock-in band)"
done_testing
