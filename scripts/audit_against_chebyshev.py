#!/usr/bin/env python3
"""Error and estimate of `punchkit` solves against Chebyshev nodes at N = 2048 or REFERENCE_N (an independent
discretization).

Usage: python3 scripts/audit_against_chebyshev.py PUNCHKIT CASES N[,N...] [REFERENCE_N]
  PUNCHKIT  the binary (e.g. build/punchkit; the reference is solved by the same binary, --nodes chebyshev --n 2048)
  CASES     a file of lines "(kappa, eps, mu, kl)" (# starts a comment line); or "random:SEED:COUNT" for the round-12 thin-layer sample
            (kappa 1 ... 3, eps 0.01 ... 0.049, kl 3500 ... 1e4, mu 1 ... kl/3000, log-uniform)
  REFERENCE_N  the reference's N (default 2048; 4096 for the flat scatter over N at kl/mu up to 5e4)
One line per (punch, case, N): the scheme, the error (flat: P relative, e absolute; parabolic: a, g relative, gamma
and e relative to max(|v|, 1e-3 a)), the estimate, BELOW where the estimate is under the error, LOOSE where it is
more than 100 max(error, 1e-14) (and below 1e-6). Used for docs/method.md section 6, round 12.
"""
import ast
import json
import math
import random
import subprocess
import sys


def solve(binary, punch, case, n, extra=()):
    kappa, eps, mu, kl = case
    args = [binary, punch, '--kappa', repr(kappa), '--eps', repr(eps), '--mu', repr(mu), '--kl', repr(kl), '--n', str(n), *extra]
    out = subprocess.run(args, capture_output=True, text=True, check=False).stdout
    try:
        return json.loads(out)
    except json.JSONDecodeError:
        return None


def error_and_estimate(punch, s, r):
    if punch == 'rectangular':
        err = max(abs(s['P_per_g'] / r['P_per_g'] - 1), abs(s['e_over_a'] - r['e_over_a']))
        est = max(s['error_P_per_g'] or math.inf, s['error_e_over_a'] or math.inf)
        return err, est
    v = 1e-3 * r['a']
    err = max(abs(s['a'] / r['a'] - 1), abs(s['g'] / r['g'] - 1), abs(s['gamma'] - r['gamma']) / max(abs(r['gamma']), v),
              abs(s['e'] - r['e']) / max(abs(r['e']), v))
    return err, s['error_estimate'] if s['error_estimate'] is not None else math.inf


def cases_of(spec):
    if spec.startswith('random:'):
        _, seed, count = spec.split(':')
        rng = random.Random(int(seed))
        out = []
        for _ in range(int(count)):
            kl = 10 ** rng.uniform(math.log10(3500), 4)
            mu = 10 ** rng.uniform(0, math.log10(kl / 3000))
            eps = 10 ** rng.uniform(-2, math.log10(0.049))
            out.append((round(rng.uniform(1, 3), 3), float('%.4g' % eps), float('%.4g' % mu), float('%.4g' % kl)))
        return out
    with open(spec, encoding='utf-8') as f:
        return [ast.literal_eval(line) for line in f if line.strip() and not line.lstrip().startswith('#')]


def main():
    if len(sys.argv) not in (4, 5):
        sys.exit(__doc__)
    binary, spec, ns = sys.argv[1], sys.argv[2], [int(x) for x in sys.argv[3].split(',')]
    reference_n = int(sys.argv[4]) if len(sys.argv) == 5 else 2048
    for punch in ('rectangular', 'parabolic'):
        for case in cases_of(spec):
            r = solve(binary, punch, case, reference_n, ('--nodes', 'chebyshev'))
            for n in ns:
                s = solve(binary, punch, case, n)
                if s is None or r is None:
                    print(punch, *case, n, 'FAILED', flush=True)
                    continue
                err, est = error_and_estimate(punch, s, r)
                flag = 'BELOW' if err > est else ('LOOSE' if est < 1e-6 and est > 100 * max(err, 1e-14) else '')
                print(punch, *case, n, s['scheme'], 'err %.2e est %.2e %s' % (err, est, flag), flush=True)


if __name__ == '__main__':
    main()
