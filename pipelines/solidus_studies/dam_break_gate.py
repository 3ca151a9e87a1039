"""Two side studies of the 2D dam break at dp = a/40 (docs/verification/sph-dam-break.md); explorations,
not checks:

 1. Is the front a few stray particles? For the plain case, the largest x of fluid particles
    with at least 3, 6 and 10 fluid neighbours within 2h, against the largest x of all, over
    the snapshots with T >= 1 (in dp).
 2. A gate: 3 wall layers against the column's face, 0.21 m tall, lifted at a constant speed
    from t = 0 (--boundary-plate, --plate-motion); the front's errors against both experiments,
    its speed dZ/dT over T = 2.4-3.2, the fluid particles moving up faster than 0.5 m/s in
    the first snapshot at or after t = 0.05 s (fluid dragged by the moving wall), and the
    residual column height against Martin & Moyce (dam_break_column_height's reading, 2-4 dp
    from the wall). The runs go on to t = 0.35 s (tau = 3.47) for the height; the front is read up to
    T = 3.4, where the experiments' data end.

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_gate \\
      --tool build/tools/solidus-sph/solidus-sph --out runs/dam-break --figures docs/figures \\
      [--speeds 1 2 4]

Writes <figures>/dam_break_gate.csv (one row per gate speed; speed 0 is the plain case) and
<figures>/dam_break_front_neighbours.csv (the neighbour check). About 40 s.
"""
import argparse
import os
import sys

import numpy as np

from . import case_file
from .checkpoint_input import csv_file, fluid_snapshots, run_tool, write_table
from .dam_break_column_height import column_top, height_errors
from .dam_break_experiments import A, G, KO, MM, MM_HEIGHT, compared
from .dam_break_front import errors
from .study_options import study_arguments

CELLS = 40
DP = A / CELLS
H = 1.3 * DP
END_TIME = 0.35  # s, tau = 3.47: past Martin & Moyce's last column height (as dam_break_pysph)
T_FRONT_END = 3.4  # the front is read up to here: the experiments' data end at T = 3.33


def front_shift(path, counts=(3, 6, 10)):
    """Largest (x_max - x_max of particles with >= n neighbours) / dp over snapshots with T >= 1."""
    worst = {n: 0.0 for n in counts}
    for t, x, y in fluid_snapshots(path):
        if not 1.0 <= t * np.sqrt(2 * G / A) <= T_FRONT_END:
            continue
        near = x > x.max() - 6 * H  # the tip and every neighbour of a particle within 4h of it
        tip = x > x.max() - 4 * H
        px, py = x[near], y[near]
        d2 = (px[tip[near]][:, None] - px[None, :]) ** 2 + (py[tip[near]][:, None] - py[None, :]) ** 2
        n = (d2 < (2 * H) ** 2).sum(axis=1) - 1
        for c in counts:
            xs = px[tip[near]][n >= c]
            shift = (x.max() - (xs.max() if xs.size else x.max() - 4 * H)) / DP
            worst[c] = max(worst[c], shift)
    return worst


def lifting_speed(text):
    """argparse type of --speeds: > 0 (0 is the plain case, run anyway; a gate moving down would
    run into the tank's floor)."""
    try:
        v = float(text)
    except ValueError:
        v = 0.0
    if not 0 < v < 1e3:
        raise argparse.ArgumentTypeError(f"'{text}': expected a lifting speed > 0 in m/s")
    return v


def main():
    ap = study_arguments(__doc__)
    ap.add_argument("--speeds", type=lifting_speed, nargs="+", default=[1.0, 2.0, 4.0],
                    help="the gate's lifting speeds [m/s] [default 1 2 4]")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    case = case_file("dam-break", "dam-break-2d.ini")
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    rows = []
    for v in [0.0] + args.speeds:
        out = os.path.join(args.out, f"dam-break-2d-{CELLS}-gate{v:g}.h5")
        gate = [] if v == 0 else ["--boundary-plate", f"{A} 0 {A + 3 * DP} 0.21",
                                  "--plate-motion", f"0 0 {v} 0 0 0 0 0",
                                  "--domain", f"-0.05 -0.05 0.55 {0.21 + v * END_TIME + 0.1}"]
        run_tool([args.tool, "--config", case, "--dp", str(DP), "--end-time",
                        str(END_TIME), "--snapshot-interval", "0.005", "--threads", "1",
                        "--output", out, "-q"] + gate, env=env)
        T, Z, up, times, top = [], [], None, [], []
        for t, x, y, vy in fluid_snapshots(out, "velocity/y"):
            times.append(t)
            top.append(column_top(x, y, DP))
            if t * np.sqrt(2 * G / A) <= T_FRONT_END:
                T.append(t * np.sqrt(2 * G / A))
                Z.append(x.max() / A)
            if up is None and t >= 0.05 - 1e-9:  # the first snapshot at or after 0.05 s
                up = int((vy > 0.5).sum())
        T, Z = np.array(T), np.array(Z)
        emm, eko = errors(T, Z, MM), errors(T, Z, KO)
        eh = height_errors(times, top, DP)
        early = MM_HEIGHT[:, 0] < 2.0
        late = compared(MM)[:, 0] >= 2.5
        speed = (np.interp(3.2, T, Z) - np.interp(2.4, T, Z)) / 0.8
        rows.append({"gate_speed_m_per_s": v, "mm_mean_abs_error": np.mean(np.abs(emm)),
                     "mm_max_abs_error": np.max(np.abs(emm)), "mm_signed_error_T_ge_2.5_min": np.min(emm[late]),
                     "mm_signed_error_T_ge_2.5_max": np.max(emm[late]),
                     "ko_mean_abs_error": np.mean(np.abs(eko)), "ko_max_abs_error": np.max(np.abs(eko)),
                     "front_speed_dZdT_2.4_3.2": speed, "fluid_rising_faster_than_0.5_at_0.05s": up,
                     "height_mean_error_tau_lt_2": np.mean(eh[early]),
                     "height_mean_error_tau_ge_2": np.mean(eh[~early])})
        print(rows[-1], flush=True)
        if v == 0:
            shift = front_shift(out)
            print("front shift (dp) when only particles with >= n neighbours count:", shift, flush=True)
            with csv_file(os.path.join(args.figures, "dam_break_front_neighbours.csv")) as w:
                w.writerow(["min_neighbours", "largest_front_shift_dp_T_ge_1"])
                for n, d in shift.items():
                    w.writerow([n, f"{d:.4g}"])
    write_table(os.path.join(args.figures, "dam_break_gate.csv"), rows)


if __name__ == "__main__":
    sys.exit(main())
