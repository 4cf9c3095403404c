#!/usr/bin/env python3
"""Compares the noisy flights of noise_study.yaml with the exact-state ones.

    build/bin/hamr mission examples/octorotor_reference/noise_study.yaml -o out/noise
    python3 examples/octorotor_reference/compare_noise_study.py out/noise/table2.json [REFERENCE.json]

For every case and scenario: the range over the seeds of the relative change
of R_S(t_f) and the largest relative change of a rotor's t_m against the
exact-state flight (a t_m after t_f counts as t_f, as in `hamr calibrate`).
With a second file, each noisy run is compared with the same seed's run of
that file instead (e.g. the study flown with half the inner sample).
"""
import json
import sys


def t_m_value(t, t_f):
    return t_f if t is None else t


def compare(run, ref, t_f):
    d_rs = run["R_s_tf"] / ref["R_s_tf"] - 1.0
    d_tm = 0.0
    for a, b in zip(run["t_m"], ref["t_m"]):
        if isinstance(a, str) or isinstance(b, str):  # "faulty"
            continue
        d_tm = max(d_tm, abs(t_m_value(a, t_f) / t_m_value(b, t_f) - 1.0))
    return d_rs, d_tm


def main():
    runs = json.load(open(sys.argv[1]))
    refs = json.load(open(sys.argv[2])) if len(sys.argv) > 2 else None
    t_f = 684.0
    outside = total = 0
    print("| scenario | case | R_S(t_f) change (min, max) | largest t_m change | lost control |")
    print("|---|---|---|---|---|")
    for scenario, exact in (("fault_free", "exact_fault_free"), ("faulty", "exact_faulty")):
        for case in ("Nominal", "B*", "FT"):
            d_rs, d_tm, lost = [], [], 0
            for seed in range(1, 21):
                name = f"{scenario}_s{seed}"
                ref = (refs[name] if refs else runs[exact])[case]
                r, t = compare(runs[name][case], ref, t_f)
                d_rs.append(r)
                d_tm.append(t)
                lost += runs[name][case]["lost_control_at"] is not None
                total += 1
                outside += abs(r) > 0.25 or t > 0.10
            print(f"| {scenario} | {case} | {min(d_rs):+.1%}, {max(d_rs):+.1%} | {max(d_tm):.1%} | {lost} |")
    print(f"\n{total} runs, {outside} outside 25 % of R_S(t_f) or 10 % of a t_m")


if __name__ == "__main__":
    main()
