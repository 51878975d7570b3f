#!/bin/sh
# make bench: the toolkit beside its peers, measured in the same run.
# Absolute times on shared machines drift; compare the ratios.
# usage: sh bench/run.sh BUILDDIR
B=${1:-build}
BIN=$B/bin
PY=/usr/bin/python3
export LC_ALL=C
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# a RAM file system keeps the disk's own speed out of the formatting figures
shm=/dev/shm; [ -d "$shm" ] && [ -w "$shm" ] || shm=$tmp
out=$(mktemp -d "$shm/whisker-bench.XXXXXX"); trap 'rm -rf "$tmp" "$out"' EXIT

secs() { # secs OUT CMD...: best wall seconds of 3 runs writing OUT (removed
	# before each run: replacing a large file would charge its freeing to us)
	o=$1; shift; best=
	for i in 1 2 3; do
		rm -f "$o"
		s=$(date +%s.%N); "$@" >/dev/null 2>&1; e=$(date +%s.%N)
		best=$(awk -v s="$s" -v e="$e" -v b="$best" 'BEGIN { t = e - s; if (b != "" && b < t) t = b; printf "%.4f", t }')
	done
	echo "$best"
}
rss() { # rss CMD...: peak resident set, MB
	/usr/bin/time -f %M "$@" 2>&1 >/dev/null | tail -1 | awk '{ printf "%.1f", $1 / 1024 }'
}

echo "== number formatting (1e7 doubles)"
"$B/bench/bench_numfmt"

