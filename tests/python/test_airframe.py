"""hamr.compile and hamr.Airframe against the paper's literal results for the
reference octorotor (Salazar et al. 2020: B_str eq. (29), controllable
quadrotors eq. (38), cut sets eq. (47), structure function eq. (40), Birnbaum
importance eq. (41), meshes of Fig. 3) and against the JSON report of the
same libraries for every shipped airframe; errors as the CLI reports them."""
import math

import numpy as np
import pytest

import hamr
from conftest import AIRFRAMES, SOURCE, airframe, run_tool, sets


@pytest.fixture(scope="module")
def octo():
    return hamr.compile(airframe("octo_ppnnppnn"), gravity=9.81)


def test_reference_octorotor(octo):
    assert octo.name == "octo_ppnnppnn"
    assert octo.rotor_count == 8
    assert octo.mass == pytest.approx(8.0, abs=1e-12)  # Table 1
    assert octo.gravity == 9.81
    d = 0.4 * math.cos(math.pi / 4)
    eq29 = np.array([
        [1, 1, 1, 1, 1, 1, 1, 1],
        [0, -d, -0.4, -d, 0, d, 0.4, d],
        [-0.4, -d, 0, d, 0.4, d, 0, -d],
        [0.015, 0.015, -0.015, -0.015, 0.015, 0.015, -0.015, -0.015],
    ])
    assert isinstance(octo.B_str, np.ndarray) and octo.B_str.shape == (4, 8)
    np.testing.assert_allclose(octo.B_str, eq29, atol=1e-12)
    assert octo.controllable_quadrotors == [(1, 3, 5, 7), (1, 4, 5, 8), (2, 3, 6, 7), (2, 4, 6, 8)]  # (38)
    assert octo.min_cut_sets(limit="unbounded") == [(1, 2), (3, 4), (5, 6), (7, 8)]  # (47)
    assert octo.meshes == [(1, 2, 5, 6), (3, 4, 7, 8)]
    assert octo.rbd_min_cut_sets == [(1, 2), (1, 6), (2, 5), (3, 4), (3, 8), (4, 7), (5, 6), (7, 8)]
    assert octo.healthy_controllable and octo.acai_healthy > 0
    assert octo.single_failure_controllable == [True] * 8  # no single-rotor cut set


def test_structure_function_is_eq40(octo):
    rng = np.random.default_rng(7)
    terms = octo.report()["rbd"]["structure_function"]
    for _ in range(20):
        R = rng.uniform(0.5, 1.0, 8)
        # (40) evaluated term by term from the report's polynomial.
        expected = sum(t["coefficient"] * np.prod([R[i - 1] for i in t["rotors"]]) for t in terms)
        assert octo.structure_function(R) == pytest.approx(expected, abs=1e-12)
    # On up/down states it is (39): 1 - prod over the path sets of (1 - prod X_i).
    for bits in range(256):
        X = np.array([(bits >> i) & 1 for i in range(8)], dtype=float)
        phi = 1.0 - np.prod([1.0 - np.prod([X[i - 1] for i in p]) for p in octo.rbd_path_sets])
        assert octo.structure_function(X) == phi


def test_birnbaum_is_eq41(octo):
    R = np.array([0.83, 0.95, 0.89, 0.97, 0.94, 1.0, 1.0, 0.72])  # Table 3's R^0
    I = octo.birnbaum(R)
    assert isinstance(I, np.ndarray) and I.shape == (8,)
    for i in range(8):  # R_S is multilinear: dR_S/dR_i = R_S(R_i = 1) - R_S(R_i = 0)
        up, down = R.copy(), R.copy()
        up[i], down[i] = 1.0, 0.0
        assert I[i] == pytest.approx(octo.structure_function(up) - octo.structure_function(down), abs=1e-12)


def test_assess(octo):
    controllable, acai, rank = octo.assess(range(1, 9))
    assert controllable and rank == 4 and acai == pytest.approx(octo.acai_healthy)
    assert octo.assess([3, 4, 5, 6, 7, 8])[0] is False  # {1,2} is a cut set (47)
    assert octo.assess([1, 3, 5, 7])[0] is True  # a controllable quadrotor (38)
    assert octo.assess([1, 3, 5, 7], limit="unbounded")[0] is True
    with pytest.raises(ValueError, match="rotor 9"):
        octo.assess([1, 9])
    with pytest.raises(ValueError, match="limit"):
        octo.min_path_sets(limit="maximum")


