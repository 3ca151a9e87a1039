"""Contact of two liquid C45 blocks (heat conduction alone), by SPH and by FEM, against the
closed-form solutions: accuracy against cost (docs/verification/contact-conduction.md).

  point CHECKPOINT --material FILE --wall FILE --row ROW.csv
      one run's error against its reference, its cost and its settings, as a one-row CSV;
  chart ROW.csv ... --case DIR --figures DIR
      the chart contact_conduction_accuracy.png and its numbers contact_conduction_accuracy.csv.

The references take the properties as each method describes them:
- SPH (cases/contact-conduction/sph.ini): two semi-infinite bodies at T1 and T2 touching at
  x = 0; the interface sits at Ti = (e1 T1 + e2 T2)/(e1 + e2), e = sqrt(k rho c), and each side
  follows T = Ti + (Tside - Ti) erf(|x| / (2 sqrt(a t))) (Carslaw & Jaeger 1959, 2.15). The SPH
  stage's density is --rho-ref (the material's density table is not used), k and c_p are the
  table's.
- FEM (mesh.ini, heat.ini): the hot block alone, its face x = 0 in contact with a "grip" at Tf
  of conductance h: (T - Tf)/(T0 - Tf) = erf(xi) + exp(-xi^2) erfcx(xi + (h/k) sqrt(a t)),
  xi = x / (2 sqrt(a t)) (Carslaw & Jaeger 1959, 2.7 (1)); rho, k, c_p from the table.
Over the 30 K each side spans, C45's k changes by 0.9 % and the FEM's rho by 0.8 %, which the
constant-property solutions leave out: each side's properties are taken at the middle of its
range, and the spread of the reference between its range's two ends is reported beside the
error (reference_spread_K), a floor below which an error says nothing.
"""
import math
import os
import numpy as np

from .accuracy_chart import ini_value, publish, sweep_cli
from .checkpoint_input import csv_file, fail, open_checkpoint, parse_config, read_csv_rows, text, values
from .material_table import read_material

KELVIN = 273.15
# The temperature range of each problem [K]: the SPH blocks' 1580 - 1520, the FEM's 1580 - 1550.
JUMP = {"SPH": 60.0, "FEM": 30.0}


def erfcx(b):
    """exp(b^2) erfc(b) for b >= 0, without overflow (asymptotic series for large b)."""
    if b < 20.0:
        return math.exp(b * b) * math.erfc(b)
    s, term = 1.0, 1.0
    for n in range(1, 6):
        term *= -(2 * n - 1) / (2 * b * b)
        s += term
    return s / (b * math.sqrt(math.pi))


def two_bodies(x, t, t1_c, t2_c, props):
    """Temperature [degC] at x [m] (array), t [s] of two semi-infinite bodies (x < 0 at t1_c,
    x > 0 at t2_c); props(side_mid_C) -> (k, rho, c)."""
    ti = 0.5 * (t1_c + t2_c)
    for _ in range(20):  # the interface temperature and the properties at each side's middle
        k1, r1, c1 = props(0.5 * (t1_c + ti))
        k2, r2, c2 = props(0.5 * (t2_c + ti))
        e1, e2 = math.sqrt(k1 * r1 * c1), math.sqrt(k2 * r2 * c2)
        ti = (e1 * t1_c + e2 * t2_c) / (e1 + e2)
    a1, a2 = k1 / (r1 * c1), k2 / (r2 * c2)
    left = ti + (t1_c - ti) * np.vectorize(math.erf)(-x / (2 * math.sqrt(a1 * t)))
    right = ti + (t2_c - ti) * np.vectorize(math.erf)(x / (2 * math.sqrt(a2 * t)))
    return np.where(x < 0, left, right)


