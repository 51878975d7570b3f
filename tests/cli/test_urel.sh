#!/bin/sh
# Relative uncertainties: --u-NAME P% is P % of NAME's value wherever it
# came from (option, preset, batch row, sweep), so it gives the u_ columns
# of the absolute uncertainty P/100 x value, for every parameter; the
# whisker-fit --u-stiffness and --u-inertia take P% too.
. "$WHISKER_TOP/tests/cli/lib.sh"
D="$WHISKER_BIN/whisker-design"
F="$WHISKER_BIN/whisker-fit"
DATA="$WHISKER_TOP/data"
cd "$T" || exit 1

# ucols FILE: the u_ cells of the first data row, one per line
ucols() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /^u_/) k[i] = 1; next }
	NR == 2 { for (i = 1; i <= NF; i++) if (i in k) print $i }' "$1"; }
# same_u A B DESC: every u_ cell of A equals B's within 1e-12 relative
same_u() {
	ucols "$1" >a.u; ucols "$2" >b.u
	[ -s a.u ] && paste -d' ' a.u b.u | awk '{ if ($1 == "" && $2 == "") next; d = $1 - $2; if (d < 0) d = -d
		m = ($1 < 0 ? -$1 : $1); if (d > 1e-12 * m + 1e-300) bad = 1 } END { exit bad }'
	ok $? "$3"
}

# every parameter, set by its option to a plausible value of EF10
for pv in length:0.17 follicle-length:0.018 membrane-diameter:0.012 membrane-thickness:0.005 \
	whisker-diameter:0.0027 tip-diameter:0.001 wetted-length:0.15 whisker-density:1200 whisker-modulus:2.4e9 \
	fluid-density:1000 kinematic-viscosity:1e-6 added-mass:1 drag-coefficient:1.2 strouhal:0.2 \
	modulus:20000 viscosity:6 boundary-constant:900 k1:3.6 b1:0.0011 sensor-stiffness:0.1 sensor-damping:0.01 \
	calibration:2 max-angle:0.27 resolution:3e-6 saturation-voltage:5 inertia:2e-5 inertia-extra:1e-6 \
	shaft-coefficient:3 speed:0.3 speed-min:0.05 speed-max:2 frequency:20 force-amplitude:1 settling-fraction:0.02; do
	n=${pv%%:*} x=${pv#*:}
	ua=$(awk -v x="$x" 'BEGIN { printf "%.17g", 0.1 * x }')
	base="--preset EF10 --$n $x"
	case $n in
	speed|speed-min|speed-max) base="$base --speed 0.3 --speed-min 0.05 --speed-max 2" ;;
	frequency|force-amplitude) base="$base --frequency 20" ;;
	resolution) base="$base --resolution 3e-6" ;;
	esac
	# shellcheck disable=SC2086
	"$D" $base --u-$n 10% >rel.csv 2>rel.err; rc=$?
	# shellcheck disable=SC2086
	"$D" $base --u-$n "$ua" >abs.csv 2>/dev/null
	ok $rc "--u-$n 10% runs ($(grep -v ': warning: ' rel.err | head -1))"
	same_u rel.csv abs.csv "--u-$n 10% = --u-$n $ua (10 % of --$n $x)"
done

