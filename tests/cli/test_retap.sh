#!/bin/sh
# Taps onto a whisker still ringing, and windows whose decay rate the
# record does not fix, at a good SNR (the fitted amplitude 50 noise sd or
# more, where the later-start checks used to be skipped):
#  - a hold released, ringing for 5 periods, then a tap (whisker-gen
#    protocol kick=1) at 40..55 dB: the fit started at the earlier release
#    and gave sigma 70 and fd 48 standard errors off, exit 0 with W10
#    only; the later starts' wd now disagrees, the start moves past the
#    tap, and the fit holds the truth;
#  - a ramp-hold-release record at zeta 0.46, 9 samples a period, 52 dB,
#    from an independent closed-form generator (tests/data): the window
#    started a period early, inside the hold, and gave fd 19 +- 3 Hz
#    (truth 52.8), sigma 24 +- 35 1/s, exit 0; the held-line change point
#    now starts it at the release (and a sigma known to no better than
#    half its value is refused at every SNR: a record that ends within a
#    decay time);
#  - holds let go at rest at 10 and 60 samples a period (whisker-gen),
#    and --from inside a hold or before a kick;
#  - a long hold released shortly before the record ends;
#  - a record quantised above its noise (a coarse ADC).
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

# protocol: t_start, ramp, hold, gap (free ringing before the tap) in
# periods of the mode; the tap's own ring about as large as the hold
while read -r fs fn zeta snr hold prev th gap seed; do
	T0=$(awk -v f="$fn" 'BEGIN { printf "%.10g", 1 / f }')
	sg=$(awk -v f="$fn" -v z="$zeta" 'BEGIN { printf "%.10g", z * 2 * 3.14159265358979 * f }')
	tr=$(awk -v T="$T0" -v th="$th" -v g="$gap" 'BEGIN { printf "%.10g", 0.1 + 1.3 * T + th * T + g * T }')
	n=$(awk -v fs="$fs" -v tr="$tr" -v s="$sg" -v T="$T0" 'BEGIN { d = 5 / s; if (d > 80 * T) d = 80 * T; printf "%d", (tr + d) * fs }')
	"$G" protocol kick=1 contacts=2 fs="$fs" n="$n" fn="$fn" zeta="$zeta" snr="$snr" \
		hold="$hold" prev="$prev" t_start=0.1 t_ramp="$(awk -v T="$T0" 'BEGIN { print 1.3 * T }')" \
		t_hold="$(awk -v T="$T0" -v h="$th" 'BEGIN { print h * T }')" \
		gap="$(awk -v T="$T0" -v g="$gap" 'BEGIN { print g * T }')" \
		offset=0.003 drift=0.001 seed="$seed" >k.csv
	"$F" impulse --medium air --warnings none k.csv >o.csv
	ok $? "tap onto a ringing whisker ($fs Hz, $fn Hz, zeta $zeta, $snr dB, $gap periods after the release): fits"
	ok_fit_within o.csv "$(gen_truth k.csv sigma)" "$(gen_truth k.csv fd)" 3.29 "  "
	t=$(csv_get o.csv t_from)
	awk -v t="$t" -v r="$(gen_truth k.csv t)" -v T="$T0" 'BEGIN { exit !(t >= r - 0.01 * T && t <= r + 2 * T) }'
	ok $? "  the window starts after the tap ($t s; tap at $(gen_truth k.csv t) s)"
done <<'LIST'
2000 48 0.01 50 0.01 1.5 2 5 1
1000 48 0.02 40 -0.01 1.7025 0.65 5.7 58
1000 48 0.02 55 0.01 1.75764 0 5.7 59
5000 18 0.02 40 0.01 1.90607 0 5.7 93
5000 48 0.02 55 0.01 1.61154 0.65 5.7 132
5000 120 0.02 40 0.01 1.95938 1.5 5.7 166
LIST

D="$WHISKER_TOP/tests/data/hold-z046-552hz.csv"
"$F" impulse --medium air --warnings none "$D" >o.csv
ok $? "a window that started inside a hold (zeta 0.46, 9 samples a period, 52 dB): fits"
ok_fit_within o.csv 169.7229609 52.78283168 3.29 "  "
t=$(csv_get o.csv t_from)
awk -v t="$t" 'BEGIN { exit !(t > 0.1828789072 && t < 0.1828789072 + 1 / 533.5) }'
ok $? "  the window starts at the first sample after the release ($t s; release at 0.18288 s)"
"$F" impulse --medium air --warnings none --from 0.1838 "$D" >o.csv
ok $? "  --from at its release: fits"
ok_fit_within o.csv 169.7229609 52.78283168 3.29 "  "

