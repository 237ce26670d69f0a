"""examples/python/friction_vs_speed.py draws its figure from a sweep (Agg backend) and writes the file."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_friction_vs_speed_example(tmp_path):
    out = tmp_path / "friction.png"
    script = SOURCE_DIR / "examples" / "python" / "friction_vs_speed.py"
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(script), "--out", str(out), "--points", "9", "--n", "48"],
                       capture_output=True, text=True, env=env, timeout=300)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10000
    assert "27 cases" in r.stdout
