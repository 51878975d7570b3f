#!/bin/sh
# Ring-downs sampled below 20 fd: W10 says so, and with zeta > 0.1 it is
# severe, because the start of the decay, found only to a sample, then
# moves sigma and fd by more than their errors (rd_coverage -p 10: fd
# covered in 86..93 % of seeded records at zeta 0.1..0.5 even at 40 dB).
# Light damping at the same sampling keeps a plain W10; --strict refuses
# both.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

"$G" impulse fs=1000 n=400 fn=100 zeta=0.3 snr=40 seed=3 >h.csv
"$F" impulse h.csv >h.out 2>h.err
ok $? "10 samples a period, zeta 0.3: fitted (exit 0)"
grep -q "W10 (severe): .*below 20 fd.*with zeta > 0.1" h.err
ok $? "10 samples a period, zeta 0.3: W10 is severe ($(grep W10 h.err | head -c 160))"
is_eq "$(csv_get h.out warnings)" "W10:severe;W12" "10 samples a period, zeta 0.3: warnings column"
expect_fail 1 "W10" "10 samples a period, zeta 0.3: refused under --strict" -- "$F" impulse --strict h.csv

"$G" impulse fs=1000 n=2000 fn=80 zeta=0.03 snr=40 seed=3 >l.csv
"$F" impulse l.csv >l.out 2>l.err
ok $? "12 samples a period, zeta 0.03: fitted (exit 0)"
grep -q "W10: .*below 20 fd" l.err && ! grep -q "W10 (severe)" l.err
ok $? "12 samples a period, zeta 0.03: W10, not severe ($(grep W10 l.err | head -c 120))"
"$G" impulse fs=5000 n=5000 fn=100 zeta=0.3 snr=40 seed=3 >f.csv
"$F" impulse f.csv >f.out 2>f.err
! grep -q "below 20 fd\|W10 (severe)" f.err
ok $? "50 samples a period, zeta 0.3: no sampling clause, not severe ($(grep W10 f.err | head -c 120))"
done_testing