def robin_body(x, t, t0_c, tf_c, h, props):
    """Temperature [degC] at depth x [m] (array), time t [s] of a semi-infinite body at t0_c whose
    surface x = 0 exchanges heat with a fluid at tf_c through h [W/(m^2 K)]."""
    mid = t0_c  # the surface's temperature, found with the properties at the range's middle
    for _ in range(20):
        k, rho, c = props(0.5 * (t0_c + mid))
        a = k / (rho * c)
        beta = h / k * math.sqrt(a * t)
        mid = tf_c + (t0_c - tf_c) * erfcx(beta)
    xi = x / (2 * math.sqrt(a * t))
    theta = np.array([math.erf(s) + math.exp(-s * s) * erfcx(s + beta) for s in np.atleast_1d(xi)])
    return tf_c + (t0_c - tf_c) * theta


def _spread(reference, mat, rho_of, bounds):
    """Largest change of `reference(props)` when each property is taken at either end of the
    temperature range `bounds` instead of the range's middle."""
    base = reference(lambda tc: (mat.property("k", tc), rho_of(tc), mat.property("cp", tc)))
    worst = 0.0
    for end in bounds:
        alt = reference(lambda tc, e=end: (mat.property("k", e), rho_of(e), mat.property("cp", e)))
        worst = max(worst, float(np.max(np.abs(alt - base))))
    return base, worst


def overshoot(temp, a, b):
    """How far [K] any temperature lies outside [min(a, b), max(a, b)], where the exact solution
    stays (the maximum principle): over 1 % of the jump marks a run that diverged."""
    return float(max(0.0, np.max(temp) - max(a, b), min(a, b) - np.min(temp)))


def evaluate_sph(f, path, mat):
    cfg = parse_config(text(f.attrs["config"]))
    step = max(f["data"].keys(), key=int)
    g = f["data"][step]
    sp = g["particles"]["fluid"]
    t = float(g.attrs["time"])
    x, y = values(sp, "position/x", "m", path), values(sp, "position/y", "m", path)
    temp = values(sp, "temperature", "K", path) - KELVIN
    dp = float(cfg["dp"])
    blocks = [b.split() for b in cfg["fluid-block"].strip("[]").replace('"', "").split(",")]
    y_mid = 0.5 * (float(blocks[0][1]) + float(blocks[0][3]))
    t1, t2 = (float(v) for v in cfg["block-temperature-C"].strip("[]").split(","))
    row = np.abs(y - y_mid) < dp  # the two rows about mid-height, beyond the kernel's reach of the free edges
    rho = float(cfg["rho-ref"])
    ref, spread = _spread(lambda props: two_bodies(x[row], t, t1, t2, props), mat, lambda tc: rho,
                          (min(t1, t2), max(t1, t2)))
    return dict(method="SPH", resolution_m=dp, h_factor=float(cfg["h-factor"]),
                time_step_setting=float(cfg["thermal-dt-factor"]),
                time_step_name="thermal-dt-factor", count=int(x.size), steps=int(step), time_s=t,
                error_K=float(np.max(np.abs(temp[row] - ref))), reference_spread_K=spread,
                overshoot_K=overshoot(temp, t1, t2))


def evaluate_heat(f, path, mat):
    cfg = parse_config(text(f.attrs["config"]))
    mesh_cfg = parse_config(text(f["provenance/config"][0]))
    step = max(f["data"].keys(), key=int)
    g = f["data"][step]
    t = float(g.attrs["time"])
    x = f["mesh/nodes"][:, 0] - float(mesh_cfg["box-lower"].split(",")[0])
    temp = values(g["mesh/nodal"], "temperature", "K", path) - KELVIN
    t0, tf, h = float(cfg["initial-C"]), float(cfg["grip-C"]), float(cfg["contact-h"])
    ref, spread = _spread(lambda props: robin_body(x, t, t0, tf, h, props), mat,
                          lambda tc: mat.property("rho", tc), (min(t0, tf), max(t0, tf)))
    return dict(method="FEM", resolution_m=float(mesh_cfg["element-size"]), h_factor=math.nan,
                time_step_setting=float(cfg["dt"]),
                time_step_name="dt [s]", count=int(x.size), steps=int(step), time_s=t,
                error_K=float(np.max(np.abs(temp - ref))), reference_spread_K=spread,
                overshoot_K=overshoot(temp, t0, tf))


