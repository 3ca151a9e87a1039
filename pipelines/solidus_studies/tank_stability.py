"""The 2D hydrostatic tank (cases/hydrostatic-tank) as a stability and accuracy check of the SPH
flow: each run is stable, inaccurate or stopped by the blow-up guard
(docs/verification/sph-stability-map.md).

  point CHECKPOINT --row ROW.csv [--bound 0.02]
      one run's verdict as a one-row CSV: its settings (dp, h/dp, CFL), its status, and the
      mid-depth pressure against rho g d;
  chart ROW.csv ... --figures DIR
      the map sph_stability_map.png (CFL against h/dp, and CFL against dp) and its numbers
      sph_stability_map.csv.

The pressure: over the snapshots of the last third of the run, the fluid particles' mean
pressure in the band |y - H/2| < dp, W/4 < x < 3W/4 (H, W: the fluid block's height and width)
against the mean of rho_ref g (S - y) over the same particles, S the free surface at the start
(the highest fluid particle + dp/2) (the check of
docs/verification/sph-hydrostatic-tank.md). A run is
- "guard" when solidus-sph stopped it (exit 1, status "stopped: <criterion> at step N");
- "inaccurate" when it ran to its end but that pressure is off by more than --bound;
- "stable" otherwise.
"""
import math
import os

import numpy as np

from .checkpoint_input import csv_file, fail, open_checkpoint, parse_config, pyplot, read_csv_rows, save_chart, text, values
from .study_options import point_and_chart

G_DEFAULT = 9.80665


def mid_depth_pressure_error(f, path, cfg):
    """(relative error of the band's mean pressure against rho g d, snapshots used)."""
    x0, y0, x1, y1 = (float(v) for v in cfg["fluid-block"].strip("[]").strip('"').split())
    dp, rho = float(cfg["dp"]), float(cfg["rho-ref"])
    g = abs(float(cfg["gravity"].split()[1])) if cfg.get("gravity") else G_DEFAULT
    steps = sorted(f["data"].keys(), key=int)
    t_end = float(f["data"][steps[-1]].attrs["time"])
    # The free surface: half a spacing above the highest fluid particle of the start (the block's
    # top where the lattice fills it exactly, a little below where dp does not divide it).
    first = f["data"][steps[0]]["particles"]["fluid"]
    y1 = float(np.max(values(first, "position/y", "m", path)[values(first, "kind", None, path) == 0])) + 0.5 * dp
    p_sum, ref_sum, used = 0.0, 0.0, 0
    for s in steps:
        snap = f["data"][s]
        if float(snap.attrs["time"]) < 2.0 / 3.0 * t_end:
            continue
        sp = snap["particles"]["fluid"]
        fluid = values(sp, "kind", None, path) == 0
        x, y = values(sp, "position/x", "m", path)[fluid], values(sp, "position/y", "m", path)[fluid]
        p = values(sp, "pressure", "Pa", path)[fluid]
        band = (np.abs(y - 0.5 * (y0 + y1)) < dp) & (x > x0 + 0.25 * (x1 - x0)) & (x < x1 - 0.25 * (x1 - x0))
        if not band.any():
            continue
        p_sum += float(np.mean(p[band]))
        ref_sum += float(np.mean(rho * g * (y1 - y[band])))
        used += 1
    if used == 0:
        return math.nan, 0
    return p_sum / ref_sum - 1.0, used


def point(args):
    with open_checkpoint(args.checkpoint, "sph") as f:
        cfg = parse_config(text(f.attrs["config"]))
        status = text(f.attrs["status"])
        error, used = mid_depth_pressure_error(f, args.checkpoint, cfg) if status == "complete" else (math.nan, 0)
        steps = max(int(s) for s in f["data"].keys())
    if status == "complete":
        verdict = "stable" if abs(error) <= args.bound else "inaccurate"
        criterion = ""
    elif status.startswith("stopped: ") and "interrupted" not in status:
        verdict = "guard"
        criterion = status[len("stopped: "):].split(" at step")[0]
    else:
        fail(f"{args.checkpoint}: status '{status}' (expected a complete run or one the blow-up guard stopped)")
    r = dict(dp=float(cfg["dp"]), h_factor=float(cfg["h-factor"]), cfl=float(cfg["cfl"]),
             integrator=cfg.get("integrator", "verlet"), verdict=verdict,
             criterion=criterion, pressure_error=error, bound=args.bound, snapshots_used=used,
             last_snapshot_step=steps, checkpoint=os.path.basename(args.checkpoint))
    with csv_file(args.row) as w:
        w.writerow(r.keys())
        w.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in r.values()])


