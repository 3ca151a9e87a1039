"""Two-phase Stefan solidification (shared/spec/REFERENCE-DATA.md §1, the steel-like example,
cases/materials/stefan-steel.csv with a 1 K mushy range at 1450 degC) by solidus-sph (heat
alone) and solidus-heat (FE) at several resolutions: the front at 10 s against Neumann's
solution, against wall time.

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.stefan_accuracy --out runs/stefan \
      [--figures docs/figures] [--bin build/tools] [--sph-dp 0.5 0.25 0.125 0.0625] [--quick]

SPH: a 2D strip 20 mm x 5 mm of particles at 1500 degC, a wall of boundary particles at x < 0
held at 1300 degC (--wall-thermal fixed), h = 1.3 dp (the default) and, at the three coarser
resolutions, h = 1.5 dp; one thread. FE: a 20 mm slab one element across (box tetrahedra of
edge e), the face x = 0 convective with h = 1e8 W/(m^2 K) to 1300 degC (a film of k/h =
0.3 um), no current; e = 1 ... 0.0625 mm, each at dt = 1, 0.2 (the default) and 0.05 s,
backward Euler, the other settings at their defaults. The front is where T rises through
1450 degC along the strip's middle row (SPH) or the slab's edge y = z = 0 (FE), interpolated
linearly, compared with Neumann's s(t) at the snapshot's time (SPH stops on the first step at
or past 10 s). The enthalpy method's front advances a particle or node at a time: the error
band over 5-10 s (snapshots every 0.5 s) is recorded beside the value at 10 s.

Writes <figures>/stefan-accuracy.csv (one row per run: method, resolution, settings, particles
or nodes, steps, wall and CPU time of the tool's process, front and its error, the band, the largest
error at the reference's tabulated temperatures) and <figures>/stefan-accuracy.png: |front
error| against wall time, both methods, the Pareto front (no other run both faster and more
accurate) and each method's default marked (--chart-only redraws it from the CSV). About 6
minutes on one core (the SPH run at
dp = 0.0625 mm takes most of it; --quick leaves it out).
"""
import argparse
import csv
import math
import os
import resource
import subprocess
import time

import numpy as np

from . import REPOSITORY, case_file
from .checkpoint_input import fail, open_checkpoint, pyplot, run_tool, save_chart, values, write_table

KELVIN = 273.15
MATERIAL = case_file("materials", "stefan-steel.csv")
LENGTH, HEIGHT = 0.02, 0.005          # m
T_WALL, T_INITIAL, T_MELT = 1300.0, 1500.0, 1450.0  # degC
TABLE_10S = [(0.5, 1313.454), (1, 1326.881), (2, 1353.543), (3, 1379.773), (5, 1430.143), (10, 1470.864)]
SPH_DEFAULT_DP, FE_DEFAULT = 0.125e-3, (0.25e-3, 0.2)


class Neumann:
    """REFERENCE-DATA §1's two-phase solution, lambda by bisection (checked against its table)."""
    rho, k, cs, cl, L = 7000.0, 30.0, 700.0, 800.0, 260e3

    def __init__(self):
        self.a_s, self.a_l = self.k / (self.rho * self.cs), self.k / (self.rho * self.cl)
        self.nu = math.sqrt(self.a_s / self.a_l)

        def f(x):
            return (self.k * (T_MELT - T_WALL) * math.exp(-x * x) / (math.sqrt(math.pi * self.a_s) * math.erf(x))
                    - self.k * (T_INITIAL - T_MELT) * math.exp(-(self.nu * x) ** 2)
                    / (math.sqrt(math.pi * self.a_l) * math.erfc(self.nu * x))
                    - self.rho * self.L * x * math.sqrt(self.a_s))
        lo, hi = 1e-9, 5.0
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
        self.lam = 0.5 * (lo + hi)
        if abs(self.lam - 0.372653) > 5e-7 or abs(self.front(10.0) * 1e3 - 5.8317) > 5e-5:
            fail(f"Neumann's lambda {self.lam:.7f} differs from REFERENCE-DATA §1's 0.372653")
        for x, t in TABLE_10S:
            if abs(self.temperature(x * 1e-3, 10.0) - t) > 5e-4:
                fail(f"Neumann's T({x} mm, 10 s) differs from REFERENCE-DATA §1's {t}")

    def front(self, t):
        return 2.0 * self.lam * math.sqrt(self.a_s * t)

    def temperature(self, x, t):
        if x <= self.front(t):
            return T_WALL + (T_MELT - T_WALL) * math.erf(x / (2 * math.sqrt(self.a_s * t))) / math.erf(self.lam)
        return T_INITIAL - (T_INITIAL - T_MELT) * math.erfc(x / (2 * math.sqrt(self.a_l * t))) / math.erfc(self.nu * self.lam)


