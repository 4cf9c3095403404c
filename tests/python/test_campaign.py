"""hamr.campaign: a small fault campaign on the reference mission returns
the summary.json that `hamr campaign` writes for the same file; a single
failure of the octorotor is predicted controllable, the loss of the cut set
{1,2} (eq. (47)) uncontrollable."""
import os
import signal
import threading

import pytest

import hamr
from conftest import MISSION, read_json, run_tool


@pytest.fixture()
def small_campaign(tmp_path):
    path = tmp_path / "campaign.yaml"
    path.write_text(
        f"mission: {MISSION}\n"
        "fault_sets: {sets: [[1], [1, 2]]}\n"
        "fault_times: [120.0]\n"
        "policies: [B*]\n",
        encoding="utf-8")
    return path


def test_summary_is_the_clis(small_campaign, hamr_tool, tmp_path):
    summary = hamr.campaign(str(small_campaign), threads=2)
    assert summary["plan"]["runs"] == 2
    out = tmp_path / "cli"
    status, _, err = run_tool(hamr_tool, "campaign", str(small_campaign), "-o", str(out), "-q", "-j", "2")
    assert status == 0, err
    results = summary.pop("results")  # the runs as arrays: test_conveniences.py
    assert set(results) >= {"index", "fault_set", "outcome", "acai"}
    assert read_json(out / "summary.json") == summary
    predicted = {tuple(f["rotors"]): f["predicted"] for f in summary["plan"]["fault_sets"]}
    assert predicted == {(1,): "controllable", (1, 2): "uncontrollable"}
    matrix = summary["confusion_matrix"]
    assert matrix["uncontrollable"]["lost_control"] == 1  # {1,2} cannot be flown


def test_output_directory_and_partial_runs(small_campaign, tmp_path):
    out = tmp_path / "kept"
    partial = hamr.campaign(str(small_campaign), threads=1, output=str(out), max_runs=1)
    assert partial == {"complete": False, "total": 2, "finished": 1}
    summary = hamr.campaign(str(small_campaign), threads=1, output=str(out))  # resumes
    assert (out / "results.csv").exists() and (out / "summary.json").exists()
    results = summary.pop("results")  # the runs as arrays: test_conveniences.py
    assert set(results) >= {"index", "fault_set", "outcome", "acai"}
    assert read_json(out / "summary.json") == summary


def test_another_campaigns_directory_needs_force(small_campaign, tmp_path):
    # The campaign directory contract of `hamr campaign` (docs/campaigns.md): the finished results
    # of another campaign are refused with the CLI's message, force=True (--force) replaces them.
    out = tmp_path / "shared"
    hamr.campaign(str(small_campaign), threads=1, output=str(out))
    other = tmp_path / "other.yaml"
    other.write_text(small_campaign.read_text(encoding="utf-8").replace("[120.0]", "[200.0]"), encoding="utf-8")
    with pytest.raises(hamr.InputError, match="--force"):
        hamr.campaign(str(other), threads=1, output=str(out))
    replaced = hamr.campaign(str(other), threads=1, output=str(out), force=True)
    replaced.pop("results")
    assert replaced["plan"]["runs"] == 2 and read_json(out / "summary.json") == replaced
    again = hamr.campaign(str(other), threads=1)
    again.pop("results")
    assert replaced == again


def test_bad_campaign(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"mission: {MISSION}\nfault_times: [120.0]\npolicies: [Z]\n", encoding="utf-8")
    with pytest.raises(hamr.InputError, match="Z"):
        hamr.campaign(str(bad))
    with pytest.raises(ValueError):
        hamr.campaign(str(bad), threads=-1)


def test_ctrl_c_stops_after_the_runs_in_flight(tmp_path):
    # The reference campaign (216 runs) on one thread takes seconds; SIGINT after 0.5 s stops it
    # like `hamr campaign`: KeyboardInterrupt, the finished runs kept for a resume.
    out = tmp_path / "interrupted"
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            hamr.campaign(str(MISSION.parent / "campaign.yaml"), threads=1, output=str(out))
    finally:
        timer.cancel()
    assert (out / "results.partial.csv").exists()
    assert not (out / "summary.json").exists()
