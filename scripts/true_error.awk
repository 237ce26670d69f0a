# True errors from joined sweep CSV rows (paste -d, of `punchkit sweep --format csv` files on one grid): `solutions`
# blocks under test, then `references` reference blocks; each block is kappa,eps,mu,kl, the outputs, resolved.
# Outputs (-v punch=...): rectangular P_per_g,e_over_a,error_P_per_g,error_e_over_a (error: max(|dP|/P, |de|));
# parabolic a,gamma,e,g,error_estimate (error: max(|da|/a, |dg|/|g|, |dgamma|/s, |de|/t), s, t = max(|v|, 1e-3 a)).
# The reference is the block with the smallest own estimate. Writes kappa,eps,mu,kl, then error_i,estimate_i per
# solution, then reference (its index among the references, from 1) and reference_estimate.
# Usage: awk -F, -v punch=rectangular -v solutions=2 -v references=2 -f scripts/true_error.awk
# A failed case's fields are null: its estimate counts as infinite (never the reference) and its error as nan.
function abs(v) { return v < 0 ? -v : v }
function numeric(v) { return v ~ /^[-+]?([0-9]|\.[0-9])/ }
function known(b,    j) { for (j = 5; j < width; ++j) if (!numeric(col(b, j))) return 0; return 1 }
function max(a, b) { return a > b ? a : b }
function col(block, j) { return $(block * width + j) }  # j = 1..width
function estimate(b) { if (!known(b)) return 1e308; return punch == "rectangular" ? max(col(b, 7), col(b, 8)) : col(b, 9) }
function error(b, r,    s, t) {
  if (punch == "rectangular") return max(abs(col(b, 5) - col(r, 5)) / abs(col(r, 5)), abs(col(b, 6) - col(r, 6)))
  s = max(abs(col(r, 6)), 1e-3 * col(r, 5)); t = max(abs(col(r, 7)), 1e-3 * col(r, 5))
  return max(max(abs(col(b, 5) - col(r, 5)) / col(r, 5), abs(col(b, 8) - col(r, 8)) / abs(col(r, 8))),
             max(abs(col(b, 6) - col(r, 6)) / s, abs(col(b, 7) - col(r, 7)) / t))
}
BEGIN {
  if (punch != "rectangular" && punch != "parabolic") { print "true_error.awk: punch must be rectangular or parabolic" > "/dev/stderr"; exit 1 }
  width = punch == "rectangular" ? 9 : 10
}
NR == 1 {
  if (NF != width * (solutions + references)) { print "true_error.awk: unexpected columns: " $0 > "/dev/stderr"; exit 1 }
  for (b = 0; b < solutions + references; ++b)
    if (col(b, width) != "resolved") { print "true_error.awk: unexpected columns: " $0 > "/dev/stderr"; exit 1 }
  printf "kappa,eps,mu,kl"
  for (i = 1; i <= solutions; ++i) printf ",error_%d,estimate_%d", i, i
  print ",reference,reference_estimate"
  next
}
{
  for (b = 0; b < solutions + references; ++b)
    for (j = 1; j <= 4; ++j)
      if (col(b, j) != $j) { print "true_error.awk: the blocks are not on one grid: " $0 > "/dev/stderr"; exit 1 }
  ref = solutions
  for (b = solutions + 1; b < solutions + references; ++b) if (estimate(b) < estimate(ref)) ref = b
  printf "%s,%s,%s,%s", $1, $2, $3, $4
  for (b = 0; b < solutions; ++b)
    if (known(b) && known(ref)) printf ",%.3e,%.3e", error(b, ref), estimate(b)
    else printf ",nan,%s", known(b) ? sprintf("%.3e", estimate(b)) : "nan"
  if (known(ref)) printf ",%d,%.3e\n", ref - solutions + 1, estimate(ref)
  else printf ",%d,nan\n", ref - solutions + 1
}
