#!/bin/sh
# Rewrite tests/golden/expected/ from the current build (after a
# deliberate change of output): sh tests/golden/regen.sh BUILDDIR
B=${1:-build}
cd "$(dirname "$0")/../.." || exit 1
WHISKER_BIN="$(cd "$B/bin" && pwd)"; PATH="$WHISKER_BIN:$PATH"; export PATH WHISKER_BIN LC_ALL=C
rm -rf tests/golden/expected; mkdir -p tests/golden/expected
i=0
grep -v '^#' tests/golden/commands | while IFS= read -r cmd; do
	i=$((i + 1)); f=$(printf 'tests/golden/expected/%03d' "$i")
	{ printf '$ %s\n' "$cmd"; sh -c "$cmd" 2>"$f.err"; echo "[exit $?]"; echo "[stderr]"; cat "$f.err"; } >"$f"
	rm -f "$f.err"
done
