#!/bin/sh
# Ring-downs held, ramped and released (tests/gen/synth_protocols.h via
# whisker-gen protocol), in every signal unit the reader takes: the fit
# recovers sigma and fd of the generator's truth within 4 standard
# uncertainties and starts at the release; a record of noise is refused.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

i=0
for unit in rad deg mm V mV; do
	for proto in "t_hold=0.4" "t_hold=0 moving=1" "contacts=3 t_hold=0.1 clip=0.9 n=25000"; do
		i=$((i + 1))
		"$G" protocol fs=5000 n=12000 fn=18 zeta=0.02 offset=0.004 drift=0.002 snr=30 \
			$proto unit=$unit seed=$i >p.csv
		"$F" impulse p.csv >o.csv 2>/dev/null
		ok $? "$unit, $proto: fits"
		ok_fit_within o.csv "$(gen_truth p.csv sigma)" "$(gen_truth p.csv fd)" 4 "$unit, $proto: "
		rel=$(sed -n 's/.*released at t = \([0-9.e+-]*\) s$/\1/p' p.csv)
		awk -v a="$(csv_get o.csv t_from)" -v r="$rel" 'BEGIN { d = a - r; exit !(d > -0.004 && d < 0.03) }'
		ok $? "$unit, $proto: window from $(csv_get o.csv t_from) s, released at $rel s"
	done
done
# the same record gives the same fit in any unit
"$G" protocol seed=7 unit=rad >a.csv
"$G" protocol seed=7 unit=deg >b.csv
"$F" impulse a.csv >a.out 2>/dev/null
"$F" impulse b.csv >b.out 2>/dev/null
is_rel "$(csv_get b.out sigma)" "$(csv_get a.out sigma)" 1e-6 "deg and rad records: the same sigma"

# noise: no ring-down, exit 1 with the reason, also under --strict
"$G" impulse fs=20000 n=20000 A=1e-3 snr=-60 seed=1 >noise.csv
expect_fail 1 "no identifiable ring-down" "pure noise at 20 kHz refused" -- "$F" impulse noise.csv
expect_fail 1 "no identifiable ring-down" "pure noise refused under --strict" -- "$F" impulse --strict noise.csv

# the generator's own bad input
expect_fail 64 "unknown unit" "whisker-gen protocol: unknown unit" -- "$G" protocol unit=furlong
expect_fail 64 "unknown key" "whisker-gen protocol: unknown key" -- "$G" protocol hold_time=1
expect_fail 64 "bad number" "whisker-gen protocol: bad number" -- "$G" protocol fs=5kHz
done_testing
