"""Where the heat solvers fail: the two-phase Stefan problem of stefan_accuracy (a melt at
1500 degC against a wall at 1300 degC, front at 10 s) with the mushy range widened from 0.1 K to
16 K and the liquid's conductivity from a quarter of the solid's to four times it, by solidus-sph
(explicit, heat alone) and solidus-heat (implicit FE) at their defaults for this problem
(docs/verification/heat-stability-map.md).

  reference --width K --ratio R --csv FILE
      the reference front for that material: a fine finite-volume solution of the same
      enthalpy equation (independent of both tools: 1D, explicit, 25 and 50 um cells over the
      20 mm, extrapolated to zero cell size), checked against the two-phase Neumann solution
      with k_s != k_l at the narrowest range;
  point --method sph|fe --width K --ratio R --reference FILE --row FILE --bin DIR --out DIR
        [--dp MM] [--element MM] [--dt S]
      one run's verdict as a one-row CSV: "stable" (front within --bound of the reference),
      "inaccurate" (beyond it), or "guard" (the tool stopped itself: exit 1, with its message);
  chart ROW.csv ... --figures DIR
      heat_stability_map.png (one map per method: mushy range against conductivity ratio, each
      point's verdict and front error) and its numbers heat_stability_map.csv.

The front is the solid's length, the integral of the solid fraction 1 - f_l(T) along the strip
(Neumann's front where the change is sharp): where T crosses T_m moves a particle, node or cell
at a time in the enthalpy method, the integral moves smoothly, so a reference can be
extrapolated and a point's error is not the phase of that stepping.
The material of a point is cases/materials/stefan-steel.csv with the solidus and liquidus at
1450 -+ width/2 degC and k = 30 W/(m K) up to the solidus, 30 R from the liquidus, linear between.
"""
import argparse
import math
import os
import subprocess
import time

import numpy as np

from . import REPOSITORY
from .checkpoint_input import fail, open_checkpoint, pyplot, read_csv_rows, save_chart, values, write_table
from .stefan_accuracy import KELVIN, LENGTH, T_INITIAL, T_MELT, T_WALL, fe_command, fe_mesh, sph_command, sph_row_profile

RHO, K_SOLID, CP_SOLID, CP_LIQUID, LATENT = 7000.0, 30.0, 700.0, 800.0, 260e3  # the Stefan example's
END = 10.0  # s: the tools' commands run to 10 s
STYLE = {"stable": dict(marker="o", color="tab:green"), "inaccurate": dict(marker="s", color="tab:orange"),
         "guard": dict(marker="X", color="tab:red")}


def material_text(width, ratio):
    ts, tl = T_MELT - 0.5 * width, T_MELT + 0.5 * width
    return (f"# The Stefan example's steel-like material (stefan-steel.csv) with a {width:g} K mushy range\n"
            f"# and k_l / k_s = {ratio:g}: written by solidus_studies.heat_stability_map.\n"
            f"name = Stefan example, mushy range {width:g} K, k_l/k_s {ratio:g}\n"
            f"solidus [degC] = {ts!r}\nliquidus [degC] = {tl!r}\nlatent_heat [J/kg] = {LATENT!r}\n"
            f"cp_solid [J/(kg*K)] = {CP_SOLID!r}\ncp_liquid [J/(kg*K)] = {CP_LIQUID!r}\n"
            "T [degC], k [W/(m*K)], cp [J/(kg*K)], rho [kg/m^3], resistivity [ohm*m]\n"
            f"{ts!r}, {K_SOLID!r}, {CP_SOLID!r}, {RHO!r}, 1.2e-6\n"
            f"{tl!r}, {K_SOLID * ratio!r}, {CP_LIQUID!r}, {RHO!r}, 1.2e-6\n")


def neumann_front(ratio, t):
    """Two-phase Neumann with k_s != k_l, a sharp front at T_m (Carslaw & Jaeger 11.2)."""
    ks, kl = K_SOLID, K_SOLID * ratio
    a_s, a_l = ks / (RHO * CP_SOLID), kl / (RHO * CP_LIQUID)
    nu = math.sqrt(a_s / a_l)

    def f(x):
        return (ks * (T_MELT - T_WALL) * math.exp(-x * x) / (math.sqrt(math.pi * a_s) * math.erf(x))
                - kl * (T_INITIAL - T_MELT) * math.exp(-(nu * x) ** 2) / (math.sqrt(math.pi * a_l) * math.erfc(nu * x))
                - RHO * LATENT * x * math.sqrt(a_s))
    lo, hi = 1e-9, 5.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 2.0 * 0.5 * (lo + hi) * math.sqrt(a_s * t)


