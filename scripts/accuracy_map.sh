#!/usr/bin/env bash
# Long run (not in CI; about 40 min on 2 cores): the true error of both punches and both variants at N = ${N:-128}
# in the (eps, mu) plane (kappa = 1.8, kl = 1000), next to the error estimate (the solvers' own: from 7N/8 for the spectral schemes). Reference per case:
# Chebyshev nodes at N = 2048 (an independent node set) or the automatic scheme at 4N or 2N, whichever reports the
# smaller error estimate (scripts/true_error.awk; the errors are the issue's quantities: flat max(|dP|/P, |de|), parabolic
# a, g relative, gamma, e relative to max(|v|, 1e-3 a)). 2N: on thin layers the long double paths end at N = 512
# (parabolic) and 1024 (flat), and the double references beyond carry more rounding than the solutions at N (round 25).
# Writes OUT/accuracy_PUNCH.csv (error_1, estimate_1: spectral; error_2, estimate_2: paper; reference 1 = Chebyshev
# 2048, 2 = automatic 4N, 3 = automatic 2N) and OUT/accuracy_map.png, where a
# hollow marker is a case above 1e-13 whose reference estimate is above a tenth of its error (reference-limited).
# PLOT_ONLY=1 redraws from the CSV files of an earlier run.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-accuracy-map}
n=${N:-128}
punchkit=${PUNCHKIT:-./build/punchkit}  # a copy keeps a long run safe from rebuilds
mkdir -p "$out"
eps=${EPS:-0.01,0.0316,0.1,0.316,1,3.16,10,31.6,100}
mu=${MU:-0.01,0.0316,0.1,0.316,1,3.16,10,31.6,100,316,1000,3162,10000,1e5,1e6}
source scripts/sweep_rows.sh
sweep() { sweep_rows "$out/sweep.log" "$@"; }  # warnings (unresolved cases: the estimate column) in the log
for punch in rectangular parabolic; do
  [ "${PLOT_ONLY:-0}" = 1 ] && break
  outputs=a,gamma,e,g,error_estimate
  [ "$punch" = rectangular ] && outputs=P_per_g,e_over_a,error_P_per_g,error_e_over_a
  grid=(--punch "$punch" --kappa 1.8 --eps "$eps" --mu "$mu" --kl 1000 --outputs "$outputs" --format csv)
  sweep "${grid[@]}" --n "$n" --variant spectral > "$out/n_${punch}_spectral.csv"
  sweep "${grid[@]}" --n "$n" --variant paper > "$out/n_${punch}_paper.csv"
  sweep "${grid[@]}" --n 2048 --nodes chebyshev > "$out/ref_${punch}_chebyshev.csv"
  sweep "${grid[@]}" --n $((4 * n)) > "$out/ref_${punch}_auto.csv"
  sweep "${grid[@]}" --n $((2 * n)) > "$out/ref_${punch}_auto_2n.csv"
  paste -d, "$out/n_${punch}_spectral.csv" "$out/n_${punch}_paper.csv" "$out/ref_${punch}_chebyshev.csv" \
    "$out/ref_${punch}_auto.csv" "$out/ref_${punch}_auto_2n.csv" |
    awk -F, -v punch="$punch" -v solutions=2 -v references=3 -f scripts/true_error.awk > "$out/accuracy_${punch}.csv"
done
cat > "$out/accuracy_map.gp" <<GP
set datafile separator ','
set terminal pngcairo size 1500,1000 enhanced
set output '$out/accuracy_map.png'
set multiplot layout 2,3 title 'log10 of the true error (against a reference) and of the estimate, N = $n, kappa = 1.8, kl = 1000'
set logscale xy
set format x '10^{%T}'
set format y '10^{%T}'
set xlabel 'mu'
set ylabel 'eps'
set xrange [0.005:2e6]
set yrange [0.005:200]
set cbrange [-16:0]
set palette defined (-16 'dark-green', -12 'green', -8 'yellow', -4 'orange', 0 'red')
lg(v) = v > 1e-16 ? log10(v) : -16
do for [f in 'rectangular parabolic'] {
  file = '$out/accuracy_'.f.'.csv'
  set title f.', spectral: true error' noenhanced
  plot file every ::1 using 3:2:(lg(\$5)) with points pt 5 ps 3.5 palette notitle, \
       file every ::1 using 3:(\$5 > 1e-13 && \$10 > 0.1 * \$5 ? \$2 : 1/0) with points pt 4 ps 3.5 lc 'black' notitle
  set title f.', spectral: error estimate' noenhanced
  plot file every ::1 using 3:2:(lg(\$6)) with points pt 5 ps 3.5 palette notitle
  set title f.', paper variant: true error' noenhanced
  plot file every ::1 using 3:2:(lg(\$7)) with points pt 5 ps 3.5 palette notitle, \
       file every ::1 using 3:(\$7 > 1e-13 && \$10 > 0.1 * \$7 ? \$2 : 1/0) with points pt 4 ps 3.5 lc 'black' notitle
}
unset multiplot
GP
gnuplot "$out/accuracy_map.gp"
for punch in rectangular parabolic; do
  awk -F, -v punch="$punch" 'function max(a, b) { return a > b ? a : b }
    NR > 1 { if ($5 <= 1e-12) a++; if ($5 <= 1e-8) b++; if ($5 > 1e-13 && $10 > 0.1 * $5) r++; if ($5 > w) w = $5; c++
             if ($6 < $5 && $6 < 1e-6 && $10 <= 0.1 * $5) { d++; dw = max(dw, $5 / $6) }
             if ($6 <= 1e-6 && $6 > 100 * max($5, 1e-14)) t++ }
    END { printf "%s, spectral, N = '"$n"': %d of %d cases at <= 1e-12, %d at <= 1e-8, worst %.1e (%d reference-limited);", punch, a, c, b, w, r
          printf " estimate below the error in %d (by up to %.1fx), more than 100x above max(error, 1e-14) in %d of the resolved\n", d, dw, t }' \
    "$out/accuracy_${punch}.csv"
done
echo "wrote $out/accuracy_map.png and the CSV files"
