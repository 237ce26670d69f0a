#!/usr/bin/env bash
# Wall clock of `punchkit PUNCH --tol 1e-12` over a grid of the box (issue 13, target 3: N <= 512 in <= 0.5 s), best of
# REPS runs (default 2) per case; one line per case: punch, eps, mu, kl, seconds, the N used, the exit code (4: the
# tolerance is below that case's rounding floor, see README, --tol). kl/mu <= 1e5 (the box).
# Usage: bash scripts/tolerance_map.sh [BINARY] [REPS]
set -euo pipefail
bin=${1:-build/punchkit}
reps=${2:-2}
[[ "$reps" =~ ^[1-9][0-9]*$ ]] || { echo "tolerance_map.sh: REPS must be a positive integer, got '$reps'" >&2; exit 2; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for punch in rectangular parabolic; do
  for eps in 0.01 0.25 10; do
    for mu in 0.01 0.03 0.1 0.3 1 10 100 10000; do
      for kl in 10 1000 10000; do
        awk -v kl="$kl" -v mu="$mu" 'BEGIN { exit !(kl / mu <= 1e5) }' || continue
        best=""
        for _ in $(seq "$reps"); do
          start=$(date +%s.%N)
          code=0
          "$bin" "$punch" --kappa 1.8 --eps "$eps" --mu "$mu" --kl "$kl" --tol 1e-12 >"$out" 2>/dev/null || code=$?
          t=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.3f", b - a }')
          best=$(awk -v a="$t" -v b="${best:-1e9}" 'BEGIN { print (a < b ? a : b) }')
        done
        n=$(grep -o '"n":[0-9]*' "$out" | head -1 | cut -d: -f2 || true)  # no output (a failed run): N=?
        printf '%s eps=%s mu=%s kl=%s %s s N=%s exit=%s\n' "$punch" "$eps" "$mu" "$kl" "$best" "${n:-?}" "$code"
      done
    done
  done
done
