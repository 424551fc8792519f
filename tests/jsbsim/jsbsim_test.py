#!/usr/bin/python3
"""Flies the JSBSim export in the real JSBSim and compares with propload's runtime.

usage: jsbsim_test.py PROPLOAD JSBSIM_SOURCE WORK_DIR TABLE.h5

1. Builds JSBSim from JSBSIM_SOURCE (build_jsbsim.sh: cached outside the clone; exit 77, ctest's
   skip, when the source is absent).
2. `propload export --format jsbsim TABLE.h5` and a test aircraft (testbed.py) held in the air.
3. Axial runs at several J and blade angles: JSBSim's thrust coefficient at every output record,
   and its thrust and power at equilibrium, against the runtime (propload.Table) at the J and
   blade angle JSBSim reports, converted to lbf and ft lbf/s here.
4. Inclined runs: the external reactions in JSBSim's body frame against the runtime's in-plane
   loads at (J, pitch, alpha, beta) turned into the body frame here (README, "Using propload in
   JSBSim"), within the table's interpolation-error estimate; and their directions: the normal
   force along the cross-flow, the moments of the README's axes section.
Prints the comparison tables; exit 0 when every check passes.
"""
import csv
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

import propload
import testbed

LBF = 4.4482216152605  # N
FT = 0.3048  # m
SLUG_PER_FT3 = 515.378818  # kg/m^3
NAME = "exported"

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def build_jsbsim(source):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "build_jsbsim.sh")
    done = subprocess.run(["bash", script, source], stdout=subprocess.PIPE, text=True)
    if done.returncode == 77:
        sys.exit(77)
    if done.returncode != 0:
        sys.exit(f"building JSBSim from {source} failed (exit {done.returncode})")
    return done.stdout.strip().splitlines()[-1]


def run_jsbsim(program, root, script, csv_path):
    done = subprocess.run([program, f"--root={root}", f"--script={script}",
                           f"--outputlogfile={csv_path}"], capture_output=True, text=True)
    if done.returncode != 0 or not os.path.exists(csv_path):
        sys.exit(f"JSBSim failed on {script}:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    with open(csv_path) as f:
        rows = list(csv.reader(f))
    header = [h.strip() for h in rows[0]]
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(header)}


def column(record, prop):
    """JSBSim's CSV captions: the property's full path (engine[0] printed as engine)."""
    for key in (prop, "/fdm/jsbsim/" + prop.replace("[0]", "")):
        if key in record:
            return record[key]
    raise KeyError(f"{prop} not in JSBSim's output ({sorted(record)[:40]})")


def export(propload_exe, table_path, work, root, aircraft, name, sense):
    """Exports the table for one sense and installs it in the JSBSim root with its aircraft."""
    out = os.path.join(work, "export", name)
    subprocess.run([propload_exe, "export", "--format", "jsbsim", table_path, out, "--name", name,
                    "--ixx-kgm2", "50", "--hub-location-m", "0,0,0", "--sense", str(sense)],
                   check=True)
    os.makedirs(f"{root}/engine", exist_ok=True)
    shutil.copy(f"{out}/{name}.xml", f"{root}/engine/")
    os.makedirs(f"{root}/aircraft/{aircraft}", exist_ok=True)
    shutil.copy(f"{out}/{name}_inclined_flow.xml", f"{root}/aircraft/{aircraft}/")
    testbed.write_aircraft(root, aircraft, name, sense)
    text = open(f"{out}/{name}.xml").read()
    return float(text.split('<diameter unit="IN">')[1].split("<")[0]) / 12.0  # ft


