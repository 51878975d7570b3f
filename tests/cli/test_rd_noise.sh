#!/bin/sh
# whisker-fit impulse on records that hold no ring-down: white noise, a
# step of the baseline in white noise, a random walk.  None may come back
# as a trusted fit: white noise and steps are refused (exit 1 with the
# reason; a step in noise used to come back oscillating, one with zeta
# 0.62 +- 0.02, exit 0 with W10 on R^2 only); a random walk is refused or
# returned only with W10 naming the correlated residuals (and so refused
# under --strict).  The noise comes from a portable generator in awk
# (a 31-bit linear congruential generator and Box-Muller), the same with
# any awk.
. "$WHISKER_TOP/tests/cli/lib.sh"
F="$WHISKER_BIN/whisker-fit"
cd "$T" || exit 1

# record KIND FS N SEED > file: t[s],theta[rad]
record() {
	awk -v kind="$1" -v fs="$2" -v n="$3" -v seed="$4" 'BEGIN {
		x = 12345 + 7919 * seed
		ts = (0.2 + 0.6 * ((seed * 37) % 10) / 10) * (n - 1) / fs
		w = 0
		print "t[s],theta[rad]"
		for (i = 0; i < n; i++) {
			x = (x * 16807) % 2147483647; u1 = (x + 0.5) / 2147483647
			x = (x * 16807) % 2147483647; u2 = (x + 0.5) / 2147483647
			g = sqrt(-2 * log(u1)) * cos(6.283185307179586 * u2)
			t = i / fs
			if (kind == "white") y = 1e-3 * g
			else if (kind == "step") y = 1e-3 * g + (t > ts ? 5e-3 : 0)
			else { w += 1e-4 * g; y = w }
			printf "%.9g,%.9g\n", t, y
		}
	}'
}

for kind in white step; do
	for fs in 200 2000 20000; do
		for seed in 1 2 3 4; do
			n=$((fs / 2 + seed * 137))
			record $kind $fs $n $seed >r.csv
			expect_fail 1 "ring-down" "$kind noise, $fs Hz, seed $seed: refused" -- "$F" impulse r.csv
		done
	done
done

back=0
for fs in 200 2000 20000; do
	for seed in 1 2 3 4 5 6; do
		n=$((fs / 2 + seed * 137))
		record walk $fs $n $seed >r.csv
		if "$F" impulse r.csv >o.csv 2>e.txt; then
			back=$((back + 1))
			grep -q "W10: .*residuals correlated (lag-1 autocorrelation" e.txt
			ok $? "random walk, $fs Hz, seed $seed: returned only with W10 on correlated residuals ($(grep W10 e.txt | head -c 200))"
			expect_fail 1 "W10" "random walk, $fs Hz, seed $seed: refused under --strict" -- "$F" impulse --strict r.csv
		else
			grep -q "ring-down" e.txt
			ok $? "random walk, $fs Hz, seed $seed: refused ($(head -c 150 e.txt))"
		fi
	done
done
echo "# random walks returned with W10: $back of 18"
done_testing