def crossing(x, t, level=T_MELT):
    """Where the profile (x increasing) first rises through `level`, linearly interpolated."""
    above = np.nonzero(t >= level)[0]
    if len(above) == 0 or above[0] == 0:
        return float("nan")
    i = above[0]
    return float(x[i - 1] + (level - t[i - 1]) * (x[i] - x[i - 1]) / (t[i] - t[i - 1]))


def measure(profiles, neumann):
    """Front error at the last profile, the band of errors over 5 s <= t, the largest error
    at the tabulated temperatures (10 s): profiles = [(time, x, T degC)]."""
    band = []
    for time_s, x, t in profiles:
        if time_s >= 5.0 - 1e-9:
            band.append(crossing(x, t) / neumann.front(time_s) - 1.0)
    time_s, x, t = profiles[-1]
    front = crossing(x, t)
    worst = max(abs(np.interp(xm * 1e-3, x, t) - neumann.temperature(xm * 1e-3, time_s)) for xm, _ in TABLE_10S)
    return {"time_s": time_s, "front_mm": front * 1e3, "reference_mm": neumann.front(time_s) * 1e3,
            "front_error_pct": 100.0 * (front / neumann.front(time_s) - 1.0),
            "band_min_pct": 100.0 * min(band), "band_max_pct": 100.0 * max(band), "worst_profile_K": worst}


