"""punchkit: rigid punches moving at constant speed over a viscoelastic layer (spectral methods).

Python bindings of the C++ library, after "The uniform motion of rectangular and parabolic punches in a
viscoelastic layer" (the paper); notation kept: kappa = 3 - 4 nu, eps = h/a, mu = lambda V/a, kl = k lambda.

    import punchkit
    k = punchkit.Kernel(kappa=1.8, eps=0.25, mu=600, kl=1000)      # eq (2.4); k.F(w), k.G(w), ... on arrays
    s = punchkit.solve_parabolic(kappa=1.8, eps=0.25, mu=600, kl=1000, n=64)   # section 4
    s.a, s.gamma, s.e, s.g, s.P_hat, s.friction, s.error_estimate, s.resolved, s.pressure(x)
    f = punchkit.solve_rectangular(eps=8, mu=600, contact="unilateral")        # section 3
    r = punchkit.sweep("parabolic", eps=[0.25, 8], mu=[1, 10, 100], outputs=["a", "friction"])

Errors: an invalid argument raises punchkit.InvalidParameter (a ValueError) whose message names the
parameter, the value and the allowed range; a numerical failure raises punchkit.NumericalFailure (a
RuntimeError).

Threads: every computation runs in C++ with the GIL released; Kernel objects are immutable and may be
shared between threads; solves in several Python threads at once are safe and run in parallel.
"""

import os as _os
import sys as _sys

# A program read from stdin (`python3 - < script.py`) has __main__.__file__ == "<stdin>", which
# multiprocessing's spawn start method (Dask's LocalCluster(processes=True)) tries to re-run in every
# worker and fails on, endlessly. Such a __main__ cannot be re-imported anyway: treat it as the
# interactive interpreter's, which has no __file__ (the workers then start without it).
_main = _sys.modules.get("__main__")
if _main is not None and getattr(_main, "__spec__", None) is None:
    _main_file = getattr(_main, "__file__", None)
    if isinstance(_main_file, str) and _main_file.startswith("<") and not _os.path.exists(_main_file):
        del _main.__file__
del _main

from .punchkit_core import (  # noqa: F401
    InvalidParameter,
    Kernel,
    NumericalFailure,
    ParabolicSolution,
    PhysicalSolution,
    RectangularSolution,
    UnilateralSolution,
    __version__,
    resolved_threshold,
    solve,
    solve_parabolic,
    solve_rectangular,
    version_info,
)
from . import punchkit_core

__all__ = [
    "InvalidParameter", "Kernel", "NumericalFailure", "ParabolicSolution", "PhysicalSolution",
    "RectangularSolution", "UnilateralSolution", "__version__", "resolved_threshold", "solve",
    "solve_parabolic", "solve_rectangular", "sweep", "version_info",
]


def _sweep_chunk(punch, kappa, eps, mu, kl, outputs, n, variant, nodes, estimate, threads):
    """One chunk of a sweep on a Dask worker (module level, so that the worker imports punchkit to run it)."""
    return punchkit_core._sweep_cases(punch, kappa, eps, mu, kl, outputs=outputs, n=n, variant=variant, nodes=nodes,
                              estimate=estimate, threads=threads)


def sweep(punch="parabolic", *, eps=(0.25, 8), mu=(1, 10, 100, 600, 1000, 10000), kappa=1.8, kl=1000,
          outputs=None, n=64, variant="spectral", nodes="auto", estimate=True, threads=None, client=None,
          chunks=None):
    """Solve the grid kappa x eps x mu x kl (the CLI's `punchkit sweep`) in parallel.

    punch: "parabolic" (section 4) or "rectangular" (section 3, full contact).
    eps, mu, kappa, kl: a number or a 1-D sequence each; the cases are their cartesian product in the order
        kappa, eps, mu, kl (kl fastest), at most 1e5 cases (checked before anything is solved).
    outputs: names to compute (default: all of the punch):
        parabolic: a, gamma, e, g, P_hat, error_estimate, friction (g, the indentation of eq 4.7, only
                   when asked);
        rectangular: P_per_g, e_over_a, sif_left, sif_right, min_Phi, error_estimate, error_P_per_g,
                   error_e_over_a.
    n, variant, nodes: as solve_parabolic / solve_rectangular. estimate=False skips the error estimates
        (faster; every case is then resolved = False).
    threads: C++ worker threads (default: all cores; on a Dask worker: 1 per task unless given). Each case
        builds its own Kernel; the kernel tables are shared through the library's thread-safe cache; the
        GIL is released while the cases are solved; Ctrl-C stops the workers.
    client: a dask.distributed.Client: the cases are split into `chunks` pieces (default: 4 per worker
        thread of the cluster, at most one per case), computed on the cluster's workers (each imports
        punchkit: it must be importable there, e.g. PYTHONPATH) and gathered in case order. The results
        equal the local sweep's exactly.

    Returns a dict of NumPy arrays, one element per case in case order: "kappa", "eps", "mu", "kl", one
    entry per output (NaN for a case that failed), "resolved" (bool: no failure and error_estimate <=
    1e-6), and "failure" (a list: None, or the failure's message, e.g. mu < 0.01 with kl > 0).
    Invalid options or parameters raise ValueError (punchkit.InvalidParameter).
    """
    import numpy as np

    names = punchkit_core._sweep_check(punch, outputs, n, variant, nodes, estimate, threads)
    grid = punchkit_core._sweep_grid(kappa, eps, mu, kl)
    if client is None:
        return punchkit_core._sweep_cases(punch, grid["kappa"], grid["eps"], grid["mu"], grid["kl"], outputs=names, n=n,
                                  variant=variant, nodes=nodes, estimate=estimate, threads=threads)
    count = len(grid["kappa"])
    if chunks is None:
        try:
            workers = sum(client.nthreads().values())
        except Exception:  # noqa: BLE001 - any client-like object: fall back to a fixed split
            workers = 2
        chunks = 4 * max(1, workers)
    if not isinstance(chunks, (int, np.integer)) or isinstance(chunks, bool) or chunks < 1:
        error = InvalidParameter(f"invalid parameter 'chunks' = {chunks!r}: must be a positive integer")
        error.parameter = "chunks"
        raise error
    chunks = int(min(chunks, count))
    bounds = np.linspace(0, count, chunks + 1).round().astype(int)
    task_threads = 1 if threads is None else threads
    futures = client.map(
        _sweep_chunk,
        [punch] * chunks,
        *[[grid[k][lo:hi] for lo, hi in zip(bounds[:-1], bounds[1:])] for k in ("kappa", "eps", "mu", "kl")],
        [names] * chunks, [n] * chunks, [variant] * chunks, [nodes] * chunks, [estimate] * chunks,
        [task_threads] * chunks,
        pure=False)
    parts = client.gather(futures)  # in the order of `futures`, i.e. case order
    result = {}
    for key in parts[0]:
        if key == "failure":
            result[key] = [f for p in parts for f in p[key]]
        else:
            result[key] = np.concatenate([p[key] for p in parts])
    return result
