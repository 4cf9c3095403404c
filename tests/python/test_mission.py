"""hamr.fly: one case of the reference mission (Salazar et al. 2020,
Section 7) flown by the same libraries as `hamr mission`: its entry of
table2.json is the CLI's, and the time series are consistent with it."""
import numpy as np
import pytest

import hamr
from conftest import MISSION, read_json, run_tool


@pytest.fixture(scope="module")
def faulty_bstar():
    return hamr.fly(str(MISSION), scenario="faulty", case="B*")


def test_time_series(faulty_bstar):
    r = faulty_bstar
    n = 8
    N = r.t.shape[0]
    assert r.scenario == "faulty" and r.case == "B*"
    assert r.state.shape == (N, 12) and r.thrusts.shape == (N, n) and r.R.shape == (N, n)
    assert r.R_S.shape == (N,) and r.position_ref.shape == (N, 3)
    assert np.all(np.diff(r.t) > 0) and r.t[0] == 0.0
    assert r.t[-1] == pytest.approx(r.final_time)
    u_max = hamr.compile(str(MISSION.parent / ".." / ".." / "airframes" / "octo_ppnnppnn.urdf")).u_max
    assert np.all(r.thrusts >= 0) and np.all(r.thrusts <= u_max + 1e-9)
    assert np.all((r.R >= 0) & (r.R <= 1)) and np.all((r.R_S >= 0) & (r.R_S <= 1))
    assert np.all(np.diff(r.R_S) <= 1e-12)  # reliabilities only decay
    assert r.faulty == (1,)  # rotor 1 blocked at 120 s, reported 1 s later
    assert r.t_m[0] == "faulty"
    assert r.lost_control_at is None
    assert r.R_s_tf == r.table2["R_s_tf"] == pytest.approx(r.R_S[-1], abs=1e-12)
    # After the FDD report rotor 1 delivers nothing and R_1 = 0.
    after = r.t > r.detection_time
    assert np.all(r.thrusts[after, 0] == 0) and np.all(r.R[after, 0] == 0)


def test_table2_entry_is_the_clis(faulty_bstar, hamr_tool, tmp_path):
    status, out, err = run_tool(hamr_tool, "mission", str(MISSION), "-o", str(tmp_path), "--no-plots", "-q")
    assert status == 0, err
    assert read_json(tmp_path / "table2.json")["faulty"]["B*"] == faulty_bstar.table2


def test_bad_scenario_and_case():
    with pytest.raises(hamr.InputError, match="no scenario named 'windy'"):
        hamr.fly(str(MISSION), scenario="windy")
    with pytest.raises(hamr.InputError, match="no case named 'C'"):
        hamr.fly(str(MISSION), scenario="faulty", case="C")
    with pytest.raises(hamr.InputError):
        hamr.fly(str(MISSION.parent / "missing.yaml"))


def test_bad_integration_step():
    # The limits the mission file's simulation.integration_step gets (docs/input_limits.md).
    with pytest.raises(ValueError, match="integration_step: must lie in"):
        hamr.fly(str(MISSION), integration_step=-1e-3)
    with pytest.raises(ValueError, match="integration_step: nan is not a finite number"):
        hamr.fly(str(MISSION), integration_step=float("nan"))
    with pytest.raises(ValueError, match="must not exceed controller.inner_sample"):
        hamr.fly(str(MISSION), integration_step=1.0)
