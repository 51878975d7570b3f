# Turn data/modules.csv into a C table (build/gen/presets.inc), so that the
# shipped CSV is the single source of the presets.  Fields hold no commas.
# The columns are taken by position, so the header (names and SI units) must
# be exactly the one below, and every row must have its nine fields with
# plain numbers where the table has numbers: anything else fails the build.
BEGIN {
	FS = ","
	want = "preset,reading,material,modulus[Pa],viscosity[Pa s],k1[N m/rad],b1[N m s/rad],kstar_paper,source"
	num = "^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$"
}
/^#/ || /^[ \t]*$/ { next }
{ sub(/\r$/, "") }
!hdr {
	hdr = 1
	if ($0 != want) {
		printf "%s:%d: header \"%s\" is not \"%s\"\n", FILENAME, FNR, $0, want > "/dev/stderr"
		bad = 1
		exit 1
	}
	next
}
{
	if (NF != 9) {
		printf "%s:%d: %d fields, want 9\n", FILENAME, FNR, NF > "/dev/stderr"
		bad = 1
		exit 1
	}
	for (i = 4; i <= 8; i++)
		if ($i !~ num) {
			printf "%s:%d: field %d \"%s\" is not a number\n", FILENAME, FNR, i, $i > "/dev/stderr"
			bad = 1
			exit 1
		}
	printf "\t{ \"%s\", \"%s\", \"%s\", %s, %s, %s, %s, %s, \"%s\" },\n", $1, $2, $3, $4, $5, $6, $7, $8, $9
	rows++
}
END {
	if (!bad && !rows) {
		print FILENAME ": no presets" > "/dev/stderr"
		exit 1
	}
}
