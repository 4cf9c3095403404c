"""The conveniences of the Python module: the state columns named as the
run CSV of `hamr mission` names them, a mission given as a dict flown as its
file, the cascade LQR the mission designs (its linearised models (20) and
(23), their zero-order-hold discretisation and the DARE gains), Run's repr,
and a campaign's runs as numpy arrays equal to results.csv."""
import csv
import json

import numpy as np
import pytest

import hamr
from conftest import AIRFRAMES, SOURCE, run_tool

SHORT = SOURCE / "tests" / "mission" / "data" / "short_mission.yaml"
SHORT_CAMPAIGN_MISSION = SOURCE / "tests" / "campaign" / "data" / "short_mission.yaml"  # 150 s


def short_mission_dict():
    """A short mission as a dict: a 20 m x 10 m lawnmower at 5 m in 120 s, two cases, no fault."""
    return {
        "airframe": str(AIRFRAMES / "octo_ppnnppnn.urdf"),
        "gravity": 9.81,
        "simulation": {"integration_step": 0.005, "output_sample": 0.25},
        "controller": {"inner_sample": 0.05, "outer_sample": 0.25,
                       "Q_in": [100.0, 820.7, 820.7, 131.3, 25.0, 8.2, 8.2, 3.6], "R_in": [1, 1, 1, 1],
                       "Q_o": [1, 1, 1, 1], "R_o": [1, 1], "max_tilt": 0.35},
        "trajectory": {"type": "lawnmower", "field_length": 20, "field_width": 10, "lane_spacing": 10,
                       "altitude": 5, "duration": 120, "max_acceleration": 0.5, "corners": "smooth",
                       "yaw_rate": 0.3, "climb_speed": 1.0, "hold": 1.0},
        "reliability": {"initial": [0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72], "lambda0": 1.86e-4,
                        "beta": 3, "gamma": 323, "R_th": 0.6, "beta_factor": 10, "reading": "time_average",
                        "udot_ref_per_umax": 1.75599},
        "fdd": {"detection_delay": 1.0},
        "loss_of_control": {"max_attitude": 1.0, "max_position_error": 10.0, "max_unallocated": 1.0,
                            "unallocated_duration": 2.0},
        "cases": {"Nominal": {"policy": "Nominal"}, "B": {"policy": "B"}},
        "scenarios": {"fault_free": {"faults": [], "cases": ["Nominal", "B"]}},
    }


