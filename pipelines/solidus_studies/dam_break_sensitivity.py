"""Dam break at the default resolution (a/40): how the surge front's lead over Martin & Moyce
(1952) and Koshizuka & Oka (1996) depends on each numerical parameter of the model.

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_sensitivity \
      --tool build/tools/solidus-sph/solidus-sph --out runs/dam-break --figures docs/figures [--jobs 2]

Each run is cases/dam-break/dam-break-2d.ini with one or two options changed (one thread each,
--jobs runs side by side). Writes <figures>/dam_break_sensitivity.csv and
<figures>/dam_break_sensitivity.png: the mean signed error for T >= 1 against Monaghan's estimate of
the artificial viscosity's kinematic viscosity, nu_art = alpha c0 h / 8 in 2D (Monaghan 2005,
Rep. Prog. Phys. 68, 1703, section 4.2), with the resolution sweep's runs
(<figures>/dam_break_resolution.csv, written by dam_break_resolution) beside them.
"""
import csv
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import case_file
from .checkpoint_input import fail, pyplot, run_tool, save_chart, write_table
from .dam_break_experiments import A, G, KO, MM, compared
from .dam_break_front import errors, front, front_speed
from .study_options import positive_int, study_arguments

DEFAULT = {"alpha": 0.1, "sound-speed": 20.0, "h-factor": 1.3, "dp": A / 40}
# (label, options changed from the case file). The pairs with alpha * c0 = 2 m/s keep the
# artificial viscosity's nu_art and change only the compressibility.
RUNS = [
    ("default", {}),
    ("alpha 0.02", {"alpha": 0.02}),
    ("alpha 0.05", {"alpha": 0.05}),
    ("alpha 0.2", {"alpha": 0.2}),
    ("alpha 0.5", {"alpha": 0.5}),
    # At CFL 0.2 alpha 1 blows up: the acoustic-viscous time-step criterion does not grow with alpha.
    ("alpha 1, CFL 0.1", {"alpha": 1.0, "cfl": 0.1}),
    ("c0 10", {"sound-speed": 10.0}),
    ("c0 40", {"sound-speed": 40.0}),
    ("c0 40, alpha 0.05", {"sound-speed": 40.0, "alpha": 0.05}),
    ("c0 80, alpha 0.025", {"sound-speed": 80.0, "alpha": 0.025}),
    ("h 1.0 dp", {"h-factor": 1.0}),
    ("h 1.7 dp", {"h-factor": 1.7}),
    ("cubic spline", {"kernel": "cubic"}),
    ("symplectic", {"integrator": "symplectic"}),
    ("Molteni diffusion", {"density-diffusion": "molteni"}),
    ("Fourtakas diffusion", {"density-diffusion": "fourtakas"}),
    ("water's nu = 1e-6 m^2/s", {"viscosity": 1e-6}),
    ("no artificial viscosity with the walls", {"wall-viscosity-factor": 0.0}),
]


def nu_art(p):
    return p["alpha"] * p["sound-speed"] * p["h-factor"] * p["dp"] / 8.0


