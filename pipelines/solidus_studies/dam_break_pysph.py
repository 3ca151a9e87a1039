"""The 2D dam break run by solidus-sph and by PySPH on the same particles: surge front and
residual column height against Martin & Moyce (1952) (their data: dam_break_experiments).

A code-to-code cross-check (docs/verification/sph-dam-break-cross-checks.md): it tells whether solidus-sph's lead over the
experiment is its own or shared by another implementation of the same model; it is not a
check of either against the experiment.

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_pysph \
      --tool build/tools/solidus-sph/solidus-sph --out runs/dam-break --figures docs/figures \
      [--cells 40 80] [--threads 2]

For each resolution a/cells: solidus-sph runs cases/dam-break/dam-break-2d.ini with --dp a/cells
to t = 0.35 s (tau = t sqrt(g/a) = 3.46, the last column-height point; the front reaches the end
wall at T = t sqrt(2g/a) = 3.8, the wave reflected there does not come back to the column
before t = 0.35 s); pysph_dam_break_2d runs PySPH's WCSPH scheme on the first snapshot of
that run. Writes <figures>/dam_break_pysph.csv (per code and resolution: the errors against
Martin & Moyce) and <figures>/dam_break_pysph.png (front and column height against time).
The column height of both codes is dam_break_column_height.column_top.
"""
import os
import subprocess
import sys

import numpy as np

from . import case_file
from .checkpoint_input import fail, fluid_snapshots, pyplot, run_tool, save_chart, write_table
from .dam_break_column_height import column_top, height_errors
from .dam_break_experiments import A, G, MM, MM_HEIGHT
from .dam_break_front import errors as front_errors
from .study_options import positive_int, study_arguments, threads

try:
    import h5py  # noqa: F401 (checkpoint_input.fluid_snapshots reads the checkpoints with it)
    import pysph  # noqa: F401 (pysph_dam_break_2d, run below, needs it)
except ImportError as e:
    sys.exit(f"dam_break_pysph: {e}: run it with Debian's /usr/bin/python3, python3-h5py and python3-pysph "
             "(pipelines/setup-debian.sh --benchmarks installs it)")

END_TIME = 0.35  # s


def solidus_series(path, dp):
    t, front, top = [], [], []
    for time, x, y in fluid_snapshots(path):
        t.append(time)
        front.append(x.max())
        top.append(column_top(x, y, dp))
    return np.array(t), np.array(front), np.array(top)


def pysph_series(path):
    try:
        d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    except (OSError, ValueError) as e:
        fail(f"{path}: not pysph_dam_break_2d's CSV (t_s, front_m, height_m) ({e})")
    return d[:, 0], d[:, 1], d[:, 2]


def errors(t, front, top, dp):
    """Relative errors against Martin & Moyce: the front at its T >= 1 points, the column height
    (top of the fluid plus half a spacing: the top of the column, not of its particles)."""
    return front_errors(t * np.sqrt(2 * G / A), front / A, MM), height_errors(t, top, dp)


def main():
    ap = study_arguments(__doc__)
    ap.add_argument("--cells", type=positive_int, nargs="+", default=[40, 80],
                    help="resolutions, cells per a = 0.1 m, i.e. dp = a/cells [1] [default 40 80]")
    ap.add_argument("--threads", type=threads, default=2,
                    help="OpenMP threads of each run, both codes [1] [default 2; 0: OpenMP's default]")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    case = case_file("dam-break", "dam-break-2d.ini")
    # The PySPH run is a module of this package, found as this one was (same PYTHONPATH, same folder).
    env = dict(os.environ, OMP_WAIT_POLICY="passive", OMP_NUM_THREADS=str(args.threads))
    rows, curves = [], []
    for cells in args.cells:
        dp = A / cells
        out = os.path.join(args.out, f"cross-check-{cells}.h5")
        run_tool([args.tool, "--config", case, "--dp", repr(dp), "--end-time", repr(END_TIME),
                        "--snapshot-interval", "0.005", "--threads", str(args.threads), "--output", out, "-q"],
                 env=env)
        pysph_csv = os.path.join(args.out, f"cross-check-{cells}-pysph.csv")
        run_tool([sys.executable, "-m", f"{__package__}.pysph_dam_break_2d", "--openmp",
                        "--from-checkpoint", out, "--tf", repr(END_TIME), "--csv", pysph_csv,
                        "-d", os.path.join(args.out, f"cross-check-{cells}-pysph"), "--disable-output", "-q"],
                 env=env, stdout=subprocess.DEVNULL)
        for code, series in (("solidus-sph", solidus_series(out, dp)), ("pysph", pysph_series(pysph_csv))):
            ef, eh = errors(*series, dp)
            late = MM_HEIGHT[:, 0] >= 2.0
            rows.append({"code": code, "cells_per_a": cells,
                         "front_mean_error": np.mean(ef), "front_max_abs_error": np.max(np.abs(ef)),
                         "height_mean_error_tau_lt_2": np.mean(eh[~late]),
                         "height_max_abs_error_tau_lt_2": np.max(np.abs(eh[~late])),
                         "height_mean_error_tau_ge_2": np.mean(eh[late]),
                         "height_max_abs_error_tau_ge_2": np.max(np.abs(eh[late]))})
            curves.append((code, cells, series, dp))
            print(rows[-1], flush=True)
    write_table(os.path.join(args.figures, "dam_break_pysph.csv"), rows, ".4f")

    plt = pyplot()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for code, cells, (t, front, top), dp in curves:
        style = "-" if code == "solidus-sph" else "--"
        label = f"{code}, a/{cells}"
        ax1.plot(t * np.sqrt(2 * G / A), front / A, style, label=label)
        ax2.plot(t * np.sqrt(G / A), (top + 0.5 * dp) / (2 * A), style, label=label)
    ax1.plot(MM[:, 0], MM[:, 1], "ko", label="Martin & Moyce 1952")
    ax2.plot(MM_HEIGHT[:, 0], MM_HEIGHT[:, 1], "ko", label="Martin & Moyce 1952")
    ax1.set_xlim(0, 3.5); ax1.set_ylim(0.8, 5)
    ax1.set_xlabel("T = t sqrt(2g/a)"); ax1.set_ylabel("Z = x/a"); ax1.set_title("surge front")
    ax2.set_xlim(0, 3.6); ax2.set_ylim(0, 1.05)
    ax2.set_xlabel("tau = t sqrt(g/a)"); ax2.set_ylabel("H = h/(2a)"); ax2.set_title("column height at the wall")
    for ax in (ax1, ax2):
        ax.legend(fontsize=8); ax.grid(alpha=0.3)
    fig.suptitle("2D dam break, same particles: solidus-sph and PySPH (WCSPH)")
    fig.tight_layout()
    save_chart(fig, os.path.join(args.figures, "dam_break_pysph.png"))


if __name__ == "__main__":
    sys.exit(main())
