"""The module checks its arguments as the CLI checks its options (docs/python.md): paths may be
str, bytes or os.PathLike and never hold a NUL byte, whole numbers have the CLI's limits (a value
out of range is hamr.InputError, a ValueError, whatever its size; a wrong type is a TypeError), and
the CLI's checks before the work (memory, names, sensors) give the same messages."""
import pathlib
import warnings

import pytest

import hamr
from conftest import AIRFRAMES, MISSION, airframe, run_tool


@pytest.fixture()
def small_campaign(tmp_path):
    path = tmp_path / "campaign.yaml"
    path.write_text(f"mission: {MISSION}\nfault_sets: {{sets: [[1]]}}\nfault_times: [120.0]\npolicies: [B*]\n",
                    encoding="utf-8")
    return path


def test_paths_may_be_str_bytes_or_pathlike():
    quad = pathlib.Path(airframe("quad_x"))
    for p in (quad, str(quad), bytes(quad)):
        assert hamr.compile(p).name == "quad_x"
    with pytest.raises(TypeError):
        hamr.compile(3)


def test_a_nul_byte_in_a_path_is_an_input_error():
    # "quad_x.urdf\0.yaml" read only up to the NUL compiled quad_x.urdf silently.
    quad = airframe("quad_x")
    for call in (lambda p: hamr.compile(p), lambda p: hamr.fly(p), lambda p: hamr.campaign(p),
                 lambda p: hamr.read_ulog(p), lambda p: hamr.assess(p), lambda p: hamr.controller(p)):
        with pytest.raises(hamr.InputError, match="the path holds a NUL byte") as info:
            call(quad + "\0.yaml")
        assert isinstance(info.value, ValueError)
        assert info.value.file == quad + "\\x00.yaml"
        assert "\n" not in str(info.value)


def test_campaign_numbers_have_the_clis_limits(small_campaign, hamr_tool, tmp_path):
    status, _, err = run_tool(hamr_tool, "campaign", str(small_campaign), "--max-runs", str(10**12))
    assert status == 2 and "--max-runs: must lie in [0, 10000000]" in err
    for kwargs, message in [({"max_runs": 10**12}, "hamr.campaign: max_runs: must lie in [0, 10000000], got 1000000000000"),
                            ({"max_runs": -1}, "hamr.campaign: max_runs: must lie in [0, 10000000], got -1"),
                            ({"threads": 2**40}, "hamr.campaign: threads: must lie in [0, 1024], got 1099511627776"),
                            ({"threads": -1}, "hamr.campaign: threads: must lie in [0, 1024], got -1"),
                            ({"threads": 1.5}, "hamr.campaign: threads: 1.5 is not a whole number")]:
        with pytest.raises(hamr.InputError) as info:
            hamr.campaign(small_campaign, **kwargs)
        assert str(info.value) == message
        assert (info.value.file, info.value.element) == ("hamr.campaign", message.split(": ")[1])
    with pytest.raises(hamr.InputError, match=r"got '1" + "0" * 23 + r"\.\.\.' \(101 characters\)"):
        hamr.campaign(small_campaign, max_runs=10**100)
    for wrong in ("2", None, True):
        with pytest.raises(TypeError):
            hamr.campaign(small_campaign, threads=wrong)


def test_campaign_paths_and_output_as_pathlike(small_campaign, tmp_path):
    out = tmp_path / "out"
    summary = hamr.campaign(small_campaign, threads=1, output=out)
    assert summary["plan"]["runs"] == 1 and (out / "summary.json").exists()
    with pytest.raises(hamr.InputError, match="output: the path holds a NUL byte"):
        hamr.campaign(small_campaign, output=str(out) + "\0x")


def test_fly_arguments_are_input_errors(tmp_path):
    for step, message in [(float("nan"), "hamr.fly: integration_step: nan is not a finite number"),
                          (1e9, "hamr.fly: integration_step: must lie in"),
                          (0.1, "hamr.fly: integration_step: must not exceed controller.inner_sample")]:
        with pytest.raises(hamr.InputError, match=message):
            hamr.fly(MISSION, integration_step=step)
    with pytest.raises(hamr.InputError, match="hamr.compile: gravity: must lie in"):
        hamr.compile(airframe("quad_x"), gravity=1e6)


