#!/usr/bin/env python3
"""Benchmark: `import hamr` + hamr.compile of the reference octorotor, in a
fresh Debian python3 each time (target: < 50 ms).

    PYTHONPATH=build/python /usr/bin/python3 tests/benchmarks/python_import_compile.py [REPEATS]

Each repeat starts a new interpreter (so the module is really loaded) and
times, inside it with time.perf_counter, (a) `import hamr` and hamr.compile
from a cold module, numpy not imported (the module loads numpy only when it
first returns an array), (b) the same after `import numpy` (not timed), and
(c) for comparison the whole interpreter run from the outside. Prints the
median and the best of each.
"""
import os
import statistics
import subprocess
import sys
import time
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
URDF = ROOT / "airframes" / "octo_ppnnppnn.urdf"

TIMED = """
import time
{pre}
t0 = time.perf_counter()
import hamr
a = hamr.compile({urdf!r})
t1 = time.perf_counter()
assert a.rotor_count == 8
print(t1 - t0)
"""


def run(pre):
    code = TIMED.format(pre=pre, urdf=str(URDF))
    t0 = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=dict(os.environ), check=True)
    wall = time.perf_counter() - t0
    return float(out.stdout.strip()), wall


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    rows = {"import hamr + compile (numpy not loaded)": [], "import hamr + compile (numpy imported before)": [],
            "python3 -c '...' whole process, wall": []}
    for _ in range(repeats):
        inside, wall = run("")
        rows["import hamr + compile (numpy not loaded)"].append(inside)
        rows["python3 -c '...' whole process, wall"].append(wall)
        inside, _ = run("import numpy")
        rows["import hamr + compile (numpy imported before)"].append(inside)
    print(f"{sys.executable}, {repeats} fresh interpreters each, {URDF.name}")
    for name, times in rows.items():
        print(f"  {name}: median {1e3 * statistics.median(times):.1f} ms, best {1e3 * min(times):.1f} ms")


if __name__ == "__main__":
    main()
