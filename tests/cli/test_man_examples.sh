#!/bin/sh
# Every command in the EXAMPLES section of every man page runs as written
# (from the top of the source tree, or a scratch copy of its data/ and
# examples/ for the shell commands; the programs on PATH) and exits 0.
. "$WHISKER_TOP/tests/cli/lib.sh"
cd "$WHISKER_TOP" || exit 1
PATH="$WHISKER_BIN:$PATH"
export PATH
# a C example links the library of this build: sanitized in build-san
case $WHISKER_BIN in */build-san/*) SAN="-fsanitize=address,undefined" ;; *) SAN= ;; esac
for page in man/*.[137]; do
	# the .Bd -literal blocks after .Sh EXAMPLES; "\e" is a backslash
	awk '/^\.Sh /{ex = ($2 == "EXAMPLES")} ex && /^\.Bd -literal/{inb = 1; cmd = ""; next}
		ex && inb && /^\.Ed/{inb = 0; print cmd; print "\001"; next}
		ex && inb {gsub(/\\e/, "\\"); gsub(/\\&/, ""); cmd = cmd $0 "\n"}' "$page" >"$T/ex"
	[ -s "$T/ex" ] || { ok 1 "$page has EXAMPLES"; continue; }
	i=0
	while :; do
		i=$((i + 1))
		awk -v n="$i" 'BEGIN{RS="\001\n"} NR == n {printf "%s", $0; found = 1} END{exit !found}' "$T/ex" >"$T/cmd" || break
		# C programs in a page (libwhisker(3)) are compiled and run, not sourced
		# (against this build's libwhisker.a; tests/cli/test_libwhisker.sh
		# builds them against the installed library through pkg-config)
		if grep -q '#include' "$T/cmd"; then
			cp "$T/cmd" "$T/ex.c"
			cc $SAN -I"$WHISKER_TOP/include" "$T/ex.c" -o "$T/ex.out" "$WHISKER_BIN/../libwhisker.a" -lcsv -ludunits2 -lnlopt -lfftw3 \
				-lsundials_cvode -lsundials_nvecserial -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm -lpthread 2>"$T/err" && "$T/ex.out" >"$T/out" 2>>"$T/err"
			ok $? "$page example $i (C program) compiles and runs"
			continue
		fi
		grep -q '^cc \|pkg-config' "$T/cmd" && continue  # build commands: run by test_libwhisker.sh
		# in a scratch directory that looks like the top of the tree (data/,
		# examples/), so that files an example writes stay out of the tree
		rm -rf "$T/top" && mkdir "$T/top" && ln -s "$WHISKER_TOP/data" "$WHISKER_TOP/examples" "$T/top/"
		(cd "$T/top" && sh -e "$T/cmd") >"$T/out" 2>"$T/err"; rc=$?
		[ $rc -eq 0 ] && [ -s "$T/out" ]
		ok $? "$page example $i: $(head -1 "$T/cmd" | cut -c1-70) (exit $rc)"
	done
done
done_testing
