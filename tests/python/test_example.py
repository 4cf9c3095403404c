"""examples/python/octorotor.py runs and writes its figure."""
import os
import subprocess
import sys

from conftest import SOURCE


def test_example_script(tmp_path):
    png = tmp_path / "octorotor.png"
    p = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "octorotor.py"), "-o", str(png)],
                       capture_output=True, text=True, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert "minimal cut sets, unbounded thrust (47): [(1, 2), (3, 4), (5, 6), (7, 8)]" in p.stdout
    assert "faulty / B*" in p.stdout and f"wrote {png}" in p.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
