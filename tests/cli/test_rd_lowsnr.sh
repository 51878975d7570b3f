#!/bin/sh
# Ring-downs at 10 dB (tests/gen/synth_protocols.h via whisker-gen
# protocol): a record whose last release cannot be told from the contacts
# before it is refused (exit 1 with the reason, with or without --strict),
# not fitted through them (it once gave sigma 3.25 +- 0.12 1/s for a
# truth of 18.85, exit 0); a single hold clipped by the sensor's range
# still fits within its errors; several holds at 12 dB are not taken for
# free lobes.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

"$G" protocol fs=5000 n=8000 snr=10 contacts=3 moving=1 t_hold=0 zeta=0.15 fn=20 gap=0.2 \
	t_ramp=0.02 seed=5 >c.csv
expect_fail 1 "ring-down" "three contacts at 10 dB: refused" -- "$F" impulse c.csv
expect_fail 1 "ring-down" "three contacts at 10 dB: refused under --strict" -- "$F" impulse --strict c.csv

for s in 1 2 3; do
	"$G" protocol fs=1000 n=3000 snr=10 clip=0.8 t_hold=0.1 seed=$s >p.csv
	"$F" impulse p.csv >o.csv 2>/dev/null
	ok $? "clipped hold at 10 dB, seed $s: fits"
	ok_fit_within o.csv "$(gen_truth p.csv sigma)" "$(gen_truth p.csv fd)" 4 "clipped hold at 10 dB, seed $s: "
done

# two 0.1 s holds 0.3 s apart at 12 dB (2 kHz, 20 Hz, zeta 0.3), 1 and 2 s
# logs, 20 seeds each: the smoothing of the lobes came from the holds'
# low-frequency spectral peak and wiped out the free swings; the first
# start fell in the first hold.  Before: 7 of 40 fitted, starting 18 ms
# before the last release (inside the hold; 5 of the 7), fd off by up to
# 4.4 u; now most fit, at most 1 in 10 from inside the hold, all within 4 u.
fits=0; early=0; off=0; both=0
for n in 2000 4000; do
	for s in $(seq 1 20); do
		"$G" protocol fs=2000 n=$n fn=20 zeta=0.3 snr=12 contacts=2 gap=0.3 t_start=0.1 \
			t_ramp=0.02 t_hold=0.1 seed=$s >h.csv
		"$F" impulse --warnings none h.csv >o.csv 2>/dev/null || continue
		fits=$((fits + 1))
		sg=$(csv_get o.csv sigma); us=$(csv_get o.csv u_sigma)
		fd=$(csv_get o.csv fd); ufd=$(csv_get o.csv u_fd)
		awk -v f="$(csv_get o.csv t_from)" 'BEGIN { exit !(f < 0.64 - 0.0005) }' && early=$((early + 1))
		{ within_u "$sg" "$us" "$(gen_truth h.csv sigma)" 4 && within_u "$fd" "$ufd" "$(gen_truth h.csv fd)" 4; } ||
			off=$((off + 1))
		within_u "$sg" "$us" "$(gen_truth h.csv sigma)" 1.96 && within_u "$fd" "$ufd" "$(gen_truth h.csv fd)" 1.96 &&
			both=$((both + 1))
	done
done
ok $((fits < 20)) "two holds at 12 dB: $fits of 40 logs fit (>= 20)"
ok $((early * 10 > fits || off > 0)) "  $early start before the last release (<= 10 %), $off lie beyond 4 u (none)"
ok $((both * 10 < fits * 6)) "  $both hold sigma and fd both within 1.96 u (>= 60 %)"
done_testing