# values a preset fills (EF10: E1 20 kPa, L 0.17 m, D 12 mm, h 5 mm, l 18 mm)
for pv in modulus:2kPa length:17mm membrane-diameter:1.2mm membrane-thickness:0.5mm follicle-length:1.8mm; do
	n=${pv%%:*} ua=${pv#*:}
	"$D" --preset EF10 --u-$n 10% >rel.csv 2>/dev/null
	"$D" --preset EF10 --u-$n "$ua" >abs.csv 2>/dev/null
	same_u rel.csv abs.csv "--preset EF10 --u-$n 10% = $ua (the preset's value)"
done
# the design of each batch row: k1 proportional to E1 (eq 5), u_k1 = 10 % k1
printf 'modulus[kPa]\n30\n40\n' >rows.csv
"$D" --preset EF10 --u-modulus 10% rows.csv >rows.out 2>/dev/null; ok $? "batch rows with --u-modulus 10%"
for r in 1 2; do
	is_rel "$(csv_get rows.out u_k1 $r)" "$(awk -v k="$(csv_get rows.out k1 $r)" 'BEGIN { printf "%.17g", 0.1 * k }')" 1e-9 \
		"row $r: u_k1 = 10 % of its k1 (its own modulus)"
done
# a row's u_modulus cell wins for that row
printf 'modulus[kPa],u_modulus\n30,1\n' >rowu.csv
"$D" --preset EF10 --u-modulus 10% rowu.csv >rowu.out 2>/dev/null
is_rel "$(csv_get rowu.out u_k1)" "$(awk -v k="$(csv_get rowu.out k1)" 'BEGIN { printf "%.17g", k / 30 }')" 1e-9 \
	"a u_modulus cell of 1 kPa replaces the 10 %"
# a u_ cell may itself be relative: "10%" of the row's value, wherever it
# came from (the row's modulus, or the preset's for a row without one)
printf 'name,modulus[kPa],u_modulus\na,30,10%%\nb,40, 5%% \n' >rowr.csv
printf 'name,modulus[kPa],u_modulus\na,30,3\nb,40,2\n' >rowa.csv
"$D" --preset EF10 rowr.csv >rowr.out 2>/dev/null; ok $? "u_modulus cells 10% and 5%"
"$D" --preset EF10 rowa.csv >rowa.out 2>/dev/null
for r in 1 2; do
	is_rel "$(csv_get rowr.out u_k1 $r)" "$(csv_get rowa.out u_k1 $r)" 1e-12 "row $r: a relative u_modulus cell = the same absolute cell"
done
printf 'name,length[mm],u_modulus\na,150,10%%\n' >rowp.csv
"$D" --preset EF10 rowp.csv >rowp.out 2>/dev/null
"$D" --preset EF10 --length 150mm --u-modulus 10% >optp.out 2>/dev/null
is_rel "$(csv_get rowp.out u_fn)" "$(csv_get optp.out u_fn)" 1e-12 "a u_modulus cell of 10% in a row without modulus: of the preset's"
printf 'name,modulus[kPa],u_modulus\na,30,-5%%\n' >rown.csv
expect_fail 65 "an uncertainty must not be negative" "u_modulus cell -5%" -- "$D" --preset EF10 rown.csv
printf 'name,modulus[kPa],u_modulus\na,30,abc%%\n' >rowb.csv
expect_fail 65 "not a relative uncertainty" "u_modulus cell abc%" -- "$D" --preset EF10 rowb.csv
# each sweep point
"$D" --preset EF10 --u-modulus 10% --sweep modulus=10e3:30e3:3 >sw.out 2>/dev/null; ok $? "a sweep with --u-modulus 10%"
is_rel "$(csv_get sw.out u_k1 3)" "$(awk -v k="$(csv_get sw.out k1 3)" 'BEGIN { printf "%.17g", 0.1 * k }')" 1e-9 \
	"sweep point 3: u_k1 = 10 % of its k1"
# bad relative values
expect_fail 64 "--u-modulus: an uncertainty must not be negative" "--u-modulus -5%" -- "$D" --preset EF10 --u-modulus -5%
expect_fail 64 "--u-resolution: is relative but resolution has no value" "a relative uncertainty of a parameter without a value" -- \
	"$D" --preset EF10 --u-resolution 5%
expect_fail 64 'unknown unit "%%"' "10%% is no unit" -- "$D" --preset EF10 --u-modulus 10%%
expect_fail 64 "--u-modulus: " "a percent sign alone" -- "$D" --preset EF10 --u-modulus %

# --- whisker-fit --u-inertia and --u-stiffness ---------------------------------
"$F" impulse --preset EF10 --medium water --columns J,u_B data/impulse-ef10.csv >/dev/null 2>&1
(cd "$WHISKER_TOP" && "$F" impulse --preset EF10 --medium water --columns J,B,u_B data/impulse-ef10.csv) >j0.csv 2>/dev/null
uj=$(awk -v j="$(csv_get j0.csv J)" 'BEGIN { printf "%.17g", 0.1 * j }')
(cd "$WHISKER_TOP" && "$F" impulse --preset EF10 --medium water --u-inertia 10% --columns u_B data/impulse-ef10.csv) >jr.csv 2>/dev/null
(cd "$WHISKER_TOP" && "$F" impulse --preset EF10 --medium water --u-inertia "$uj" --columns u_B data/impulse-ef10.csv) >ja.csv 2>/dev/null
is_rel "$(csv_get jr.csv u_B)" "$(csv_get ja.csv u_B)" 1e-12 "whisker-fit --u-inertia 10% = 10 % of the geometry's J"
(cd "$WHISKER_TOP" && "$F" impulse --stiffness 3.6 --u-stiffness 5% --columns u_J_eff data/impulse-ef10.csv) >kr.csv 2>/dev/null
(cd "$WHISKER_TOP" && "$F" impulse --stiffness 3.6 --u-stiffness 0.18 --columns u_J_eff data/impulse-ef10.csv) >ka.csv 2>/dev/null
is_rel "$(csv_get kr.csv u_J_eff)" "$(csv_get ka.csv u_J_eff)" 1e-12 "whisker-fit --u-stiffness 5% = 0.18 N m/rad of --stiffness 3.6"
expect_fail 64 "a relative uncertainty needs --stiffness" "--u-stiffness 5% without --stiffness" -- \
	"$F" impulse --u-stiffness 5% "$DATA/impulse-ef10.csv"
expect_fail 64 "uncertainty of --stiffness, which is not given" "--u-stiffness 0.01 without --stiffness (was ignored, exit 0)" -- \
	"$F" impulse --u-stiffness 0.01 "$DATA/impulse-ef10.csv"
done_testing
