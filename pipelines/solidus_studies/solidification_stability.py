"""The closed box of freezing steel (cases/solidification-box) as a stability, accuracy and cost
check of SPH solidification: each run, at a solid viscosity, a CFL number and an integrator, is
stable, inaccurate or stopped by the blow-up guard
(docs/verification/solidification-stability.md).

  point CHECKPOINT --material FILE --row ROW.csv [--bound 0.01] [--temperature-tolerance 0.1]
        [--wall FILE] [--timing FILE]
      one run's verdict as a one-row CSV: its settings, its status, the final volume against
      M/rho_s, the freezing time, the temperatures' excursion, its steps, time step and cost;
  chart ROW.csv ... --figures DIR
      solidification_stability.png (the map per integrator: solid viscosity against CFL; the
      cost and the mean time step against the solid viscosity) and its numbers
      solidification_stability.csv.

The references are independent of the runs:
- the final volume: the fluid's mass M over the material's solid density rho_s = rho(T_s) (mass
  conservation and the material table): V = sum m/rho over the fluid particles of the last
  snapshot, the measure of the test SphSolidification.ClosedBoxShrinks...;
- the temperatures: conduction's maximum principle keeps every particle within [the walls'
  temperature, the initial one] (the run series' min_temperature and max_temperature).
The freezing time, the first row of the run series with liquid_fraction <= 1e-9, is reported,
not judged: no closed form gives it for this box, and it moves by 10 % between dp and dp/2.

A run is
- "guard" when solidus-sph stopped it (exit 1, status "stopped: <criterion> at step N");
- "inaccurate" when it ran to its end but its volume is off M/rho_s by more than --bound, a
  temperature leaves [wall, initial] by more than --temperature-tolerance K, or liquid is left;
- "stable" otherwise.
"""
import math
import os
import re

import numpy as np

from .checkpoint_input import (csv_file, fail, open_checkpoint, parse_config, pyplot, read_csv_rows, save_chart, text,
                               values, write_table)
from .material_table import read_material
from .study_options import point_and_chart
from .tank_stability import STYLE  # the verdicts' markers, as on the flow's map

KELVIN = 273.15


def default_solid_viscosity(cfg):
    """solidus-sph's default --solid-viscosity: h c0 / (8 CFL) (docs/sph.md, Solidification)."""
    h = float(cfg["dp"]) * float(cfg["h-factor"])
    return h * float(cfg["sound-speed"]) / (8.0 * float(cfg["cfl"]))


def series_column(run, name, path):
    if name not in run:
        fail(f"{path}: the run series has no column '{name}' (expected a run with --material and the flow on)")
    return run[name][()]


def final_volume(f, path):
    """(sum m/rho, sum m) of the fluid particles of the last snapshot [m^2, kg/m in 2D]."""
    last = f["data"][max(f["data"].keys(), key=int)]["particles"]
    sp = last[next(iter(last.keys()))]
    fluid = values(sp, "kind", None, path) == 0
    m, rho = values(sp, "mass", None, path)[fluid], values(sp, "density", "kg/m^3", path)[fluid]
    return float(np.sum(m / rho)), float(np.sum(m))


def freezing_time_of(path):
    """The first time of the run series of the checkpoint `path` with liquid_fraction <= 1e-9
    (NaN when liquid is left)."""
    with open_checkpoint(path, "sph") as f:
        run = f["series"]["run"]
        t, liquid = series_column(run, "time", path), series_column(run, "liquid_fraction", path)
    frozen = liquid <= 1e-9
    return float(t[np.argmax(frozen)]) if frozen.any() else math.nan


