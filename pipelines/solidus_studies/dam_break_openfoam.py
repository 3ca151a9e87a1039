"""The 2D dam break by a finite-volume Navier-Stokes solver with a volume of fluid (OpenFOAM's
interFoam, Debian's openfoam 1912): an independent method's surge front and column height, for
docs/verification/sph-dam-break-cross-checks.md.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_openfoam --out runs/openfoam \
        --figures docs/figures [--cells 20 40 80] [--walls slip noSlip] [--plot-only]

Why: the SPH front leads Martin & Moyce by more as the resolution grows (docs/verification/sph-dam-break.md). Is that
lead SPH's, or does any converged solution of the flow's equations lead the experiment? interFoam
shares no code and no discretisation with SPH: a fixed grid, a sharp interface (MULES), water and
air both solved, incompressible. Same scene as cases/dam-break/dam-break-2d.ini: a column a = 0.1 m
wide and 2a high at the left wall of a tank 5a long and 3a high (open at the top), released at
t = 0, g = 9.80665 m/s^2. Water rho 1000 kg/m^3, nu 1e-6 m^2/s; air rho 1 kg/m^3, nu 1.48e-5 m^2/s;
surface tension 0.07 N/m; laminar. Walls "slip" (the inviscid flow SPH's artificial viscosity
approximates) or "noSlip" (the experiment's).

Each run: a grid of square cells a/cells, to t = 0.35 s, fields every 0.005 s. The front is the
largest x at which the water fraction crosses 0.5 along any row of cells (linear between cell
centres); the column height H is read 5-10 mm from the left wall (solidus-sph reads its
column 2-4 dp = 5-10 mm from the wall at a/40) as the top of the water connected to the floor
(where the fraction first falls through 0.5 going up), and H_water as all the water above that
spot (the fraction summed over the cells), each averaged over the cell columns there. Writes
<figures>/dam_break_openfoam.csv (the errors, one row per run), <figures>/dam_break_openfoam_front.csv (T, Z, H of each run) and
<figures>/dam_break_openfoam.png (the fronts, the experiments, and solidus-sph's a/40 and a/120
fronts), and <figures>/dam_break_openfoam_vs_sph.csv (each solidus-sph front of the resolution
sweep, <figures>/dam_break_front.csv, against the finest grid of each wall condition, T = 1-3.4)
when the sweep's curves are there. It also prints each run's column height read in bands of
distance from the wall (--height-bands), and the front of any other solidus-sph run of the case
against the finest grids (--sph-checkpoints).
"""
import argparse
import os
import shutil

import numpy as np

from .checkpoint_input import csv_file, pyplot, save_chart, write_table
from .dam_break_column_height import height_errors
from .dam_break_experiments import A, G, KO, MM, MM_EARLY, MM_HEIGHT, compared
from .dam_break_front import errors, front_curve, front_speed
from .interfoam import read_alpha, run, write, write_case, write_times
from .study_options import parse_bands, positive_int

LENGTH, HEIGHT = 5 * A, 3 * A  # tank, m
END_TIME, WRITE_INTERVAL = 0.35, 0.005  # s

def write_dam_break(case, cells, walls, max_courant):
    """The dam break: the tank, and a setFieldsDict that fills the column x < a, y < 2a."""
    nx, ny = write_case(case, LENGTH, HEIGHT, A / cells, walls, max_courant, END_TIME, WRITE_INTERVAL)
    write(case, "system/setFieldsDict", "dictionary", f"""
defaultFieldValues ( volScalarFieldValue alpha.water 0 );
regions ( boxToCell {{ box (0 0 -1) ({A} {2 * A} 1); fieldValues ( volScalarFieldValue alpha.water 1 ); }} );
""")
    return nx, ny


