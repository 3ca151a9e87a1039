"""Cooling of a long cylinder with a convective surface, Bi = 1, by the FEM heat stage, against
Carslaw & Jaeger's Bessel series (Conduction of Heat in Solids, 1959, §7.7): accuracy against
cost (docs/verification/fem-transient-cylinder.md).

  point CHECKPOINT --wall FILE --row ROW.csv
      one run's error against the series, its cost and its settings, as a one-row CSV;
  chart ROW.csv ... --case DIR --figures DIR
      fem_transient_cylinder_accuracy.png and its numbers fem_transient_cylinder_accuracy.csv.

theta = (T - T_inf)/(T_i - T_inf) = sum_n C_n exp(-l_n^2 Fo) J0(l_n r / R), where
l J1(l) = Bi J0(l) and C_n = 2 J1(l_n) / (l_n (J0(l_n)^2 + J1(l_n)^2)); Fo = alpha t / R^2.
The error is the largest |T - T_exact| over the run's centre and surface probes at every step
with Fo >= 0.1 (the series is summed over the roots below 40: the next term is below 1e-60).
The material is constant (cases/transient-cylinder/constant.csv), so the series is exact for it.
"""
import math
import os

from .accuracy_chart import ini_value, publish, sweep_cli
from .checkpoint_input import csv_file, fail, open_checkpoint, parse_config, read_csv_rows, text, values
from .material_table import read_material


def bessel_j(order, x):
    """J0 or J1 of x >= 0 by its power series (enough for x < 40 to 1e-5, for x < 15 to 1e-12)."""
    term = (x / 2) ** order / math.factorial(order)
    total, k = term, 0
    while abs(term) > 1e-17 * max(1.0, abs(total)) or k < 5:
        k += 1
        term *= -(x / 2) ** 2 / (k * (k + order))
        total += term
    return total


def roots(bi, upto=40.0):
    """The roots l > 0 of l J1(l) - Bi J0(l) below `upto`, by bisection."""
    f = lambda lam: lam * bessel_j(1, lam) - bi * bessel_j(0, lam)
    out, a, step = [], 1e-6, 0.01
    while a < upto:
        b = a + step
        if f(a) * f(b) < 0:
            lo, hi = a, b
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
            out.append(0.5 * (lo + hi))
        a = b
    return out


def theta(r_over_R, fo, lams):
    return sum(2 * bessel_j(1, lam) / (lam * (bessel_j(0, lam) ** 2 + bessel_j(1, lam) ** 2))
               * math.exp(-lam * lam * fo) * bessel_j(0, lam * r_over_R) for lam in lams)


def point(args):
    with open_checkpoint(args.checkpoint, "heat") as f:
        cfg = parse_config(text(f.attrs["config"]))
        mesh_cfg = parse_config(text(f["provenance/config"][0]))
        status = text(f.attrs["status"])
        probes = f["series/probes"]
        t = values(probes, "time", "s", args.checkpoint)
        centre = values(probes, "centre", "K", args.checkpoint)
        surface = values(probes, "surface", "K", args.checkpoint)
        nodes = f["mesh/nodes"].shape[0]
        steps = int(f["state/heat/integers/step"][0])
    mat = read_material(args.material)
    k, rho, cp = (mat.property(n, 750.0) for n in ("k", "rho", "cp"))
    radius = 0.5 * float(mesh_cfg["diameter"])
    h = float(cfg["convection-h"])
    t_i, t_inf = float(cfg["initial-C"]), float(cfg["convection-ambient-C"])
    bi, alpha = h * radius / k, k / (rho * cp)
    lams = roots(bi)
    error = 0.0
    for ti, c, s in zip(t, centre, surface):
        fo = alpha * ti / radius ** 2
        if fo < 0.1:
            continue
        for probe, r in ((c, 0.0), (s, 1.0)):
            exact = t_inf + (t_i - t_inf) * theta(r, fo, lams) + 273.15
            error = max(error, abs(probe - exact))
    try:
        wall = float(open(args.wall).read().split()[0])
    except (OSError, ValueError, IndexError):
        fail(f"{args.wall}: no wall time (remake the run: make -B {args.checkpoint})")
    row = dict(scheme=cfg["scheme"], element_size_m=float(mesh_cfg["element-size"]), dt_s=float(cfg["dt"]),
               biot=bi, nodes=nodes, steps=steps, wall_s=wall, error_K=error, status=status,
               checkpoint=os.path.basename(args.checkpoint))
    with csv_file(args.row) as w:
        w.writerow(row.keys())
        w.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in row.values()])


# The chart: its file name, title, axis labels and the error drawn at the top.
CHART = dict(
    name="fem_transient_cylinder_accuracy",
    title="Cooling of a long cylinder, Bi = 1, by FEM: error against cost\n"
          "(centre and surface against Carslaw & Jaeger's series, Fo 0.1-1; T_i - T_inf = 500 K)",
    ylabel="largest |T - T_exact| [K]  (errors above 100 K drawn at 100)",
    count_label="nodes (a slice two elements thick)",
    top=100.0)


def chart(args):
    rows = read_csv_rows(args.rows)
    if not rows:
        fail("no rows to chart")
    size = float(ini_value(os.path.join(args.case, "mesh.ini"), "element-size"))
    dt = float(ini_value(os.path.join(args.case, "heat.ini"), "dt"))
    scheme = ini_value(os.path.join(args.case, "heat.ini"), "scheme")
    for r in rows:
        for key in ("element_size_m", "dt_s", "wall_s", "error_K"):
            r[key] = float(r[key])
        r.update(family=r["scheme"], series=r["dt_s"], count=int(r["nodes"]), floor_K=0.0, diverged=0,
                 series_label=f"{r['scheme']}, dt = {r['dt_s']:g} s",
                 default=int(r["scheme"] == scheme and math.isclose(r["element_size_m"], size)
                             and math.isclose(r["dt_s"], dt)))
    rows.sort(key=lambda r: (r["scheme"], r["dt_s"], -r["element_size_m"]))
    keys = ["scheme", "element_size_m", "dt_s", "nodes", "steps", "wall_s", "error_K", "default", "pareto", "status"]
    publish(rows, args.figures, keys, **CHART)


def main():
    sweep_cli(__doc__, "cases/transient-cylinder (its setting is marked)", point, chart)


if __name__ == "__main__":
    main()
