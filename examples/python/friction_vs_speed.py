#!/usr/bin/env python3
"""The parabolic punch's hysteretic friction against speed: a sweep over mu (punchkit.sweep), one curve per eps.

    PYTHONPATH=build/python python3 examples/python/friction_vs_speed.py [--out friction_vs_speed.png]

friction = gamma - e = T/P sqrt(Theta_f R/P) in the paper's normalization (docs/physics.md), against
mu = lambda V/a (kappa = 1.8, kl = 1000, the paper's example). Cases the error estimate does not resolve
at this n are drawn as open circles.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import punchkit  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="friction_vs_speed.png", help="image file (PNG, SVG or PDF by its suffix)")
    ap.add_argument("--n", type=int, default=64, help="modes")
    ap.add_argument("--points", type=int, default=17, help="values of mu from 1 to 1e4")
    args = ap.parse_args()

    eps = [0.25, 1.0, 8.0]
    mu = np.logspace(0, 4, args.points)
    r = punchkit.sweep("parabolic", eps=eps, mu=mu, kappa=1.8, kl=1000, outputs=["friction"], n=args.n)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for e in eps:
        sel = r["eps"] == e
        m, f, ok = r["mu"][sel], r["friction"][sel], r["resolved"][sel]
        line, = ax.semilogx(m, f, "-", label=f"eps = {e:g}")
        ax.semilogx(m[ok], f[ok], "o", color=line.get_color(), ms=4)
        ax.semilogx(m[~ok], f[~ok], "o", mfc="none", color=line.get_color(), ms=5)
    ax.set_xlabel("mu = lambda V / a")
    ax.set_ylabel("friction  T/P sqrt(Theta_f R / P)")
    ax.set_title(f"parabolic punch, kappa = 1.8, kl = 1000 (punchkit {punchkit.__version__})")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    failed = sum(f is not None for f in r["failure"])
    print(f"{args.out}: {len(r['mu'])} cases, {int(r['resolved'].sum())} resolved, {failed} failed")


if __name__ == "__main__":
    main()