def front_x(alpha, dx):
    """The largest x at which a row's water fraction falls through 0.5, linear between centres."""
    best = 0.0
    xc = (np.arange(alpha.shape[1]) + 0.5) * dx
    for row in alpha:
        wet = np.nonzero(row >= 0.5)[0]
        if wet.size == 0:
            continue
        i = wet[-1]
        if i + 1 < row.size:
            x = xc[i] + dx * (row[i] - 0.5) / (row[i] - row[i + 1])
        else:
            x = LENGTH
        best = max(best, x)
    return best


def column_height(alpha, dx, band=(5.0, 10.0)):
    """Water depth band[0]-band[1] mm from the left wall (by default 5-10 mm), two ways, each the
    mean over the cell columns whose centres lie there:
    the top of the water connected to the floor (where the fraction first falls through 0.5 going
    up, linear between centres: what solidus-sph's column_top reads), and the fraction summed
    over the column's cells (all the water above that spot, droplets and film included)."""
    xc = (np.arange(alpha.shape[1]) + 0.5) * dx
    band = np.nonzero((xc >= 1e-3 * band[0]) & (xc <= 1e-3 * band[1]))[0]
    tops = []
    for i in band:
        col = alpha[:, i]
        dry = np.nonzero(col < 0.5)[0]
        j = dry[0] if dry.size else col.size
        tops.append(0.0 if j == 0 else (j - 0.5) * dx + (dx * (col[j - 1] - 0.5) / (col[j - 1] - col[j])
                                                             if j < col.size else 0.5 * dx))
    return float(np.mean(tops)), float(alpha[:, band].sum(axis=0).mean() * dx)


def results(case, nx, ny, bands):
    """t [s], front x [m], column height [m] two ways (column_height, 5-10 mm from the wall), the
    water's volume per metre of depth [m^2], at t = 0 and each write; and the connected column
    height in each of `bands` (mm from the wall), one array per band."""
    dx = LENGTH / nx
    times = write_times(case)
    t = np.array([0.0] + [float(d) for d in times])
    alphas = [read_alpha(os.path.join(case, "0", "alpha.water"), nx, ny)]
    alphas += [read_alpha(os.path.join(case, d, "alpha.water"), nx, ny) for d in times]
    X = np.array([front_x(a, dx) for a in alphas])
    h = np.array([column_height(a, dx) for a in alphas])
    water = np.array([a.sum() * dx * dx for a in alphas])
    in_bands = [np.array([column_height(a, dx, b)[0] for a in alphas]) for b in bands]
    return t, X, h[:, 0], h[:, 1], water, in_bands


