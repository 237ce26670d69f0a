#!/usr/bin/env bash
# Long run (not in CI): where each variant reaches 1e-12, 1e-8, 1e-4 in the (eps, mu) plane.
# Uses `punchkit sweep` (error estimate N against N/2) for both punches and both variants at
# N = ${N:-128}, kappa = 1.8, kl = 1000; writes OUT/accuracy_*.csv and OUT/accuracy_map.png.
# Rectangular: the larger of the P and e estimates (the issue's quantities; the pointwise Phi
# estimate at N/2 is dominated by the edge layer); parabolic: the estimate of a, gamma, e, g.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-accuracy-map}
n=${N:-128}
mkdir -p "$out"
eps=0.01,0.0316,0.1,0.316,1,3.16,10,31.6,100
mu=0.01,0.0316,0.1,0.316,1,3.16,10,31.6,100,316,1000,3162,10000,1e5,1e6
for punch in rectangular parabolic; do
  for variant in spectral paper; do
    outputs=error_estimate,error_estimate
    [ "$punch" = rectangular ] && outputs=error_P_per_g,error_e_over_a
    ./build/punchkit sweep --punch "$punch" --variant "$variant" --n "$n" --eps "$eps" --mu "$mu" --kl 1000 \
      --outputs "$outputs" --format csv | grep -v '^#' > "$out/accuracy_${punch}_${variant}.csv"
  done
done
cat > "$out/accuracy_map.gp" <<GP
set datafile separator ','
set terminal pngcairo size 1300,1000 enhanced
set output '$out/accuracy_map.png'
set multiplot layout 2,2 title 'log10(error estimate), N = $n, kappa = 1.8, kl = 1000 (contours at -12, -8, -4)'
set logscale xy
set format x '10^{%T}'
set format y '10^{%T}'
set xlabel 'mu'
set ylabel 'eps'
set cbrange [-16:0]
set palette defined (-16 'dark-green', -12 'green', -8 'yellow', -4 'orange', 0 'red')
set view map
set pm3d map interpolate 0,0
do for [f in 'rectangular_spectral rectangular_paper parabolic_spectral parabolic_paper'] {
  set title f noenhanced
  splot '$out/accuracy_'.f.'.csv' every ::1 using 3:2:((\$5 > \$6 ? \$5 : \$6) > 0 ? log10(\$5 > \$6 ? \$5 : \$6) : -16) with points pt 5 ps 3.5 palette notitle
}
unset multiplot
GP
gnuplot "$out/accuracy_map.gp"
echo "wrote $out/accuracy_map.png and the CSV files"