def test_state_columns_are_the_run_csvs(hamr_tool, tmp_path):
    assert hamr.STATE_COLUMNS == ("x", "y", "z", "phi", "theta", "psi", "vx", "vy", "vz", "p", "q", "r")
    out = tmp_path / "out"
    status, _, err = run_tool(hamr_tool, "mission", str(SHORT), "-o", str(out), "-q", "--no-plots")
    assert status == 0, err
    with open(out / "runs" / "faulty_B.csv", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    assert tuple(rows[0][1:13]) == hamr.STATE_COLUMNS
    run = hamr.fly(SHORT, "faulty", "B")
    assert run.state_columns == hamr.STATE_COLUMNS
    csv_state = np.array([[float(v) for v in row[1:13]] for row in rows[1:]])
    np.testing.assert_allclose(run.state, csv_state, rtol=1e-8, atol=1e-9)  # the CSV's 9 significant digits
    z = run.state[:, hamr.STATE_COLUMNS.index("z")]
    assert abs(np.median(z[len(z) // 4:len(z) // 2]) - 5.0) < 0.1  # the short mission's altitude, before the fault


def test_mission_as_a_dict_flies_as_its_file(tmp_path):
    d = short_mission_dict()
    path = tmp_path / "m.yaml"
    path.write_text(json.dumps(d), encoding="utf-8")  # JSON is YAML: the same mission as a file
    from_dict, from_file = hamr.fly(d, "fault_free", "B"), hamr.fly(path, "fault_free", "B")
    assert from_dict.table2 == from_file.table2
    np.testing.assert_array_equal(from_dict.state, from_file.state)
    assert d == short_mission_dict()  # the dict is not changed
    # numpy values are written as their lists.
    d["reliability"]["initial"] = np.array(d["reliability"]["initial"])
    assert hamr.fly(d, "fault_free", "B").table2 == from_file.table2


def test_a_bad_mission_dict_is_named_like_a_file():
    d = short_mission_dict()
    d["trajectory"]["duration"] = -1
    with pytest.raises(hamr.InputError) as info:
        hamr.fly(d)
    assert (info.value.file, info.value.element) == ("hamr mission dict", "trajectory.duration")
    d = short_mission_dict()
    d["cases"]["B"]["policy"] = "null"  # a str stays a str, not YAML's null
    with pytest.raises(hamr.InputError, match="null"):
        hamr.fly(d)
    d = short_mission_dict()
    d["gravity"] = float("nan")
    with pytest.raises(hamr.InputError, match="gravity"):
        hamr.fly(d)
    d = short_mission_dict()
    d["cases"]["huge"] = {"policy": "x" * (1 << 20)}
    with pytest.raises(hamr.InputError, match="is larger than the limit of 1048576 bytes for a YAML file"):
        hamr.fly(d)
    loop = []
    loop.append(loop)
    d = short_mission_dict()
    d["scenarios"]["fault_free"]["faults"] = loop
    with pytest.raises(hamr.InputError, match="nested deeper than 32 levels"):
        hamr.fly(d)
    for bad in ({1: 2}, {"gravity": object()}):
        with pytest.raises(TypeError):
            hamr.fly(bad)


def test_controller_is_the_missions_cascade_lqr():
    c = hamr.controller(SHORT)
    inner, outer = c["inner"], c["outer"]
    assert inner["states"] == ("z", "phi", "theta", "psi", "vz", "p", "q", "r")
    assert outer["inputs"] == ("phi_ref", "theta_ref")
    m, g, J = c["mass"], c["gravity"], c["inertia"]
    # (20): A_in = [[0 I4], [0 0]], B_in = [0; diag(1/m, 1/Jxx, 1/Jyy, 1/Jzz)].
    A_in = np.block([[np.zeros((4, 4)), np.eye(4)], [np.zeros((4, 8))]])
    B_in = np.vstack([np.zeros((4, 4)), np.diag([1 / m, 1 / J[0], 1 / J[1], 1 / J[2]])])
    np.testing.assert_array_equal(inner["A"], A_in)
    np.testing.assert_allclose(inner["B"], B_in, rtol=1e-15)
    # (23): A_o = [[0 I2], [0 0]], B_o = [[0 0], [0 0], [0 g], [-g 0]].
    np.testing.assert_array_equal(outer["B"], [[0, 0], [0, 0], [0, g], [-g, 0]])
    assert (inner["sample"], outer["sample"]) == (0.05, 0.25)
    np.testing.assert_allclose(c["hover"], [m * g, 0, 0, 0])
    for loop in (inner, outer):
        A, B, T = loop["A"], loop["B"], loop["sample"]
        # A is nilpotent (A^2 = 0): the zero-order hold is exactly Ad = I + A T, Bd = (I T + A T^2 / 2) B.
        n = A.shape[0]
        np.testing.assert_allclose(loop["Ad"], np.eye(n) + A * T, atol=1e-12)
        np.testing.assert_allclose(loop["Bd"], (np.eye(n) * T + A * T * T / 2) @ B, rtol=1e-9, atol=1e-15)
        # The DARE by fixed-point iteration and K = (R + Bd' P Bd)^-1 Bd' P Ad (Delta u = K e).
        Ad, Bd, Q, R = loop["Ad"], loop["Bd"], loop["Q"], loop["R"]
        P = Q.copy()
        for _ in range(20000):
            K = np.linalg.solve(R + Bd.T @ P @ Bd, Bd.T @ P @ Ad)
            P_next = Q + Ad.T @ P @ (Ad - Bd @ K)
            if np.max(np.abs(P_next - P)) < 1e-12 * np.max(np.abs(P)):
                break
            P = P_next
        np.testing.assert_allclose(loop["P"], P, rtol=1e-8)
        np.testing.assert_allclose(loop["K"], K, rtol=1e-7, atol=1e-10)
    np.testing.assert_allclose(hamr.controller(short_mission_dict())["inner"]["K"], inner["K"])


def test_run_repr_names_the_run_and_its_outcome():
    kept = hamr.fly(short_mission_dict(), "fault_free", "Nominal")
    assert repr(kept) == (f"<hamr.Run 'fault_free' 'Nominal': {len(kept.t)} samples over 120 s, R_S(t_f) "
                          f"{kept.R_s_tf:.3g}, RMS position error {kept.rms_position_error:.3g} m, kept control>")
    lost = hamr.fly(SHORT, "faulty", "A")  # Case A loses control after rotor 1 (tests/mission/data)
    assert lost.lost_control_at is not None
    assert repr(lost).startswith("<hamr.Run 'faulty' 'A': ")
    assert repr(lost).endswith(f"lost control at {lost.lost_control_at:.6g} s ({lost.lost_control_reason})>")


def test_campaign_runs_are_arrays_of_results_csv(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(f"mission: {SHORT_CAMPAIGN_MISSION}\nfault_sets: [[1], [2], [1, 2]]\nfault_times: [120]\n"
                    "policies: [Nominal, B]\n", encoding="utf-8")
    out = tmp_path / "out"
    summary = hamr.campaign(path, threads=2, output=out)
    runs = summary["results"]
    with open(out / "results.csv", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    assert list(runs) == header
    assert all(len(a) == summary["runs"] == 6 for a in runs.values())
    for k, name in enumerate(header):
        a = runs[name]
        for row, value in zip(rows, a):
            if a.dtype.kind in "if":
                assert (np.isnan(value) if row[k] == "" else value == float(row[k])), (name, row[k], value)
            else:
                assert value == row[k], (name, row[k], value)
    assert runs["index"].dtype == np.int64 and list(runs["index"]) == list(range(6))
    assert runs["acai"].dtype == np.float64
    assert runs["outcome"].dtype.kind == "U"
    # The cut set {1,2} of (47) is predicted uncontrollable and is lost under both cases.
    assert runs["fault_set"].dtype.kind == "U"  # rotor lists are text, even a campaign of single faults
    cut = runs["fault_set"] == "1+2"
    assert cut.sum() == 2 and set(runs["outcome"][cut]) == {"lost_control"}