@pytest.mark.parametrize("path", sorted(AIRFRAMES.glob("*.urdf")), ids=lambda p: p.stem)
def test_sets_as_in_the_report(path):
    a = hamr.compile(str(path))
    j = a.report()
    assert a.name == j["name"] and a.rotor_count == j["rotor_count"]
    np.testing.assert_array_equal(a.B_str, np.array(j["B_str"]))
    np.testing.assert_array_equal(a.acai_single_failure, np.array(j["acai"]["single_failure"]))
    assert a.controllable_quadrotors == sets(j["controllable_quadrotors"])
    for limit in ("rated", "unbounded"):
        assert a.min_path_sets(limit) == sets(j["controllability"][limit]["min_path_sets"])
        assert a.min_cut_sets(limit=limit) == sets(j["controllability"][limit]["min_cut_sets"])
    assert a.meshes == sets(j["rbd"]["meshes"])
    # The verdict rule's band and boundary flags (docs/verdict_rule.md), in the report's order.
    assert a.margin == j["verdict_rule"]["margin"] and a.volume_tolerance == j["verdict_rule"]["volume_tolerance"]
    assert a.healthy_boundary == j["acai"]["healthy_boundary"]
    assert a.single_failure_boundary == j["acai"]["single_failure_boundary"]
    assert a.boundary_quadrotors == sets(j["boundary_quadrotors"])
    for limit in ("rated", "unbounded"):
        assert a.min_path_sets_boundary(limit) == j["controllability"][limit]["min_path_sets_boundary"]
        assert a.min_cut_sets_boundary(limit=limit) == j["controllability"][limit]["min_cut_sets_boundary"]
    assert a.rbd_path_sets == sets(j["rbd"]["path_sets"])
    for s in a.min_cut_sets() + a.controllable_quadrotors:
        assert list(s) == sorted(s) and all(1 <= r <= a.rotor_count for r in s)


def test_boundary_verdicts_of_the_pnpnpn_hexarotor():
    # Du et al. 2015: a PNPNPN hexarotor survives no single failure, its hover point is on the
    # boundary (ACAI exactly 0); by symmetry every rotor gets the same verdict (docs/verdict_rule.md).
    for name in ("hexa_pnpnpn", "hexa_pnpnpn_repr"):  # the second: positions written as repr(0.3*cos(a))
        a = hamr.compile(airframe(name))
        assert a.single_failure_controllable == [False] * 6, name
        assert a.single_failure_boundary == [True] * 6, name
        np.testing.assert_array_equal(a.acai_single_failure, np.zeros(6))
        assert a.min_cut_sets() == [(1,), (2,), (3,), (4,), (5,), (6,)], name
        assert a.min_cut_sets_boundary() == [True] * 6, name
        assert a.controllable_quadrotors == [], name
        assert a.boundary_quadrotors == [(1, 2, 4, 5), (1, 3, 4, 6), (2, 3, 5, 6)], name
        assert a.on_boundary([2, 3, 4, 5, 6]) and a.assess([2, 3, 4, 5, 6]) == (False, 0.0, 4)
        assert not a.on_boundary(range(1, 7)) and a.assess(range(1, 7))[0]
    # margin=0 is `hamr compile --margin 0`: exact verdicts on the file's doubles, where the last
    # digit decides (rotors 1-4 tolerable, 5 and 6 fatal): the report's own figures for the band.
    exact = hamr.compile(airframe("hexa_pnpnpn_repr"), margin=0.0)
    assert exact.margin == 0.0 and exact.report()["verdict_rule"]["margin_source"] == "--margin"
    assert exact.single_failure_controllable == [True, True, True, True, False, False]
    assert exact.single_failure_boundary == [False] * 6


def test_bad_arguments():
    quad = airframe("quad_x")
    for kwargs, message in [({"gravity": float("nan")}, "gravity: nan is not a finite number"),
                            ({"gravity": 1e6}, "gravity: must lie in"),
                            ({"margin": -1.0}, "margin: must lie in"),
                            ({"margin": float("inf")}, "margin: inf is not a finite number")]:
        with pytest.raises(ValueError, match=message):
            hamr.compile(quad, **kwargs)


def test_export(octo):
    name, text = octo.export("px4")
    assert name == "octo_ppnnppnn_px4.params"
    assert "1\t1\tCA_ROTOR_COUNT\t8\t6\n" in text
    with pytest.raises(hamr.InputError):
        octo.export("inav")
    # ArduPilot's custom mix: the .parm (FRAME_CLASS 15) and the script.
    files = octo.export_files("ardupilot")
    assert [f for f, _ in files] == ["octo_ppnnppnn_ardupilot.parm", "octo_ppnnppnn_ardupilot.lua"]
    assert "\nFRAME_CLASS 15\n" in files[0][1]


def test_export_mirrored_spins():
    # airframes/quad_x.urdf spins the mirror of PX4's quad X: refused in stock order unless asked.
    quad = hamr.compile(airframe("quad_x"))
    with pytest.raises(hamr.InputError, match="the spins are the mirror of PX4's quad X"):
        quad.export("px4")
    assert quad.export("px4", mirrored_spins=True)[0] == "quad_x_px4.params"
    assert quad.export("px4", motor_order="urdf")[0] == "quad_x_px4.params"


@pytest.mark.parametrize("bad", ["not_xml.urdf", "not_urdf.sdf", "missing.urdf"])
def test_input_errors_carry_the_cli_message(bad, hamr_tool, tmp_path):
    path = str(SOURCE / "tests" / "airframe" / "data" / bad)
    with pytest.raises(hamr.InputError) as info:
        hamr.compile(path)
    e = info.value
    assert isinstance(e, ValueError)
    assert str(e) == f"{e.file}: {e.element}: {e.problem}" or str(e) == f"{e.file}: {e.problem}"
    status, out, err = run_tool(hamr_tool, "compile", path, "-o", str(tmp_path / "out"))
    assert status == 2
    assert err == f"hamr: error: {e}\n"  # the CLI prints the same message after its prefix


def test_bad_gravity():
    with pytest.raises(ValueError):
        hamr.compile(airframe("quad_x"), gravity=0.0)
