#!/bin/sh
# Randomised command lines across the four programs (seeded, deterministic):
# random options and values (valid, out of domain, wrong dimension,
# e-notation, empty, huge, tiny, unknown options), shipped data and bad
# files.  Invariants of every run (whisker-design(1) ... EXIT STATUS, FILES):
#  - the exit status is one of 0 1 64 65 66 69 70 73 74;
#  - a failed run writes nothing to standard output, except the streaming
#    outputs (whisker-sim and whisker-calib apply to standard output, design
#    rows read from standard input), and never for a usage error (64);
#  - a failed run prints exactly one message line (warnings aside), and no
#    sanitizer report;
#  - with -o, a failed run leaves the target as it was (absent or untouched),
#    and no run leaves any other file in its working directory.
# RANDOM_SEED and RANDOM_CASES override the seed and the number of runs.
. "$(dirname "$0")/lib.sh"
SEED=${RANDOM_SEED:-12}
CASES=${RANDOM_CASES:-250}
D=$WHISKER_TOP/data
BAD=$WHISKER_TOP/tests/bad
export ASAN_OPTIONS=exitcode=86 UBSAN_OPTIONS=exitcode=86:print_stacktrace=1

# a calibration record for apply and report
"$WHISKER_BIN/whisker-calib" tow --preset EF10 --bench "$D/bench-ef10.csv" \
	-o "$T/cal.csv" "$D/tow-ef10.csv" 2>/dev/null
[ -s "$T/cal.csv" ] || { ok 1 "a calibration record for the random runs"; done_testing; exit 1; }
printf 'not,a,record\n1,2\n' >"$T/badcal.csv"

# the generator: Park-Miller (exact in doubles), one command line per case,
# words already shell-quoted
awk -v seed="$SEED" -v n="$CASES" -v D="$D" -v BAD="$BAD" -v CAL="$T/cal.csv" \
	-v BADCAL="$T/badcal.csv" '
