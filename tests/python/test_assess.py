"""hamr.assess: the reliability assessment of a PX4 flight log from Python,
as `hamr assess` makes it (docs/assess.md): numpy arrays and the report of
the public SITL log, a mission's own ULog (hamr mission --ulog) giving that
run's R_S(t_f), os.PathLike arguments, and hamr.InputError for bad input."""
import math

import numpy as np
import pytest

import hamr
from conftest import AIRFRAMES, MISSION, SOURCE, read_json, run_tool

DATA = SOURCE / "tests" / "flightlog" / "data"
SITL = DATA / "sample_px4_events.ulg"
VTOL = DATA / "sample_log_small.ulg"


def test_sitl_log_from_its_own_parameters():
    a = hamr.assess(SITL)  # a pathlib.Path: os.PathLike
    assert a.rotors == 4
    n = a.t.shape[0]
    assert n > 100
    assert a.R.shape == (n, 4) and a.thrusts.shape == (n, 4) and a.R_S.shape == (n,)
    assert np.all(np.diff(a.t) > 0) and a.t[0] >= 0
    assert np.all(np.diff(a.R, axis=0) <= 0)  # reliabilities only fall
    assert 0 < a.R_S_tf <= 1 and math.isfinite(a.R_S_tf)
    assert a.R_S[-1] == a.R_S_tf
    assert list(a.R_tf) == list(a.R[-1])
    assert len(a.t_m) == 4
    assert a.report["airframe"]["source"] == "log parameters"
    assert a.report["flight_interval"]["segments"] == 1
    assert a.report["thrusts"]["topic"] == "actuator_motors"
    assert a.summary.startswith("assess ")


def test_vtol_needs_an_airframe_and_its_motors():
    with pytest.raises(hamr.InputError) as e:
        hamr.assess(str(VTOL))
    assert e.value.element == "CA_ROTOR_COUNT" and "--airframe" in e.value.problem
    a = hamr.assess(VTOL, airframe=AIRFRAMES / "quad_x.urdf", motors=[5, 6, 7, 8], resample=20)
    assert a.report["thrusts"]["channels"] == [5, 6, 7, 8]
    assert a.report["samples"]["resample_hz"] == 20
    assert 0 < a.R_S_tf <= 1


@pytest.mark.parametrize("kwargs, element", [
    ({"motors": [1, 2, 3, 13]}, "--motors"),
    ({"motors": [1, 2]}, "--motors"),
    ({"resample": 0}, "--resample"),
    ({"initial": [1, 1]}, "--initial"),
    ({"initial": [1, 1, 1, 2]}, "--initial"),
])
def test_bad_arguments(kwargs, element):
    with pytest.raises(hamr.InputError) as e:
        hamr.assess(SITL, **kwargs)
    assert e.value.element == element
    assert isinstance(e.value, ValueError)


def test_a_missions_own_ulog(tmp_path, hamr_tool):
    # The reference mission shortened to 120 s over a 20 m x 10 m field, its fault-free Nominal run.
    text = MISSION.read_text().replace("../../airframes/", str(AIRFRAMES) + "/")
    text = text.replace("duration: 684 ", "duration: 120 ").replace("field_length: 60 ", "field_length: 20 ")
    text = text.replace("field_width: 50 ", "field_width: 10 ")
    text = text[:text.index("\nscenarios:")] + "\nscenarios:\n  fault_free:\n    faults: []\n    cases: [Nominal]\n"
    mission = tmp_path / "mission.yaml"
    mission.write_text(text)
    status, _, err = run_tool(hamr_tool, "mission", str(mission), "-o", str(tmp_path / "out"), "--ulog", "--no-plots", "-q")
    assert status == 0, err
    want = read_json(tmp_path / "out" / "table2.json")["fault_free"]["Nominal"]["R_s_tf"]
    initial = [0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72]
    a = hamr.assess(tmp_path / "out" / "runs" / "fault_free_Nominal.ulg", mission=mission, initial=initial)
    assert abs(a.R_S_tf - want) / want < 0.02
    assert a.t.shape == (2400,)  # 120 s at the inner sample of 0.05 s
    assert list(a.R0) == initial
