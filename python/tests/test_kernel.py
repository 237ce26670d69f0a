"""Kernel: every function against `punchkit kernel` (the CLI), array shapes, bad input."""
import numpy as np
import pytest

import punchkit
from conftest import assert_same, cli

W = [-2.0, -1.3, -0.5, -1e-3, 0.0, 0.01, 0.3, 1.0, 1.7, 2.0]
CASES = [dict(kappa=1.8, eps=0.25, mu=600.0, kl=1000.0), dict(kappa=1.8, eps=8.0, mu=1.0, kl=1000.0),
         dict(kappa=2.2, eps=0.05, mu=0.3, kl=10.0), dict(kappa=1.4, eps=1.0, mu=10.0, kl=0.0)]


def cli_kernel(p, ws):
    args = ["kernel"]
    for k in ("kappa", "eps", "mu", "kl"):
        args += [f"--{k}", repr(p[k])]
    args += ["--w", ",".join(repr(w) for w in ws)]
    return cli(*args)["points"]


@pytest.mark.parametrize("p", CASES, ids=lambda p: "eps{eps}-mu{mu}-kl{kl}".format(**p))
def test_functions_equal_cli(p):
    k = punchkit.Kernel(**p)
    ref = cli_kernel(p, W)
    w = np.array(W)
    values = {"F": k.F(w), "dFdw": k.dFdw(w), "G": k.G(w), "F1": k.F1(w / p["eps"]), "F4": k.F4(w / p["mu"])}
    if p["kl"] > 0:
        values.update(F2=k.F2(w / p["eps"]), F3=k.F3(w / p["eps"]), K2=k.K2(w))
    every = k.all(w)
    for i, row in enumerate(ref):
        assert row["w"] == W[i]
        for name, arr in values.items():
            assert_same(float(arr[i]), row[name], f"{name}({W[i]})")
        for name in ("F1", "F2", "F3", "F4", "K2", "F", "dFdw", "G"):
            assert_same(float(every[name][i]), row[name], f"all()[{name}]({W[i]})")


def test_shapes_and_scalars():
    k = punchkit.Kernel()
    w = np.linspace(-2, 2, 24).reshape(2, 3, 4)
    for f in (k.F, k.G, k.K2, k.dFdw):
        out = f(w)
        assert isinstance(out, np.ndarray) and out.shape == w.shape and out.dtype == np.float64
        assert out[1, 2, 3] == f(float(w[1, 2, 3]))
    assert k.F1(w).shape == w.shape and k.F4(w).shape == w.shape
    assert isinstance(k.F(0.5), float) and isinstance(k.F(np.float64(0.5)), float)
    assert k.F(np.array(0.5)) == k.F(0.5)
    assert k.F([0.5, 1]).shape == (2,)
    assert k.F(np.array([], dtype=float)).shape == (0,)
    assert k.F(np.zeros((0, 3))).shape == (0, 3)
    # integers are converted, non-contiguous views too
    assert k.F(np.array([1, 2])).tolist() == k.F(np.array([1.0, 2.0])).tolist()
    big = np.linspace(-2, 2, 40).reshape(5, 8)[:, ::3]
    assert not big.flags.c_contiguous
    assert k.F(big).tolist() == k.F(np.ascontiguousarray(big)).tolist()
    d = k.all(w)
    assert set(d) == {"w", "F1", "F2", "F3", "F4", "K2", "F", "dFdw", "G"} and d["G"].shape == w.shape


def test_bad_input():
    k = punchkit.Kernel(kl=0.0)
    with pytest.raises(ValueError, match="'w'.*at index \\(0, 1\\)"):
        k.F(np.array([[0.1, 3.0]]))
    with pytest.raises(ValueError, match="'w' = nan") as e:
        k.G([0.0, np.nan])
    assert e.value.parameter == "w" and isinstance(e.value, punchkit.InvalidParameter)
    with pytest.raises(ValueError, match="'t' = inf"):
        k.F1([np.inf])
    with pytest.raises(ValueError, match="'s' = nan"):
        punchkit.Kernel.F4(np.nan)
    with pytest.raises(ValueError, match="'kl' = 0"):
        k.K2(0.5)  # viscous functions need kl > 0
    with pytest.raises(ValueError, match="'t'"):
        punchkit.Kernel().F2(100.0)  # outside the viscous table (|t| <= w_max/eps = 8)
    with pytest.raises(TypeError, match="'w'"):
        k.F(np.array([1 + 2j]))
    with pytest.raises(TypeError, match="'w'"):
        k.F(["a"])
    with pytest.raises(TypeError, match="'w'"):
        k.F(np.array([True]))
    for bad in (dict(kappa=0.5), dict(eps=-1.0), dict(mu=float("nan")), dict(kl=-1.0)):
        name = next(iter(bad))
        with pytest.raises(ValueError, match=f"'{name}' ="):
            punchkit.Kernel(**bad)
    with pytest.raises(TypeError):
        punchkit.Kernel(1.8, 0.25, 600, 1000)  # keyword-only


def test_nan_results_documented():
    k = punchkit.Kernel(kl=1000.0)
    assert np.isnan(k.dFdw(0.0))  # logarithmic singularity (kernel_table.hpp)
    assert np.isfinite(k.G(0.0))
    e = punchkit.Kernel(kl=0.0).all([0.5])
    assert np.isnan(e["F2"][0]) and np.isnan(e["K2"][0]) and np.isfinite(e["F"][0])


def test_version():
    import re
    assert re.fullmatch(r"\d+\.\d+\.\d+", punchkit.__version__)
    from conftest import cli_path
    import subprocess
    out = subprocess.run([cli_path(), "--version"], capture_output=True, text=True).stdout
    assert out.strip() == "punchkit " + punchkit.__version__
    assert ".".join(map(str, punchkit.version_info)) == punchkit.__version__