def run(tool, out_dir, index, label, changed):
    out = os.path.join(out_dir, f"dam-break-2d-sensitivity-{index}.h5")
    cmd = [tool, "--config", case_file("dam-break", "dam-break-2d.ini"),
           "--end-time", str(3.4 / np.sqrt(2 * G / A)), "--snapshot-interval", "0.005", "--threads", "1",
           "--timing", out + ".timing.csv", "--output", out, "-q"]
    for k, v in changed.items():
        cmd += [f"--{k}", str(v)]
    run_tool(cmd, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    T, Z, timing = front(out, out + ".timing.csv")
    emm, eko = errors(T, Z, MM), errors(T, Z, KO)
    p = dict(DEFAULT, **{k: v for k, v in changed.items() if k in DEFAULT})
    row = {"run": label, "options": " ".join(f"--{k} {v}" for k, v in changed.items()),
           "alpha": p["alpha"], "sound_speed_m_s": p["sound-speed"], "h_factor": p["h-factor"],
           "nu_art_m2_s": nu_art(p), "steps": int(timing["steps"]), "wall_time_s": timing["wall_time"],
           "mm_mean_error": np.mean(emm), "mm_mean_abs_error": np.mean(np.abs(emm)), "mm_max_abs_error": np.max(np.abs(emm)),
           "mm_error_T_ge_2.3": np.max(np.abs(emm[compared(MM)[:, 0] >= 2.3])),
           "ko_mean_error": np.mean(eko), "ko_mean_abs_error": np.mean(np.abs(eko)), "ko_max_abs_error": np.max(np.abs(eko)),
           "front_speed_dZdT_T_2.3_3.1": front_speed(T, Z)}
    print(f"{label}: mean error vs Martin & Moyce {100 * row['mm_mean_error']:+.1f} %, "
          f"mean |error| {100 * row['mm_mean_abs_error']:.1f} %, "
          f"max {100 * row['mm_max_abs_error']:.1f} %", flush=True)
    return row


def main():
    ap = study_arguments(__doc__)
    ap.add_argument("--jobs", type=positive_int, default=2, help="runs at once, one thread each [1] [default 2]")
    ap.add_argument("--plot-only", action="store_true",
                    help="redraw the chart from <figures>/dam_break_sensitivity.csv, run nothing (--tool and "
                         "--out are still required but unused) [default: off]")
    args = ap.parse_args()
    table = os.path.join(args.figures, "dam_break_sensitivity.csv")
    if args.plot_only:
        try:
            with open(table) as f:
                rows = [{k: (v if k in ("run", "options") else float(v)) for k, v in r.items()}
                        for r in csv.DictReader(f)]
        except (OSError, ValueError, TypeError, AttributeError) as e:
            fail(f"{table}: cannot read the study's CSV, as this script writes it ({e})")
        if not rows or "nu_art_m2_s" not in rows[0]:
            fail(f"{table}: no rows with nu_art_m2_s: expected the CSV this script writes")
        return plot(rows, args.figures)
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    with ThreadPoolExecutor(args.jobs) as pool:
        rows = list(pool.map(lambda a: run(args.tool, args.out, a[0], *a[1]), enumerate(RUNS)))
    print(f"Martin & Moyce: dZ/dT = {front_speed(MM[:, 0], MM[:, 1]):.3f} over T = 2.3-3.1")
    write_table(table, rows)
    plot(rows, args.figures)


def plot(rows, figures):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.8, 4.6))
    groups = [("alpha", lambda r: r["run"].startswith("alpha") or r["run"] == "default", "o", "alpha 0.02-1 (c0 20; alpha 1 at CFL 0.1)"),
              ("c0", lambda r: r["run"] in ("c0 10", "c0 40"), "s", "c0 10, 40 m/s (alpha 0.1)"),
              ("same nu_art", lambda r: "alpha 0.0" in r["run"] and r["run"].startswith("c0"), "D",
               "c0 40, 80 m/s at alpha c0 = 2 m/s"),
              ("h", lambda r: r["run"].startswith("h "), "^", "h = 1.0, 1.7 dp"),
              ("other", lambda r: r["run"] in ("cubic spline", "symplectic", "water's nu = 1e-6 m^2/s"), "x",
               "cubic spline; symplectic; water's nu = 1e-6 m^2/s"),
              ("walls", lambda r: r["run"] == "no artificial viscosity with the walls", "v",
               "no artificial viscosity with the walls"),
              ("diffusion", lambda r: r["run"].endswith("diffusion"), "+", "Molteni, Fourtakas diffusion")]
    for _, member, marker, label in groups:
        rs = [r for r in rows if member(r)]
        ax.plot([r["nu_art_m2_s"] for r in rs], [100 * r["mm_mean_error"] for r in rs], marker,
                ls="none", ms=7, mfc="none" if marker != "x" else None, label=label)
    resolution = os.path.join(figures, "dam_break_resolution.csv")
    if os.path.exists(resolution):  # the sweep's errors are absolute, but every one of its runs leads
        with open(resolution) as f:
            res = list(csv.DictReader(f))
        ax.plot([0.1 * 20 * 1.3 * float(r["dp_m"]) / 8 for r in res],
                [100 * float(r["mm_mean_abs_error"]) for r in res], "k*-", ms=8,
                label="dp = a/20 ... a/120 (alpha 0.1, c0 20)")
        for r in res:
            ax.annotate(f"a/{r['cells_per_a']}", (0.1 * 20 * 1.3 * float(r["dp_m"]) / 8,
                                                   100 * float(r["mm_mean_abs_error"])), fontsize=7)
    ax.axhline(5, color="k", lw=0.8, ls=":", label="+-5 %")
    ax.axhline(-5, color="k", lw=0.8, ls=":")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("artificial viscosity nu_art = alpha c0 h / 8 [m^2/s]")
    ax.set_ylabel("mean front error vs Martin & Moyce, T >= 1 [%] (> 0: leads)")
    ax.set_title("2D dam break (a/40 unless marked): front lead against nu_art")
    ax.legend(fontsize=7); ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    save_chart(fig, os.path.join(figures, "dam_break_sensitivity.png"))


if __name__ == "__main__":
    sys.exit(main())