function rnd(k) { x = (x * 16807) % 2147483647; return int(x / 2147483647 * k) }
function pick(s,   a, m) { m = split(s, a, "|"); return a[rnd(m) + 1] }
function q(s) { gsub(/\047/, "\047\\\047\047", s); return "\047" s "\047" }
function num(   r) {
	r = rnd(20)
	if (r < 12) return pick("0.17|0.5|2|1e-3|7.5e2|0.005|0.02|1.5E-2|3e+0|0.2")
	if (r < 15) return pick("170mm|3psi|12Hz|15deg|5mm|20 Hz")
	if (r < 17) return pick("-1|0|1e308|1e-320|1e400|-0|1e-300|4.9e-324|1.7976931348623157e308")
	if (r < 19) return pick("|abc|1e|--|nan|inf|0x10|1,5| 1|1 m")
	return pick("2kg|5s|3m2|1V|10N|4rad|7Pa|2m/s|1kHz|9|1e3ms")
}
function param() {
	return pick("--length|--follicle-length|--membrane-diameter|--membrane-thickness|--whisker-diameter|--tip-diameter|--wetted-length|--whisker-density|--fluid-density|--added-mass|--modulus|--viscosity|--boundary-constant|--k1|--b1|--sensor-stiffness|--calibration|--max-angle|--resolution|--inertia|--speed|--speed-min|--speed-max|--frequency|--settling-fraction")
}
function common(   s, r, i, m) {
	s = ""
	r = rnd(20)
	if (r == 0) s = s " --preset " q(pick("ef10|XX|EF10 "))
	else if (r > 1) s = s " --preset " q(pick("EF10|EF30|MM30|EF10-milli"))
	if (rnd(4) == 0) s = s " --medium " q(pick("water|air|water|air|water|air|oil|"))
	m = rnd(3)
	for (i = 0; i < m; i++) s = s " " param() " " q(num())
	r = rnd(24)
	if (r == 0) s = s " " pick("--bogus|--len|-z|--format=xml|--precision 99|--precision -1|--columns nope|--warnings loud")
	else if (r == 1) s = s " --format " pick("csv|tsv|json")
	else if (r == 2) s = s " --precision " q(pick("3|17|0|"))
	else if (r == 3) s = s " --strict"
	else if (r == 4) s = s " --units --warnings " pick("none|full|summary")
	return s
}
function infile() {
	return q(pick(D "/scale-ef10.csv|" D "/impulse-ef10.csv|" D "/bench-ef10.csv|" D "/modules.csv|" \
		BAD "/empty.csv|" BAD "/ragged.csv|" BAD "/nan.csv|" BAD "/binary.csv|" BAD "/header-only.csv|" \
		BAD "/unterminated-quote.csv|" BAD "/wrong-unit.csv|/nonexistent/x.csv|" BAD "/fit/impulse-short.csv|" \
		BAD "/fit/scale-two-rows.csv|" BAD "/sim/flow-nan.csv|" BAD "/design/negative-length.csv"))
}
function sweep(   name) {
	name = pick("length|modulus|membrane-thickness|k1|bogus|speed")
	return " --sweep " q(name "=" pick("0.1|1e-3|170mm|-1|abc||1e308|log:1e6") ":" pick("0.3|1|2e9|0|1Hz|") ":" pick("3|10|1|0|-1|2.5|1e16||x"))
}
function design(   s, r, i, m) {
	s = "whisker-design" common()
	r = rnd(7)
	if (r == 0) { m = rnd(4); for (i = 0; i < m; i++) s = s sweep()
		if (rnd(3) == 0) s = s " --shard " q(pick("1/2|2/2|3/2|0/1|1/0|a/b|"))
		if (rnd(3) == 0) s = s " --jobs " q(pick("1|2|4|0|65|-1|1e3")) }
	else if (r == 1) s = s " --u-" pick("length|modulus|k1") " " q(num())
	else if (r == 5) s = s " --mc " q(pick("10|100|0|-1|1e12|x|")) " --u-length " q(num()) " --seed " q(pick("1|7|-1|x"))
	else if (r == 2) s = s " --target-" pick("fr|fn|fd|umax|sensitivity") " " q(num())
	else if (r == 3) s = s " " q(pick(D "/table1.csv|" BAD "/design/ragged.csv|" BAD "/design/nan.csv|" BAD "/design/unknown-preset.csv|" BAD "/design/negative-length.csv|" BAD "/design/binary.csv"))
	else if (r == 4) { s = s " -"; stdin = pick(D "/table1.csv|" BAD "/design/ragged.csv|" BAD "/design/negative-length.csv|" BAD "/empty.csv") }
	return s
}
function fit(   s, sc) {
	sc = pick("scale|impulse|module|n|scale|impulse|module|n|bogus")
	s = "whisker-fit " sc common()
	if (rnd(3) == 0) s = s " " pick("--arm|--from|--to|--stiffness|--u-stiffness|--u-inertia") " " q(num())
	if (rnd(5) == 0) s = s " " pick("--no-drift|--no-intercept")
	if (sc == "module") s = s " --scale " infile() " --impulse " infile()
	else s = s " " infile()
	return s
}
function sim(   s, r) {
	s = "whisker-sim" common()
	r = rnd(8)
	if (r == 0) s = s " --step " q(num())
	else if (r == 1) s = s " --impulse " q(pick("1e-6|0|-1|x|1e300"))
	else if (r == 2) s = s " --pulse " q(pick("1:0.01|1:0.01:0.02|1|x:y|1:-1"))
	else if (r == 3) s = s " --sine " q(pick("1:10|1:10Hz|1:0|1:1e9|1"))
	else if (r == 4) s = s " --chirp " q(pick("1:1:10|1:1:10:log|1:0:10:log|1:10"))
	else if (r == 5) s = s " --flow " q(pick(D "/flow-cylinder.csv|" BAD "/sim/flow-nan.csv|" BAD "/sim/flow-not-increasing.csv|" BAD "/sim/flow-one-row.csv|" BAD "/empty.csv"))
	else if (r == 6) s = s " --force-record " q(pick(BAD "/sim/force-two-columns.csv|" BAD "/sim/force-wrong-unit.csv|" BAD "/nan.csv"))
	else s = s " --freq-response " q(pick("1:100:5|1Hz:1kHz:3|0:1:3|1:100:0|1:100:1e12|x"))
	if (r <= 4) {
		s = s " --duration " q(pick("0.01|0.1|50ms|1e9|-1|0||1e400|3Hz"))
		s = s " --rate " q(pick("100|1e3|2kHz|1e9|0|-5|2s||abc"))
	}
	if (rnd(4) == 0) s = s " " pick("--theta0|--omega0") " " q(num())
	return s
}
function calib(   s, sc) {
	sc = pick("bench|tow|apply|report|bench|tow|apply|report|bogus")
	s = "whisker-calib " sc common()
	if (sc == "bench") s = s " " q(pick(D "/bench-ef10.csv|" BAD "/ragged.csv|" BAD "/empty.csv|" D "/tow-ef10.csv"))
	else if (sc == "tow") s = s " --bench " q(pick(D "/bench-ef10.csv|" BAD "/nan.csv")) " " q(pick(D "/tow-ef10.csv|" D "/tow-raw-ef10.csv|" BAD "/ragged.csv"))
	else if (sc == "apply") {
		if (rnd(3) == 0) s = s " --lowpass " q(pick("5|0|1e9|x|5s"))
		s = s " " q(pick(CAL "|" CAL "|" BADCAL "|/nonexistent")) " " q(pick(D "/stream-ef10.csv|" BAD "/nan.csv|" BAD "/ragged.csv|" D "/still-ef10.csv"))
	} else if (sc == "report") {
		if (rnd(2) == 0) s = s " --resolution " q(num())
		if (rnd(3) == 0) s = s " --noise-file " q(pick(D "/still-ef10.csv|" BAD "/nan.csv"))
		s = s " " q(pick(CAL "|" BADCAL))
	} else s = s " " infile()
	return s
}
BEGIN {
	x = seed % 2147483646 + 1
	for (c = 1; c <= n; c++) {
		stdin = "/dev/null"
		r = rnd(4)
		cmd = r == 0 ? design() : r == 1 ? fit() : r == 2 ? sim() : calib()
		r = rnd(10)
		out = "-"
		if (r < 3) { out = "new"; cmd = cmd " -o out.csv" }
		else if (r < 5) { out = "old"; cmd = cmd " -o out.csv" }
		print out "\t" stdin "\t" cmd
	}
}' >"$T/cases" || { ok 1 "case generator"; done_testing; exit 1; }

