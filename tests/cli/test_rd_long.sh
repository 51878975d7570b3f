#!/bin/sh
# A lab log much longer than its ring-down (whisker-gen impulse: one kick,
# then mostly baseline): a 10 s and a 100 s log at 2 kHz of a 20 Hz,
# zeta 0.3 decay over in 0.1 s, at 15 dB.  Both fit, within their errors
# (they were refused, "no identifiable ring-down": the baseline's noise
# drowned the decay's spectral peak); the window still runs to the end.
# A tap in the middle of a long log, whose first lobe looked held.
# A fit that does not converge says how to set the free decay by hand.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

# the truth: sigma = zeta 2 pi fn, fd = fn sqrt(1 - zeta^2)
sg0=$(awk 'BEGIN { printf "%.10g", 0.3 * 2 * 3.14159265358979 * 20 }')
fd0=$(awk 'BEGIN { printf "%.10g", 20 * sqrt(1 - 0.09) }')
for n in 20000 200000; do
	"$G" impulse fs=2000 n=$n fn=20 zeta=0.3 snr=15 t_pre=0.1 seed=1 >l.csv
	"$F" impulse --warnings none l.csv >o.csv
	ok $? "$n-sample log of a 0.1 s ring-down: fits"
	ok_fit_within o.csv "$sg0" "$fd0" 3.29 "  "
	is_eq "$(csv_get o.csv t_to)" "$(awk -v n=$n 'BEGIN { printf "%.10g", (n - 1) / 2000 }')" "  the window runs to the record's end"
done

# a tap 2 s into a 10 s log, at 15 dB (seed 8): only the decay's first
# two lobes stand above the noise, and the first, 18 ms above half its
# peak against the second's 8 ms, was taken for a held lobe; the fit
# started a lobe late and was refused ("no ring-down peak stands above
# the noise").  A held lobe must also outlast a free lobe of the period
# the spectrum after it shows (a third of it)
"$G" impulse fs=2000 n=20000 fn=20 zeta=0.3 snr=15 t_pre=2 seed=8 >m.csv
"$F" impulse --warnings none m.csv >o.csv
ok $? "a tap 2 s into a 10 s log, a single big lobe after the first: fits"
sg=$(csv_get o.csv sigma); us=$(csv_get o.csv u_sigma)
within_u "$sg" "$us" "$sg0" 3.29
ok $? "  sigma $sg +- $us (truth $sg0)"
tr=$(csv_get o.csv t_release)
awk -v t="$tr" 'BEGIN { exit !(t >= 1.995 && t <= 2.01) }'
ok $? "  t_release $tr at the kick (2 s)"

# a fit that does not converge (a 75 ms log at 2 kHz of a 70 Hz, zeta 0.5
# kick at 10 dB, seed 22) says how to set the free decay by hand; with
# --from given it does not
"$G" impulse fs=2000 n=150 fn=70 zeta=0.5 snr=10 t_pre=0.005 seed=22 >c.csv
expect_fail 1 "did not converge in 8 rounds; --from T (at the release) and --to T set the free decay by hand" \
	"no convergence: refused with the way out" -- "$F" impulse c.csv
"$F" impulse --from 0.003 --to 0.07 c.csv >/dev/null 2>err.txt
rc=$?
grep -q -- "--from T" err.txt
ok $((1 - $?)) "  with --from given, no such hint (exit $rc: $(head -c 120 err.txt))"
done_testing