# a sigma known to no better than half its value: a kick whose record
# ends 0.7 decay times after it (56 dB, independent generator) is refused
D3="$WHISKER_TOP/tests/data/kick-ends-early.csv"
expect_fail 1 "the decay is not determined" "a record that ends 0.7 decay times after the kick: refused" -- \
	"$F" impulse --medium air --warnings none "$D3"
grep -q "it ends within a decay time" "$T/err"
ok $? "  the refusal names the likely causes"

# holds let go at rest, 40 dB, from a 50 Hz mode: at 10 samples a
# period and zeta 0.45..0.5 the window started a sample or three inside
# the hold, the model bent through the held samples, and fd came out 5..16
# standard errors low with exit 0 (W10 only); at 60 samples a period and
# zeta 0.45 it started a few samples inside (fd 6 to 14 standard errors
# low in 16 of 40 such records).  A change point between the held line
# and the decay (refitted from each later start within a period) moves
# the start to within a sample (10 a period) or three (60 a period) of
# the release (the two zeta 0.28..0.29 records fitted before too)
while read -r fs n zeta ramp th seed tol; do
	"$G" protocol fs="$fs" n="$n" fn=50 zeta="$zeta" snr=40 hold=0.01 contacts=1 t_start=0.05 \
		t_ramp="$ramp" t_hold="$th" offset=0.002 drift=0.001 seed="$seed" >h.csv
	"$F" impulse --medium air --warnings none h.csv >o.csv
	ok $? "a hold let go at rest, $fs Hz for a 50 Hz mode, zeta $zeta (seed $seed): fits"
	ok_fit_within o.csv "$(gen_truth h.csv sigma)" "$(gen_truth h.csv fd)" 3.29 "  "
	t=$(csv_get o.csv t_from)
	awk -v t="$t" -v r="$(gen_truth h.csv t)" -v fs="$fs" -v k="$tol" 'BEGIN { exit !(t > r - (k + 0.01) / fs && t < r + (k + 1.01) / fs) }'
	ok $? "  the window starts within $tol sample(s) of the release ($t s; release at $(gen_truth h.csv t) s)"
done <<'LIST'
514.28 154 0.475 0.0374 0.00454 4 1
476.6735 143 0.5 0.01944 0.0095 14 1
483.1933 144 0.463 0.0224 0.01398 29 1
499.4298 149 0.446 0.02698 0.0117 40 1
475.5635 142 0.448 0.06222 0.00858 47 1
499.6533 149 0.496 0.05082 0.01568 60 1
492.7487 147 0.282 0.02992 0.00926 5 1
498.0046 149 0.292 0.05128 0.01476 33 1
3018.4141 1207 0.45 0.03048 0.03604 1 3
2956.4920 1182 0.45 0.02992 0.02314 5 3
2918.9901 1167 0.45 0.021 0.03694 10 3
2964.3779 1185 0.45 0.06514 0.01536 12 3
LIST

# a window the optimiser cannot fit (16 dB, zeta 0.3, 11 samples a
# period, independent generator): a refusal that says what to do (it
# said "NLopt failed: FAILURE")
D2="$WHISKER_TOP/tests/data/hold-z030-1638hz.csv"
expect_fail 1 "set the free decay by hand" "a window the optimiser cannot fit: refused with the --from hint" -- \
	"$F" impulse --medium air --warnings none "$D2"
grep -q "did not converge: the optimiser" "$T/err"
ok $? "  the reason in the project's words"

# a hold of 40 periods released 6.7 decay times before the record ends
# (zeta 0.36, 50 dB, the drift the way of the hold): the baseline, taken
# from the last quarter, lay in the hold, the first start fell in the
# last samples, and the record was refused ("the free decay after t =
# 0.7149 s holds fewer than 16 samples"); the baseline from the last 1/16
# finds the release
T0=$(awk 'BEGIN { printf "%.10g", 1 / 71.376 }')
for seed in 1 2 3; do
	"$G" protocol fs=9915.47 n=7089 fn=71.376 zeta=0.359 snr=50 hold=-0.0125 offset=-0.016 drift=-0.0037 \
		t_start="$(awk -v T="$T0" 'BEGIN { print 4.5 * T }')" t_ramp="$(awk -v T="$T0" 'BEGIN { print 3.52 * T }')" \
		t_hold="$(awk -v T="$T0" 'BEGIN { print 40 * T }')" seed=$seed >h.csv
	"$F" impulse --medium air --warnings none h.csv >o.csv
	ok $? "a 40-period hold released near the record's end (seed $seed): fits"
	ok_fit_within o.csv "$(gen_truth h.csv sigma)" "$(gen_truth h.csv fd)" 3.29 "  "
	t=$(csv_get o.csv t_release)
	awk -v t="$t" -v r="$(gen_truth h.csv t)" 'BEGIN { exit !(t >= r - 2e-4 && t <= r + 1e-3) }'
	ok $? "  t_release $t at the release ($(gen_truth h.csv t) s)"
