#!/bin/sh
# Ring-downs sampled below 20 fd: W10 says so.  With zeta > 0.1 the start
# of the decay, found only to a sample, moves sigma and fd by more than a
# fixed window's errors say (rd_coverage -p 10: fd covered in 86..93 % of
# seeded records at zeta 0.1..0.5 even at 40 dB); the errors there come
# from replicates of the whole fit, start choice included, which bring
# 40 dB into the band.  At a poor SNR (20 dB) sigma is still covered in
# 80..95 % only, and W10 is severe there.  Light damping at the same
# sampling keeps a plain W10; --strict refuses every W10.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
G="$WHISKER_BIN/whisker-gen"
cd "$T" || exit 1

"$G" impulse fs=1000 n=400 fn=100 zeta=0.3 snr=20 seed=3 >h.csv
"$F" impulse h.csv >h.out 2>h.err
ok $? "10 samples a period, zeta 0.3, 20 dB: fitted (exit 0)"
grep -q "W10 (severe): .*below 20 fd.*with zeta > 0.1 at this noise" h.err
ok $? "10 samples a period, zeta 0.3, 20 dB: W10 is severe ($(grep W10 h.err | head -c 160))"
is_eq "$(csv_get h.out warnings)" "W10:severe;W12" "10 samples a period, zeta 0.3, 20 dB: warnings column"
expect_fail 1 "W10" "10 samples a period, zeta 0.3, 20 dB: refused under --strict" -- "$F" impulse --strict h.csv

"$G" impulse fs=1000 n=400 fn=100 zeta=0.3 snr=40 seed=3 >g.csv
"$F" impulse g.csv >g.out 2>g.err
ok $? "10 samples a period, zeta 0.3, 40 dB: fitted (exit 0)"
grep -q "W10: .*below 20 fd" g.err && ! grep -q "W10 (severe)" g.err
ok $? "10 samples a period, zeta 0.3, 40 dB: W10, not severe ($(grep W10 g.err | head -c 160))"
is_eq "$(csv_get g.out warnings)" "W10;W12" "10 samples a period, zeta 0.3, 40 dB: warnings column"
expect_fail 1 "W10" "10 samples a period, zeta 0.3, 40 dB: refused under --strict" -- "$F" impulse --strict g.csv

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