def main():
    propload_exe, source, work, table_path = sys.argv[1:5]
    program = build_jsbsim(source)
    shutil.rmtree(work, ignore_errors=True)
    root = os.path.join(work, "root")
    D_ft = export(propload_exe, table_path, work, root, "testbed", NAME, 1)
    export(propload_exe, table_path, work, root, "testbed_ccw", NAME + "_ccw", -1)
    D_m = D_ft * FT

    table = propload.Table(table_path)
    with h5py.File(table_path, "r") as f:
        twist = float(f.attrs["blade_angle_075R_at_zero_pitch"])
        steady = f["steady/coefficients"][()]
        error_max = f["steady/coefficients"].attrs["interpolation_error_relative_max"]
    ranges = steady.reshape(-1, 6).max(axis=0) - steady.reshape(-1, 6).min(axis=0)
    tolerance = error_max * ranges  # the table's own estimate of its interpolation error

    def runtime(J, blade_angle_deg, alpha=0.0, beta=0.0):
        return table.steady(J, np.radians(blade_angle_deg) - twist, alpha, beta)

    def power_for(J, blade_angle_deg, V, rho_si=1.112):
        """Motor power (W) whose equilibrium is near J (axial CP of the table)."""
        c, _ = runtime(J, blade_angle_deg)
        cp = -(math.pi ** 4 / 8) * c[3]
        n = V / (J * D_m)
        return cp * rho_si * n ** 3 * D_m ** 5

    V = 100.0  # m/s
    print(f"JSBSim {program}\ntable {table_path}, D = {D_m:.4f} m")
    print("\n== axial flow: JSBSim's FGPropeller against propload's runtime, at equilibrium ==")
    print(f"{'J':>7} {'blade':>7} {'rpm':>8} {'T JSBSim lbf':>14} {'T propload':>14} {'rel':>9} "
          f"{'P JSBSim ft lbf/s':>18} {'P propload':>14} {'rel':>9}")
    axial = [(0.65, 25.5), (0.8, 29.0), (0.95, 31.5), (1.1, 33.5), (0.9, 26.5), (1.15, 28.0)]
    for k, (J_target, blade) in enumerate(axial):
        script = testbed.write_run(root, "testbed", f"axial{k}", V, 0.0, 0.0,
                                   power_for(J_target, blade, V), blade, 15.0)
        r = run_jsbsim(program, root, script, f"{work}/axial{k}.csv")
        J = column(r, "propulsion/engine[0]/advance-ratio")
        angle = column(r, "propulsion/engine[0]/blade-angle")
        inside = (J >= 0.6) & (J <= 1.2)
        c, _ = runtime(J[inside], angle[inside])
        ct_ref = (math.pi ** 3 / 8) * c[:, 0]
        ct = column(r, "propulsion/engine[0]/thrust-coefficient")[inside]
        check(inside.sum() > 10 and np.max(np.abs(ct - ct_ref)) <= 1e-9 * np.max(np.abs(ct_ref)),
              f"axial{k}: thrust coefficient at {inside.sum()} records, max |dCT| = "
              f"{np.max(np.abs(ct - ct_ref)):.2e}")
        # Equilibrium: the last record (rpm steady).
        rpm = column(r, "propulsion/engine[0]/propeller-rpm")
        rho = column(r, "atmosphere/rho-slugs_ft3")[-1]
        n = rpm[-1] / 60.0
        c_end, flags = runtime(J[-1], angle[-1])
        T_ref = (math.pi ** 3 / 8) * c_end[0] * rho * n ** 2 * D_ft ** 4
        P_ref = -(math.pi ** 4 / 8) * c_end[3] * rho * n ** 3 * D_ft ** 5
        T = column(r, "propulsion/engine[0]/thrust-lbs")[-1]
        P = column(r, "propulsion/engine[0]/propeller-power-ftlbps")[-1]
        steady_rpm = abs(rpm[-1] - rpm[-2]) <= 1e-6 * rpm[-1]
        print(f"{J[-1]:7.4f} {angle[-1]:7.3f} {rpm[-1]:8.1f} {T:14.2f} {T_ref:14.2f} "
              f"{T / T_ref - 1:9.1e} {P:18.1f} {P_ref:14.1f} {P / P_ref - 1:9.1e}")
        check(steady_rpm and flags == 0 and abs(T / T_ref - 1) < 1e-6 and abs(P / P_ref - 1) < 1e-6,
              f"axial{k}: thrust and power at equilibrium (J {J[-1]:.4f}, blade {angle[-1]:.2f} deg)")

    def inclined_runs(aircraft, sense, cases):
        """Runs at (alpha, beta) in degrees; returns the body-frame reactions per case."""
        print(f"\n== inclined flow, sense {sense}: JSBSim's external reactions (body frame) "
              "against propload ==")
        print(f"{'alpha':>6} {'beta':>6} {'J':>6} | {'Y lbf':>9} {'ref':>9} | {'Z lbf':>9} "
              f"{'ref':>9} | {'M ft lbf':>10} {'ref':>10} | {'N ft lbf':>10} {'ref':>10}")
        blade, J_axial = 29.0, 0.9
        found = {}
        for k, (alpha_deg, beta_deg) in enumerate(cases):
            a, b = math.radians(alpha_deg), math.radians(beta_deg)
            name = f"{aircraft}_inclined{k}"
            script = testbed.write_run(root, aircraft, name, V, a, b,
                                       power_for(J_axial, blade, V * math.cos(a) * math.cos(b)),
                                       blade, 15.0)
            r = run_jsbsim(program, root, script, f"{work}/{name}.csv")
            get = lambda p: float(column(r, p)[-1])
            alpha, beta = get("aero/alpha-rad"), get("aero/beta-rad")
            J = get("propulsion/engine[0]/advance-ratio") / (math.cos(alpha) * math.cos(beta))
            # Sense -1 is the mirror image (y -> -y) of propload's propeller: the loads at
            # (alpha, -beta) with CFy, CMx, CMz of opposite sign.
            c, flags = runtime(J, get("propulsion/engine[0]/blade-angle"), alpha, sense * beta)
            if sense < 0:
                c = c * np.array([1, -1, 1, -1, 1, -1])
            coefficients = [get(f"propload/engine[0]/{n}") for n in ("CFy", "CFz", "CMy", "CMz")]
            for value, comp in zip(coefficients, (1, 2, 4, 5)):
                check(abs(value - c[comp]) <= tolerance[comp],
                      f"{name}: {propload.COMPONENTS[comp]} JSBSim {value:.6e} propload "
                      f"{c[comp]:.6e} (table error estimate {tolerance[comp]:.1e})")
            # Dimensional, in JSBSim's body frame (x forward, y right, z down), with the runtime's
            # normalisation: propload's y and z (left, up) are body -y and -z.
            rho_si = get("atmosphere/rho-slugs_ft3") * SLUG_PER_FT3
            n = get("propulsion/engine[0]/propeller-rpm") / 60.0
            force_scale = 0.5 * rho_si * (math.pi * n * D_m) ** 2 * math.pi * (D_m / 2) ** 2
            loads = c * np.array([force_scale] * 3 + [force_scale * D_m / 2] * 3)
            ref = {"Y": -loads[1] / LBF, "Z": -loads[2] / LBF,
                   "M": -loads[4] / (LBF * FT), "N": -loads[5] / (LBF * FT)}
            jsb = {"Y": get("forces/fby-external-lbs"), "Z": get("forces/fbz-external-lbs"),
                   "M": get("moments/m-external-lbsft"), "N": get("moments/n-external-lbsft")}
            print(f"{alpha_deg:6.1f} {beta_deg:6.1f} {J:6.3f} | {jsb['Y']:9.2f} {ref['Y']:9.2f} |"
                  f" {jsb['Z']:9.2f} {ref['Z']:9.2f} | {jsb['M']:10.2f} {ref['M']:10.2f} |"
                  f" {jsb['N']:10.2f} {ref['N']:10.2f}")
            bound = {"Y": tolerance[1] * force_scale / LBF, "Z": tolerance[2] * force_scale / LBF,
                     "M": tolerance[4] * force_scale * D_m / 2 / (LBF * FT),
                     "N": tolerance[5] * force_scale * D_m / 2 / (LBF * FT)}
            for key in "YZMN":
                check(abs(jsb[key] - ref[key]) <= bound[key],
                      f"{name}: body {key} JSBSim {jsb[key]:.2f} propload {ref[key]:.2f} "
                      f"(bound {bound[key]:.2f})")
            check(flags == 0 and abs(get("forces/fbx-external-lbs")) < 1e-9 and
                  abs(get("moments/l-external-lbsft")) < 1e-9,
                  f"{name}: inside the table; no external X force or rolling moment")
            # Directions: the in-plane force along the cross-flow, the in-plane part of the wind
            # relative to the body, -(v, w) in body axes.
            cross = np.array([-get("velocities/v-aero-fps"), -get("velocities/w-aero-fps")])
            force = np.array([jsb["Y"], jsb["Z"]])
            cosine = force @ cross / (np.linalg.norm(force) * np.linalg.norm(cross))
            check(cosine > 0.99, f"{name}: in-plane force along the cross-flow (cos = {cosine:.4f})")
            found[(alpha_deg, beta_deg)] = jsb
        return found

    cw = inclined_runs("testbed", 1, [(6.0, 0.0), (-6.0, 0.0), (0.0, 3.0), (0.0, -3.0),
                                      (5.0, 2.5), (8.0, -4.0)])
    ccw = inclined_runs("testbed_ccw", -1, [(6.0, 0.0), (0.0, 3.0), (5.0, 2.5)])

    print("\n== signs (README, axes and signs: CFz > 0 and CMz > 0 at alpha > 0; beta = alpha "
          "turned by 90 deg) ==")
    check(cw[(6.0, 0.0)]["Z"] < 0 and cw[(6.0, 0.0)]["N"] < 0,
          "sense 1, alpha +6: normal force up (body Z < 0), yawing moment nose left (N < 0)")
    check(cw[(-6.0, 0.0)]["Z"] > 0 and cw[(-6.0, 0.0)]["N"] > 0,
          "sense 1, alpha -6: normal force down (Z > 0), yawing moment nose right (N > 0)")
    check(cw[(0.0, 3.0)]["Y"] < 0 and cw[(0.0, 3.0)]["M"] < 0,
          "sense 1, beta +3 (wind from the right): side force to the left (Y < 0), pitching "
          "moment nose down (M < 0)")
    check(cw[(0.0, -3.0)]["Y"] > 0 and cw[(0.0, -3.0)]["M"] > 0,
          "sense 1, beta -3: side force to the right (Y > 0), pitching moment nose up (M > 0)")
    check(ccw[(6.0, 0.0)]["Z"] < 0 and ccw[(6.0, 0.0)]["N"] > 0,
          "sense -1, alpha +6: normal force up (Z < 0), yawing moment nose right (N > 0)")
    check(ccw[(0.0, 3.0)]["Y"] < 0 and ccw[(0.0, 3.0)]["M"] > 0,
          "sense -1, beta +3: side force to the left (Y < 0), pitching moment nose up (M > 0)")
    if failures:
        sys.exit(f"{len(failures)} check(s) failed")
    print("all checks passed")


if __name__ == "__main__":
    main()
