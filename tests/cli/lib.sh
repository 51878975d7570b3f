# lib.sh - TAP helpers for the CLI tests (sourced by tests/cli/test_*.sh).
# Each test runs the built programs ($WHISKER_BIN) with LC_ALL=C in a
# temporary directory; numbers are compared with a stated tolerance.
export LC_ALL=C
: "${WHISKER_BIN:?run through tests/run.sh}"
: "${WHISKER_TOP:?run through tests/run.sh}"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

# WHISKER_VALGRIND=1: every toolkit program runs under valgrind (memcheck,
# full leak check); an error or a definite or indirect leak exits 99, which
# no test accepts, and prints valgrind's report on standard error.
# WHISKER_BIN then points at wrappers (the libraries and whisker-gen, the
# independent generator, are linked as they are).
# The wrappers live outside $T (tests list $T's hidden files) and name
# valgrind by its full path (tests run programs with a reduced PATH).
if [ "${WHISKER_VALGRIND:-0}" = 1 ]; then
	VG=$(mktemp -d)
	trap 'rm -rf "$T" "$VG"' EXIT
	vg=$(command -v valgrind) || { echo "Bail out! WHISKER_VALGRIND=1 needs valgrind"; exit 1; }
	mkdir -p "$VG/bin"
	for f in "$WHISKER_BIN"/../libwhisker.*; do [ -e "$f" ] && ln -s "$f" "$VG/"; done
	for p in "$WHISKER_BIN"/*; do
		case ${p##*/} in
		whisker-gen) ln -s "$p" "$VG/bin/" ;;
		*) printf '#!/bin/sh\nexec "%s" -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect "%s" "$@"\n' \
			"$vg" "$p" >"$VG/bin/${p##*/}"
		   chmod 755 "$VG/bin/${p##*/}" ;;
		esac
	done
	WHISKER_BIN="$VG/bin"
fi
N=0
FAILED=0

ok() { # ok COND-STATUS DESCRIPTION
	N=$((N + 1))
	if [ "$1" -eq 0 ]; then echo "ok $N - $2"; else echo "not ok $N - $2"; FAILED=$((FAILED + 1)); fi
}

# is_rel GOT WANT RTOL DESCRIPTION
is_rel() {
	if awk -v g="$1" -v w="$2" -v r="$3" 'BEGIN { if (g == "" || w == "") exit 1; d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w; exit !(d <= r * a) }'; then
		ok 0 "$4 = $1 (want $2, rtol $3)"
	else
		ok 1 "$4 = $1 (want $2, rtol $3)"
	fi
}

# is_eq GOT WANT DESCRIPTION (exact text)
is_eq() {
	if [ "$1" = "$2" ]; then ok 0 "$3"; else ok 1 "$3: got '$1', want '$2'"; fi
}

# within_u GOT U WANT K: |GOT - WANT| <= K U (status; empty cells fail)
within_u() {
	awk -v g="$1" -v u="$2" -v w="$3" -v k="$4" 'BEGIN { if (g == "" || u == "" || w == "") exit 1; d = g - w; if (d < 0) d = -d; exit !(d <= k * u) }'
}

# gen_truth FILE KEY: a number from the "# truth:" lines of a whisker-gen log
# ("KEY = X", or "KEY = X s" ending a line)
gen_truth() {
	sed -n 's/^# truth: .*[ (]'"$2"' = \([-0-9.e+]*\).*/\1/p;s/^# truth: .*'"$2"' = \([-0-9.e+]*\) s$/\1/p' "$1" | head -1
}

# ok_fit_within CSV SIGMA FD K LABEL: two checks, the sigma and the fd of
# a whisker-fit impulse CSV each within K of their u of the truths
ok_fit_within() {
	_s=$(csv_get "$1" sigma); _us=$(csv_get "$1" u_sigma)
	_f=$(csv_get "$1" fd); _uf=$(csv_get "$1" u_fd)
	within_u "$_s" "$_us" "$2" "$4"
	ok $? "${5}sigma $_s +- $_us (truth $2)"
	within_u "$_f" "$_uf" "$3" "$4"
	ok $? "${5}fd $_f +- $_uf (truth $3)"
}

# csv_get FILE COLUMN [ROW]: the cell of a CSV with a header (row 1 = first data row)
csv_get() {
	awk -F, -v c="$2" -v r="${3:-1}" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next }
		NR == r + 1 { if (k) print $k; exit }' "$1"
}

# expect_fail CODE SUBSTRING DESCRIPTION -- command...: exit code, one-line
# message containing SUBSTRING (model-validity warning lines aside), empty
# standard output
expect_fail() {
	want=$1; sub=$2; desc=$3; shift 4
	"$@" >"$T/out" 2>"$T/err"; rc=$?
	lines=$(grep -vc ': warning: ' "$T/err")
	if [ "$rc" -eq "$want" ] && [ ! -s "$T/out" ] && [ "$lines" -eq 1 ] && grep -qF -- "$sub" "$T/err"; then
		ok 0 "$desc (exit $rc: $(grep -v ': warning: ' "$T/err" | head -1))"
	else
		ok 1 "$desc: exit $rc (want $want), stdout $(wc -c <"$T/out") bytes, stderr: $(head -c 300 "$T/err" | tr '\n' '|')"
	fi
}

done_testing() {
	echo "1..$N"
	[ "$FAILED" -eq 0 ]
}

# tsv_get FILE COLUMN [ROW]: the same for TSV (text cells may hold commas)
tsv_get() {
	awk -F'\t' -v c="$2" -v r="${3:-1}" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == c) k = i; next }
		NR == r + 1 { if (k) print $k; exit }' "$1"
}
