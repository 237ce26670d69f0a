"""The GIL is released during the C++ work: another Python thread runs while a call is in progress.

Not a timing test (the machine may be loaded): a Python thread records perf_counter() in a loop while the
main thread makes one long call; with the GIL held during the call that thread could not run at all between
the call's start and end, so the check is that it ran in the middle of the call."""
import threading
import time

import numpy as np
import pytest

import punchkit


def ran_during(call, min_seconds=0.05):  # 10 switch intervals (5 ms) in the middle 60%
    stamps, stop = [], threading.Event()
    started = threading.Event()

    def other():
        started.set()
        while not stop.is_set():
            stamps.append(time.perf_counter())
            sum(range(200))

    t = threading.Thread(target=other)
    t.start()
    started.wait()
    t0 = time.perf_counter()
    call()
    t1 = time.perf_counter()
    stop.set()
    t.join()
    assert t1 - t0 >= min_seconds, f"the call took only {t1 - t0:.3f} s: too short to test"
    lo, hi = t0 + 0.2 * (t1 - t0), t1 - 0.2 * (t1 - t0)
    return sum(lo < s < hi for s in stamps)


def long_parabolic():
    punchkit.solve_parabolic(eps=0.25, mu=600, kl=1000, n=1024)


def long_rectangular():
    punchkit.solve_rectangular(eps=0.25, mu=600, kl=1000, n=2048)


def long_kernel():
    k = punchkit.Kernel()
    w = np.linspace(-2, 2, 3_000_000)
    for _ in range(3):
        k.F(w)


def long_sweep():
    # n = 512: at n = 256 the warmed sweep (shared per-(n, mu) set-ups) took 0.048 s, below the 0.05 s the check needs
    punchkit.sweep("parabolic", eps=[0.25, 0.5, 1, 2, 4, 8], mu=[10, 100, 1000], kl=1000, n=512, threads=2)


@pytest.mark.parametrize("call", [long_parabolic, long_rectangular, long_kernel, long_sweep],
                         ids=lambda f: f.__name__)
def test_other_thread_runs_during_call(call):
    call()  # warm the kernel cache
    assert ran_during(call) > 0


def test_threads_solve_at_once_consistently():
    # several Python threads solving at once give the same results as one after the other
    cases = [dict(eps=e, mu=m, kl=1000, n=96) for e in (0.25, 8) for m in (600, 1000)]
    serial = [punchkit.solve_parabolic(**c).a for c in cases]
    out = [None] * len(cases)

    def work(i):
        out[i] = punchkit.solve_parabolic(**cases[i]).a

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(cases))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out == serial
    shared = punchkit.Kernel()
    w = np.linspace(-2, 2, 100_001)
    ref = shared.G(w)
    res = [None] * 4
    ts = [threading.Thread(target=lambda i=i: res.__setitem__(i, shared.G(w))) for i in range(4)]
    for t in ts:
        t.start()
    for t in ts:
        t.join()
    assert all(np.array_equal(r, ref) for r in res)


def test_check_detects_a_call_holding_the_gil():
    # the control: builtin sum over a range runs in C without releasing the GIL, so the other thread cannot run
    n = 10**7
    while True:
        t0 = time.perf_counter()
        sum(range(n))
        if time.perf_counter() - t0 >= 0.3:
            break
        n *= 2
    assert ran_during(lambda: sum(range(n)), min_seconds=0.2) == 0
