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
./build/punchkit sweep "${grid[@]}" --outputs "$out" --n "$REF" --nodes chebyshev | grep -v '^#' > "$tmp/ref.csv"
# the columns below: the parameters, the outputs, then `resolved` (checked here, so a changed layout fails loudly)
head -n 1 "$tmp/ref.csv" | grep -q ",$(echo "$out" | tr -d ' '),resolved$" || { echo "accuracy_check: unexpected columns: $(head -n 1 "$tmp/ref.csv")" >&2; exit 1; }
for n in $NS; do
  ./build/punchkit sweep "${grid[@]}" --outputs "$out" --n "$n" | grep -v '^#' > "$tmp/n.csv"
  paste -d, "$tmp/n.csv" "$tmp/ref.csv" | awk -F, -v n="$n" -v punch="$punch" '
    function abs(v) { return v < 0 ? -v : v }
    function max(a, b) { return a > b ? a : b }
    NR == 1 { next }
    {
      if (punch == "rectangular") {  # cols: 1-4 params, 5 P, 6 e, 7 errP, 8 erre, 9 resolved | ref 10.. : 14 P, 15 e
        err = max(abs($5 - $14) / abs($14), abs($6 - $15)); est = max($7, $8)
      } else {  # 5 a, 6 gamma, 7 e, 8 g, 9 est, 10 resolved | ref 15 a, 16 gamma, 17 e, 18 g
        s = max(abs($16), 1e-3 * $15); t = max(abs($17), 1e-3 * $15)
        err = max(max(abs($5 - $15) / $15, abs($8 - $18) / abs($18)), max(abs($6 - $16) / s, abs($7 - $17) / t))
        est = $9
      }
      printf "%s N=%d kappa=%s eps=%s mu=%s kl=%s error=%.1e estimate=%.1e\n", punch, n, $1, $2, $3, $4, err, est
      if (err > worst) worst = err
    }
    END { printf "%s N=%d worst error %.1e\n", punch, n, worst }'
done
rm -rf "$tmp"
