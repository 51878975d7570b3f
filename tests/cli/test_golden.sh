#!/bin/sh
# The outputs of the README, man-page and demo commands (standard output,
# standard error, exit status) stay byte-identical to tests/golden/expected
# unless a change is deliberate (then: sh tests/golden/regen.sh BUILDDIR).
. "$WHISKER_TOP/tests/cli/lib.sh"
cd "$WHISKER_TOP" || exit 1
PATH="$WHISKER_BIN:$PATH"; export PATH
i=0
grep -v '^#' tests/golden/commands | {
while IFS= read -r cmd; do
	i=$((i + 1)); f=$(printf 'tests/golden/expected/%03d' "$i")
	( cd "$T" && ln -sf "$WHISKER_TOP"/data "$WHISKER_TOP"/examples "$WHISKER_TOP"/tests . 2>/dev/null; true )
	{ printf '$ %s\n' "$cmd"; sh -c "$cmd" 2>"$T/err"; echo "[exit $?]"; echo "[stderr]"; cat "$T/err"; } >"$T/got"
	if cmp -s "$T/got" "$f"; then ok 0 "golden $i: $(echo "$cmd" | cut -c1-60)"
	else ok 1 "golden $i: $cmd: $(diff "$f" "$T/got" | head -5 | tr '\n' '|')"; fi
done
done_testing
}
