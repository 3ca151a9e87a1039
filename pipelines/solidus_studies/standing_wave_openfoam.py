"""The standing wave of tests/sph/test_standing_wave.cpp by a finite-volume solver with a volume
of fluid (OpenFOAM's interFoam, Debian's openfoam 1912): does a method that is not SPH meet
linear theory in this setup? If it does, the test's reference and its measure are sound, and
the SPH codes' short period is SPH's.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.standing_wave_openfoam \
        --out /tmp/openfoam-wave [--cells-per-metre 400 800] [--amplitude 0.005] [--length 0.2]

Water 0.1 m deep in a tank of length L and height 0.2 m (open at the top), its surface at
0.1 m + A cos(pi x / L), at rest at t = 0 (the fraction of each cell below that surface, from
64 samples across the cell). Slip walls, no surface tension (linear theory has neither); water
rho 1000 kg/m^3, nu 1e-6 m^2/s (its damping, 2 nu k^2 = 5e-4 1/s, is negligible), air rho
1 kg/m^3. The period is read as the C++ test reads it: from the first to the fourth zero
crossing of the water's centre of mass along x (here the fraction-weighted mean of the cell
centres), over at most three periods. Prints the period against linear theory for each grid.
About 1 min at 400 cells per metre, 6 min at 800, on one core.
"""
import argparse
import math
import os

import numpy as np

from .interfoam import GRAVITY, read_alpha, run, write_case, write_times

DEPTH = 0.1  # m


def initial_fraction(nx, ny, dx, amplitude, length, samples=64):
    """Water fraction of each cell below DEPTH + amplitude cos(pi x / length), x fastest."""
    k = math.pi / length
    alpha = np.empty((ny, nx))
    y0 = np.arange(ny) * dx
    for i in range(nx):
        xs = (i + (np.arange(samples) + 0.5) / samples) * dx
        eta = DEPTH + amplitude * np.cos(k * xs)
        alpha[:, i] = np.clip((eta[None, :] - y0[:, None]) / dx, 0.0, 1.0).mean(axis=1)
    return alpha


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for the OpenFOAM cases (created if missing)")
    ap.add_argument("--cells-per-metre", type=int, nargs="+", default=[400, 800],
                    help="grids, cells per metre [default 400 800: 2.5 mm and 1.25 mm, the SPH test's dp]")
    ap.add_argument("--amplitude", type=float, default=0.005, help="A, m [default 0.005]")
    ap.add_argument("--length", type=float, default=0.2, help="tank length L, m [default 0.2]")
    ap.add_argument("--max-courant", type=float, default=0.25,
                    help="largest Courant number of the adaptive step, 1 [default 0.25]")
    args = ap.parse_args()
    k = math.pi / args.length
    theory = 2 * math.pi / math.sqrt(GRAVITY * k * math.tanh(k * DEPTH))
    os.makedirs(args.out, exist_ok=True)
    for n in args.cells_per_metre:
        dx = 1.0 / n
        case = os.path.join(args.out, f"standing-wave-{n}")
        nx, ny = round(args.length / dx), round(2 * DEPTH / dx)
        alpha0 = initial_fraction(nx, ny, dx, args.amplitude, args.length)
        field = f"nonuniform List<scalar> {nx * ny}\n(\n" + "\n".join(f"{v:.10g}" for v in alpha0.ravel()) + "\n)"
        write_case(case, args.length, 2 * DEPTH, dx, "slip", args.max_courant, end_time=3.0 * theory,
                   write_interval=0.004, sigma=0.0, max_dt=0.002, alpha=field)
        wall = run(case)
        times = write_times(case)
        xc = (np.arange(nx) + 0.5) * dx
        t, centre = [0.0], []
        for a in [alpha0] + [read_alpha(os.path.join(case, d, "alpha.water"), nx, ny) for d in times]:
            centre.append((a.sum(axis=0) * xc).sum() / a.sum() - 0.5 * args.length)
        t += [float(d) for d in times]
        t, centre = np.array(t), np.array(centre)
        s = np.nonzero(np.sign(centre[1:]) != np.sign(centre[:-1]))[0]
        zeros = t[s] + (t[s + 1] - t[s]) * centre[s] / (centre[s] - centre[s + 1])
        if zeros.size < 4:
            raise SystemExit(f"{case}: the centre of mass crossed L/2 {zeros.size} times in 3 periods")
        period = 2.0 * (zeros[3] - zeros[0]) / 3.0
        print(f"interFoam standing wave, dx = {1e3 * dx:g} mm ({nx} x {ny} cells), A = {args.amplitude} m, "
              f"L = {args.length} m: period {period:.4f} s, linear theory {theory:.4f} s "
              f"({100 * (period / theory - 1):+.2f} %); centre of mass amplitude {1e3 * np.abs(centre).max():.3f} mm "
              f"(theory {1e3 * 2 * args.amplitude * args.length / (math.pi ** 2 * DEPTH):.3f} mm); "
              f"{wall:.0f} s", flush=True)


if __name__ == "__main__":
    main()
