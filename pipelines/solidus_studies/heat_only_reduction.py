"""Model reduction: heat-only stepping at rest (solidus-sph --rest-speed) on the settling tank of
cases/settling-tank. Runs full physics and each rest speed, and charts what it saves (steps and
wall time against full physics) and what it costs (the largest temperature difference from full
physics at the snapshots, over the temperature span).

  PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.heat_only_reduction \\
      --tool build/tools/solidus-sph/solidus-sph --out runs/heat-only --figures docs/figures
"""
import csv
import os

from . import case_file
from .checkpoint_input import fail, open_checkpoint, pyplot, run_tool, save_chart, write_table
from .study_options import study_arguments
SPEEDS = [1e-3, 3e-4, 1e-4, 3e-5, 1e-5]  # m/s; 0 is full physics


def run(tool, out, speed):
    """The run at rest speed `speed` (0: full physics): its checkpoint and its timing row."""
    name = os.path.join(out, f"rest-{speed:g}")
    command = [tool, "-q", "--config", case_file("settling-tank", "settling-tank.ini"), "--material",
               case_file("settling-tank", "liquid.csv"), "--rest-speed", f"{speed:g}", "--output", name + ".h5",
               "--timing", name + ".csv"]
    if not (os.path.exists(name + ".h5") and os.path.exists(name + ".csv")):
        run_tool(command)
    with open(name + ".csv") as f:
        timing = next(csv.DictReader(f))
    return name + ".h5", timing


def temperatures(path):
    """Each snapshot's (time, fluid temperatures in id order)."""
    import numpy as np
    with open_checkpoint(path, "sph") as f:
        out = []
        for key in sorted(f["data"], key=int):
            g = f["data"][key]["particles"]["fluid"]
            kind, ids, t = g["kind"][:], g["id"][:], g["temperature"][:]
            order = np.argsort(ids)
            out.append((float(f["data"][key].attrs["time"]), t[order][kind[order] == 0]))
        return out


def main():
    ap = study_arguments(__doc__)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    os.makedirs(args.figures, exist_ok=True)
    full_path, full_timing = run(args.tool, args.out, 0.0)
    full = temperatures(full_path)
    span = max(float(t.max() - t.min()) for _, t in full)
    rows = []
    for speed in SPEEDS:
        path, timing = run(args.tool, args.out, speed)
        reduced = temperatures(path)
        # Full steps end just past a snapshot time, heat-only steps on it: within a full step.
        if len(reduced) != len(full) or any(abs(a - b) > 1e-3 for (a, _), (b, _) in zip(reduced, full)):
            fail(f"{path}: snapshot times differ from full physics' ({full_path}) by more than 1 ms")
        worst = max(float(abs(a - b).max()) for (_, a), (_, b) in zip(full, reduced))
        rows.append({"rest_speed_m_per_s": speed, "steps": int(timing["steps"]),
                     "full_steps": int(full_timing["steps"]),
                     "step_ratio": int(full_timing["steps"]) / int(timing["steps"]),
                     "wall_s": float(timing["wall_time_s"]), "full_wall_s": float(full_timing["wall_time_s"]),
                     "max_temperature_difference_K": worst, "temperature_span_K": span,
                     "relative_difference": worst / span})
    write_table(os.path.join(args.figures, "heat_only_reduction.csv"), rows)
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.loglog([r["step_ratio"] for r in rows], [100 * r["relative_difference"] for r in rows], "o-")
    for r in rows:
        ax.annotate(f"{1e3 * r['rest_speed_m_per_s']:g} mm/s", (r["step_ratio"], 100 * r["relative_difference"]),
                    textcoords="offset points", xytext=(5, 3), fontsize=8)
    ax.axhline(1.0, color="grey", ls="--", lw=0.8)
    ax.set_xlabel("steps of full physics / steps with heat-only stepping")
    ax.set_ylabel("largest temperature difference, % of the span")
    ax.set_title("Heat-only stepping at rest: what it saves, what it costs\n"
                 "(settling tank, 1.5 s; label: --rest-speed; dashed: the 1 % tolerance)", fontsize=9)
    fig.tight_layout()
    save_chart(fig, os.path.join(args.figures, "heat_only_reduction.png"))


if __name__ == "__main__":
    main()
