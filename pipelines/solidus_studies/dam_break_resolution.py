"""Dam break at several resolutions: surge front against Martin & Moyce (1952) and Koshizuka &
Oka (1996) (their data: dam_break_experiments), error against wall time.

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_resolution \
      --tool build/tools/solidus-sph/solidus-sph --out runs/dam-break --figures docs/figures \
      [--threads 1] [--cells 20 40 60 80 120] [--dimension 2]

Writes <figures>/dam_break_front.png (front against time, each resolution, both experiments),
<figures>/dam_break_error_vs_wall_time.png and <figures>/dam_break_resolution.csv (the numbers);
with --dimension 3, the same names with dam_break_3d_. Each run: cases/dam-break/dam-break-2d.ini
(or -3d.ini) with --dp a/cells. The 3D tank is 4a long: reference points beyond Z = 3.9 (the
front at its end wall) are left out there.
"""
import os
import sys

import numpy as np

from . import case_file
from .checkpoint_input import csv_file, pyplot, run_tool, save_chart, write_table
from .dam_break_experiments import A, G, KO, MM, MM_EARLY, compared
from .dam_break_front import errors, front, front_speed
from .study_options import positive_int, study_arguments, threads


def main():
    ap = study_arguments(__doc__)
    ap.add_argument("--threads", type=threads, default=1, help="OpenMP threads of each run [1] [default 1]")
    ap.add_argument("--cells", type=positive_int, nargs="+", default=[20, 40, 60, 80, 120],
                    help="resolutions, cells per a = 0.1 m, i.e. dp = a/cells [1] [default 20 40 60 80 120]")
    ap.add_argument("--dimension", type=int, choices=[2, 3], default=2, help="2 or 3 [default 2]")
    args = ap.parse_args()
    name = "dam_break" if args.dimension == 2 else "dam_break_3d"
    max_z = np.inf if args.dimension == 2 else 3.9
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    case = case_file("dam-break", f"dam-break-{args.dimension}d.ini")
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    rows, curves = [], []
    for cells in args.cells:
        out = os.path.join(args.out, f"dam-break-{args.dimension}d-{cells}.h5")
        run_tool([args.tool, "--config", case, "--dp", str(A / cells), "--end-time",
                        str(3.4 / np.sqrt(2 * G / A)), "--snapshot-interval", "0.005",
                        "--threads", str(args.threads), "--timing", out + ".timing.csv", "--output", out, "-q"],
                 env=env)
        T, Z, timing = front(out, out + ".timing.csv")
        emm, eko = errors(T, Z, MM, max_z), errors(T, Z, KO, max_z)
        rows.append({"cells_per_a": cells, "dp_m": A / cells, "particles": int(timing["particles"]),
                     "fluid_particles": int(timing["fluid_particles"]), "steps": int(timing["steps"]),
                     "wall_time_s": timing["wall_time"], "threads": int(timing["threads"]),
                     "mm_mean_abs_error": np.mean(np.abs(emm)), "mm_max_abs_error": np.max(np.abs(emm)),
                     "mm_error_T_ge_2.3": np.max(np.abs(emm[compared(MM, max_z)[:, 0] >= 2.3])),
                     "ko_mean_abs_error": np.mean(np.abs(eko)), "ko_max_abs_error": np.max(np.abs(eko)),
                     "front_speed_T_2.3_3.1": front_speed(T, Z, max_z)})
        curves.append((cells, T, Z))
        print(rows[-1], flush=True)
    # Results go through a temporary file and a rename: an interrupted run leaves the old ones.
    write_table(os.path.join(args.figures, f"{name}_resolution.csv"), rows)
    with csv_file(os.path.join(args.figures, f"{name}_front.csv")) as w:
        w.writerow(["cells_per_a", "T", "Z"])
        for cells, T, Z in curves:
            for t, z in zip(T, Z):
                w.writerow([cells, f"{t:.5f}", f"{z:.5f}"])

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for cells, T, Z in curves:
        ax.plot(T, Z, label=f"SPH, dp = a/{cells}")
    ax.plot(MM[:, 0], MM[:, 1], "ko", label="Martin & Moyce 1952")
    ax.plot(MM_EARLY[:, 0], MM_EARLY[:, 1], "ko", mfc="none")
    ax.plot(KO[:, 0], KO[:, 1], "rs", label="Koshizuka & Oka 1996")
    Tr = np.linspace(0, 1.6, 20)
    ax.plot(Tr, 1 + 2 * Tr, "k:", label="shallow water bound 1 + 2T")
    ax.set_xlim(0, 3.5); ax.set_ylim(0.8, 5)
    ax.set_xlabel("T = t sqrt(2g/a)"); ax.set_ylabel("Z = x/a")
    ax.set_title(f"{args.dimension}D dam break: surge front")
    ax.legend(); ax.grid(alpha=0.3)
    fig.tight_layout()
    save_chart(fig, os.path.join(args.figures, f"{name}_front.png"))

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    wall = [r["wall_time_s"] for r in rows]
    ax.loglog(wall, [r["mm_mean_abs_error"] for r in rows], "o-", label="mean |error| vs Martin & Moyce, T >= 1")
    ax.loglog(wall, [r["mm_max_abs_error"] for r in rows], "s--", label="max |error| vs Martin & Moyce, T >= 1")
    ax.loglog(wall, [r["ko_mean_abs_error"] for r in rows], "^-", label="mean |error| vs Koshizuka & Oka, T >= 1")
    for r in rows:
        ax.annotate(f"a/{r['cells_per_a']}", (r["wall_time_s"], r["mm_mean_abs_error"]))
    ax.axhline(0.05, color="k", lw=0.8, ls=":", label="5 % target")
    ax.set_xlabel(f"wall time [s] ({rows[0]['threads']} thread(s), shared 2-core machine)")
    ax.set_ylabel("relative front error")
    ax.set_title(f"{args.dimension}D dam break: front error against wall time")
    ax.legend(fontsize=8); ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    save_chart(fig, os.path.join(args.figures, f"{name}_error_vs_wall_time.png"))


if __name__ == "__main__":
    sys.exit(main())
