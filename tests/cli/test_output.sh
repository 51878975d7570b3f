#!/bin/sh
# Output files and faults (whisker-design(1), FILES): -o writes through
# symbolic links, to FIFOs and devices in place, keeps a replaced file's
# mode and owner, takes the longest legal name; a fatal signal leaves no
# temporary file and the program dies by that signal; a full disk, a
# closed pipe, an unreadable input and a read-only target give their
# sysexits code and one message line; --format json is always valid JSON.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
F="$WHISKER_BIN/whisker-fit"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

skip() { N=$((N + 1)); echo "ok $N # skip $1"; }
# hidden: the hidden entries (temporary files) of a directory, one a line
hidden() { ls -A "${1:-.}" | grep '^\.' ; }
# a large sweep (9 million rows, gigabytes): only ever run to be killed
BIG="--preset EF10 --sweep length=0.1:0.3:3000 --sweep modulus=log:10kPa:100kPa:3000"

"$D" --preset EF10 >ref.csv 2>/dev/null

# --- -o through symbolic links ---------------------------------------------
echo OLD >real.csv
ln -s real.csv link.csv
"$D" --preset EF10 -o link.csv 2>/dev/null
ok $? "-o through a symlink: exit 0"
[ -L link.csv ] && [ "$(readlink link.csv)" = real.csv ]; ok $? "the symlink is kept"
cmp -s real.csv ref.csv; ok $? "the symlink's target holds the output"
is_eq "$(hidden)" "" "no temporary file left beside the link or the target"

mkdir -p sub/deep
echo OLD >sub/deep/t.csv
ln -s deep/t.csv sub/l2
ln -s sub/l2 chain.csv
"$D" --preset EF10 -o chain.csv 2>/dev/null
cmp -s sub/deep/t.csv ref.csv && [ -L chain.csv ] && [ -L sub/l2 ]
ok $? "-o through a chain of relative links into a subdirectory: the end is written, both links kept"
is_eq "$(hidden sub/deep)$(hidden sub)$(hidden)" "" "no temporary file left along the chain"

ln -s new-target.csv dangling.csv
"$D" --preset EF10 -o dangling.csv 2>/dev/null
cmp -s new-target.csv ref.csv && [ -L dangling.csv ]
ok $? "-o through a dangling symlink creates its target and keeps the link"

# --- to a FIFO, a device, standard output under another name ---------------
mkfifo fifo
cat fifo >fifo.out &
reader=$!
"$D" --preset EF10 -o fifo 2>/dev/null
rc=$?
wait $reader
[ "$rc" -eq 0 ] && [ -p fifo ] && cmp -s fifo.out ref.csv
ok $? "-o to a FIFO: written in place, still a FIFO"
is_eq "$(hidden)" "" "no temporary file beside the FIFO"

"$D" --preset EF10 -o /dev/null 2>/dev/null && [ -c /dev/null ]
ok $? "-o /dev/null: written in place, still a character device"

# a link to /proc/self/fd/1 made here (never the system's /dev/stdout)
ln -s /proc/self/fd/1 so
"$D" --preset EF10 -o so >so.out 2>/dev/null
rc=$?
[ "$rc" -eq 0 ] && [ -L so ] && cmp -s so.out ref.csv
ok $? "-o to a link to /proc/self/fd/1, standard output a file: the output goes there, the link stays"
echo first >app.out
"$D" --preset EF10 -o so >>app.out 2>/dev/null
{ echo first; cat ref.csv; } | cmp -s - app.out
ok $? "the same with >>: appended, not replaced"
"$D" --preset EF10 -o so 2>/dev/null | cat >pipe.out
cmp -s pipe.out ref.csv && [ -L so ]
ok $? "the same with standard output a pipe"
ln -s /proc/self/fd/2 se
echo first >se.out
"$D" --preset EF10 -o se 2>>se.out
[ "$(head -1 se.out)" = first ] && grep -v ': warning: ' se.out | tail -n +2 | cmp -s - ref.csv
ok $? "-o to a link to /proc/self/fd/2: appended to standard error's file, not replaced"
[ -L se ]; ok $? "the /proc/self/fd/2 link stays"
echo OLD >fd3.out
"$D" --preset EF10 -o /proc/self/fd/3 3>fd3.out 2>/dev/null
cmp -s fd3.out ref.csv; ok $? "-o /proc/self/fd/3: written in place through the descriptor's file"
is_eq "$(hidden)" "" "no temporary file beside the /proc/self/fd links"