def point(args):
    mat = read_material(args.material)
    t_s, t_l = float(mat.scalars["solidus"]), float(mat.scalars["liquidus"])
    rho_s = mat.property("rho", t_s)
    nu_l = mat.property("mu", t_l) / mat.property("rho", t_l)
    with open_checkpoint(args.checkpoint, "sph") as f:
        cfg = parse_config(text(f.attrs["config"]))
        status = text(f.attrs["status"])
        run = f["series"]["run"]
        t = series_column(run, "time", args.checkpoint)
        dt = series_column(run, "dt", args.checkpoint)
        binding = series_column(run, "dt_binding", args.checkpoint)
        liquid = series_column(run, "liquid_fraction", args.checkpoint)
        t_min = float(np.min(series_column(run, "min_temperature", args.checkpoint))) - KELVIN
        t_max = float(np.max(series_column(run, "max_temperature", args.checkpoint))) - KELVIN
        volume, mass = final_volume(f, args.checkpoint) if status == "complete" else (math.nan, math.nan)
        # A complete run reached its last snapshot's time (the series keeps every 10th step).
        reached = float(f["data"][max(f["data"].keys(), key=int)].attrs["time"]) if status == "complete" else float(t[-1])
        last_step = max(int(k) for k in f["data"].keys())
    stopped_at = re.search(r" at step (\d+)", status)
    # a complete run's last step is its last snapshot's; a stopped one's, its status's
    steps = int(stopped_at.group(1)) if status.startswith("stopped: ") and stopped_at else last_step
    frozen = liquid <= 1e-9
    freezing_time = float(t[np.argmax(frozen)]) if frozen.any() else math.nan
    t_wall, t_init = float(cfg["wall-temperature-C"]), float(cfg["temperature-C"])
    excursion = max(t_wall - t_min, t_max - t_init, 0.0)
    volume_error = volume / (mass / rho_s) - 1.0 if status == "complete" else math.nan
    nu_option = float(cfg.get("solid-viscosity", "0"))
    nu_s = nu_option if nu_option > 0 else default_solid_viscosity(cfg)
    integrator = cfg.get("integrator", "auto")
    if integrator == "auto":  # with solidification (docs/sph.md)
        integrator = "symplectic"
    reference_time, time_error = math.nan, math.nan
    if args.reference:
        reference_time = freezing_time_of(args.reference)
        time_error = freezing_time / reference_time - 1.0
    criterion, reason = "", ""
    if status == "complete":
        reasons = []
        if args.reference and not abs(time_error) <= args.time_bound:
            reasons.append(f"freezing time {100 * time_error:+.1f} % off the reference")
        if not abs(volume_error) <= args.bound:
            reasons.append(f"volume {100 * volume_error:+.2f} %")
        if excursion > args.temperature_tolerance:
            reasons.append(f"T off [wall, initial] by {excursion:.3g} K")
        if not frozen.any():
            reasons.append(f"liquid left at the end ({float(liquid[-1]):.3g})")
        verdict = "inaccurate" if reasons else "stable"
        reason = "; ".join(reasons)
    elif status.startswith("stopped: ") and "interrupted" not in status:
        verdict = "guard"
        criterion = status[len("stopped: "):].split(" at step")[0]
    else:
        fail(f"{args.checkpoint}: status '{status}' (expected a complete run or one the blow-up guard stopped)")
    wall = math.nan
    if args.wall:
        try:
            wall = float(open(args.wall).read().split()[0])
        except (OSError, ValueError, IndexError):
            fail(f"{args.wall}: no wall time (remake the run: make -B {args.checkpoint})")
    solver_wall, force_evaluations = math.nan, math.nan
    if args.timing and os.path.isfile(args.timing):
        rows = read_csv_rows([args.timing])
        if rows:
            solver_wall = float(rows[0]["wall_time_s"])
            force_evaluations = float(rows[0]["force_evaluations"])
    role = "reference" if os.path.basename(args.checkpoint).startswith("reference-") else "point"
    r = dict(role=role, integrator=integrator, cfl=float(cfg["cfl"]), solid_viscosity_option=nu_option,
             rigid_solid_fraction=float(cfg.get("rigid-solid-fraction", "1")),
             solid_viscosity=nu_s, default_viscosity=nu_option == 0.0, nu_s_over_nu_l=nu_s / nu_l,
             verdict=verdict, criterion=criterion, reason=reason,
             volume_error=volume_error, bound=args.bound, temperature_excursion_K=excursion,
             freezing_time_s=freezing_time, reference_freezing_time_s=reference_time,
             freezing_time_error=time_error, time_bound=args.time_bound if args.reference else math.nan,
             time_reached_s=reached, steps=steps,
             mean_dt_s=reached / steps if steps > 0 else math.nan, median_dt_s=float(np.median(dt)),
             viscous_bound_share=float(np.mean(binding == 2)),
             viscous_limit_s=0.125 * (float(cfg["dp"]) * float(cfg["h-factor"])) ** 2 / nu_s,
             wall_s=wall, solver_wall_s=solver_wall, force_evaluations=force_evaluations,
             status=status, checkpoint=os.path.basename(args.checkpoint))
    write_table(args.row, [r])


FLOATS = ("reference_freezing_time_s", "freezing_time_error", "time_bound", "cfl", "solid_viscosity_option",
          "rigid_solid_fraction",
          "solid_viscosity", "nu_s_over_nu_l", "volume_error", "bound",
          "temperature_excursion_K", "freezing_time_s", "time_reached_s", "mean_dt_s", "median_dt_s",
          "viscous_bound_share", "viscous_limit_s", "wall_s", "solver_wall_s", "force_evaluations")


