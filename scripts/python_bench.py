#!/usr/bin/env python3
"""Overhead of the Python bindings (issue 19): one solve_parabolic call from Python against the same work in C++
(KernelTable + solve_parabolic_punch, timed inside the module: same library, flags and threads), and Kernel.F on
1e6 points against the C++ loop over KernelTable::F.

    PYTHONPATH=build/python /usr/bin/python3 scripts/python_bench.py [--repeats 200] [--n 64]

Both sides are timed alternately, call by call, and the minimum and median per call are compared (the machine
may be loaded by other work: the minimum is the least disturbed estimate).
"""
import argparse
import timeit

import numpy as np

import punchkit
from punchkit import punchkit_core


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeats", type=int, default=300, help="solves on each side")
    ap.add_argument("--rounds", type=int, default=7, help="rounds of Kernel.F calls")
    ap.add_argument("--n", type=int, default=64)
    a = ap.parse_args()
    case = dict(kappa=1.8, eps=0.25, mu=600.0, kl=1000.0)  # the paper's case
    punchkit.solve_parabolic(**case, n=a.n)  # warm the kernel cache
    # single calls, alternating Python and C++, so that both see the same load; min and median per call
    py, cpp = [], []
    for _ in range(a.repeats):
        py.append(timeit.timeit(lambda: punchkit.solve_parabolic(**case, n=a.n), number=1))
        cpp.append(punchkit_core._cpp_seconds_per_parabolic_solve(**case, n=a.n, repeats=1))
    print(f"solve_parabolic (kappa=1.8, eps=0.25, mu=600, kl=1000, n={a.n}, with error estimate and g), "
          f"{a.repeats} alternating single calls:")
    for what, f in (("min", np.min), ("median", np.median)):
        tp, tc = f(py), f(cpp)
        print(f"  {what:6s}: Python {tp * 1e3:.3f} ms/call, C++ {tc * 1e3:.3f} ms/call, overhead {100 * (tp / tc - 1):+.1f}%")

    k = punchkit.Kernel(**case)
    w = np.linspace(-2.0, 2.0, 1_000_000)
    k.F(w)
    fp, fc = [], []
    for _ in range(a.rounds):
        fp.append(timeit.timeit(lambda: k.F(w), number=3) / 3 / w.size)
        fc.append(punchkit_core._cpp_seconds_per_kernel_F_point(k, w.size, 3))
    tp, tc = min(fp), min(fc)
    print("Kernel.F on 1e6 points in [-2, 2]:")
    print(f"  Python {tp * 1e9:.2f} ns/point ({tp * w.size * 1e3:.1f} ms/call), C++ {tc * 1e9:.2f} ns/point,"
          f" ratio {tp / tc:.3f}")


if __name__ == "__main__":
    main()