# --- a replaced file keeps its mode and owner --------------------------------
echo OLD >m600.csv
chmod 600 m600.csv
"$D" --preset EF10 -o m600.csv 2>/dev/null
is_eq "$(stat -c %a m600.csv)" 600 "-o onto a 0600 file: still 0600"
chmod 640 m600.csv
"$D" --preset EF10 -o m600.csv 2>/dev/null
is_eq "$(stat -c %a m600.csv)" 640 "-o onto a 0640 file: still 0640"
(umask 077 && "$D" --preset EF10 -o new077.csv 2>/dev/null)
is_eq "$(stat -c %a new077.csv)" 600 "a new file follows the umask (077: 0600)"
if [ "$(id -u)" -eq 0 ]; then
	echo OLD >owned.csv
	chown 65534:65534 owned.csv
	"$D" --preset EF10 -o owned.csv 2>/dev/null
	is_eq "$(stat -c %u:%g owned.csv)" 65534:65534 "as root, -o onto another user's file keeps its owner and group"
else
	skip "owner kept: needs root"
fi

# --- long names ----------------------------------------------------------------
long=$(printf '%0246d' 0 | tr 0 a).csv
"$D" --preset EF10 -o "$long" 2>err
rc=$?
[ "$rc" -eq 0 ] && cmp -s "$long" ref.csv; ok $? "-o with a 250-character name (exit $rc: $(grep -v ': warning: ' err | head -1))"
rm -f "$long"
wide=$(i=0; while [ $i -lt 123 ]; do printf '\303\251'; i=$((i + 1)); done).csv
"$D" --preset EF10 -o "$wide" 2>err
rc=$?
[ "$rc" -eq 0 ] && cmp -s "$wide" ref.csv; ok $? "-o with a 250-byte name of two-byte characters (exit $rc)"
rm -f "$wide"
is_eq "$(hidden)" "" "no temporary file left by the long names"

