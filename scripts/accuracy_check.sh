#!/usr/bin/env bash
# True error over a parameter grid (not in CI): both punches at N = $NS (default 128 256) against
# Chebyshev nodes at N = $REF (default 2048, --nodes chebyshev), with the error estimate at each N.
# Flat punch: |dP|/P and |de| (P_per_g, e_over_a); parabolic: |da|/a, |dg|/|g|, and |dgamma|, |de|
# relative to max(|v|, 1e-3 a). Prints one line per case and N, and the worst per N.
# Usage: EPS=0.01,0.1 MU=0.1,10 KL=0,1000 bash scripts/accuracy_check.sh [rectangular|parabolic]
set -euo pipefail
cd "$(dirname "$0")/.."
punch=${1:-rectangular}
EPS=${EPS:-0.01,0.03,0.1,0.25,1,8}
MU=${MU:-0.01,0.1,0.3,1,10,1000}
KL=${KL:-0,10,1000}
KAPPA=${KAPPA:-1.8}
NS=${NS:-128 256}
REF=${REF:-2048}
tmp=$(mktemp -d)
grid=(--punch "$punch" --kappa "$KAPPA" --eps "$EPS" --mu "$MU" --kl "$KL" --format csv)
if [ "$punch" = rectangular ]; then out=P_per_g,e_over_a,error_P_per_g,error_e_over_a
else out=a,gamma,e,g,error_estimate; fi
source scripts/sweep_rows.sh
sweep_rows /dev/stderr "${grid[@]}" --outputs "$out" --n "$REF" --nodes chebyshev > "$tmp/ref.csv"
for n in $NS; do
  sweep_rows /dev/stderr "${grid[@]}" --outputs "$out" --n "$n" > "$tmp/n.csv"
  paste -d, "$tmp/n.csv" "$tmp/ref.csv" | awk -F, -v punch="$punch" -v solutions=1 -v references=1 -f scripts/true_error.awk |
    awk -F, -v n="$n" -v punch="$punch" '
      NR == 1 { next }
      { printf "%s N=%d kappa=%s eps=%s mu=%s kl=%s error=%.1e estimate=%.1e\n", punch, n, $1, $2, $3, $4, $5, $6
        if ($5 + 0 > worst) worst = $5 + 0 }
      END { printf "%s N=%d worst error %.1e\n", punch, n, worst }'
done
rm -rf "$tmp"
