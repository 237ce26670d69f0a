"""Retardation spectra (issue 17): Kernel(..., spectrum=[(kl, mu), ...]) and the solvers against the CLI's --spectrum."""
import numpy as np
import pytest

import punchkit
from conftest import assert_same, cli

SPECTRUM = [(300.0, 20.0), (700.0, 2000.0)]
TEXT = "300:20,700:2000"


def test_kernel_equals_cli():
    k = punchkit.Kernel(eps=0.25, spectrum=SPECTRUM)
    assert k.spectrum == SPECTRUM
    out = cli("kernel", "--eps", 0.25, "--spectrum", TEXT, "--w", "-1.5,-0.2,0.3,1.9")
    for row in out["rows"] if "rows" in out else out["points"]:
        w = row["w"]
        for name in ("F", "G", "K2"):
            assert_same(float(getattr(k, name)(w)), row[name], f"{name}({w})")


def test_solvers_equal_cli():
    p = punchkit.solve_parabolic(eps=0.25, spectrum=SPECTRUM, n=64)
    c = cli("parabolic", "--eps", 0.25, "--spectrum", TEXT, "--n", 64)
    for name in ("a", "gamma", "e", "g", "error_estimate"):
        assert_same(getattr(p, name), c[name], name)
    assert p.scheme == c["scheme"] and p.resolved == c["resolved"]
    r = punchkit.solve_rectangular(eps=0.25, spectrum=SPECTRUM, n=64)
    c = cli("rectangular", "--eps", 0.25, "--spectrum", TEXT, "--n", 64)
    for name in ("P_per_g", "e_over_a"):
        assert_same(getattr(r, name), c[name], name)


def test_one_term_spectrum_is_kl_mu():
    a = punchkit.solve_parabolic(eps=0.5, spectrum=[(50.0, 3.0)], n=32)
    b = punchkit.solve_parabolic(eps=0.5, kl=50.0, mu=3.0, n=32)
    assert a.a == b.a and a.gamma == b.gamma


def test_invalid_term_is_named():
    with pytest.raises(ValueError, match=r"spectrum\[1\]\.mu"):
        punchkit.Kernel(spectrum=[(1.0, 2.0), (1.0, -3.0)])