def point(args):
    with open_checkpoint(args.checkpoint, None) as f:
        stage, status = text(f.attrs["stage"]), text(f.attrs["status"])
        mat = read_material(args.material)
        if stage == "sph":
            r = evaluate_sph(f, args.checkpoint, mat)
        elif stage == "heat":
            r = evaluate_heat(f, args.checkpoint, mat)
        else:
            fail(f"{args.checkpoint}: a solidus-{stage} checkpoint (expected a heat or an sph one)")
    try:
        wall = float(open(args.wall).read().split()[0])
    except (OSError, ValueError, IndexError):
        fail(f"{args.wall}: no wall time (remake the run: make -B {args.checkpoint})")
    r.update(wall_s=wall, status=status, checkpoint=os.path.basename(args.checkpoint))
    with csv_file(args.row) as w:
        w.writerow(r.keys())
        w.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in r.values()])


def read_rows(paths):
    rows = read_csv_rows(paths)
    for r in rows:
        for k in ("resolution_m", "h_factor", "time_step_setting", "wall_s", "error_K", "reference_spread_K",
                  "overshoot_K"):
            r[k] = float(r[k])
        r["count"] = int(r["count"])
    return rows


# The chart: its file name, title, axis labels and the error drawn at the top.
CHART = dict(
    name="contact_conduction_accuracy",
    title="Contact of two liquid C45 blocks at 1580/1520 °C: error against cost, SPH and FEM\n"
          "(red x: diverged, a temperature outside the initial range by > 1 % of it; error capped at 60 K)",
    ylabel="largest |T - T_exact| at t = 0.8 s [K]  (jump 60 K)",
    count_label="particles (SPH, 2D) or nodes (FEM, 3D)",
    top=60.0)


def chart(args):
    rows = read_rows(args.rows)
    if not rows:
        fail("no rows to chart")
    case = args.case
    value = lambda file, key: float(ini_value(os.path.join(case, file), key))
    h_case = value("sph.ini", "h-factor")
    defaults = {"SPH": (value("sph.ini", "dp"), value("sph.ini", "thermal-dt-factor")),
                "FEM": (value("mesh.ini", "element-size"), value("heat.ini", "dt"))}
    for r in rows:
        # Stopped by the blow-up guard (a temperature runaway), or left the initial range by 1 %.
        r["diverged"] = int(str(r["status"]).startswith("stopped:") or not math.isfinite(r["error_K"])
                            or r["overshoot_K"] > 0.01 * JUMP[r["method"]])
    for r in rows:
        d = defaults[r["method"]]
        other_h = r["method"] == "SPH" and not math.isclose(r["h_factor"], h_case)
        r["default"] = int(math.isclose(r["resolution_m"], d[0]) and math.isclose(r["time_step_setting"], d[1])
                           and not other_h)
        if r["method"] == "FEM":
            family, label = "FEM", f"FEM dt = {r['time_step_setting']:g} s"
        elif other_h:  # its own family: one line per h/dp
            family, label = f"SPH h = {r['h_factor']:g} dp", f"SPH C = {r['time_step_setting']:g}, h = {r['h_factor']:g} dp"
        else:
            family, label = "SPH", f"SPH C = {r['time_step_setting']:g}"
        r.update(family=family, series=r["time_step_setting"], floor_K=r["reference_spread_K"], series_label=label)
    rows.sort(key=lambda r: (r["method"], r["family"], r["time_step_setting"], -r["resolution_m"]))
    keys = ["method", "resolution_m", "h_factor", "time_step_name", "time_step_setting", "count", "steps", "time_s",
            "wall_s", "error_K", "reference_spread_K", "overshoot_K", "default", "pareto", "diverged", "status"]
    publish(rows, args.figures, keys, **CHART)


def main():
    sweep_cli(__doc__, "cases/contact-conduction (its settings are marked)", point, chart)


if __name__ == "__main__":
    main()
