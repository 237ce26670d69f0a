"""solve_parabolic, solve_rectangular (full and unilateral contact), solve (SI units) against the CLI."""
import numpy as np
import pytest

import punchkit
from conftest import assert_same, cli

X = [-1.0, -0.9, -0.5, 0.0, 0.3, 0.9, 1.0]
XI = [-0.9, -0.5, 0.0, 0.3, 0.9]  # interior: the flat punch's pressure is singular at the edges


def layer_args(p):
    return [a for k in ("kappa", "eps", "mu", "kl") for a in (f"--{k}", repr(float(p[k])))]


PARABOLIC = [
    dict(kappa=1.8, eps=0.25, mu=600, kl=1000, n=64),                       # the paper's case
    dict(kappa=1.8, eps=8, mu=1000, kl=1001, n=48, variant="paper"),
    dict(kappa=1.8, eps=0.25, mu=1, kl=10000, n=32, tol=1e-10, max_n=512),  # edge layer: sine-mapped, doubling
    dict(kappa=2.0, eps=1, mu=0.5, kl=100, n=64, nodes="chebyshev"),        # windowed split
    dict(kappa=1.8, eps=2, mu=100, kl=0, n=16),                             # elastic
]


def command_args(punch, c):
    """The CLI command equivalent to the keyword arguments c."""
    args = [punch, *layer_args(c), "--n", c["n"], "--x", ",".join(map(repr, X))]
    for k in ("variant", "nodes", "tol"):
        if k in c:
            args += [f"--{k}", c[k]]
    if "max_n" in c:
        args += ["--max-n", c["max_n"]]
    return args


@pytest.mark.parametrize("case", PARABOLIC, ids=lambda c: "-".join(f"{k}{v}" for k, v in c.items()))
def test_parabolic_equals_cli(case):
    c = dict(case)
    ref = cli(*command_args("parabolic", c), expect_rc=(0, 4))
    s = punchkit.solve_parabolic(**c)
    for name in ("a", "gamma", "e", "g", "P_hat", "friction", "error_estimate", "kappa", "eps", "mu", "kl"):
        assert_same(getattr(s, name), ref[name], name)
    assert s.n == ref["n"] and s.scheme == ref["scheme"] and s.resolved is ref["resolved"]
    assert s.variant == ref["variant"]
    p = s.pressure(np.array(X))
    for i, row in enumerate(ref["points"]):
        assert_same(float(p[i]), row["p"], f"pressure({X[i]})")
    assert s.friction == s.gamma - s.e
    if "tol" in c:
        assert s.n > c["n"]  # the doubling ran


def test_parabolic_paper_table_value():
    # independent of the CLI: the paper's table (eps = 8, mu = 600, kl = 1001): a x 100 = 90.94 (README)
    s = punchkit.solve_parabolic(eps=8, mu=600, kl=1001)
    assert round(100 * s.a, 2) == 90.94 and s.resolved


RECTANGULAR = [
    dict(kappa=1.8, eps=0.25, mu=600, kl=1000, n=64),
    dict(kappa=1.8, eps=8, mu=1, kl=1000, n=64),                              # sine-mapped (kl/mu >= 150)
    dict(kappa=1.8, eps=1, mu=10, kl=100, n=16, tol=1e-12, max_n=1024),
    dict(kappa=1.6, eps=0.5, mu=50, kl=10, n=40, variant="paper", nodes="chebyshev"),
]


@pytest.mark.parametrize("case", RECTANGULAR, ids=lambda c: "-".join(f"{k}{v}" for k, v in c.items()))
def test_rectangular_equals_cli(case):
    c = dict(case)
    ref = cli(*command_args("rectangular", c), expect_rc=(0, 4))
    s = punchkit.solve_rectangular(**c)
    for name in ("P_per_g", "e_over_a", "sif_left", "sif_right", "min_Phi", "error_estimate", "error_P_per_g",
                 "error_e_over_a", "error_Phi", "condition_estimate"):
        assert_same(getattr(s, name), ref[name], name)
    assert s.n == ref["n"] and s.scheme == ref["scheme"] and s.resolved is ref["resolved"]
    assert list(s.contact) == ref["contact"]
    phi = s.Phi(np.array(X))
    p = s.pressure(np.array(XI))
    for i, row in enumerate(ref["points"]):
        assert_same(float(phi[i]), row["Phi"], f"Phi({X[i]})")
        if abs(X[i]) < 1:
            assert_same(float(p[XI.index(X[i])]), row["p"], f"pressure({X[i]})")
        else:
            assert row["p"] is None
    with pytest.raises(ValueError, match="'x' = 1"):
        s.pressure([0.0, 1.0])  # singular at the edge


@pytest.mark.parametrize("mu", [600, 1000])
def test_unilateral_equals_cli(mu):
    ref = cli("rectangular", "--eps", 8, "--mu", mu, "--kl", 1000, "--contact", "unilateral", "--x", ",".join(map(repr, XI)))
    s = punchkit.solve_rectangular(eps=8, mu=mu, kl=1000, contact="unilateral")
    assert isinstance(s, punchkit.UnilateralSolution)
    for name in ("P_per_g", "e_over_a", "sif_left", "sif_right", "min_Phi", "error_estimate"):
        assert_same(getattr(s, name), ref[name], name)
    assert list(s.contact) == ref["contact"] and s.contact[1] < 1 and not s.full_contact
    assert s.resolved is ref["resolved"] and s.n == ref["n"]
    phi, p = s.Phi(np.array(XI)), s.pressure(np.array(XI))
    for i, row in enumerate(ref["points"]):
        assert_same(float(phi[i]), row["Phi"], f"Phi({XI[i]})")
        assert_same(float(p[i]), row["p"], f"pressure({XI[i]})")


