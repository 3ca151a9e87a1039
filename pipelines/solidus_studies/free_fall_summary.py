"""What a free-fall run did, snapshot by snapshot (the figures of docs/verification/sph-free-fall.md):
the lowest fluid particle, the spread (radius from the block's axis that 99.9 % of the fluid
particles lie within, and the largest), the fluid particles below the substrate's underside
(z < -0.03 m: run off its edges), and the fluid density range; then the extreme densities over
the run and which time-step criterion bound the steps. A run with heat (free-fall-heat.ini) adds
the substrate's hottest particle and when, and the fluid's solid fraction, snapshot by snapshot.

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.free_fall_summary runs/free-fall.h5
"""
import sys

import numpy as np

from .checkpoint_input import open_checkpoint, snapshots, values

AXIS = (0.0775, 0.0775)  # the block's vertical axis, m (fluid-block "0 0 0 0.155 0.155 0.155")
SUBSTRATE_BOTTOM = -0.03  # m (boundary-plate "... -0.03 ... 0")
CRITERIA = {0: "force", 1: "acoustic-viscous", 2: "viscous", 3: "thermal"}


def main(path):
    with open_checkpoint(path, "sph") as f:  # a wrong file: one line naming it
        lo, hi, wall_hi = np.inf, -np.inf, -np.inf
        hottest = (-np.inf, None)  # the substrate's hottest temperature [K] and its time
        print("t [s]  lowest fluid z [m]  r 99.9 % [m]  r max [m]  below substrate  fluid density [kg/m^3]"
              "  [hottest substrate [degC]  solid fraction]")
        for g, sp in snapshots(f, path):
            x, y, z = (values(sp, "position/" + c, "m", path) for c in "xyz")
            rho, fl = values(sp, "density", "kg/m^3", path), values(sp, "kind", None, path) == 0
            r = np.hypot(x[fl] - AXIS[0], y[fl] - AXIS[1])
            lo, hi = min(lo, rho[fl].min()), max(hi, rho[fl].max())
            if (~fl).any():
                wall_hi = max(wall_hi, rho[~fl].max())
            heat = ""
            if "solid_fraction" in sp and (~fl).any():  # a run with heat and solidification
                t = values(sp, "temperature", "K", path)
                if t[~fl].max() > hottest[0]:
                    hottest = (t[~fl].max(), g.attrs["time"])
                m = values(sp, "mass", None, path)
                fs = values(sp, "solid_fraction", "1", path)
                heat = f"  {t[~fl].max() - 273.15:.1f}  {(m[fl] * fs[fl]).sum() / m[fl].sum():.3f}"
            print(f"{g.attrs['time']:.3f}  {z[fl].min():.3f}  {np.percentile(r, 99.9):.3f}  {r.max():.3f}  "
                  f"{int((z[fl] < SUBSTRATE_BOTTOM).sum())}  {rho[fl].min():.0f}-{rho[fl].max():.0f}{heat}")
        print(f"fluid density over the run: {lo:.0f}-{hi:.0f} kg/m^3; wall density up to {wall_hi:.0f}")
        if hottest[1] is not None:
            print(f"hottest substrate particle: {hottest[0] - 273.15:.1f} degC at t = {hottest[1]:.3f} s")
        if "series/run" not in f:
            raise SystemExit(f"{path}: no series/run (expected a solidus-sph checkpoint)")
        run = f["series/run"]
        binding, counts = np.unique(run["dt_binding"][:], return_counts=True)
        print("binding criterion of the sampled steps:",
              ", ".join(f"{CRITERIA.get(int(b), b)} {c}" for b, c in zip(binding, counts)))


if __name__ == "__main__":
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        # --help (or a wrong call): the usage; exit 0 for --help, 2 otherwise
        print(__doc__, file=sys.stdout if sys.argv[1:] in (["-h"], ["--help"]) else sys.stderr)
        sys.exit(0 if sys.argv[1:] in (["-h"], ["--help"]) else 2)
    main(sys.argv[1])