def timed(command):
    """(wall, CPU) seconds of the tool's process: on a shared machine the CPU time (user + system)
    is the steadier of the two."""
    before, start = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
    run_tool(command, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    wall, after = time.perf_counter() - start, resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def sph_command(tool, dp, h_factor, material, path, snapshot_interval=0.5):
    """The SPH strip: heat alone, the wall a plate of fixed boundary particles at x < 0, one thread."""
    wall = math.ceil(2 * h_factor - 1e-9) * dp
    return [tool, "-q", "--dimension", "2", "--dp", repr(dp), "--h-factor", repr(h_factor),
            "--fluid-block", f"0 0 {LENGTH} {HEIGHT}", "--boundary-plate", f"{-wall!r} 0 0 {HEIGHT}",
            "--block-temperature-C", repr(T_INITIAL), "--wall-temperature-C", repr(T_WALL),
            "--wall-thermal", "fixed", "--material", material, "--flow", "false", "--rho-ref", "7000",
            "--gravity", "0 0", "--end-time", "10", "--snapshot-interval", repr(snapshot_interval), "--threads", "1",
            "--output", path]


def fe_mesh(bindir, out, element):
    """The FE slab one element across, made once per element size."""
    mesh = os.path.join(out, f"fe-mesh-{element * 1e6:.0f}um.h5")
    if not os.path.exists(mesh):
        run_tool([os.path.join(bindir, "solidus-mesh", "solidus-mesh"), "-q", "--shape", "box",
                  "--box-lower", "0,0,0", "--box-upper", f"{LENGTH},{element!r},{element!r}",
                  "--element-size", repr(element), "--output", mesh], stdout=subprocess.DEVNULL)
    return mesh


def fe_command(bindir, mesh, material, path, dt, snapshot_interval=0.5):
    """The FE slab: no current, the face x = 0 convective with h = 1e8 W/(m^2 K) to the wall's temperature."""
    return [os.path.join(bindir, "solidus-heat", "solidus-heat"), "-q", "--input", mesh, "--output", path,
            "--material", material, "--initial-C", repr(T_INITIAL), "--programme", "off 10",
            "--radiation-tags", "y_low", "--emissivity", "0", "--contact-tags", "y_high", "--contact-h", "0",
            "--convection-tags", "x_low", "--convection-h", "1e8", "--convection-ambient-C", repr(T_WALL),
            "--electrode-high", "x_high", "--electrode-low", "x_low", "--control-point", "0.01,0,0",
            "--probe", "wall:0,0,0", "--dt", repr(dt), "--snapshot-interval", repr(snapshot_interval)]


def sph_row_profile(g, path, dp):
    """(time, x, T degC) along the strip's middle row of the snapshot group g, and the particle count."""
    sp = g["particles"]["fluid"]
    kind = values(sp, "kind", None, path)
    x, y = values(sp, "position/x", "m", path), values(sp, "position/y", "m", path)
    t = values(sp, "temperature", "K", path) - KELVIN
    rows = round(HEIGHT / dp)
    row = (kind == 0) & (np.abs(y - (rows // 2 + 0.5) * dp) < 0.25 * dp)
    order = np.argsort(x[row])
    return (float(g.attrs["time"]), x[row][order], t[row][order]), len(kind)


def sph_run(tool, out, dp, h_factor):
    path = os.path.join(out, f"sph-dp{dp * 1e6:.0f}um-h{h_factor}.h5")
    seconds = timed(sph_command(tool, dp, h_factor, MATERIAL, path))
    profiles, count, steps = [], 0, 0
    with open_checkpoint(path, "sph") as f:
        for key in sorted(f["data"].keys(), key=int)[1:]:
            profile, count = sph_row_profile(f["data"][key], path, dp)
            profiles.append(profile)
            steps = int(key)
    return {"method": "SPH", "resolution_mm": dp * 1e3, "setting": f"h = {h_factor} dp", "dt_s": float("nan"),
            "count": count, "steps": steps, "wall_time_s": seconds[0], "cpu_time_s": seconds[1],
            "default": int(dp == SPH_DEFAULT_DP and h_factor == 1.3)}, profiles


def fe_run(bindir, out, element, dt):
    mesh = fe_mesh(bindir, out, element)
    path = os.path.join(out, f"fe-{element * 1e6:.0f}um-dt{dt}.h5")
    seconds = timed(fe_command(bindir, mesh, MATERIAL, path, dt))
    profiles = []
    with open_checkpoint(path, "heat") as f:
        nodes = values(f["mesh"], "nodes", "m", path)
        edge = (nodes[:, 1] == 0.0) & (nodes[:, 2] == 0.0)
        order = np.argsort(nodes[edge, 0])
        for key in sorted(f["data"].keys(), key=int)[1:]:
            g = f["data"][key]
            t = values(g["mesh"]["nodal"], "temperature", "K", path) - KELVIN
            profiles.append((float(g.attrs["time"]), nodes[edge, 0][order], t[edge][order]))
        steps = len(f["series"]["control"]["time"]) - 1
    return {"method": "FE", "resolution_mm": element * 1e3, "setting": f"dt = {dt} s", "dt_s": dt,
            "count": len(nodes), "steps": steps, "wall_time_s": seconds[0], "cpu_time_s": seconds[1],
            "default": int((element, dt) == FE_DEFAULT)}, profiles


def pareto(points):
    """Indices of the points (time, error) that no other point beats in both."""
    return [i for i, (t, e) in enumerate(points)
            if not any((t2 <= t and e2 < e) or (t2 < t and e2 <= e) for t2, e2 in points)]


def chart(rows, path):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(9.6, 4.8))
    style = {"SPH": ("tab:blue", "o"), "FE": ("tab:red", "s")}
    groups = {}
    for r in rows:
        groups.setdefault((r["method"], r["setting"]), []).append(r)
    for (method, setting), rs in groups.items():
        rs.sort(key=lambda r: r["wall_time_s"])
        colour, marker = style[method]
        fill = "full" if setting in ("h = 1.3 dp", "dt = 0.2 s") else "none"
        ls = {"h = 1.3 dp": "-", "h = 1.5 dp": "--", "dt = 0.2 s": "-", "dt = 1.0 s": ":", "dt = 0.05 s": "--"}[setting]
        times, errors = [r["wall_time_s"] for r in rs], [abs(r["front_error_pct"]) for r in rs]
        ax.plot(times, errors, ls, color=colour, marker=marker, fillstyle=fill, label=f"{method}, {setting}")
        # Up to the worst |error| over 5-10 s: how far the stepwise front strays from its value at 10 s.
        worst = [max(abs(r["band_min_pct"]), abs(r["band_max_pct"])) for r in rs]
        ax.vlines(times, errors, worst, color=colour, lw=0.6, alpha=0.5)
        for r in rs:
            ax.annotate(f"{r['resolution_mm']:g}", (r["wall_time_s"], abs(r["front_error_pct"])),
                        textcoords="offset points", xytext=(4, 3), fontsize=6, color=colour)
    pts = [(r["wall_time_s"], abs(r["front_error_pct"])) for r in rows]
    front = sorted((pts[i] for i in pareto(pts)), key=lambda p: p[0])
    ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="k", lw=1.0, alpha=0.6,
            label="Pareto front")
    for r in rows:
        if r["default"]:
            ax.plot(r["wall_time_s"], abs(r["front_error_pct"]), "*", ms=16, mfc="gold", mec="k",
                    label=f"{r['method']} default ({r['resolution_mm']:g} mm, {r['setting']})")
    ax.axhline(2.0, color="grey", ls="-.", lw=0.8, label="criterion 2 %")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time of the run [s] (one thread, shared 2-core machine: see docs/verification/stefan.md)")
    ax.set_ylabel("|front error| at 10 s [%]")
    ax.set_title("Two-phase Stefan (REFERENCE-DATA §1), 1 K mushy range: front at 10 s\n"
                 "labels: dp (SPH) or element size (FE) [mm]; bars: up to the worst |error| over 5-10 s",
                 fontsize=9)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    save_chart(fig, path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="folder for the runs' checkpoints (created if missing)")
    ap.add_argument("--figures", default=os.path.join(REPOSITORY, "docs", "figures"),
                    help="folder for stefan-accuracy.png and .csv [default docs/figures]")
    ap.add_argument("--bin", default=os.path.join(REPOSITORY, "build", "tools"),
                    help="the built tools' folder [default build/tools]")
    ap.add_argument("--sph-dp", type=float, nargs="+", default=[0.5, 0.25, 0.125, 0.0625],
                    help="SPH particle spacings [mm] [default 0.5 0.25 0.125 0.0625]")
    ap.add_argument("--fe-size", type=float, nargs="+", default=[1.0, 0.5, 0.25, 0.125, 0.0625],
                    help="FE element sizes [mm] [default 1 0.5 0.25 0.125 0.0625]")
    ap.add_argument("--quick", action="store_true", help="leave out the finest SPH spacing (0.0625 mm)")
    ap.add_argument("--chart-only", action="store_true",
                    help="run nothing: redraw the chart from <figures>/stefan-accuracy.csv")
    args = ap.parse_args()
    if args.chart_only:
        table = os.path.join(args.figures, "stefan-accuracy.csv")
        if not os.path.isfile(table):
            fail(f"{table}: no such file (expected the sweep's numbers; run without --chart-only)")
        with open(table, newline="") as f:
            rows = [{k: (v if k in ("method", "setting") else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]
        chart(rows, os.path.join(args.figures, "stefan-accuracy.png"))
        return
    for tool in ("solidus-sph", "solidus-heat", "solidus-mesh"):
        exe = os.path.join(args.bin, tool, tool)
        if not os.access(exe, os.X_OK):
            fail(f"{exe}: not an executable (expected the built {tool}; --bin)")
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    neumann = Neumann()
    rows = []

    def add(run):
        row, profiles = run
        row.update(measure(profiles, neumann))
        rows.append(row)
        print(f"{row['method']} {row['resolution_mm']:g} mm, {row['setting']}: front {row['front_mm']:.4f} mm "
              f"({row['front_error_pct']:+.2f} %, band {row['band_min_pct']:+.2f} .. {row['band_max_pct']:+.2f} %), "
              f"profile {row['worst_profile_K']:.2f} K, {row['wall_time_s']:.1f} s wall, {row['cpu_time_s']:.1f} s CPU",
              flush=True)

    for element in args.fe_size:
        for dt in (1.0, 0.2, 0.05):
            add(fe_run(args.bin, args.out, element * 1e-3, dt))
    sph = os.path.join(args.bin, "solidus-sph", "solidus-sph")
    spacings = [d for d in args.sph_dp if not (args.quick and d <= 0.0625 + 1e-12)]
    for dp in sorted(spacings, reverse=True):
        add(sph_run(sph, args.out, dp * 1e-3, 1.3))
    for dp in sorted(spacings, reverse=True)[:3]:
        add(sph_run(sph, args.out, dp * 1e-3, 1.5))
    write_table(os.path.join(args.figures, "stefan-accuracy.csv"), rows)
    chart(rows, os.path.join(args.figures, "stefan-accuracy.png"))


if __name__ == "__main__":
    main()
