"""Chart of a Gleeble C45 heating run: programme, control thermocouple, centre and surface at
mid-span, and the Joule power, from a solidus-heat checkpoint.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.gleeble_c45_chart \
        runs/gleeble-c45/heat.h5 out.png

The chart is written atomically (a temporary file renamed onto out.png); its format follows
out.png's extension (png, pdf, svg).
"""
import argparse
import os

from .checkpoint_input import fail, open_checkpoint, pyplot, save_chart


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", help="a solidus-heat checkpoint of the scene (cases/gleeble-c45/heat.ini)")
    ap.add_argument("chart", help="the chart to write (.png, .pdf or .svg)")
    args = ap.parse_args()
    if os.path.splitext(args.chart)[1].lower() not in (".png", ".pdf", ".svg"):
        fail(f"{args.chart}: expected a chart name ending in .png, .pdf or .svg")
    plt = pyplot()

    f = open_checkpoint(args.checkpoint, "heat")  # a wrong file: one line naming it
    for group in ("series/control", "series/probes", "series/energy"):
        if group not in f:
            fail(f"{args.checkpoint}: no {group} (expected a solidus-heat checkpoint of the Gleeble scene)")
    c, p, e = f["series/control"], f["series/probes"], f["series/energy"]
    fig, (a, b) = plt.subplots(2, 1, figsize=(8, 7), sharex=True, gridspec_kw={"height_ratios": [3, 1]})
    a.plot(c["time"][1:], c["setpoint"][1:] - 273.15, "k--", lw=1, label="programme")
    a.plot(c["time"][:], c["control_temperature"][:] - 273.15, label="control thermocouple")
    for name in ("centre", "surface"):
        if name in p:
            a.plot(p["time"][:], p[name][:] - 273.15, label=f"{name}, mid-span")
    a.axhline(1412.42, color="grey", lw=0.8)
    a.text(2, 1418, "solidus 1412.42 °C", color="grey", fontsize=8)
    a.set_ylabel("temperature (°C)")
    a.legend(loc="lower right")
    a.set_title("Gleeble C45: resistance heating, PID on the thermocouple")
    b.plot(e["time"][:], e["power"][:])
    b.set_ylabel("Joule power (W)")
    b.set_xlabel("time (s)")
    ax2 = b.twinx()
    ax2.plot(c["time"][:], c["error"][:], color="tab:red", lw=0.6)
    ax2.set_ylabel("control error (K)", color="tab:red")
    ax2.set_ylim(-5, 5)
    fig.tight_layout()
    # The pipeline's target: renamed into place only once complete (make would otherwise take a
    # chart cut short by an interrupt for an up-to-date one).
    save_chart(fig, args.chart, dpi=110)


if __name__ == "__main__":
    main()
