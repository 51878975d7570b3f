#!/bin/sh
# Every program's --help (generated from its option and column tables)
# and its man page list the same options, and every output column that
# --help lists is documented in the man page's OUTPUT section.
. "$WHISKER_TOP/tests/cli/lib.sh"
for page in "$WHISKER_TOP"/man/whisker-*.1; do
	prog=$(basename "$page" .1)
	[ -x "$WHISKER_BIN/$prog" ] || { ok 1 "$prog is built for $page"; continue; }
	"$WHISKER_BIN/$prog" --help >"$T/help"; ok $? "$prog --help exits 0"
	# options: --name in --help against .It Fl \-name in the page
	grep -o -- '--[a-zA-Z][a-zA-Z0-9-]*[a-zA-Z0-9]' "$T/help" | sort -u >"$T/h.opts"
	grep '^\.It Fl' "$page" | grep -o '\\-[a-zA-Z][a-zA-Z0-9-]*' | sed 's/^\\/-/' | sort -u >"$T/m.opts"
	missing=$(comm -23 "$T/h.opts" "$T/m.opts" | tr '\n' ' ')
	[ -z "$missing" ]; ok $? "$prog: the man page documents every --help option${missing:+ (missing: $missing)}"
	extra=$(comm -13 "$T/h.opts" "$T/m.opts" | tr '\n' ' ')
	[ -z "$extra" ]; ok $? "$prog: --help lists every option of the man page${extra:+ (not in --help: $extra)}"
	"$WHISKER_BIN/$prog" -h | cmp -s - "$T/help"; ok $? "$prog -h is --help"
	"$WHISKER_BIN/$prog" -V | grep -q "^$prog (whisker toolkit) [0-9]"; ok $? "$prog -V"
	# output columns: "  name  help" lines after an "Output columns" heading
	awk '/^Output columns/ { on = 1; next } on && /^  [A-Za-z]/ { print $1 } /^$/ { on = 0 }' "$T/help" |
		grep -v '\.\.\.$' | sort -u >"$T/h.cols"
	awk '/^\.Sh / { on = ($2 == "OUTPUT") } on' "$page" >"$T/m.out"
	[ -s "$T/h.cols" ]; ok $? "$prog --help lists output columns"
	missing=
	for col in $(cat "$T/h.cols"); do
		grep -qw -- "$col" "$T/m.out" || missing="$missing $col"
	done
	[ -z "$missing" ]; ok $? "$prog: OUTPUT documents every column of --help${missing:+ (missing:$missing)}"
done
done_testing