def test_the_clis_checks_before_the_work(tmp_path, hamr_tool):
    # The memory a campaign needs, refused before the plan is enumerated, as by the CLI.
    big = tmp_path / "big.yaml"
    big.write_text(f"mission: {MISSION}\nfault_sets: [[1]]\nfault_times: [120]\npolicies: [Nominal]\n"
                   "run_limit: 10000000\nrandom_initial_reliability: {samples: 9999999}\n", encoding="utf-8")
    with pytest.raises(hamr.InputError, match="GB of memory") as info:
        hamr.campaign(big)
    status, _, err = run_tool(hamr_tool, "campaign", str(big), "-o", str(tmp_path / "o"))
    assert status == 2 and err == f"hamr: error: {info.value}\n"
    # A name the one name rule refuses, with the CLI's message.
    text = MISSION.read_text(encoding="utf-8").replace("../../airframes", str(AIRFRAMES))
    bidi = tmp_path / "bidi.yaml"
    bidi.write_text(text.replace("  FT:  {policy", '  "F\\u202eT":  {policy'), encoding="utf-8")
    with pytest.raises(hamr.InputError, match=r"the name 'F\\u202eT' holds a bidirectional formatting character"):
        hamr.fly(bidi)
    # A sensors setting without a Kalman filter, named by its key.
    noisy = tmp_path / "noisy.yaml"
    noisy.write_text(text.replace("sensors: none ", "sensors: {type: imu_gnss, gyroscope: {noise_density: 1e-12, "
                                                    "random_walk: 0}} "), encoding="utf-8")
    with pytest.raises(hamr.InputError) as info:
        hamr.fly(noisy)
    assert info.value.element == "sensors" and "no steady-state Kalman filter" in info.value.problem


def test_sixteen_rotor_ring_flies_without_a_slow_run_warning(tmp_path):
    # The ring of tests/support/ring_urdf.hpp: 16 rotors, 56 833 structure terms, which made each
    # run about 10 times as long as the octorotor's (a RuntimeWarning). Its structure function is
    # now evaluated by its decision diagram (docs/compiler.md): no warning, the run flies.
    ring = tmp_path / "ring16.urdf"
    import math
    parts = ['<?xml version="1.0"?>\n<robot name="ring">\n  <link name="base_link"><inertial><origin xyz="0 0 0" '
             'rpy="0 0 0"/><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.02"/>'
             '</inertial></link>\n']
    for k in range(16):
        a = -2.0 * 3.14159265358979 * k / 16
        parts.append(f'  <joint name="j{k}" type="continuous"><origin xyz="{0.3 * math.cos(a):f} {0.3 * math.sin(a):f} 0" '
                     f'rpy="0 0 0"/><axis xyz="0 0 1"/><parent link="base_link"/><child link="r{k}"/></joint>\n'
                     f'  <link name="r{k}"><inertial><mass value="0.01"/><inertia ixx="1e-5" ixy="0" ixz="0" '
                     f'iyy="1e-5" iyz="0" izz="2e-5"/></inertial></link>\n  <gazebo><plugin name="m{k}" '
                     f'filename="librotors_gazebo_motor_model.so"><jointName>j{k}</jointName><turningDirection>'
                     f'{"cw" if k % 2 == 0 else "ccw"}</turningDirection><motorConstant>1e-5</motorConstant>'
                     '<momentConstant>0.016</momentConstant><maxRotVelocity>1000</maxRotVelocity></plugin></gazebo>\n')
    ring.write_text("".join(parts) + "</robot>\n", encoding="utf-8")
    text = MISSION.read_text(encoding="utf-8")
    text = text.replace("../../airframes/octo_ppnnppnn.urdf", str(ring))
    text = text.replace("[0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72]", "[" + ", ".join(["0.9"] * 16) + "]")
    text = text.replace("duration: 684 ", "duration: 150 ").replace("field_length: 60 ", "field_length: 20 ")
    text = text.replace("field_width: 50 ", "field_width: 10 ")
    mission = tmp_path / "ring.yaml"
    mission.write_text(text[:text.index("scenarios:")] + "scenarios:\n  fault_free: {faults: [], cases: [Nominal]}\n",
                       encoding="utf-8")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        hamr.fly(mission)
    slow = [w for w in caught if issubclass(w.category, RuntimeWarning)]
    assert slow == []
