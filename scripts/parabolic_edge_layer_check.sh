#!/usr/bin/env bash
# Long run (not in CI, ~1 min): the parabolic punch's a, gamma, e, g with the automatic scheme
# (sine-mapped from kl/mu >= 500) at N = 128 and 192 against the orthogonal-polynomial method
# (Chebyshev nodes) at N = 2048, over eps = 0.25, 1, 8, mu = 1, 10, kl = 500 ... 1e4 with
# kl/mu >= 500 (kappa = 1.8): the cases where the edge layer (width ~mu/kl) matters. Prints each
# case, the worst relative error of the four quantities and the N = 128 error estimate.
# Needs the build (bash scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
grid=(--punch parabolic --eps 0.25,1,8 --mu 1,10 --kl 500,1000,2000,3000,5000,10000 --format csv)
./build/punchkit sweep "${grid[@]}" --n 2048 --nodes chebyshev --outputs a,gamma,e,g | grep -v '^#' > "$tmp/ref.csv"
./build/punchkit sweep "${grid[@]}" --n 128 --outputs a,gamma,e,g,error_estimate | grep -v '^#' > "$tmp/128.csv"
./build/punchkit sweep "${grid[@]}" --n 192 --outputs a,gamma,e,g | grep -v '^#' > "$tmp/192.csv"
paste -d, "$tmp/128.csv" "$tmp/192.csv" "$tmp/ref.csv" | awk -F, '
  function rel(x, y) { d = (x - y) / y; return d < 0 ? -d : d }
  function worst(o,   w, i, r) { w = 0; for (i = 5; i <= 8; i++) { r = rel($(i + o), $(i + 17)); if (r > w) w = r }; return w }
  NR == 1 { print "eps,mu,kl,kl/mu,err(N=128),estimate(N=128),err(N=192)"; next }
  $4 / $3 < 500 { next }
  { w1 = worst(0); w2 = worst(9); printf "%s,%s,%s,%g,%.1e,%.1e,%.1e\n", $2, $3, $4, $4 / $3, w1, $9, w2
    if ($4 / $3 <= 1000 && w1 > m1) m1 = w1; if (w1 > a1) a1 = w1; if (w2 > a2) a2 = w2 }
  END { printf "worst: N = 128 %.1e (kl/mu <= 1e3: %.1e), N = 192 %.1e (against Chebyshev nodes at N = 2048)\n", a1, m1, a2 }'
rm -rf "$tmp"
