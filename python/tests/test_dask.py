"""The sweep on a Dask cluster of 2 worker processes equals the local sweep exactly."""
import os

import numpy as np
import pytest

import punchkit

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    # the worker processes import punchkit: they inherit PYTHONPATH (set by ctest) from this process
    import punchkit as pk
    os.environ["PYTHONPATH"] = os.pathsep.join(
        [os.path.dirname(os.path.dirname(pk.__file__)), *filter(None, [os.environ.get("PYTHONPATH")])])
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None,
                                       silence_logs=40)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def equal(a, b):
    assert set(a) == set(b)
    for k in a:
        if k == "failure":
            assert a[k] == b[k]
        else:
            assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape
            assert np.array_equal(a[k], b[k], equal_nan=True), k


def test_dask_equals_local(client):
    axes = dict(eps=[0.25, 1, 8], mu=[0.001, 3, 100, 1000], kl=[100, 1000])  # mu = 0.001: failure rows
    local = punchkit.sweep("parabolic", outputs=["a", "gamma", "e", "friction", "error_estimate"], n=24, **axes)
    remote = punchkit.sweep("parabolic", outputs=["a", "gamma", "e", "friction", "error_estimate"], n=24,
                            client=client, **axes)
    equal(remote, local)
    assert remote["failure"][0] is not None and np.isnan(remote["a"][0])
    assert len(remote["failure"]) == 24
    # the work ran on the workers (each imported punchkit there)
    versions = client.run(lambda: __import__("punchkit").__version__)
    assert len(versions) == 2 and set(versions.values()) == {punchkit.__version__}


def test_dask_chunks(client):
    axes = dict(eps=[0.5, 2], mu=[10, 100, 1000], kl=1000)
    local = punchkit.sweep("rectangular", outputs=["P_per_g", "e_over_a"], n=16, **axes)
    for chunks in (1, 4, 100):
        equal(punchkit.sweep("rectangular", outputs=["P_per_g", "e_over_a"], n=16, client=client, chunks=chunks, **axes),
              local)
    with pytest.raises(ValueError, match="'chunks'") as e:
        punchkit.sweep("rectangular", n=16, client=client, chunks=0, **axes)
    assert e.value.parameter == "chunks"
    with pytest.raises(ValueError, match="'outputs'"):  # checked before anything is sent to the cluster
        punchkit.sweep("rectangular", outputs=["a"], client=client, **axes)


def test_dask_from_a_script_on_stdin():
    # `python3 - < script.py`: spawn-started workers must not try to re-run "<stdin>" (punchkit/__init__.py)
    import subprocess
    import sys
    script = """
import numpy as np, punchkit
from dask.distributed import Client, LocalCluster
local = punchkit.sweep("parabolic", eps=[0.25, 8], mu=[10, 1000], kl=1000, outputs=["a"])
with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as lc, Client(lc) as c:
    remote = punchkit.sweep("parabolic", eps=[0.25, 8], mu=[10, 1000], kl=1000, outputs=["a"], client=c)
print("equal" if np.array_equal(local["a"], remote["a"]) else "different")
"""
    r = subprocess.run([sys.executable, "-"], input=script, capture_output=True, text=True, timeout=120,
                       env=dict(os.environ))
    assert r.returncode == 0 and r.stdout.strip().endswith("equal"), r.stderr[-2000:]
