"""Frozen solids as a model reduction (solidus-sph --rigid-solid-fraction below 1) on the closed
box of freezing steel (cases/solidification-box; the runs: `make -f pipelines/solidification-box.mk
frozen`, each row made by solidification_stability's `point`): what freezing the mushy zone
earlier saves (force evaluations, the exact measure of the solver's work; wall time) and what it
costs in accuracy against the full model (rigid only when fully solid, f = 1) at the same solid
viscosity (the freezing time), with the final volume against M/rho_s as an independent check of
both (docs/verification/solidification-stability.md#frozen-solids).

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.frozen_solids ROW.csv ... --figures DIR
      frozen_solids.png and its numbers frozen_solids.csv
"""
import argparse
import math
import os

from .checkpoint_input import fail, pyplot, read_csv_rows, save_chart, write_table

KEYS = ("rigid_solid_fraction", "solid_viscosity", "default_viscosity", "verdict", "criterion", "reason", "steps",
        "force_evaluations", "wall_s", "freezing_time_s", "reference_freezing_time_s", "freezing_time_error", "time_bound",
        "volume_error", "viscous_bound_share", "status")


def load(paths):
    rows = read_csv_rows(paths)
    if not rows:
        fail("no rows to chart")
    out = []
    for r in rows:
        if "rigid_solid_fraction" not in r:
            fail(f"a row has no rigid_solid_fraction column (remake it: make -f pipelines/solidification-box.mk frozen)")
        o = {k: r[k] for k in KEYS}
        for k in ("rigid_solid_fraction", "solid_viscosity", "force_evaluations", "wall_s", "freezing_time_s",
                  "reference_freezing_time_s", "freezing_time_error", "time_bound", "volume_error", "viscous_bound_share"):
            o[k] = float(o[k])
        o["steps"] = int(o["steps"])
        if not math.isfinite(o["force_evaluations"]):  # a stopped run writes no timing: symplectic, two a step
            o["force_evaluations"] = 2.0 * o["steps"]
        o["default_viscosity"] = o["default_viscosity"] == "True"
        out.append(o)
    # The full model's own row: its freezing time is its reference.
    for o in out:
        if o["rigid_solid_fraction"] == 1.0:
            o["reference_freezing_time_s"], o["freezing_time_error"] = o["freezing_time_s"], 0.0
    out.sort(key=lambda o: (o["solid_viscosity"], o["rigid_solid_fraction"]))
    return out


def chart(args):
    rows = load(args.rows)
    os.makedirs(args.figures, exist_ok=True)
    base = os.path.join(args.figures, "frozen_solids")
    write_table(base + ".csv", rows)
    plt = pyplot()
    fig, (cost, time, volume) = plt.subplots(1, 3, figsize=(15, 4.8))
    for nu in sorted({o["solid_viscosity"] for o in rows}):
        mine = [o for o in rows if o["solid_viscosity"] == nu]
        full = next((o for o in mine if o["rigid_solid_fraction"] == 1.0), None)
        label = f"ν_s {nu:.3g} m²/s" + (" (default)" if mine[0]["default_viscosity"] else "")
        f = [o["rigid_solid_fraction"] for o in mine]
        line = cost.plot(f, [o["force_evaluations"] / full["force_evaluations"] if full else math.nan for o in mine],
                         "o-", label=label)[0]
        colour = line.get_color()
        time.plot(f, [100 * o["freezing_time_error"] for o in mine], "o-", color=colour, label=label)
        volume.plot(f, [100 * o["volume_error"] for o in mine], "o-", color=colour, label=label)
        for o in mine:
            if o["verdict"] != "stable":  # beyond the map's bounds: here, the freezing time's
                time.scatter([o["rigid_solid_fraction"]], [100 * o["freezing_time_error"]], s=140,
                             facecolors="none", edgecolors="red")
    cost.axhline(1.0, color="grey", lw=0.8)
    cost.set(xlabel="rigid from solid fraction f", ylabel="force evaluations / full model's (f = 1)",
             title="what it saves")
    bound = next((o["time_bound"] for o in rows if math.isfinite(o["time_bound"])), math.nan)
    time.axhline(0.0, color="grey", lw=0.8)
    for sign in (-1, 1):
        time.axhline(sign * 100 * bound, color="red", lw=0.8, ls=":")
    time.set(xlabel="rigid from solid fraction f", ylabel="freezing time − full model's [%]",
             title="what it costs: the freezing time")
    volume.axhline(0.0, color="grey", lw=0.8)
    volume.set(xlabel="rigid from solid fraction f", ylabel="final volume / (M/ρ_s) − 1 [%]",
               title="check: the final volume against mass conservation")
    for ax in (cost, time, volume):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Frozen solids on the closed box (2D, 144 fluid particles, symplectic, CFL 0.2): particles rigid "
                 "from solid fraction f instead of 1; red circles: freezing time beyond the map's 2 % bound", fontsize=10)
    fig.tight_layout()
    save_chart(fig, base + ".png")
    for o in rows:
        print(f"f {o['rigid_solid_fraction']:g} nu_s {o['solid_viscosity']:.3g}: {o['verdict']}, {o['steps']} steps, "
              f"{o['force_evaluations']:.0f} evaluations, {o['wall_s']:.2f} s, freezing {o['freezing_time_s']:.4g} s "
              f"({100 * o['freezing_time_error']:+.2f} %), volume {100 * o['volume_error']:+.2f} %")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rows", nargs="+", help="the frozen sweep's rows (runs/solidification-box/frozen/table.csv)")
    ap.add_argument("--figures", required=True, help="folder for the chart and its CSV (created if missing)")
    chart(ap.parse_args())


if __name__ == "__main__":
    main()