class Enthalpy:
    """The tools' tabulated H(T) for this material (c_p linear across the range, the latent heat
    released linearly over it), H = 0 at the solidus, and its inverse, vectorised."""

    def __init__(self, width):
        self.ts, self.w = T_MELT - 0.5 * width, width
        self.hl = 0.5 * (CP_SOLID + CP_LIQUID) * width + LATENT

    def h(self, t):
        u = np.clip(t - self.ts, 0.0, self.w)
        mushy = CP_SOLID * u + (CP_LIQUID - CP_SOLID) * u * u / (2 * self.w) + LATENT * u / self.w
        return np.where(t <= self.ts, CP_SOLID * (t - self.ts),
                        np.where(t >= self.ts + self.w, self.hl + CP_LIQUID * (t - self.ts - self.w), mushy))

    def t(self, h):
        a, b = (CP_LIQUID - CP_SOLID) / (2 * self.w), CP_SOLID + LATENT / self.w
        hm = np.clip(h, 0.0, self.hl)
        u = 2 * hm / (b + np.sqrt(b * b + 4 * a * hm))  # the quadratic's root, stable for small a
        return np.where(h <= 0, self.ts + h / CP_SOLID,
                        np.where(h >= self.hl, self.ts + self.w + (h - self.hl) / CP_LIQUID, self.ts + u))


def conductivity(t, width, ratio):
    ts = T_MELT - 0.5 * width
    return K_SOLID * (1.0 + (ratio - 1.0) * np.clip((t - ts) / width, 0.0, 1.0))


def solid_fraction(t, width):
    """1 - the liquid fraction, linear across the mushy range (the tools' Eqs. 9-10)."""
    return 1.0 - np.clip((t - (T_MELT - 0.5 * width)) / width, 0.0, 1.0)


def reference_front(width, ratio, cells=800, length=LENGTH):
    """Explicit finite volumes on the enthalpy: the wall at x = 0 held at T_WALL (half a cell
    away), the far end (at `length`) insulated; the front where T crosses T_m at END."""
    dx = length / cells
    x = (np.arange(cells) + 0.5) * dx
    rel = Enthalpy(width)
    h = np.full(cells, float(rel.h(np.array(T_INITIAL))))
    dt = 0.4 * dx * dx * RHO * CP_SOLID / (K_SOLID * max(1.0, ratio))
    steps = int(math.ceil(END / dt))
    dt = END / steps
    flux = np.zeros(cells + 1)
    for _ in range(steps):
        t = rel.t(h)
        k = conductivity(t, width, ratio)
        kf = 2 * k[1:] * k[:-1] / (k[1:] + k[:-1])  # flux continuity between cells
        flux[1:-1] = -kf * (t[1:] - t[:-1]) / dx
        flux[0] = -k[0] * (t[0] - T_WALL) / (0.5 * dx)
        h -= dt / (RHO * dx) * (flux[1:] - flux[:-1])
    # The solid's length, the integral of the solid fraction: Neumann's front for a sharp one.
    # (The place where T crosses T_m moves a cell at a time in the enthalpy method; this moves
    # smoothly and converges.)
    return float(np.sum(solid_fraction(rel.t(h), width)) * dx)