# --- unprivileged: a read-only target, a read-only directory, an unreadable input
as_nobody() { setpriv --reuid=65534 --regid=65534 --clear-groups "$@"; }
chmod 755 "$T"
mkdir nob && chown 65534:65534 nob
if [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null && as_nobody "$D" --version >/dev/null 2>&1; then
	echo KEEP >nob/ro.csv
	chown 65534:65534 nob/ro.csv
	chmod 444 nob/ro.csv
	expect_fail 73 "cannot create nob/ro.csv: Permission denied" "-o onto a read-only file: exit 73" -- \
		as_nobody "$D" --preset EF10 -o nob/ro.csv
	is_eq "$(cat nob/ro.csv)$(hidden nob)" KEEP "the read-only file is untouched, nothing left"
	mkdir nob/rodir && chown 65534:65534 nob/rodir && chmod 555 nob/rodir
	expect_fail 73 "cannot create nob/rodir/x.csv: Permission denied" "-o into a read-only directory: exit 73" -- \
		as_nobody "$D" --preset EF10 -o nob/rodir/x.csv
	is_eq "$(ls -A nob/rodir)" "" "nothing left in the read-only directory"
	printf 'preset\nEF10\n' >nob/secret.csv
	chmod 000 nob/secret.csv
	expect_fail 66 "cannot open nob/secret.csv: Permission denied" "whisker-design: an unreadable input: exit 66" -- \
		as_nobody "$D" nob/secret.csv
	cp "$DATA/scale-ef10.csv" nob/scale.csv
	chmod 000 nob/scale.csv
	expect_fail 66 "nob/scale.csv: Permission denied" "whisker-fit: an unreadable input: exit 66" -- \
		as_nobody "$F" scale nob/scale.csv
else
	for t in "read-only file" "read-only file untouched" "read-only directory" "read-only directory empty" \
		"unreadable input (design)" "unreadable input (fit)"; do
		skip "$t: needs root and setpriv to run as nobody"
	done
fi

# --- fatal signals mid-run: no temporary file, death by the same signal ----------
# A background job of a non-interactive shell ignores SIGINT, and an ignored
# signal stays ignored (as it should); env --default-signal restores it.
if env --default-signal=INT true 2>/dev/null; then
	for run in INT:1 TERM:1 HUP:1 TERM:4; do
		sig=${run%:*}
		jobs=${run#*:}
		dir=sig$sig$jobs
		mkdir "$dir"
		env --default-signal=INT,HUP "$D" $BIG --jobs "$jobs" -o "$dir/big.csv" 2>/dev/null &
		pid=$!
		# wait (at most 5 s) for the temporary file, then 0.3 s more
		i=0
		while [ -z "$(hidden "$dir")" ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
		had=$(hidden "$dir")
		sleep 0.3
		kill -"$sig" $pid
		( sleep 5; kill -9 $pid 2>/dev/null ) &
		guard=$!
		wait $pid 2>/dev/null
		rc=$?
		kill $guard 2>/dev/null
		case $sig in INT) want=130 ;; TERM) want=143 ;; HUP) want=129 ;; esac
		[ -n "$had" ] && [ "$rc" -eq "$want" ] && [ -z "$(ls -A "$dir")" ]
		ok $? "SIG$sig mid-run with -o and --jobs $jobs: exit $rc (want $want), temporary ${had:-none} seen before, nothing left"
		rm -rf "$dir"
	done
else
	skip "SIGINT, SIGTERM, SIGHUP mid-run: env --default-signal is missing"
fi

