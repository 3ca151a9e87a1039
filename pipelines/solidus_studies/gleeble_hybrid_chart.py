"""Charts of the Gleeble C45 scene's hybrid solidification: the centre and surface temperature at
mid-span against time, the solidus and liquidus marked, and the mushy-zone volume against time,
for one or more hybrid-stage checkpoints (each a label=path), with their numbers as CSV.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.gleeble_hybrid_chart \\
        --out docs/figures/hybrid_gleeble_c45.png "tabulated H(T)=runs/gleeble-c45/sph.h5" ...

Times are from the end of the hold (the current off). The probes are the particles' Shepard sums
(solidus-sph --probe centre:..., surface:...). Solidus and liquidus: cases/materials/c45.csv.
"""
import argparse

import numpy as np

from .checkpoint_input import fail, open_checkpoint, pyplot, save_chart, write_table
from .gleeble_hybrid_report import crossing

SOLIDUS_C, LIQUIDUS_C = 1412.42, 1494.79


def series(path):
    with open_checkpoint(path, "sph") as f:
        run = f["series/run"]
        for name in ("probe_centre", "probe_surface", "mushy_volume"):
            if name not in run:
                fail(f"{path}: /series/run has no {name} (a hybrid run with --probe centre:... and surface:...)")
        return {k: run[k][:] for k in ("time", "probe_centre", "probe_surface", "mushy_volume", "liquid_fraction")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the chart (PNG); its numbers go beside it as .csv")
    ap.add_argument("runs", nargs="+", help="LABEL=CHECKPOINT")
    a = ap.parse_args()
    plt = pyplot()
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.2))
    rows, summary = [], []
    for item in a.runs:
        label, _, path = item.partition("=")
        if not path:
            fail(f"{item}: expected LABEL=CHECKPOINT")
        s = series(path)
        t = s["time"]
        c, su = s["probe_centre"] - 273.15, s["probe_surface"] - 273.15
        line, = ax.plot(t, c, label=f"{label}: centre")
        ax.plot(t, su, "--", color=line.get_color(), label=f"{label}: surface")
        bx.plot(t, s["mushy_volume"] * 1e9, color=line.get_color(), label=label)
        mushy = s["mushy_volume"]
        gone = np.nonzero(mushy <= 1e-3 * mushy[0])[0]
        summary.append({"run": label, "centre_below_solidus_s": crossing(t, s["probe_centre"], SOLIDUS_C + 273.15),
                        "surface_below_solidus_s": crossing(t, s["probe_surface"], SOLIDUS_C + 273.15),
                        "mushy_gone_s": float(t[gone[0]]) if len(gone) else float("nan"),
                        "end_s": float(t[-1])})
        for i in range(len(t)):
            rows.append({"run": label, "time_s": t[i], "centre_C": c[i], "surface_C": su[i],
                         "mushy_volume_mm3": s["mushy_volume"][i] * 1e9, "liquid_fraction": s["liquid_fraction"][i]})
    for ax_ in (ax,):
        ax_.axhline(SOLIDUS_C, color="k", lw=0.8, ls=":")
        ax_.axhline(LIQUIDUS_C, color="k", lw=0.8, ls="-.")
        ax_.text(0.01, SOLIDUS_C, " solidus", va="bottom", transform=ax_.get_yaxis_transform(), fontsize=8)
        ax_.text(0.01, LIQUIDUS_C, " liquidus", va="bottom", transform=ax_.get_yaxis_transform(), fontsize=8)
    ax.set_xlabel("time after the current off [s]")
    ax.set_ylabel("temperature at mid-span [°C]")
    ax.legend(fontsize=7)
    ax.set_title("centre and surface (particles' probes)", fontsize=9)
    bx.set_xlabel("time after the current off [s]")
    bx.set_ylabel("mushy-zone volume [mm³]")
    bx.legend(fontsize=7)
    bx.set_title("volume between solidus and liquidus", fontsize=9)
    fig.tight_layout()
    save_chart(fig, a.out)
    write_table(a.out.rsplit(".", 1)[0] + ".csv", rows)
    write_table(a.out.rsplit(".", 1)[0] + "_summary.csv", summary)
    first = summary[0]["centre_below_solidus_s"]
    for row in summary:
        print(f"{row['run']}: centre below the solidus after {row['centre_below_solidus_s']:.3f} s "
              f"({100 * (row['centre_below_solidus_s'] / first - 1):+.2f} % against {summary[0]['run']}), "
              f"surface after {row['surface_below_solidus_s']:.3f} s, mushy zone gone after {row['mushy_gone_s']:.3f} s")


if __name__ == "__main__":
    main()
