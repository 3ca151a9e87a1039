"""Summarise a solidus-heat checkpoint of the Gleeble C45 scene against the seed's FEM figures.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.gleeble_c45_report runs/gleeble-c45/heat.h5

Prints: the largest control error after the first second of each programme segment, the
centre and surface temperature at mid-span at the end of heating, their difference, the
length of the zone above the solidus (on the axis and on the surface), the energy balance,
and the peak power / voltage / current.
"""
import argparse

import numpy as np

from .checkpoint_input import fail, open_checkpoint

SOLIDUS_C = 1412.42
SEED = {"centre": 1421.5, "surface": 1380.0, "difference": 41.25}


def segment_starts(programme, t0_c):
    starts, t, temp = [0.0], 0.0, t0_c
    for item in programme.split(";"):
        w = item.split()
        if not w:
            continue
        if w[0] == "ramp":
            rate, target = abs(float(w[1])), float(w[2])
            t += abs(target - temp) / rate
            temp = target
        else:
            t += float(w[1])
        starts.append(t)
    return starts


def config_value(config, key, default):
    for line in config.splitlines():
        if line.split("=")[0].strip() == key:
            return line.split("=", 1)[1].strip().strip('"')
    return default


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", help="a solidus-heat checkpoint of the scene (cases/gleeble-c45/heat.ini)")
    path = ap.parse_args().checkpoint
    f = open_checkpoint(path, "heat")  # a wrong file: one line naming it, not a traceback
    for group in ("series/control", "series/probes", "series/energy", "mesh/nodes"):
        if group not in f:
            fail(f"{path}: no {group} (expected a solidus-heat checkpoint of the Gleeble scene)")
    config = f.attrs["config"]
    config = config.decode() if isinstance(config, bytes) else str(config)
    programme = config_value(config, "programme", "ramp 20 1350; ramp 1 1430; hold 30")
    t0 = float(config_value(config, "initial-C", "20"))
    c = f["series/control"]
    time, err = c["time"][:], c["error"][:]
    starts = segment_starts(programme, t0)
    worst = 0.0
    for i, t in enumerate(time):
        if t <= 0 or not np.isfinite(err[i]):
            continue
        seg = max(j for j, s in enumerate(starts[:-1]) if s < t - 1e-9)
        if t - starts[seg] >= 1.0:
            worst = max(worst, abs(err[i]))
    print(f"largest control error after 1 s of each segment: {worst:.3f} K")
    p = f["series/probes"]
    names = [n for n in p.keys() if n != "time"]
    for n in names:
        print(f"probe {n}: {p[n][-1] - 273.15:.2f} degC at t = {p['time'][-1]:.2f} s")
    if "centre" in p and "surface" in p:
        centre, surface = p["centre"][-1] - 273.15, p["surface"][-1] - 273.15
        print(f"end of heating: centre {centre:.2f} degC (seed {SEED['centre']}), surface {surface:.2f} degC "
              f"(seed {SEED['surface']}), difference {centre - surface:.2f} K (seed {SEED['difference']})")
    steps = sorted(f["data"].keys(), key=int)
    last = f["data"][steps[-1]]
    temp = last["mesh/nodal/temperature"][:] - 273.15
    nodes = f["mesh/nodes"][:]
    r = np.hypot(nodes[:, 0], nodes[:, 1])
    rmax = r.max()
    for label, sel in (("axis", r < 1e-9), ("surface", r > rmax * (1 - 1e-9))):
        # Axial profile along the line (nodes of the axis or of the surface line at angle 0),
        # the solidus crossings interpolated linearly between nodes.
        line = sel & (np.abs(nodes[:, 1]) < 1e-9) & (nodes[:, 0] >= 0)
        order = np.argsort(nodes[line, 2])
        z, tz = nodes[line, 2][order], temp[line][order]
        above = tz > SOLIDUS_C
        length = 0.0
        if above.any():
            i0, i1 = np.argmax(above), len(above) - 1 - np.argmax(above[::-1])
            lo = z[i0] if i0 == 0 else z[i0 - 1] + (SOLIDUS_C - tz[i0 - 1]) * (z[i0] - z[i0 - 1]) / (tz[i0] - tz[i0 - 1])
            hi = z[i1] if i1 == len(z) - 1 else z[i1] + (tz[i1] - SOLIDUS_C) * (z[i1 + 1] - z[i1]) / (tz[i1] - tz[i1 + 1])
            length = (hi - lo) * 1000
        print(f"zone above the solidus on the {label}: {length:.1f} mm; peak {temp[sel].max():.2f} degC")
    print(f"peak temperature anywhere: {temp.max():.2f} degC; liquid fraction max "
          f"{last['mesh/nodal/liquid_fraction'][:].max():.3f}")
    e = f["series/energy"]
    joule = e["joule_energy"][-1]
    losses = {k: e[k][-1] for k in e.keys() if k.startswith("loss_")}
    dh = e["enthalpy_change"][-1]
    print(f"energy: Joule {joule:.1f} J = enthalpy change {dh:.1f} J + losses " +
          ", ".join(f"{k[5:]} {v:.1f} J" for k, v in losses.items()) +
          f"; imbalance {(joule - dh - sum(losses.values())) / joule:.2e}")
    print(f"peak power {e['power'][:].max():.0f} W, voltage {e['voltage'][:].max():.3f} V, "
          f"current {e['current'][:].max():.0f} A")


if __name__ == "__main__":
    main()
