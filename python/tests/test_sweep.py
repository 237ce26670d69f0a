"""sweep: against `punchkit sweep` (the CLI), the dict's layout, failures, threads, bad input."""
import numpy as np
import pytest

import punchkit
from conftest import assert_same, cli


def cli_sweep(punch, eps, mu, kappa, kl, outputs, n=64, expect_rc=(0,), extra=()):
    j = lambda v: ",".join(map(repr, v))  # noqa: E731
    ref = cli("sweep", "--punch", punch, "--eps", j(eps), "--mu", j(mu), "--kappa", j(kappa), "--kl", j(kl),
              "--outputs", ",".join(outputs), "--n", n, *extra, expect_rc=expect_rc)
    return ref["points"]


def check(result, ref, outputs):
    assert len(ref) == len(result["kappa"])
    for i, row in enumerate(ref):
        for name in ("kappa", "eps", "mu", "kl", *outputs):
            assert_same(float(result[name][i]), row[name], f"case {i} {name}")
        assert bool(result["resolved"][i]) is row["resolved"]
        assert result["failure"][i] == row.get("failure")


def test_parabolic_equals_cli():
    axes = dict(eps=[0.25, 8.0], mu=[10.0, 600.0], kappa=[1.8], kl=[0.0, 1000.0])
    outputs = ["a", "gamma", "e", "g", "P_hat", "friction", "error_estimate"]
    r = punchkit.sweep("parabolic", outputs=outputs, n=32, **axes)
    check(r, cli_sweep("parabolic", outputs=outputs, n=32, **axes), outputs)
    assert set(r) == {"kappa", "eps", "mu", "kl", *outputs, "resolved", "failure"}
    for k in ("kappa", "eps", "mu", "kl", *outputs):
        assert r[k].shape == (8,) and r[k].dtype == np.float64
    assert r["resolved"].dtype == bool and isinstance(r["failure"], list)
    # case order: kappa, eps, mu, kl (kl fastest)
    assert r["eps"].tolist() == [0.25] * 4 + [8.0] * 4 and r["kl"].tolist() == [0.0, 1000.0] * 4


def test_rectangular_with_failures_equals_cli():
    # mu = 0.001 with kl > 0 is refused by the solver: a failure row (NaN, message), the other cases are solved
    axes = dict(eps=[1.0], mu=[0.001, 5.0], kappa=[1.8, 2.2], kl=[100.0])
    outputs = ["P_per_g", "e_over_a", "sif_left", "sif_right", "min_Phi", "error_estimate", "error_P_per_g",
               "error_e_over_a"]
    r = punchkit.sweep("rectangular", outputs=outputs, n=32, **axes)
    check(r, cli_sweep("rectangular", outputs=outputs, n=32, expect_rc=(3,), **axes), outputs)
    assert r["failure"][0] is not None and "'mu'" in r["failure"][0] and np.isnan(r["P_per_g"][0])
    assert r["failure"][1] is None and not r["resolved"][0]


def test_threads_and_defaults():
    one = punchkit.sweep("parabolic", eps=[0.5, 2], mu=[3, 30, 300], kl=100, outputs=["a", "friction"], n=24, threads=1)
    two = punchkit.sweep("parabolic", eps=[0.5, 2], mu=[3, 30, 300], kl=100, outputs=["a", "friction"], n=24, threads=3)
    for k in ("a", "friction", "mu"):
        assert one[k].tolist() == two[k].tolist()
    assert "g" not in one and one["a"].shape == (6,)
    d = punchkit.sweep("parabolic", eps=1, mu=10, n=16)  # scalars, the punch's default outputs
    assert set(d) >= {"a", "gamma", "e", "g", "P_hat", "error_estimate", "friction"} and d["a"].shape == (1,)
    s = punchkit.solve_parabolic(eps=1, mu=10, n=16)
    assert d["a"][0] == s.a and d["friction"][0] == s.friction


def test_no_estimate():
    r = punchkit.sweep("parabolic", eps=1, mu=[10, 20], outputs=["a"], n=16, estimate=False)
    assert not r["resolved"].any()
    with pytest.raises(ValueError, match="'estimate'"):
        punchkit.sweep("parabolic", eps=1, mu=10, outputs=["error_estimate"], estimate=False)


@pytest.mark.parametrize("kwargs, name", [
    (dict(punch="cone"), "punch"),
    (dict(outputs=["P_per_g"]), "outputs"),
    (dict(outputs=[]), "outputs"),
    (dict(eps=[1, -1]), "eps"),
    (dict(mu=[]), "mu"),
    (dict(kappa=[[1.8]]), "kappa"),
    (dict(kl=np.nan), "kl"),
    (dict(n=1), "n"),
    (dict(threads=0), "threads"),
    (dict(variant="x"), "variant"),
    (dict(eps=np.ones(100), mu=np.ones(100), kl=np.ones(11)), "grid"),
])
def test_bad_input(kwargs, name):
    kwargs = {"punch": "parabolic", **kwargs}
    with pytest.raises(ValueError, match=f"'{name}'") as e:
        punchkit.sweep(**kwargs)
    assert e.value.parameter == name


def test_ctrl_c_stops_a_sweep():
    import signal
    import subprocess
    import sys
    import time
    code = ("import sys, punchkit\nprint('ready', flush=True)\ntry:\n"
            "    punchkit.sweep('parabolic', eps=[0.25, 0.5, 1, 2, 4, 8], mu=[10, 100, 1000, 3000], kl=1000, n=2048,"
            " threads=2)\n    print('finished')\nexcept KeyboardInterrupt:\n    print('interrupted')\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.5)  # the sweep takes ~7 s uninterrupted (2 threads; 0.46 s at n = 512, which let it finish first)
    t0 = time.perf_counter()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=120)
    assert out.strip() == "interrupted" and p.returncode == 0
    assert time.perf_counter() - t0 < 30  # the workers stop after their current case