done

# a hold at 60 dB read through an ADC whose step (1e-4 rad, 1 % of the
# hold) is 14 x the noise: neighbouring samples are often equal, the
# residuals are the steps, not noise, and later starts disagreed by
# chance (the fit moved to them: sigma 200..700 against 91.6, or "-nan
# noise variances"); a quantised record keeps the poor-SNR checks only
for seed in 1 3 4 6 8; do
	"$G" protocol fs=5000 n=3000 fn=54 zeta=0.27 snr=60 t_start=0.05 t_ramp=0.03 t_hold=0.05 hold=0.01 seed=$seed |
		awk -F, '/^#/ || /^t/ { print; next } { printf "%s,%.6f\n", $1, int($2 / 0.0001 + ($2 < 0 ? -0.5 : 0.5)) * 0.0001 }' >q.csv
	"$F" impulse --medium air --warnings none q.csv >o.csv
	ok $? "a hold read through a coarse ADC (seed $seed): fits"
	ok_fit_within o.csv "$(gen_truth q.csv sigma)" "$(gen_truth q.csv fd)" 3.29 "  "
done

# a tap onto a ringing whisker in an odd unit and sampling still fits
"$G" protocol kick=1 contacts=2 fs=20000 n=60000 fn=48 zeta=0.01 snr=50 hold=0.01 prev=1.5 \
	t_start=0.1 t_ramp=0.03 t_hold=0.05 gap=0.1 unit=mV seed=3 >m.csv
"$F" impulse --medium air --warnings none m.csv >o.csv
ok $? "the same in mV at 20 kHz: fits"
ok_fit_within o.csv "$(gen_truth m.csv sigma)" "$(gen_truth m.csv fd)" 3.29 "  "

# a log with gaps: its window's mean rate is not its sampling's, and the
# refusal named a "Nyquist frequency 261.6 Hz" of a log sampled at 3.7 kHz
expect_fail 1 "near half the window's mean sampling rate, 261.6 Hz (19 samples over 0.03441 s, with gaps)" \
	"gaps: the refusal names the mean rate and the gaps" -- "$F" impulse --medium air "$WHISKER_TOP/tests/data/impulse-gaps.csv"
done_testing

# --from inside a hold or in the baseline before a kick: the model bent
# through the straight stretch at the window's head, exit 0 (100 samples
# a period, zeta 0.02, 40 dB: --from 10 samples before a kick gave fd 4.8
# standard errors low, half a period into a hold fd 5.5 low; in the
# shipped log, 5 samples before the kick, fd 10 low); now refused,
# with where the free decay starts; --from at the release still fits
"$G" protocol fs=5000 n=8000 fn=48 zeta=0.02 snr=40 hold=0.01 contacts=1 t_start=0.1 t_ramp=0.05 t_hold=0.3 seed=2 >fh.csv
"$G" impulse fs=5000 n=6000 fn=48 zeta=0.02 snr=40 t_pre=0.1 seed=4 >fk.csv
cp "$WHISKER_TOP/data/impulse-ef10.csv" ef.csv
while read -r file from at what; do
	expect_fail 1 "starts before the free decay" "--from $from, $what: refused" -- \
		"$F" impulse --medium air --warnings none --from "$from" "$file"
	t=$(sed -n 's/.* to t = \([0-9.e+-]*\) s.*/\1/p' "$T/err")
	awk -v t="$t" -v a="$at" 'BEGIN { exit !(t >= a - 0.001 && t <= a + 0.001) }'
	ok $? "  the message puts the free decay's start at $t s (truth $at s)"
done <<'LIST'
fh.csv 0.44 0.45 half a period into a hold
fh.csv 0.448 0.45 10 samples into a hold
fk.csv 0.09 0.1 half a period before a kick
fk.csv 0.098 0.1 10 samples before a kick
fh.csv 0.3 0.45 7 periods into a hold
ef.csv 0.01 0.05 the shipped log, 40 periods of baseline before its kick
ef.csv 0.049 0.05 the shipped log, 5 samples before its kick (clipped peaks)
LIST
for file in fh.csv fk.csv; do
	r=$(gen_truth "$file" t)
	"$F" impulse --medium air --warnings none --from "$(awk -v r="$r" 'BEGIN { print r + 0.0002 }')" "$file" >o.csv
	ok $? "--from a sample after the release ($file): fits"
	ok_fit_within o.csv "$(gen_truth "$file" sigma)" "$(gen_truth "$file" fd)" 3.29 "  "
done
