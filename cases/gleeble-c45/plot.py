#!/usr/bin/python3
"""Chart of a Gleeble C45 heating run: programme, control thermocouple, centre and surface at
mid-span, and the Joule power, from a solidus-heat checkpoint.

    plot.py heat.h5 out.png
"""
import sys
import h5py
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

f = h5py.File(sys.argv[1], "r")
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
fig.savefig(sys.argv[2], dpi=110)
