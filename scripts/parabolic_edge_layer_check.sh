#!/usr/bin/env bash
# Long run (not in CI, ~40 s): the parabolic punch's a, gamma, e, g with the automatic scheme
# (sine-mapped from kl/mu >= 300) at N = 64, 96, 128 against the orthogonal-polynomial method
# (Chebyshev nodes) at N = 2048, over eps = 0.25, 1, 8, mu = 1, 10, kl = 300 ... 1e4 with
# kl/mu >= 300 (kappa = 1.8): the cases where the edge layer (width ~mu/kl) matters. Prints each
# case, the worst relative error of the four quantities and the N = 128 error estimate.
# The grid can be changed: EPS=.. MU=.. KL=.. MIN_RATIO=.. (kl/mu below it skipped), e.g. the whole
# box of the issue: EPS=0.25,1,8 MU=1,3,10,100,1000,10000 KL=0,10,100,300,1000,3000,10000 MIN_RATIO=0
# (~2 min). Needs the build (bash scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tmp=$(mktemp -d)
min_ratio=${MIN_RATIO:-300}
grid=(--punch parabolic --eps "${EPS:-0.25,1,8}" --mu "${MU:-1,10}" --kl "${KL:-300,1000,2000,3000,5000,10000}" --format csv)
./build/punchkit sweep "${grid[@]}" --n 2048 --nodes chebyshev --outputs a,gamma,e,g | grep -v '^#' > "$tmp/ref.csv"
for n in 64 96; do
  ./build/punchkit sweep "${grid[@]}" --n $n --outputs a,gamma,e,g | grep -v '^#' > "$tmp/$n.csv"
done
./build/punchkit sweep "${grid[@]}" --n 128 --outputs a,gamma,e,g,error_estimate | grep -v '^#' | cut -d, -f5- > "$tmp/128.csv"
# columns: 1-8 N = 64, 9-16 N = 96, 17-20 N = 128 (a, gamma, e, g), 21 its estimate, 22-29 reference
paste -d, "$tmp/64.csv" "$tmp/96.csv" "$tmp/128.csv" "$tmp/ref.csv" | awk -F, -v min_ratio="$min_ratio" '
  function abs(v) { return v < 0 ? -v : v }
  # relative error; gamma and e (0 at kl = 0) relative to max(|value|, 1e-3 a), as the error estimate
  function rel(x, y, s) { s = abs(y); if (s < 1e-3 * abs($26)) s = 1e-3 * abs($26); return abs(x - y) / s }
  function worst(first,   w, i, r) { w = 0; for (i = 0; i < 4; i++) { r = rel($(first + i), $(26 + i)); if (r > w) w = r }; return w }
  NR == 1 { print "eps,mu,kl,kl/mu,err(N=64),err(N=96),err(N=128),estimate(N=128)"; next }
  $4 / $3 < min_ratio { next }
  { w64 = worst(5); w96 = worst(13); w128 = worst(17)
    printf "%s,%s,%s,%g,%.1e,%.1e,%.1e,%.1e\n", $2, $3, $4, $4 / $3, w64, w96, w128, $21
    if (w128 > a) a = w128; if ($21 < w128) under++; if ($21 < w128 / 3 && w128 > 1e-13) far++; n++ }
  END { printf "%d cases; worst at N = 128: %.1e (against Chebyshev nodes at N = 2048); estimate below the error: %d cases, of them 3x below and the error above 1e-13: %d\n", n, a, under, far }'
rm -rf "$tmp"