c=0; bad=0
while IFS='	' read -r out in cmd; do
	c=$((c + 1))
	dir=$T/case; rm -rf "$dir"; mkdir "$dir"
	[ "$out" = old ] && echo "old content" >"$dir/out.csv"
	(cd "$dir" && eval "\"\$WHISKER_BIN/\"$cmd" <"$in" >../stdout 2>../stderr); rc=$?
	why=
	case $rc in 0|1|64|65|66|69|70|73|74) ;; *) why="exit status $rc" ;; esac
	if grep -q 'Sanitizer\|runtime error' "$T/stderr"; then why="sanitizer report"; fi
	if [ "$rc" -ne 0 ] && [ -z "$why" ]; then
		lines=$(grep -vc ': warning: ' "$T/stderr")
		[ "$lines" -eq 1 ] || why="$lines message lines"
		if [ -s "$T/stdout" ]; then
			stream=no
			case $out:$cmd in
			-:whisker-sim*|-:"whisker-calib apply"*) stream=yes ;;
			-:whisker-design*) [ "$in" != /dev/null ] && stream=yes ;;
			esac
			if [ "$stream" = no ] || [ "$rc" -eq 64 ]; then why="$why; $(wc -c <"$T/stdout") bytes on standard output"; fi
		fi
	fi
	if [ "$out" != - ] && [ -s "$T/stdout" ] && [ -z "$why" ]; then why="standard output written with -o"; fi
	if [ "$rc" -ne 0 ] && [ "$out" = old ] && [ "$(cat "$dir/out.csv" 2>/dev/null)" != "old content" ]; then
		why="$why; the old -o target was changed"
	fi
	if [ "$rc" -ne 0 ] && [ "$out" = new ] && [ -e "$dir/out.csv" ]; then why="$why; a failed run left out.csv"; fi
	left=$(cd "$dir" && ls -A | grep -vx 'out.csv')
	[ -n "$left" ] && why="$why; left behind: $(echo $left)"
	if [ -n "$why" ]; then
		bad=$((bad + 1))
		ok 1 "seed $SEED case $c: $why: (cd \$T && $cmd <$in) -> exit $rc: $(head -c 300 "$T/stderr" | tr '\n' '|')"
	fi
done <"$T/cases"
ok $([ "$c" -eq "$CASES" ] && echo 0 || echo 1) "seed $SEED: $c random runs ($bad failed the invariants)"
done_testing
