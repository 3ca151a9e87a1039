"""Martin & Moyce's (1952) residual column height H = h/(2a) of the 2D dam break, and where it is
read: the top of the fluid next to the left wall x = 0.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_column_height \
        runs/dam-break/cross-check-40.h5 [--dp 0.0025] [--bands 0:2 2:4 4:6 8:10]

prints, for a solidus-sph checkpoint of the case (cases/dam-break/dam-break-2d.ini run to
t = 0.35 s, as dam_break_pysph writes it), the mean error of H against Martin & Moyce for
tau = t sqrt(g/a) < 2 and for tau = 2-3.44, read in each band of x (in units of dp from the
wall). dam_break_pysph and pysph_dam_break_2d read H with column_top (band 2-4 dp).
"""
import argparse

import numpy as np

from .checkpoint_input import fail, fluid_snapshots
from .dam_break_experiments import A, G, MM_HEIGHT
from .study_options import parse_bands


def column_top(x, y, dp, band=(2.0, 4.0)):
    """Height of the water column next to the left wall x = 0: the top of the fluid in
    band[0] dp <= x < band[1] dp (by default the third and fourth particle columns of the
    initial lattice) that is connected to the floor (no vertical gap of 2 dp or more below it).
    By default not the particles touching the wall: PySPH's dynamic boundary particles hold a
    film of fluid one particle thick at the wall's full height (solidus-sph's keep their density
    at least rho_ref, so their pressure never pulls), and a droplet above the column does not
    count either."""
    ys = np.sort(y[(x >= band[0] * dp) & (x < band[1] * dp)])
    if ys.size == 0:
        return 0.0
    gaps = np.nonzero(np.diff(ys) >= 2.0 * dp)[0]
    return float(ys[gaps[0]] if gaps.size else ys[-1])


def height_errors(t, top, dp):
    """Relative errors of H (the top of the fluid plus half a spacing: the top of the column,
    not of its particles) at Martin & Moyce's points; NaN at points outside the run's time span
    (a run of the case to 0.25 s ends at tau = 2.5), rather than the run's last height. A grid
    solver's interface is the column's top itself: pass dp = 0."""
    H = (np.asarray(top) + 0.5 * dp) / (2 * A)
    tau = np.asarray(t) * np.sqrt(G / A)
    return np.interp(MM_HEIGHT[:, 0], tau, H, left=np.nan, right=np.nan) / MM_HEIGHT[:, 1] - 1.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", help="a solidus-sph checkpoint of cases/dam-break/dam-break-2d.ini")
    ap.add_argument("--dp", type=float, default=A / 40, help="its particle spacing [m] [default a/40 = 0.0025]")
    ap.add_argument("--bands", nargs="+", default=["0:2", "2:4", "4:6", "8:10"],
                    help="bands of x where the height is read, FROM:TO in dp from the wall [default 0:2 2:4 4:6 8:10]")
    args = ap.parse_args()
    if not args.dp > 0:
        fail(f"--dp {args.dp:g}: expected a particle spacing > 0 in m")
    bands = parse_bands(args.bands, "--bands", "dp")
    t, tops = [], {b: [] for b in bands}
    for time, x, y in fluid_snapshots(args.checkpoint):
        t.append(time)
        for b in bands:
            tops[b].append(column_top(x, y, args.dp, b))
    tau_end = t[-1] * np.sqrt(G / A)
    late = MM_HEIGHT[:, 0] >= 2.0
    covered = MM_HEIGHT[:, 0] <= tau_end
    if not covered[late].any():
        print(f"the run ends at tau = {tau_end:.2f}, before Martin & Moyce's points for tau >= 2")
    elif not covered.all():
        print(f"the run ends at tau = {tau_end:.2f}: Martin & Moyce's points up to "
              f"tau = {MM_HEIGHT[covered, 0].max():.2f} only")
    for b in bands:
        e = height_errors(t, tops[b], args.dp)
        line = f"x = {b[0]:g}-{b[1]:g} dp: mean error of H, tau < 2: {100 * np.nanmean(e[~late]):+.1f} %"
        if covered[late].any():
            line += (f"; tau = 2-{MM_HEIGHT[covered, 0].max():.2f}: "
                     f"{100 * np.nanmean(e[late]):+.1f} %")
        print(line)


if __name__ == "__main__":
    main()
