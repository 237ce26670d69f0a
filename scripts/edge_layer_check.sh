#!/usr/bin/env bash
# Long run (not in CI, ~20 s): the flat punch's P and e at N = 128 against N = 1024 over
# eps = 0.25, 1, 8, mu = 1, 10, kl = 150 ... 1e4 (kappa = 1.8): the cases where the edge layer
# (width ~mu/kl) matters. Prints each case and the worst relative error of P and absolute error of e.
# Needs the build (bash scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
grid=(--punch rectangular --eps 0.25,1,8 --mu 1,10 --kl 150,500,1000,1500,3000,5000,10000 --outputs P_per_g,e_over_a --format csv)
./build/punchkit sweep "${grid[@]}" --n 128 | grep -v '^#' > /tmp/edge_layer_128.csv
./build/punchkit sweep "${grid[@]}" --n 1024 | grep -v '^#' > /tmp/edge_layer_1024.csv
paste -d, /tmp/edge_layer_128.csv /tmp/edge_layer_1024.csv | awk -F, '
  NR == 1 { print "eps,mu,kl,dP/P,de"; next }
  { dp = ($5 - $11) / $11; if (dp < 0) dp = -dp; de = $6 - $12; if (de < 0) de = -de;
    printf "%s,%s,%s,%.1e,%.1e\n", $2, $3, $4, dp, de; if (dp > wp) wp = dp; if (de > we) we = de }
  END { printf "worst: dP/P %.1e, de %.1e (N = 128 against N = 1024)\n", wp, we }'