def short(criterion):
    return (criterion.replace("density runaway", "density").replace("time step below the floor", "dt floor")
            .replace("particle left the domain", "domain").replace("non-finite", "NaN"))


def chart(args):
    rows = read_csv_rows(args.rows)
    if not rows:
        fail("no rows to chart")
    for r in rows:
        for k in FLOATS:
            r[k] = float(r[k])
        r["steps"] = int(r["steps"])
        r["default_viscosity"] = r["default_viscosity"] == "True"
    rows.sort(key=lambda r: (r["integrator"] != "verlet", r["cfl"], r["solid_viscosity"]))
    for r in rows:  # Verlet evaluates the forces once a step, the symplectic scheme twice (--timing
        # says so for the complete runs; a stopped run writes no timing)
        r["force_evaluations"] = float(r["steps"] * (2 if r["integrator"] == "symplectic" else 1))
    os.makedirs(args.figures, exist_ok=True)
    base = os.path.join(args.figures, "solidification_stability")
    keys = ["role", "integrator", "cfl", "solid_viscosity", "default_viscosity", "nu_s_over_nu_l", "verdict", "criterion",
            "reason", "volume_error", "bound", "temperature_excursion_K", "freezing_time_s", "reference_freezing_time_s",
            "freezing_time_error", "time_bound", "time_reached_s", "steps", "mean_dt_s", "viscous_bound_share", "force_evaluations", "wall_s",
            "solver_wall_s"]
    with csv_file(base + ".csv") as w:
        w.writerow(keys)
        for r in rows:
            w.writerow([f"{r[k]:.6g}" if isinstance(r[k], float) else r[k] for k in keys])
    plt = pyplot()
    names = sorted({r["integrator"] for r in rows}, key=lambda n: n != "verlet")
    cfls = sorted({r["cfl"] for r in rows})
    nu_ratio = rows[0]["nu_s_over_nu_l"] / rows[0]["solid_viscosity"]
    bound = rows[0]["bound"]
    refs = [r for r in rows if r["role"] == "reference"]
    ref_cfl = f"{refs[0]['cfl']:g}" if refs else "-"
    default_nus = {r["solid_viscosity"] for r in rows if r["default_viscosity"]}
    time_bound = next((r["time_bound"] for r in rows if math.isfinite(r["time_bound"])), math.nan)
    fig = plt.figure(figsize=(14, 10))
    grid = fig.add_gridspec(2, 6)
    maps = [fig.add_subplot(grid[0, 3 * k:3 * k + 3]) for k in range(2)]
    costs = [fig.add_subplot(grid[1, 2 * k:2 * k + 2]) for k in range(3)]
    for ax, name in zip(maps, names):
        mine = [r for r in rows if r["integrator"] == name]
        for verdict, style in STYLE.items():
            for role, marker, suffix in (("point", style["marker"], ""), ("reference", "D", f" (reference, CFL {ref_cfl})")):
                pts = [r for r in mine if r["verdict"] == verdict and r["role"] == role]
                if not pts:
                    continue
                ax.scatter([r["solid_viscosity"] for r in pts], [r["cfl"] for r in pts], s=90, label=verdict + suffix,
                           edgecolors=["black" if r["default_viscosity"] else "none" for r in pts], linewidths=1.5,
                           marker=marker, color=style["color"])
        for r in mine:
            if r["verdict"] == "guard":
                note = f"{short(r['criterion'])}\nt={1e3 * r['time_reached_s']:.1f} ms"
            elif r["role"] == "reference":
                note = f"V {100 * r['volume_error']:+.2f}%\nt_f {1e3 * r['freezing_time_s']:.1f} ms"
            else:
                note = f"V {100 * r['volume_error']:+.2f}%\nt_f {100 * r['freezing_time_error']:+.1f}%"
            # The defaults lie close to the listed viscosities: their labels go below.
            below = r["default_viscosity"] or r["role"] == "reference" and r["solid_viscosity"] in default_nus
            ax.annotate(note, (r["solid_viscosity"], r["cfl"]), textcoords="offset points",
                        xytext=(0, -9 if below else 8), ha="center", va="top" if below else "bottom", fontsize=5.5)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_yticks(cfls)
        ax.set_yticklabels([f"{c:g}" for c in cfls])
        ax.minorticks_off()
        ax.set_ylim(min(cfls) / 1.5, max(cfls) * 1.6)
        ax.margins(x=0.12)
        ax.set_xlabel("solid viscosity nu_s [m^2/s] (black ring: the default h c0/(8 CFL))")
        ax.set_ylabel("CFL number (--cfl)")
        top = ax.secondary_xaxis("top", functions=(lambda x: x * nu_ratio, lambda x: x / nu_ratio))
        top.set_xlabel("nu_s / nu_l", fontsize=8)
        ax.set_title(f"{name}", fontsize=10, pad=2)
        ax.grid(True, which="major", alpha=0.3)
    for ax in maps[:len(names)]:
        ax.legend(fontsize=7, loc="lower left")
    point_cfls = {r["cfl"] for r in rows if r["role"] == "point"}
    colours = {c: col for c, col in zip(cfls, ["tab:blue", "tab:purple", "tab:brown", "tab:olive", "tab:cyan"])}
    lines = {"verlet": "--", "symplectic": "-"}
    for ax, key, label in ((costs[0], "wall_s", "wall time [s] (one thread, shared machine)"),
                           (costs[1], "force_evaluations", "force evaluations (steps x 1 Verlet, x 2 symplectic)"),
                           (costs[2], "mean_dt_s", "mean time step [s] (time reached / steps)")):
        for name in names:
            for c in cfls:
                mine = sorted((r for r in rows if r["integrator"] == name and r["cfl"] == c and
                               (r["role"] == "point" or r["cfl"] not in point_cfls)),
                              key=lambda r: r["solid_viscosity"])
                if not mine:
                    continue
                ax.plot([r["solid_viscosity"] for r in mine], [r[key] for r in mine], lines.get(name, ":"),
                        color=colours[c], lw=1, label=f"{name}, CFL {c:g}")
                for r in mine:
                    ax.scatter([r["solid_viscosity"]], [r[key]], s=40, zorder=3,
                               edgecolors="black" if r["default_viscosity"] else "none", **STYLE[r["verdict"]])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("solid viscosity nu_s [m^2/s]")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    nus = np.logspace(np.log10(min(r["solid_viscosity"] for r in rows)), np.log10(max(r["solid_viscosity"] for r in rows)), 50)
    limit = rows[0]["viscous_limit_s"] * rows[0]["solid_viscosity"]
    costs[2].plot(nus, limit / nus, "k:", lw=1.2, label="viscous limit 0.125 h^2/nu_s")
    costs[0].legend(fontsize=6.5, loc="upper left")
    costs[2].legend(fontsize=6.5, loc="upper right")
    for ax in costs[:2]:
        ax.set_title("stopped runs (crosses): the cost up to the stop", fontsize=8)
    for ax in maps[len(names):]:
        ax.axis("off")
    fig.suptitle("SPH solidification, closed 6 x 6 mm box frozen by 1000 degC walls (dp 0.5 mm, h 1.5 dp, c0 15 m/s, "
                 "0.1 s): each point a run,\nstable, inaccurate (final volume off M/rho_s by > "
                 f"{100 * bound:g} %, freezing time t_f off the symplectic CFL {ref_cfl} run at the same nu_s by > "
                 f"{100 * time_bound:g} %,\nT outside [wall, initial], or liquid left) or stopped by the blow-up guard "
                 "(labels: volume and freezing-time errors, or criterion and time of the stop)", fontsize=9, y=0.995)
    fig.tight_layout(rect=(0, 0, 1, 0.965))
    save_chart(fig, base + ".png", dpi=100)


def main():
    def add_point(p):
        p.add_argument("--material", required=True, help="the run's material file (its solid density, liquid viscosity)")
        p.add_argument("--bound", type=float, default=0.01, help="largest relative volume error of a stable run")
        p.add_argument("--temperature-tolerance", type=float, default=0.1,
                       help="largest excursion [K] of a temperature outside [wall, initial] of a stable run")
        p.add_argument("--reference", help="the run whose freezing time is the convergence reference of this one "
                       "(the same solid viscosity at a smaller time step)")
        p.add_argument("--time-bound", type=float, default=0.02,
                       help="largest relative freezing-time error against --reference of a stable run")
        p.add_argument("--wall", help="the file holding the run's wall time [s] (pipelines/solidification-box.mk)")
        p.add_argument("--timing", help="the run's --timing CSV, where it wrote one (complete runs)")

    point_and_chart(__doc__, add_point, lambda c: None, point, chart)


if __name__ == "__main__":
    main()
