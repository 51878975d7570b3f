#!/bin/sh
# The main job on the shipped data: design a sensor like the paper's EF10
# module.  usage: examples/demo.sh BINDIR
set -e
BIN=${1:-build/bin}
export LC_ALL=C
echo "== whisker-design --preset EF10 (the paper's EF10 module, Table I as printed)"
"$BIN/whisker-design" --preset EF10 --precision 4
echo
echo "== the same module in milli units (MODEL.md reading B), at 0.1 m/s"
"$BIN/whisker-design" --preset EF10-milli --speed 0.1 --precision 4
echo
echo "== a stiffer membrane and a longer whisker, with units"
"$BIN/whisker-design" --preset EF10 --modulus 3psi --length 6.7in --precision 4
echo
echo "== batch: examples/designs.csv"
"$BIN/whisker-design" --preset EF10 --precision 4 examples/designs.csv
echo
echo "== inverse design: the membrane modulus for a 100 Hz peak, and a ranking of real silicones"
"$BIN/whisker-design" --preset EF10 --target-fr 100Hz --precision 4 2>/dev/null
"$BIN/whisker-design" --preset EF10 --target-fr 100Hz --materials --top 4 --precision 4
echo
echo "== for each whisker length, the modulus that keeps a 50 Hz peak (Kelvin-Voigt damping)"
"$BIN/whisker-design" --preset EF10 --target-fr 50Hz --damping kelvin-voigt \
	--sweep length=12cm:22cm:6 --precision 4 2>/dev/null | cut -d, -f1-6,15-17
echo
echo "== whisker-fit: characterise the EF10 module from its shipped (synthetic) scale and impulse logs"
"$BIN/whisker-fit" scale --preset EF10 --precision 4 \
	--columns file,K,u_K,k1,u_k1,r2,hysteresis,linearity data/scale-ef10.csv 2>/dev/null
"$BIN/whisker-fit" impulse --preset EF10 --medium water --precision 4 \
	--columns file,t_release,sigma,u_sigma,fd,u_fd,zeta,u_zeta,ts,B,u_B data/impulse-ef10.csv 2>/dev/null
"$BIN/whisker-fit" module --preset EF10 --medium water --precision 4 \
	--columns K,u_K,k1,u_k1,J_eff,u_J_eff,B,u_B,J,J_ratio,u_J_ratio,fr \
	--scale data/scale-ef10.csv --impulse data/impulse-ef10.csv 2>/dev/null