def extrapolated_front(width, ratio, cells, length=LENGTH):
    """The enthalpy method's front converges at first order in the cell size (a cell changes
    phase at a time): Richardson's 2 f(dx) - f(2 dx), and the two fronts."""
    fine, coarse = reference_front(width, ratio, cells, length), reference_front(width, ratio, cells // 2, length)
    return 2.0 * fine - coarse, fine, coarse


def reference(args):
    start = time.perf_counter()
    front, fine, coarse = extrapolated_front(args.width, args.ratio, args.cells)
    neumann = neumann_front(args.ratio, END)
    # The reference itself, checked: at a narrow range, in a domain long enough to be
    # semi-infinite over 10 s (60 mm; 100 and 200 um cells), it is Neumann's sharp front. (Over
    # the tools' 20 mm the liquid's far end matters where it conducts well: 4 % at k_l = 4 k_s.)
    if args.width <= 0.1 + 1e-12:
        long = extrapolated_front(args.width, args.ratio, 600, 3 * LENGTH)[0]
        if abs(long / neumann - 1.0) > 0.005:
            fail(f"reference at {args.width} K, ratio {args.ratio}: front {long * 1e3:.4f} mm over 60 mm is not "
                 f"within 0.5 % of Neumann's {neumann * 1e3:.4f} mm")
    write_table(args.csv, [{"width_K": args.width, "ratio": args.ratio, "front_mm": front * 1e3,
                            "front_25um_mm": fine * 1e3, "front_50um_mm": coarse * 1e3,
                            "neumann_mm": neumann * 1e3, "seconds": time.perf_counter() - start}], ".10g")


def profile_sph(path, dp):
    with open_checkpoint(path, "sph") as f:
        return sph_row_profile(f["data"][sorted(f["data"].keys(), key=int)[-1]], path, dp)[0]


def profile_fe(path):
    with open_checkpoint(path, "heat") as f:
        nodes = values(f["mesh"], "nodes", "m", path)
        edge = (nodes[:, 1] == 0.0) & (nodes[:, 2] == 0.0)
        order = np.argsort(nodes[edge, 0])
        last = sorted(f["data"].keys(), key=int)[-1]
        g = f["data"][last]
        t = values(g["mesh"]["nodal"], "temperature", "K", path) - KELVIN
        return float(g.attrs["time"]), nodes[edge, 0][order], t[edge][order]


def point(args):
    ref = read_csv_rows([args.reference])[0]
    os.makedirs(args.out, exist_ok=True)
    name = "sph" if args.method == "sph" else f"fe{args.dt:g}"
    stem = os.path.join(args.out, f"{name}-w{args.width:g}-r{args.ratio:g}")
    material = stem + ".csv"
    with open(material, "w") as f:
        f.write(material_text(args.width, args.ratio))
    if args.method == "sph":
        command = sph_command(os.path.join(args.bin, "solidus-sph", "solidus-sph"), args.dp * 1e-3, 1.3, material,
                              stem + ".h5", snapshot_interval=5)
        setting = f"dp {args.dp:g} mm h = 1.3 dp"
    else:
        mesh = fe_mesh(args.bin, args.out, args.element * 1e-3)
        command = fe_command(args.bin, mesh, material, stem + ".h5", args.dt, snapshot_interval=5)
        setting = f"element {args.element:g} mm dt {args.dt:g} s"
    start = time.perf_counter()
    run = subprocess.run(command, stderr=subprocess.PIPE, text=True, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    wall = time.perf_counter() - start
    row = {"method": args.method.upper() if args.method == "sph" else "FE", "setting": setting,
           "width_K": args.width, "ratio": args.ratio, "reference_mm": float(ref["front_mm"]),
           "front_mm": float("nan"), "error_pct": float("nan"), "verdict": "", "wall_time_s": wall, "message": ""}
    if run.returncode == 1:  # the tool stopped itself: a point of the map, with its reason
        row["verdict"] = "guard"
        row["message"] = run.stderr.strip().splitlines()[-1][:300] if run.stderr.strip() else "exit 1"
    elif run.returncode != 0:
        fail(f"{command[0]} failed (exit {run.returncode}) at width {args.width}, ratio {args.ratio}: {run.stderr.strip()}")
    else:
        t, x, temp = profile_sph(stem + ".h5", args.dp * 1e-3) if args.method == "sph" else profile_fe(stem + ".h5")
        if abs(t - END) > 1e-6 * END and args.method == "fe":
            fail(f"{stem}.h5: last snapshot at {t} s, not {END} s")
        if args.method == "sph":  # each particle of the row stands for dp of it
            front = float(np.sum(solid_fraction(temp, args.width))) * args.dp * 1e-3
        else:  # T linear along each element edge: the integral on a fine sampling of it
            fine = np.linspace(0.0, LENGTH, 20001)
            front = float(np.trapz(solid_fraction(np.interp(fine, x, temp), args.width), fine))
        # SPH's last step passes 10 s by less than a step: the reference front moves as sqrt(t).
        reference_now = float(ref["front_mm"]) * math.sqrt(t / END)
        row["front_mm"] = front * 1e3
        row["error_pct"] = 100.0 * (front * 1e3 / reference_now - 1.0)
        row["verdict"] = "stable" if abs(row["error_pct"]) <= args.bound else "inaccurate"
    write_table(args.row, [row], ".6g")


def chart(args):
    rows = read_csv_rows(args.rows)
    if not rows:
        fail("no rows to chart")
    for r in rows:
        for k in ("width_K", "ratio", "reference_mm", "front_mm", "error_pct", "wall_time_s"):
            r[k] = float(r[k])
    os.makedirs(args.figures, exist_ok=True)
    write_table(os.path.join(args.figures, "heat_stability_map.csv"), rows, ".6g")
    plt = pyplot()
    methods = sorted({(r["method"], r["setting"]) for r in rows})
    fig, axes = plt.subplots(1, len(methods), figsize=(5.2 * len(methods), 4.4), squeeze=False)
    for ax, (method, setting) in zip(axes[0], methods):
        for r in (r for r in rows if (r["method"], r["setting"]) == (method, setting)):
            ax.plot(r["width_K"], r["ratio"], ms=11, ls="none", **STYLE[r["verdict"]])
            label = "stopped" if r["verdict"] == "guard" else f"{r['error_pct']:+.1f} %"
            ax.annotate(label, (r["width_K"], r["ratio"]), textcoords="offset points", xytext=(7, 4), fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ratios = sorted({r["ratio"] for r in rows})
        ax.set_yticks(ratios)
        ax.set_yticklabels([f"{q:g}" for q in ratios])
        ax.minorticks_off()
        ax.set_xlabel("mushy range T_l - T_s [K]")
        ax.set_ylabel("k_liquid / k_solid")
        ax.set_title(f"{method} ({setting})", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.margins(0.25)
    for verdict, style in STYLE.items():
        axes[0][-1].plot([], [], ls="none", ms=9, label={"stable": f"stable, front within {args.bound:g} %",
                                                         "inaccurate": f"front off by more than {args.bound:g} %",
                                                         "guard": "stopped by the tool"}[verdict], **style)
    axes[0][-1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    fig.suptitle("Two-phase Stefan, the solid's length at 10 s against a fine finite-volume solution of the same "
                 "enthalpy equation:\nwhere each heat solver holds as the mushy range narrows and the conductivities "
                 "part (labels: front error)", fontsize=9)
    fig.tight_layout()
    save_chart(fig, os.path.join(args.figures, "heat_stability_map.png"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("reference", help="the reference front of one material")
    p = sub.add_parser("point", help="one run's verdict as a one-row CSV")
    for q in (r, p):
        q.add_argument("--width", type=float, required=True, help="mushy range [K]")
        q.add_argument("--ratio", type=float, required=True, help="k_liquid / k_solid [1]")
    r.add_argument("--csv", required=True, help="the reference's one-row CSV")
    r.add_argument("--cells", type=int, default=800,
                   help="finite volumes over the 20 mm, and half as many for the extrapolation [default 800: 25 um]")
    p.add_argument("--method", choices=("sph", "fe"), required=True)
    p.add_argument("--reference", required=True, help="the reference's CSV (reference --csv)")
    p.add_argument("--row", required=True, help="the CSV row to write")
    p.add_argument("--bin", default=os.path.join(REPOSITORY, "build", "tools"), help="the built tools' folder")
    p.add_argument("--out", required=True, help="folder for the run's checkpoint")
    p.add_argument("--dp", type=float, default=0.125, help="SPH particle spacing [mm] [default 0.125, stefan's default]")
    p.add_argument("--element", type=float, default=0.25, help="FE element size [mm] [default 0.25]")
    p.add_argument("--dt", type=float, default=0.2, help="FE time step [s] [default 0.2]")
    p.add_argument("--bound", type=float, default=2.0, help="front error bound [%%] [default 2, the Stefan check's]")
    c = sub.add_parser("chart", help="the maps and their CSV from the rows")
    c.add_argument("rows", nargs="+")
    c.add_argument("--figures", required=True)
    c.add_argument("--bound", type=float, default=2.0, help="the bound the points were judged by [%%]")
    args = ap.parse_args()
    {"reference": reference, "point": point, "chart": chart}[args.command](args)


if __name__ == "__main__":
    main()