def against_finest(T_sph, Z_sph, finest, name):
    """An SPH front (T, Z) against each wall condition's finest interFoam front over T = 1-3.4
    (Martin & Moyce's range), at the SPH samples: yields (walls, cells, relative differences)
    and prints their mean and largest."""
    m = (T_sph >= 1.0) & (T_sph <= 3.4)
    for walls, of_cells, T, Z, *_ in finest.values():
        diff = Z_sph[m] / np.interp(T_sph[m], T, Z) - 1.0
        print(f"{name} against interFoam {walls} a/{of_cells}, T = 1-3.4: mean {100 * np.mean(diff):+.1f} %, "
              f"mean |difference| {100 * np.mean(np.abs(diff)):.1f} %, max {100 * np.max(np.abs(diff)):.1f} %")
        yield walls, of_cells, diff


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for the OpenFOAM cases (created if missing)")
    ap.add_argument("--figures", required=True,
                    help="folder for the chart and its CSV numbers (created if missing; docs/figures updates the docs)")
    ap.add_argument("--cells", type=positive_int, nargs="+", default=[20, 40, 80],
                    help="resolutions, cells per a = 0.1 m [1] [default 20 40 80]")
    ap.add_argument("--walls", nargs="+", choices=["slip", "noSlip"], default=["slip", "noSlip"],
                    help="wall conditions for the velocity [default slip noSlip]")
    ap.add_argument("--max-courant", type=float, default=0.25,  # checked > 0 below
                    help="largest Courant number of the adaptive step (flow and interface), 1 [default 0.25]")
    ap.add_argument("--height-bands", nargs="+", default=["0:5", "5:10", "20:25", "40:50"],
                    help="bands of distance from the left wall, mm (from:to), in which each run's column "
                         "height is also printed against Martin & Moyce [default 0:5 5:10 20:25 40:50]")
    ap.add_argument("--sph-checkpoints", nargs="*", default=[],
                    help="solidus-sph checkpoints of cases/dam-break/dam-break-2d.ini (any options) whose "
                         "fronts are also printed against the finest grids [default none]")
    ap.add_argument("--plot-only", action="store_true",
                    help="do not run OpenFOAM: read the cases already under --out")
    args = ap.parse_args()
    bands = parse_bands(args.height_bands, "--height-bands", "mm")
    if not args.max_courant > 0:
        raise SystemExit(f"--max-courant {args.max_courant:g}: expected a Courant number > 0")
    for tool in ("blockMesh", "setFields", "interFoam"):
        if not args.plot_only and shutil.which(tool) is None:
            raise SystemExit(f"{tool}: not found; install OpenFOAM with pipelines/setup-debian.sh --benchmarks")
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    rows, curves = [], []
    tau_scale, T_scale = np.sqrt(G / A), np.sqrt(2 * G / A)
    for walls in args.walls:
        for cells in args.cells:
            case = os.path.join(args.out, f"dam-break-{walls}-{cells}")
            nx, ny = round(LENGTH / (A / cells)), round(HEIGHT / (A / cells))
            wall_time = float("nan")
            if not args.plot_only:
                write_dam_break(case, cells, walls, args.max_courant)
                print(f"openfoam: {walls} walls, a/{cells} ({nx} x {ny} cells) ...", flush=True)
                wall_time = run(case)
                with open(os.path.join(case, "wall_time_s"), "w") as f:
                    f.write(f"{wall_time:.1f}\n")
            elif not os.path.isdir(os.path.join(case, "0")):
                raise SystemExit(f"{case}: no OpenFOAM case to read (--plot-only reads the runs of an earlier call)")
            elif os.path.exists(os.path.join(case, "wall_time_s")):
                wall_time = float(open(os.path.join(case, "wall_time_s")).read())
            # A run stopped early keeps the fields it wrote: its errors cover the points up to
            # its end (end_time_s), NaN after.
            t, X, h, h_water, water, in_bands = results(case, nx, ny, bands)
            T, Z, tau, H, H_water = t * T_scale, X / A, t * tau_scale, h / (2 * A), h_water / (2 * A)
            emm, eko = errors(T, Z, MM), errors(T, Z, KO)
            # The interface is the column's top itself: no half spacing to add (dp = 0).
            eh, ehw = height_errors(t, h, 0.0), height_errors(t, h_water, 0.0)
            early, late = MM_HEIGHT[:, 0] < 2.0, MM_HEIGHT[:, 0] >= 2.0
            for b, hb in zip(bands, in_bands):
                e = height_errors(t, hb, 0.0)
                print(f"{walls} a/{cells}, column height {b[0]:g}-{b[1]:g} mm from the wall: mean error "
                      f"tau < 2 {100 * np.nanmean(e[early]):+.1f} %, tau = 2-3.44 {100 * np.nanmean(e[late]):+.1f} %")
            rows.append({"walls": walls, "cells_per_a": cells, "cells": nx * ny, "wall_time_s": wall_time,
                         "end_time_s": t[-1],
                         "mm_mean_error": np.mean(emm), "mm_mean_abs_error": np.mean(np.abs(emm)),
                         "mm_max_abs_error": np.max(np.abs(emm)),
                         "mm_error_T_ge_2.3": np.max(np.abs(emm[compared(MM)[:, 0] >= 2.3])),
                         "ko_mean_abs_error": np.mean(np.abs(eko)), "ko_max_abs_error": np.max(np.abs(eko)),
                         "front_speed_T_2.3_3.1": front_speed(T, Z),
                         "height_mean_error_tau_lt_2": np.nanmean(eh[early]),
                         "height_mean_error_tau_2_3.44": np.nanmean(eh[late]),
                         "height_max_abs_error_tau_2_3.44": np.nanmax(np.abs(eh[late])),
                         "water_depth_mean_error_tau_lt_2": np.nanmean(ehw[early]),
                         "water_depth_mean_error_tau_2_3.44": np.nanmean(ehw[late]),
                         "water_volume_change": water[-1] / water[0] - 1.0})
            curves.append((walls, cells, T, Z, tau, H, H_water))
            print({k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in rows[-1].items()}, flush=True)

    # Results through a temporary file and a rename (checkpoint_input): never half written.
    write_table(os.path.join(args.figures, "dam_break_openfoam.csv"), rows)
    with csv_file(os.path.join(args.figures, "dam_break_openfoam_front.csv")) as w:
        w.writerow(["walls", "cells_per_a", "T", "Z", "tau", "H", "H_water"])
        for walls, cells, T, Z, tau, H, H_water in curves:
            for row in zip(T, Z, tau, H, H_water):
                w.writerow([walls, cells] + [f"{v:.5f}" for v in row])

    # solidus-sph's fronts (the resolution sweep's curves) against the finest grid of each wall
    # condition, over T = 1-3.4 at the sweep's snapshots (Martin & Moyce's range).
    finest = {walls: max((c for c in curves if c[0] == walls), key=lambda c: c[1]) for walls in args.walls}
    sph = os.path.join(args.figures, "dam_break_front.csv")
    if os.path.exists(sph):
        d = np.genfromtxt(sph, delimiter=",", names=True)
        with csv_file(os.path.join(args.figures, "dam_break_openfoam_vs_sph.csv")) as w:
            w.writerow(["sph_cells_per_a", "openfoam_walls", "openfoam_cells_per_a", "mean_difference",
                        "mean_abs_difference", "max_abs_difference"])
            for cells in np.unique(d["cells_per_a"]).astype(int):
                m = d["cells_per_a"] == cells
                for walls, of_cells, diff in against_finest(d["T"][m], d["Z"][m], finest, f"solidus-sph a/{cells}"):
                    w.writerow([cells, walls, of_cells, f"{np.mean(diff):.4f}", f"{np.mean(np.abs(diff)):.4f}",
                                f"{np.max(np.abs(diff)):.4f}"])
    for path in args.sph_checkpoints:
        list(against_finest(*front_curve(path), finest, path))

    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for walls, cells, T, Z, *_ in curves:
        ax.plot(T, Z, ls="-" if walls == "slip" else "--", label=f"interFoam, {walls} walls, a/{cells}")
    if os.path.exists(sph):
        for cells in (40, 120):
            m = d["cells_per_a"] == cells
            if m.any():
                ax.plot(d["T"][m], d["Z"][m], ":", lw=2, label=f"solidus-sph, dp = a/{cells}")
    ax.plot(MM[:, 0], MM[:, 1], "ko", label="Martin & Moyce 1952")
    ax.plot(MM_EARLY[:, 0], MM_EARLY[:, 1], "ko", mfc="none")
    ax.plot(KO[:, 0], KO[:, 1], "rs", label="Koshizuka & Oka 1996")
    ax.set_xlim(0, 3.5); ax.set_ylim(0.8, 5)
    ax.set_xlabel("T = t sqrt(2g/a)"); ax.set_ylabel("Z = x/a")
    ax.set_title("2D dam break: a volume-of-fluid solver's front")
    ax.legend(fontsize=7); ax.grid(alpha=0.3)
    fig.tight_layout()
    save_chart(fig, os.path.join(args.figures, "dam_break_openfoam.png"))


if __name__ == "__main__":
    main()
