"""Shared fixtures of the pytest suite of the Python module `hamr`.

Run by ctest (test python_module) as
    PYTHONPATH=build/python HAMR_SOURCE_DIR=. HAMR_TOOL=build/bin/hamr /usr/bin/python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("HAMR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
AIRFRAMES = SOURCE / "airframes"
MISSION = SOURCE / "examples" / "octorotor_reference" / "mission.yaml"


def airframe(name):
    return str(AIRFRAMES / f"{name}.urdf")


def sets(json_list):
    """A JSON list of rotor sets as the module gives them: a list of tuples."""
    return [tuple(s) for s in json_list]


@pytest.fixture(scope="session")
def hamr_tool():
    tool = os.environ.get("HAMR_TOOL")
    if not tool:
        pytest.skip("HAMR_TOOL (the hamr command) is not set")
    return tool


def run_tool(tool, *args, cwd=None):
    """The hamr command; returns (exit status, stdout, stderr)."""
    p = subprocess.run([tool, *args], capture_output=True, text=True, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


def read_json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)