STYLE = {"stable": dict(marker="o", color="tab:green"), "inaccurate": dict(marker="s", color="tab:orange"),
         "guard": dict(marker="X", color="tab:red")}


def chart(args):
    rows = read_csv_rows(args.rows)
    if not rows:
        fail("no rows to chart")
    for r in rows:
        for k in ("dp", "h_factor", "cfl", "pressure_error", "bound"):
            r[k] = float(r[k])
    rows.sort(key=lambda r: (r["integrator"] != "verlet", r["dp"], r["h_factor"], r["cfl"]))
    os.makedirs(args.figures, exist_ok=True)
    base = os.path.join(args.figures, "sph_stability_map")
    with csv_file(base + ".csv") as w:
        keys = ["dp", "h_factor", "cfl", "integrator", "verdict", "criterion", "pressure_error", "bound",
                "snapshots_used"]
        w.writerow(keys)
        for r in rows:
            w.writerow([f"{r[k]:.6g}" if isinstance(r[k], float) else r[k] for k in keys])
    plt = pyplot()
    # The h/dp panel at the dp most runs share; the dp panel at the h/dp most runs share (both
    # with Verlet); the integrators' panel at both.
    verlet = [r for r in rows if r["integrator"] == "verlet"]
    dps = [r["dp"] for r in verlet]
    hfs = [r["h_factor"] for r in verlet]
    dp_main = max(set(dps), key=dps.count)
    hf_main = max(set(hfs), key=hfs.count)
    names = sorted({r["integrator"] for r in rows}, key=lambda n: n != "verlet")
    for r in rows:
        r["integrator_index"] = names.index(r["integrator"])
    panels = [("h_factor", "h / dp (Verlet)", [r for r in verlet if r["dp"] == dp_main], f"dp = {dp_main:g} m"),
              ("dp", "dp [m] (Verlet)", [r for r in verlet if r["h_factor"] == hf_main], f"h = {hf_main:g} dp"),
              ("integrator_index", "integrator", [r for r in rows if r["dp"] == dp_main and r["h_factor"] == hf_main],
               f"dp = {dp_main:g} m, h = {hf_main:g} dp")]
    panels = [p for p in panels if len({r[p[0]] for r in p[2]}) > 1] or panels[:1]
    fig, axes = plt.subplots(1, len(panels), figsize=(max(7.5, 4.6 * len(panels)), 4.8), squeeze=False)
    bound = rows[0]["bound"]
    for ax, (key, label, mine, fixed) in zip(axes[0], panels):
        for verdict, style in STYLE.items():
            pts = [r for r in mine if r["verdict"] == verdict]
            ax.scatter([r[key] for r in pts], [r["cfl"] for r in pts], s=90, label=verdict, **style)
        for r in mine:
            note = (f"{100 * r['pressure_error']:+.1f}%" if r["verdict"] != "guard"
                    else r["criterion"].replace("density runaway", "density").replace("time step below the floor", "dt"))
            ax.annotate(note, (r[key], r["cfl"]), textcoords="offset points", xytext=(7, -3), fontsize=6)
        ax.set_yscale("log")
        ax.margins(x=0.15, y=0.15)
        if key == "dp":
            ax.set_xscale("log")
        if key == "integrator_index":
            ax.set_xticks(range(len(names)))
            ax.set_xticklabels(names)
            ax.set_xlim(-0.6, len(names) - 0.4)
        ax.set_xlabel(label)
        ax.set_ylabel("CFL number (--cfl)")
        ax.set_title(f"{fixed}", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=3)
    fig.suptitle("SPH stability map, 2D hydrostatic tank: each point a run, stable, inaccurate\n"
                 f"(mid-depth pressure off rho g d by > {100 * bound:g} %) or stopped by the blow-up guard "
                 "(labels: pressure error or criterion)", fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    save_chart(fig, base + ".png", dpi=100)


def main():
    def add_point(p):
        p.add_argument("--bound", type=float, default=0.02, help="largest relative pressure error of a stable run")

    point_and_chart(__doc__, add_point, lambda c: None, point, chart)


if __name__ == "__main__":
    main()
