#!/bin/sh
# Option, subcommand, --columns and --sweep suggestions in all four
# programs: a typo (an edit or a transposition, small against the name's
# length) names the option meant; anything farther gets no suggestion, only
# "unknown option X (try 'PROG --help')".
. "$WHISKER_TOP/tests/cli/lib.sh"
B=$WHISKER_BIN
cd "$T" || exit 1

# suggest PROG [SUBCMD] TYPED WANT: exit 64, "did you mean --WANT?"
suggest() {
	p=$1; shift
	if [ $# -eq 3 ]; then sub=$1; shift; else sub=; fi
	# shellcheck disable=SC2086
	expect_fail 64 "unknown option $1; did you mean --$2? (try '$p --help')" "$p $sub$1 suggests --$2" -- "$B/$p" $sub "$1" 1
}
# none PROG [SUBCMD] TYPED: exit 64, no suggestion
none() {
	p=$1; shift
	if [ $# -eq 2 ]; then sub=$1; shift; else sub=; fi
	# shellcheck disable=SC2086
	expect_fail 64 "unknown option $1 (try '$p --help')" "$p $sub$1: nothing near, no suggestion" -- "$B/$p" $sub "$1" 1
	! grep -q 'did you mean' "$T/err"; ok $? "$p $sub$1: no 'did you mean'"
}
suggest whisker-design --lenght length        # transposition
suggest whisker-design --lenth length         # one deletion
suggest whisker-design --frequncy frequency
suggest whisker-design --u-modlus u-modulus
suggest whisker-design --mx mc                # 2 letters: 1 edit
none whisker-design --zz                      # 2 letters, 2 edits: not --mc
none whisker-design --zzzzzz
none whisker-design --qqq
suggest whisker-sim --duraton duration
suggest whisker-sim --stepp step
none whisker-sim --zz
none whisker-sim --wxyz
suggest whisker-fit scale --armm arm
none whisker-fit scale --zz
none whisker-fit scale --abcdefghij
suggest whisker-calib bench --presset preset
none whisker-calib bench --zz
# subcommands
expect_fail 64 'unknown subcommand "scal"; did you mean scale?' "whisker-fit scal suggests scale" -- "$B/whisker-fit" scal x.csv
expect_fail 64 'unknown subcommand "zz": expected scale, impulse, module or n' "whisker-fit zz: no suggestion" -- "$B/whisker-fit" zz x.csv
expect_fail 64 'unknown subcommand "aply"; did you mean apply?' "whisker-calib aply suggests apply" -- "$B/whisker-calib" aply x.csv
expect_fail 64 'unknown subcommand "xy"' "whisker-calib xy" -- "$B/whisker-calib" xy x.csv
! grep -q 'did you mean' "$T/err"; ok $? "whisker-calib xy: no suggestion"
# --columns and --sweep use the same rule
expect_fail 64 '--columns: no output column "zz" (try' "--columns zz: no suggestion" -- "$B/whisker-design" --preset EF10 --columns zz
expect_fail 64 'did you mean "fn"' "--columns fm suggests fn" -- "$B/whisker-design" --preset EF10 --columns fm
expect_fail 64 'did you mean --sweep length=' "--sweep lenght= suggests length" -- "$B/whisker-design" --preset EF10 --sweep lenght=0.1:0.2:2
done_testing