echo
echo "== design sweep: 1e6 designs (1000 lengths x 1000 moduli), full predictions, CSV"
SW="--preset EF10 --sweep length=0.1:0.3:1000 --sweep modulus=log:10kPa:100kPa:1000"
t1=$(secs "$out/w1.csv" "$BIN/whisker-design" $SW -o "$out/w1.csv")
t2=$(secs "$out/w2.csv" "$BIN/whisker-design" $SW --jobs 2 -o "$out/w2.csv")
cmp -s "$out/w1.csv" "$out/w2.csv" && same=identical || same=DIFFERENT
rows=$(($(wc -l <"$out/w1.csv") - 1)); bytes=$(wc -c <"$out/w1.csv")
rm -f "$out/w2.csv"
td=$(secs "$tmp/wd.csv" "$BIN/whisker-design" $SW --jobs 2 -o "$tmp/wd.csv"); rm -f "$tmp/wd.csv"
$PY bench/bench_sweep.py 1000 1000 "$out" >"$tmp/py.txt" 2>&1 || echo "numpy peer failed: $(cat "$tmp/py.txt")"
npc=$(awk '$1 == "numpy_compute" { print $2 }' "$tmp/py.txt")
nps=$(awk '$1 == "numpy_savetxt" { print $2 }' "$tmp/py.txt")
pdc=$(awk '$1 == "pandas_to_csv" { print $2 }' "$tmp/py.txt")
rm -f "$out"/*.csv
awk -v r="$rows" -v b="$bytes" -v t1="$t1" -v t2="$t2" -v td="$td" -v nc="$npc" -v ns="$nps" -v pc="$pdc" -v same="$same" 'BEGIN {
	printf "%-44s %8s %12s\n", "(whisker-design: best of 3 runs)", "seconds", "M rows/s"
	printf "%-44s %8.3f %12.3f\n", "whisker-design, 1 thread, RAM file", t1, r / t1 / 1e6
	printf "%-44s %8.3f %12.3f\n", "whisker-design --jobs 2, RAM file", t2, r / t2 / 1e6
	printf "%-44s %8.3f %12.3f\n", "whisker-design --jobs 2, disk file", td, r / td / 1e6
	printf "%-44s %8.3f %12.3f\n", "numpy compute only", nc, r / nc / 1e6
	printf "%-44s %8.3f %12.3f\n", "numpy.savetxt(%.17g), RAM file (1 run)", ns, r / ns / 1e6
	printf "%-44s %8.3f %12.3f\n", "pandas.to_csv, RAM file (1 run)", pc, r / pc / 1e6
	printf "rows %d, %.0f bytes/row; outputs of 1 and 2 threads %s\n", r, b / r, same
	printf "ratio whisker-design --jobs 2 / numpy compute+savetxt: %.1fx\n", (nc + ns) / t2
	printf "ratio whisker-design 1 thread / numpy compute+savetxt: %.1fx\n", (nc + ns) / t1
}'

echo
echo "== sweep memory: peak RSS (output to /dev/null)"
for n in 317 1000 3163; do
	m=$(rss "$BIN/whisker-design" --preset EF10 --sweep length=0.1:0.3:$n --sweep modulus=log:10kPa:100kPa:$n --jobs 2 -o /dev/null)
	echo "$((n * n)) rows: $m MB"
done

echo
echo "== CSV reading"
"$B/bench/bench_csv" "$tmp/read.csv" 100

echo
echo "== lab-log reading: whisker_log_read beside pandas.read_csv (best of 3, same run)"
"$BIN/whisker-gen" impulse n=1000000 >"$tmp/impulse.csv"
"$B/bench/bench_csv" --log "$tmp/impulse.csv" "$tmp/read.csv" >"$tmp/log.txt" 2>&1 ||
	echo "bench_csv --log failed: $(cat "$tmp/log.txt")"
$PY bench/bench_csv.py "$tmp/impulse.csv" "$tmp/read.csv" >>"$tmp/log.txt" 2>&1 ||
	echo "pandas peer failed: $(tail -3 "$tmp/log.txt")"
awk -v imp="$tmp/impulse.csv" '
	$1 == "log" || $1 == "pandas" {
		name = $2 == imp ? "impulse log, 1e6 rows" : "100 MB ring-down log"
		who = $1 == "log" ? "whisker_log_read" : "pandas.read_csv"
		printf "%-22s %-17s %7.1f MB %8d rows %7.3f s %7.1f MB/s  (CPU %6.3f s, %7.1f MB/s)\n", name, who, $3, $4, $5, $6, $7, $8
		key = $2; if ($1 == "log") w[key] = $6; else p[key] = $6
	}
	END { for (k in w) if (k in p) printf "ratio whisker/pandas (MB/s), %s: %.2fx\n", k == imp ? "impulse log" : "100 MB log", w[k] / p[k] }' "$tmp/log.txt"
rm -f "$tmp/read.csv" "$tmp/impulse.csv" "$tmp/log.txt"

echo
echo "== impulse fit against log length"
if [ -x "$B/bench/bench_fit" ] && [ -f bench/run_fit.sh ]; then
	sh bench/run_fit.sh "$B"
fi

echo
echo "== start-up: one whisker-design run (mean of 200)"
for args in "--preset EF10" "--preset EF10 --modulus 3psi --length 6.7in"; do
	s=$(date +%s.%N)
	i=0; while [ $i -lt 200 ]; do "$BIN/whisker-design" $args >/dev/null 2>&1; i=$((i + 1)); done
	e=$(date +%s.%N)
	awk -v s="$s" -v e="$e" -v a="$args" 'BEGIN { printf "%-48s %.2f ms\n", a, (e - s) * 1000 / 200 }'
done

echo
echo "== whisker-calib apply: a voltage stream to theta, U, u_U (output to /dev/null)"
if [ -x "$BIN/whisker-gen" ]; then
	"$BIN/whisker-calib" tow --preset EF10 --bench data/bench-ef10.csv data/tow-ef10.csv -o "$tmp/cal.csv"
	printf "%-10s %8s %12s %14s\n" rows seconds "M rows/s" "peak RSS MB"
	for n in 100000 1000000 10000000; do
		"$BIN/whisker-gen" stream n=$n fs=1000 noise=2e-5 >"$out/s.csv"
		runs=3; [ $n -ge 10000000 ] && runs=1
		best=
		for i in $(seq $runs); do
			s=$(date +%s.%N); "$BIN/whisker-calib" apply "$tmp/cal.csv" "$out/s.csv" >/dev/null; e=$(date +%s.%N)
			best=$(awk -v s="$s" -v e="$e" -v b="$best" 'BEGIN { t = e - s; if (b != "" && b < t) t = b; printf "%.4f", t }')
		done
		m=$(rss "$BIN/whisker-calib" apply "$tmp/cal.csv" "$out/s.csv")
		awk -v n="$n" -v t="$best" -v m="$m" 'BEGIN { printf "%-10d %8.3f %12.3f %14s\n", n, t, n / t / 1e6, m }'
	done
	s=$(date +%s.%N); "$BIN/whisker-calib" apply --lowpass 50 --causal "$tmp/cal.csv" "$out/s.csv" >/dev/null; e=$(date +%s.%N)
	m=$(rss "$BIN/whisker-calib" apply --lowpass 50 --causal "$tmp/cal.csv" "$out/s.csv")
	awk -v s="$s" -v e="$e" -v m="$m" 'BEGIN { printf "1e7 rows, causal 2nd-order low-pass: %.3f s, %.3f M rows/s, peak RSS %s MB\n", e - s, 1e7 / (e - s) / 1e6, m }'
	rm -f "$out/s.csv"
fi

echo
echo "== simulation: EF10 sine at f_r from rest, 100 s, 1 kHz output (1e5 rows); a 1e5-sample flow record"
"$B/bench/bench_sim" "$out" >"$tmp/sim.txt" 2>&1 || echo "bench_sim failed: $(tail -1 "$tmp/sim.txt")"
$PY bench/bench_sim.py "$out" >>"$tmp/sim.txt" 2>&1 || echo "SciPy peer failed: $(tail -1 "$tmp/sim.txt")"
rm -f "$out"/whisker-bench-flow*.csv
awk '
/^#/ { print; next }
NF >= 4 { c = $1; m = $2; t[c, m] = $3; e[c, m] = $4; key[c] = key[c] " " m
	ours = (m ~ /^(adams|bdf|exact|closed)/)
	printf "%-5s %-28s %10.4f s  max error %-9s rad %s\n", c, (ours ? "whisker " : "") m, $3, $4, $6 " " $7 }
END {
	# peer / fastest of ours at equal or smaller error: CVODE, and exact
	n = split("sine:RK45 sine:DOP853 sine:LSODA sine:lsim flow:RK45 flow:LSODA", P, " ")
	for (i = 1; i <= n; i++) {
		split(P[i], q, ":"); c = q[1]; p = q[2]
		if (!((c, p) in t)) continue
		best = ""; bt = 0
		split(key[c], ms, " ")
		for (j in ms) {
			m = ms[j]
			if (m !~ /^(adams|bdf)/) continue
			if (e[c, m] + 0 <= e[c, p] + 0 && (best == "" || t[c, m] + 0 < bt)) { best = m; bt = t[c, m] }
		}
		if (best != "")
			printf "ratio %s %s / whisker %s (error %s <= %s): %.1fx\n", c, p, best, e[c, best], e[c, p], t[c, p] / bt
		else
			printf "ratio %s %s: no whisker CVODE run at equal or smaller error\n", c, p
		if ((c, "exact") in t)
			printf "ratio %s %s / whisker exact (error %s%s): %.0fx\n", c, p, e[c, "exact"],
			       c == "flow" ? ", the reference" : "", t[c, p] / t[c, "exact"]
	}
	if (("sine", "exact") in t && t["sine", "closed-form"] > 0)
		printf "ratio sine exact / closed form: %.2f (target <= 10)\n", t["sine", "exact"] / t["sine", "closed-form"]
}' "$tmp/sim.txt"