PHYSICAL = [
    dict(punch="parabolic", P=1000, R=0.1, h=0.06, V=4.5, lambda_=1, beta=0.000999, G=1e6, nu=0.3),
    dict(punch="parabolic", P=1000, R=0.1, h=0.01, V=0.1, lambda_=0.01, beta=0.001, G=1e7, nu=0.45, n=32, x=[-0.5, 0.0, 0.5]),
    dict(punch="rectangular", a=0.01, delta=1e-4, h=0.08, V=6, lambda_=1, beta=0.001, G=1e6, nu=0.3, contact="unilateral"),
    dict(punch="rectangular", a=0.01, delta=1e-4, h=0.005, V=1, lambda_=1, kl=100, G=1e6, nu=0.25, points=5),
]


@pytest.mark.parametrize("case", PHYSICAL, ids=lambda c: f"{c['punch']}-h{c['h']}")
def test_physical_equals_cli(case):
    c = dict(case)
    args = ["solve"]
    for k, v in c.items():
        flag = {"lambda_": "lambda"}.get(k, k)
        if k == "x":
            v = ",".join(map(repr, v))
        args += [f"--{flag}", v]
    ref = cli(*args)
    s = punchkit.solve(**c)
    for name in ("V", "P", "a", "eps", "mu", "kl", "kappa", "gamma", "e", "delta", "T", "friction_coefficient",
                 "dissipation", "moment", "error_estimate"):
        assert_same(getattr(s, name), ref[name], name)
    assert s.punch == ref["punch"] and s.n == ref["n"] and s.resolved is ref["resolved"]
    assert s.contact.tolist() == ref["contact"]
    assert s.x.shape == s.q.shape == (len(ref["points"]),)
    for i, row in enumerate(ref["points"]):
        assert_same(float(s.x[i]), row["x"], "x")
        assert_same(float(s.q[i]), row["q"], "q")


@pytest.mark.parametrize("call, name", [
    (lambda: punchkit.solve_parabolic(eps=-1), "eps"),
    (lambda: punchkit.solve_parabolic(kappa=3.5), "kappa"),
    (lambda: punchkit.solve_parabolic(mu=float("nan")), "mu"),
    (lambda: punchkit.solve_parabolic(mu=1e-3), "mu"),  # kl > 0 needs mu >= 0.01 (supported_range.hpp)
    (lambda: punchkit.solve_parabolic(n=1), "n"),
    (lambda: punchkit.solve_parabolic(n=5000), "n"),
    (lambda: punchkit.solve_parabolic(tol=0.0), "tol"),
    (lambda: punchkit.solve_parabolic(n=64, max_n=32), "max_n"),
    (lambda: punchkit.solve_parabolic(variant="exact"), "variant"),
    (lambda: punchkit.solve_parabolic(nodes="random"), "nodes"),
    (lambda: punchkit.solve_parabolic(variant="paper", nodes="sine-mapped"), "nodes"),
    (lambda: punchkit.solve_rectangular(contact="partial"), "contact"),
    (lambda: punchkit.solve_rectangular(contact="unilateral", tol=1e-8), "tol"),
    (lambda: punchkit.solve_rectangular(eps=0), "eps"),
    (lambda: punchkit.solve_parabolic().pressure([0.5, 1.5]), "x"),
    (lambda: punchkit.solve_parabolic().pressure([np.nan]), "x"),
    (lambda: punchkit.solve(punch="parabolic", P=-1, R=0.1, h=0.06, V=4.5, lambda_=1, beta=0.000999, G=1e6), "P"),
    (lambda: punchkit.solve(punch="cone"), "punch"),
    (lambda: punchkit.solve(punch="parabolic", P=1000, R=0.1, h=0.06, V=4.5, lambda_=1, beta=0.000999, G=1e6,
                            x=[2.0]), "x"),
])
def test_bad_input_names_parameter(call, name):
    with pytest.raises(ValueError, match=f"'{name}'") as e:
        call()
    assert isinstance(e.value, punchkit.InvalidParameter) and e.value.parameter == name
    assert "must be" in str(e.value)  # the allowed range


def test_numerical_failure_is_runtime_error():
    assert issubclass(punchkit.NumericalFailure, RuntimeError)
    assert issubclass(punchkit.InvalidParameter, ValueError)


def test_solution_api():
    s = punchkit.solve_parabolic(n=32, error_estimate=False)
    assert np.isnan(s.error_estimate) and s.resolved is False and s.is_resolved(1.0) is False
    assert s.Phi_series.basis == "chebyshev" and s.Phi_series.coefficients.shape == (34,)  # T_0..T_{n+1}
    xs = np.linspace(-0.9, 0.9, 7)
    assert np.allclose(s.Phi_series(xs), s.pressure(xs) * np.sqrt(1 - xs**2), rtol=0, atol=1e-15)
    x = np.linspace(-1, 1, 12).reshape(3, 4)
    assert s.pressure(x).shape == (3, 4) and isinstance(s.pressure(0.0), float)
    assert "ParabolicSolution" in repr(s)
    s = punchkit.solve_parabolic(n=32, indentation=False)
    assert np.isnan(s.g)