# the --plot temporary: a stand-in gnuplot that never finishes
mkdir fakebin plotdir
printf '#!/bin/sh\necho $$ >"%s/gp.pid"\nexec sleep 30\n' "$T" >fakebin/gnuplot
chmod 755 fakebin/gnuplot
PATH="$T/fakebin:$PATH" "$F" scale --plot plotdir/p.svg -o /dev/null "$DATA/scale-ef10.csv" 2>/dev/null &
pid=$!
i=0
while [ ! -s gp.pid ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
had=$(hidden plotdir)
kill -TERM $pid
wait $pid 2>/dev/null
rc=$?
[ -s gp.pid ] && kill "$(cat gp.pid)" 2>/dev/null
[ -n "$had" ] && [ "$rc" -eq 143 ] && [ -z "$(ls -A plotdir)" ]
ok $? "SIGTERM while gnuplot draws: exit $rc (want 143), plot temporary ${had:-none} seen before, nothing left"

# --- /dev/full: every program's output, --help and --version ---------------------
full() { # full DESCRIPTION -- command...
	desc=$1; shift 2
	"$@" >/dev/full 2>err; rc=$?
	lines=$(grep -vc ': warning: ' err)
	[ "$rc" -eq 74 ] && [ "$lines" -eq 1 ] && grep -q 'No space left on device' err
	ok $? "$desc into /dev/full: exit $rc (want 74), $lines message line(s): $(grep -v ': warning: ' err | head -1)"
}
full "whisker-design" -- "$D" --preset EF10
full "whisker-design --help" -- "$D" --help
full "whisker-design --version" -- "$D" --version
full "whisker-design batch" -- "$D" ref.csv
full "whisker-fit scale" -- "$F" scale "$DATA/scale-ef10.csv"
full "whisker-fit impulse" -- "$F" impulse "$DATA/impulse-ef10.csv"
full "whisker-fit --help" -- "$F" --help
full "whisker-fit --version" -- "$F" --version
expect_fail 74 "write error on /dev/full: No space left on device" "-o /dev/full: exit 74" -- \
	"$D" --preset EF10 -o /dev/full
"$D" --help >h.txt 2>/dev/null && [ -s h.txt ]; ok $? "--help to a file still exits 0"

# --- a closed pipe, a closed standard output ------------------------------------
rc=$( { { "$D" $BIG 2>perr; echo $? >&3; } | head -c1 >/dev/null; } 3>&1 )
[ "$rc" -eq 141 ] && [ "$(grep -vc ': warning: ' perr)" -eq 0 ]
ok $? "a closed pipe (| head -c1): killed by SIGPIPE (exit $rc, want 141), no message"
rc=$( { { env --ignore-signal=PIPE "$D" $BIG 2>perr; echo $? >&3; } | head -c1 >/dev/null; } 3>&1 )
[ "$rc" -eq 74 ] && [ "$(grep -vc ': warning: ' perr)" -eq 1 ] && grep -q 'write error on standard output: Broken pipe' perr
ok $? "a closed pipe with SIGPIPE ignored: exit $rc (want 74), one message: $(grep -v ': warning: ' perr | head -1)"
"$D" --preset EF10 >&- 2>err
rc=$?
[ "$rc" -eq 74 ] && [ "$(grep -vc ': warning: ' err)" -eq 1 ]; ok $? "a closed standard output: exit $rc (want 74)"

# --- two runs writing the same -o at once ----------------------------------------
"$D" --preset EF10 --sweep length=0.1:0.3:20000 >refA.csv 2>/dev/null
"$D" --preset EF10 --sweep length=0.1:0.31:20000 >refB.csv 2>/dev/null
"$D" --preset EF10 --sweep length=0.1:0.3:20000 -o same.csv 2>/dev/null &
a=$!
"$D" --preset EF10 --sweep length=0.1:0.31:20000 -o same.csv 2>/dev/null &
b=$!
wait $a; ra=$?
wait $b; rb=$?
[ "$ra" -eq 0 ] && [ "$rb" -eq 0 ] && { cmp -s same.csv refA.csv || cmp -s same.csv refB.csv; }
ok $? "two runs writing the same -o at once: both exit 0 ($ra, $rb), the file is one complete output"
is_eq "$(hidden)" "" "no temporary file left by the two runs"

# --- --format json is valid JSON whatever the input bytes ------------------------
json_ok() { python3 -c 'import json,sys; [json.loads(l.decode("utf-8")) for l in sys.stdin.buffer]'; }
printf 'preset,length,n\377ote\nEF10,0.1,"a\377\001b\303\n\355\240\200"\n' >bad8.csv
"$D" --format json bad8.csv 2>/dev/null >bad8.json
json_ok <bad8.json; ok $? "a batch cell and a column name with invalid UTF-8 and controls: valid JSON"
python3 -c 'import json,sys; r = json.loads(open("bad8.json", "rb").read().decode("utf-8")); sys.exit(r["n\ufffdote"] != "a\ufffd\x01b\ufffd\n\ufffd\ufffd\ufffd")'
ok $? "invalid bytes become U+FFFD (one per maximal subpart), controls are escaped"
cp "$DATA/scale-ef10.csv" "$(printf 'sc\377ale.csv')"
"$F" scale --format json "$(printf 'sc\377ale.csv')" 2>/dev/null | json_ok
ok $? "whisker-fit: a file name with invalid UTF-8 in the JSON output: valid JSON"

# --- messages --------------------------------------------------------------------
printf 'preset,length\nEF10,1e400\n' >huge.csv
expect_fail 65 'huge.csv:2: column "length": number out of range: "1e400"' "1e400 in a CSV cell: out of range, as for options" -- \
	"$D" huge.csv
grep -v '^#' "$DATA/scale-ef10.csv" | head -2 >one.csv
expect_fail 65 "scale log has 1 row;" "a one-row scale log: \"1 row\"" -- "$F" scale one.csv
grep -v '^#' "$DATA/impulse-ef10.csv" | head -2 >one-i.csv
expect_fail 65 "ring-down has 1 sample;" "a one-sample ring-down: \"1 sample\"" -- "$F" impulse one-i.csv

done_testing
