"""The accuracy-against-cost chart the sweeps share (contact_conduction, transient_cylinder):
error against wall time and against particle or node count, one line per family and time-step
setting across resolutions, diverged runs crossed out, the Pareto front of error against wall
time and the case files' setting marked, and the reference's own uncertainty shaded.

Each row is a dict with: family (e.g. "SPH", "FEM", "crank-nicolson"), series (the time-step
setting, a float), series_label, count, wall_s, error_K, diverged (0/1), default (0/1) and
floor_K (the reference's own uncertainty).
"""
import math

import os

from .checkpoint_input import csv_file, fail, pyplot, save_chart

COLOURS = ("Blues", "Oranges", "Greens", "Purples")
MARKERS = ("o", "s", "^", "D")


def pareto(rows):
    """The rows no other row beats in both wall time and error (the front, by wall time)."""
    ok = sorted((r for r in rows if math.isfinite(r["error_K"]) and not r["diverged"]),
                key=lambda r: (r["wall_s"], r["error_K"]))
    front, best = [], math.inf
    for r in ok:
        if r["error_K"] < best:
            front.append(r)
            best = r["error_K"]
    return front


def draw(rows, path, title, ylabel, count_label, top):
    """The chart of `rows` as the PNG `path`; errors above `top` [K] are drawn at it."""
    plt = pyplot()
    front = pareto(rows)
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6), sharey=True)
    families = list(dict.fromkeys(r["family"] for r in rows))
    for k, family in enumerate(families):
        mine = [r for r in rows if r["family"] == family]
        settings = sorted({r["series"] for r in mine})
        cmap = plt.get_cmap(COLOURS[k % len(COLOURS)])
        for i, s in enumerate(settings):
            pts = sorted((r for r in mine if r["series"] == s), key=lambda r: r["count"])
            colour = cmap(0.45 + 0.5 * i / max(1, len(settings) - 1))
            for ax, xkey in zip(axes, ("wall_s", "count")):
                xs = [r[xkey] for r in pts]
                es = [min(r["error_K"], top) if math.isfinite(r["error_K"]) else top for r in pts]
                ax.plot(xs, es, marker=MARKERS[k % len(MARKERS)], color=colour,
                        label=pts[0]["series_label"] if ax is axes[0] else None)
                for r, xv, e in zip(pts, xs, es):
                    if r["diverged"]:
                        ax.plot([xv], [e], "x", color="red", ms=10, mew=2)
    positive = [r["error_K"] for r in rows if math.isfinite(r["error_K"]) and r["error_K"] > 0]
    floor = max(r["floor_K"] for r in rows)
    for ax, xkey in zip(axes, ("wall_s", "count")):
        d = [r for r in rows if r["default"]]
        ax.plot([r[xkey] for r in d], [r["error_K"] for r in d], "*", ms=18, mfc="none", mec="black", mew=1.5,
                label="case file's setting" if ax is axes[0] else None)
        if floor > 0:
            ax.axhspan(1e-9, floor, color="0.85", zorder=0, label="reference's own spread" if ax is axes[0] else None)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_ylim(0.3 * min(positive + [top]), 2 * top)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].plot([r["wall_s"] for r in front], [r["error_K"] for r in front], "o-", color="green", lw=5, ms=14,
                 alpha=0.35, label="Pareto front (error against wall time)", zorder=0)
    axes[0].set_xlabel("wall time of the run [s] (one thread)")
    axes[1].set_xlabel(count_label)
    axes[0].set_ylabel(ylabel)
    fig.legend(fontsize=7, loc="center right")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.8, 1))
    save_chart(fig, path, dpi=100)
    return front


def ini_value(path, key):
    """The value of `key` in a case file (`name = value` lines, # comments), as a string."""
    try:
        lines = open(path, encoding="utf-8").read().splitlines()
    except OSError as e:
        fail(f"{path}: cannot read it ({e.strerror}): expected a case file")
    for line in lines:
        body = line.split("#", 1)[0]
        if "=" in body and body.split("=", 1)[0].strip() == key:
            return body.split("=", 1)[1].strip().strip('"')
    fail(f"{path}: no '{key}'")


def publish(rows, figures, keys, name, title, ylabel, count_label, top):
    """The rows (marked with the Pareto front) as `figures`/`name`.csv with the columns `keys`,
    and their chart as `name`.png (draw)."""
    front = pareto(rows)
    for r in rows:
        r["pareto"] = int(r in front)
    os.makedirs(figures, exist_ok=True)
    base = os.path.join(figures, name)
    with csv_file(base + ".csv") as w:
        w.writerow(keys)
        for r in rows:
            w.writerow([f"{r[k]:.6g}" if isinstance(r[k], float) else r[k] for k in keys])
    draw(rows, base + ".png", title, ylabel, count_label, top)


def sweep_cli(description, case_help, point, chart):
    """The command line of a sweep with a reference: `point CHECKPOINT --material --wall --row`
    and `chart ROWS... --case --figures` (study_options.point_and_chart)."""
    from .study_options import point_and_chart

    def add_point(p):
        p.add_argument("--material", required=True, help="the material file the run used")
        p.add_argument("--wall", required=True, help="file holding the run's wall time [s]")

    def add_chart(c):
        c.add_argument("--case", required=True, help=case_help)

    point_and_chart(description, add_point, add_chart, point, chart)
