"""One version for the package: CMake's project(VERSION) is hamr.__version__
and what `hamr --version` prints."""
import re

import hamr

from conftest import SOURCE, run_tool


def project_version():
    text = (SOURCE / "CMakeLists.txt").read_text(encoding="utf-8")
    m = re.search(r"project\(hamr VERSION (\d+\.\d+\.\d+)", text)
    assert m, "no project(hamr VERSION ...) in CMakeLists.txt"
    return m.group(1)


def test_module_version_is_the_project_version():
    assert hamr.__version__ == project_version()


def test_tool_version_is_the_module_version(hamr_tool):
    status, out, err = run_tool(hamr_tool, "--version")
    assert status == 0, err
    assert out.strip() == f"hamr {hamr.__version__}"
    assert err == ""
