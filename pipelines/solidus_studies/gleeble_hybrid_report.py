"""The Gleeble C45 scene end to end: our figures beside the seed's and the experiment's.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.gleeble_hybrid_report \\
        --heat runs/gleeble-c45/heat.h5 --sph runs/gleeble-c45/sph.h5 --pores runs/gleeble-c45/pores.h5

Reads the heat stage's probes (end of heating), the hybrid stage's "run" series (the particles'
probes, mushy-zone volume, liquid fraction) and "hybrid_energy" series (the balance across the
FE-SPH interface), and the pores summary. Times are from the end of the hold (the current off).
The solidification time at the centre is when the centre probe (a Shepard sum of the particles)
falls below the solidus; the seed's and the experiment's figures are the seed paper's (section 3:
"the solidification process lasts 0.6 seconds", the model "finished 0.35 seconds faster").
Prints a table (text); --csv FILE writes the same figures as CSV.
"""
import argparse

import numpy as np

from .checkpoint_input import fail, open_checkpoint

SEED_MODEL = {"centre_end_heating_C": 1421.5, "surface_end_heating_C": 1380.0, "solidification_time_s": 0.25,
              "mushy_minimum_s": 0.3}
EXPERIMENT = {"surface_end_heating_C": 1430.0, "solidification_time_s": 0.6}


def crossing(t, y, level):
    """First time y falls to `level` or below (linear between rows); NaN if never."""
    below = np.nonzero(y <= level)[0]
    if len(below) == 0:
        return float("nan")
    i = below[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) * (t[i] - t[i - 1]) / (y[i] - y[i - 1]))


def figures(heat_path, sph_path, pores_path, solidus_C):
    out = {}
    with open_checkpoint(heat_path, "heat") as h:
        pr = h["series/probes"]
        out["centre_end_heating_C"] = float(pr["centre"][-1]) - 273.15
        out["surface_end_heating_C"] = float(pr["surface"][-1]) - 273.15
    with open_checkpoint(sph_path, "sph") as f:
        run = f["series/run"]
        t = run["time"][:]
        if "probe_centre" not in run:
            fail(f"{sph_path}: no probe_centre column in /series/run (run the hybrid stage with --probe centre:...)")
        centre = run["probe_centre"][:]
        mushy = run["mushy_volume"][:]
        solidus = solidus_C + 273.15
        out["solidification_time_s"] = crossing(t, centre, solidus)
        out["end_time_s"] = float(t[-1])
        out["centre_end_C"] = float(centre[-1]) - 273.15
        out["mushy_start_mm3"] = float(mushy[0]) * 1e9
        gone = np.nonzero(mushy <= 1e-3 * mushy[0])[0]
        out["mushy_gone_s"] = float(t[gone[0]]) if len(gone) else float("nan")
        out["liquid_fraction_end"] = float(run["liquid_fraction"][-1])
        out["void_volume_mm3"] = float(run["void_volume"][-1]) * 1e9 if "void_volume" in run else float("nan")
        b = f["series/hybrid_energy"]
        out["balance_error_J"] = float(b["balance_error"][-1])
        out["interface_heat_J"] = float(b["interface_heat"][-1])
        # Shrinkage that mass and densities predict: the fluid particles' mass frozen from the
        # density they had at the start to the solid's at the solidus (cases/materials/c45.csv).
        last = sorted(f["data"].keys(), key=int)[-1]
        p = f["data"][last]["particles"]["steel"]
        kind = p["kind"][:]
        m, rho = p["mass"][:], p["density"][:]
        out["particle_volume_mm3"] = float(np.sum((m / rho)[kind == 0])) * 1e9
    import h5py
    with h5py.File(pores_path, "r") as g:
        pores = g["series/pores"]
        vol = pores["volume"][:]
        out["pores"] = int(len(vol))
        out["pore_volume_mm3"] = float(np.sum(vol)) * 1e9
        if len(vol):
            k = int(np.argmax(vol))
            out["largest_pore_at_mm"] = tuple(float(pores[c][k]) * 1e3 for c in ("centroid_x", "centroid_y", "centroid_z"))
        else:
            out["largest_pore_at_mm"] = None
    return out


def table(x):
    def f(v, fmt):
        return "—" if v is None or (isinstance(v, float) and np.isnan(v)) else fmt.format(v)

    rows = [
        ("centre at the end of heating [degC]", f(x["centre_end_heating_C"], "{:.1f}"), f(SEED_MODEL["centre_end_heating_C"], "{:.1f}"), "—"),
        ("surface at the end of heating [degC]", f(x["surface_end_heating_C"], "{:.1f}"), f(SEED_MODEL["surface_end_heating_C"], "{:.1f}"),
         f(EXPERIMENT["surface_end_heating_C"], "{:.0f} (set point)")),
        ("centre below the solidus after [s]", f(x["solidification_time_s"], "{:.2f}"), f(SEED_MODEL["solidification_time_s"], "{:.2f}"),
         f(EXPERIMENT["solidification_time_s"], "{:.1f}")),
        ("mushy zone gone after [s]", f(x["mushy_gone_s"], "{:.2f}"), "least at 0.3", "—"),
        ("pores (count, volume [mm^3])", f"{x['pores']}, {x['pore_volume_mm3']:.3f}", "a porous zone", "a porous zone"),
        ("largest pore at (x, y, z) [mm]",
         "—" if x["largest_pore_at_mm"] is None else "({:.2f}, {:.2f}, {:.2f})".format(*x["largest_pore_at_mm"]),
         "centre", "centre"),
    ]
    w0 = max(len(r[0]) for r in rows)
    lines = [f"{'':{w0}}  {'Solidus':>22}  {'seed model':>14}  {'experiment':>16}"]
    for r in rows:
        lines.append(f"{r[0]:{w0}}  {r[1]:>22}  {r[2]:>14}  {r[3]:>16}")
    lines.append("")
    lines.append(f"hybrid stage: t = 0 .. {x['end_time_s']:.2f} s after the current off; centre {x['centre_end_C']:.1f} degC "
                 f"at the end, liquid fraction {x['liquid_fraction_end']:.4f}; unfed shrinkage (void) "
                 f"{x['void_volume_mm3']:.3f} mm^3; FE-SPH energy balance {x['balance_error_J']:.2e} J of "
                 f"{x['interface_heat_J']:.1f} J exchanged")
    lines.append("seed figures: seed paper section 3 (its FEM end-of-heating figures; the model solidified "
                 "0.35 s before the experiment's 0.6 s)")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--heat", required=True)
    ap.add_argument("--sph", required=True)
    ap.add_argument("--pores", required=True)
    ap.add_argument("--solidus-C", type=float, default=1412.42, help="solidus [degC] (cases/materials/c45.csv)")
    ap.add_argument("--csv", help="also write the figures as CSV")
    a = ap.parse_args()
    x = figures(a.heat, a.sph, a.pores, a.solidus_C)
    print(table(x))
    if a.csv:
        with open(a.csv, "w") as out:
            out.write("quantity,value\n")
            for k, v in x.items():
                out.write(f"{k},{v}\n")


if __name__ == "__main__":
    main()
