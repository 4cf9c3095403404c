#!/usr/bin/env python3
"""The reference octorotor from Python: compile it, print its cut sets and
controllable quadrotors, fly the faulty scenario (rotor 1 blocked at 120 s)
under case B*, and plot R_S and the rotor thrusts to a PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/octorotor.py [-o out/python/octorotor.png]

(Debian's python3 with python3-numpy and python3-matplotlib; docs/python.md.)
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import hamr  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="out/python/octorotor.png", help="PNG file to write")
    args = parser.parse_args()

    a = hamr.compile(str(ROOT / "airframes" / "octo_ppnnppnn.urdf"), gravity=9.81)
    print(f"{a.name}: {a.rotor_count} rotors, {a.mass:.3g} kg, ACAI {a.acai_healthy:.4g} N")
    print("controllable quadrotors (38):", a.controllable_quadrotors)
    print("minimal cut sets, unbounded thrust (47):", a.min_cut_sets(limit="unbounded"))
    print("minimal cut sets, rated thrust:", a.min_cut_sets(limit="rated"))
    print("meshes:", a.meshes)

    run = hamr.fly(str(ROOT / "examples" / "octorotor_reference" / "mission.yaml"), scenario="faulty", case="B*")
    lost = "kept control" if run.lost_control_at is None else f"lost control at {run.lost_control_at:.2f} s"
    print(f"faulty / B*: R_S(t_f) = {run.R_s_tf:.4f}, {lost}, rotors declared faulty {run.faulty}, "
          f"RMS position error {run.rms_position_error:.3f} m")

    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    top.plot(run.t, run.R_S)
    top.set_ylabel("R_S")
    top.set_title(f"{a.name}, faulty scenario, case B*")
    for i in range(a.rotor_count):
        bottom.plot(run.t, run.thrusts[:, i], label=f"u{i + 1}", linewidth=0.8)
    bottom.set_xlabel("t [s]")
    bottom.set_ylabel("thrust [N]")
    bottom.legend(ncol=4, fontsize="small")
    out = pathlib.Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
