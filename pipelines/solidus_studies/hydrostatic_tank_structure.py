"""Does a fluid at rest stay at rest? How the interior of a solidus-sph tank moves off its
starting lattice, and what it settles into.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.hydrostatic_tank_structure runs/tank.h5

prints, for each snapshot of a checkpoint of a tank started on the solver's lattice (square in
2D, simple cubic in 3D), over the interior (the fluid at least 3 h from every face of the
starting fluid block):
- the rms displacement from the starting sites and the rms drift since the previous snapshot,
  in units of the starting spacing dp;
- bond orientational order: in 2D psi_4 and psi_6 over the 4 and 6 nearest neighbours (1 on a
  square or a hexagonal lattice; 0.44 and 0.36 for random bond directions), in 3D Steinhardt's
  Q6 over the 12 nearest (0.57 fcc, 0.48 hcp; 0.29 for random bond directions);
- the rms speed [m/s], and the part of it at the particles' scale: the rms of each particle's
  velocity less the mean velocity of the interior particles in its cell of side 4 dp (a slosh or
  a circulation is in the mean, a particle-scale stirring in the rest).
docs/verification/sph-at-rest.md quotes these for cases/hydrostatic-tank at several --h-factor.
"""
import argparse

import numpy as np
from scipy.spatial import cKDTree
from scipy.special import sph_harm

from .checkpoint_input import open_checkpoint, snapshots as fluid_species, values


def snapshots(path):
    """(time [s], ids, positions (n, 3) [m], velocities (n, 3) [m/s], smoothing length [m]) of the
    fluid particles of each snapshot, sorted by id."""
    # The file's stage, species and units are checked: a wrong file is one line naming it.
    with open_checkpoint(path, "sph") as f:
        for g, sp in fluid_species(f, path):
            fluid = values(sp, "kind", None, path) == 0
            ids = values(sp, "id", None, path)[fluid]
            order = np.argsort(ids)
            x = np.stack([values(sp, "position/" + c, "m", path)[fluid] for c in "xyz"], axis=1)[order]
            v = np.stack([values(sp, "velocity/" + c, "m/s", path)[fluid] for c in "xyz"], axis=1)[order]
            h = sp["smoothing_length"]
            h = float(h.attrs["value"]) if "value" in h.attrs else float(h[:][fluid][0])
            yield g.attrs["time"], ids[order], x, v, h


def psi(bonds, n):
    """Mean |<e^{i n theta}>| over the first n bonds of each particle (2D)."""
    theta = np.arctan2(bonds[:, :n, 1], bonds[:, :n, 0])
    return float(np.abs(np.exp(1j * n * theta).mean(axis=1)).mean())


def steinhardt(bonds, l):
    """Mean Steinhardt Q_l over the bonds (n, k, 3) of each particle (3D)."""
    r = np.linalg.norm(bonds, axis=2)
    polar = np.arccos(np.clip(bonds[..., 2] / r, -1.0, 1.0))
    azimuth = np.arctan2(bonds[..., 1], bonds[..., 0])
    q2 = sum(np.abs(sph_harm(m, l, azimuth, polar).mean(axis=1)) ** 2 for m in range(-l, l + 1))
    return float(np.sqrt(4 * np.pi / (2 * l + 1) * q2).mean())


def particle_scale_speed(x, v, cell):
    """rms of v less the mean v of the particles in each cubic (square) cell of side `cell`."""
    _, which = np.unique(np.floor(x / cell).astype(np.int64), axis=0, return_inverse=True)
    which = which.ravel()
    count = np.bincount(which)
    mean = np.stack([np.bincount(which, v[:, c]) / count for c in range(v.shape[1])], axis=1)
    return float(np.sqrt(((v - mean[which]) ** 2).sum(axis=1).mean()))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("checkpoint", help="a solidus-sph checkpoint of a tank started at rest on its lattice")
    args = ap.parse_args()
    try:
        series = list(snapshots(args.checkpoint))
    except (OSError, KeyError) as e:
        raise SystemExit(f"{args.checkpoint}: not a solidus-sph checkpoint with fluid snapshots ({e})")
    if not series:
        raise SystemExit(f"{args.checkpoint}: holds no snapshot")
    t0, ids0, sites, v0, h = series[0]
    dim = 3 if np.ptp(sites[:, 2]) > 0 else 2
    sites = sites[:, :dim].copy()
    dp = float(cKDTree(sites).query(sites, 2)[0][:, 1].min())
    low, high = sites.min(axis=0) - dp / 2, sites.max(axis=0) + dp / 2
    inside = np.all((sites > low + 3 * h) & (sites < high - 3 * h), axis=1)
    order = "psi_4  psi_6" if dim == 2 else "   Q6"
    print(f"{args.checkpoint}: {dim}D, dp {dp:g} m, h {h / dp:.3g} dp, {inside.sum()} interior particles")
    print(f"  t [s]  displacement [dp]  drift [dp]  {order}  rms speed [m/s]  particle-scale [m/s]")
    previous = sites
    for t, ids, x, v, _ in series:
        if not np.array_equal(ids, ids0):
            raise SystemExit(f"{args.checkpoint}: snapshot at t = {t:g} s holds other fluid particles than the first")
        x, v = x[:, :dim], v[:, :dim]
        bonds = x[cKDTree(x).query(x[inside], 13)[1][:, 1:]] - x[inside][:, None, :]
        measures = f"{psi(bonds, 4):5.3f}  {psi(bonds, 6):5.3f}" if dim == 2 else f"{steinhardt(bonds, 6):5.3f}"
        displacement = np.sqrt(((x[inside] - sites[inside]) ** 2).sum(axis=1).mean()) / dp
        drift = np.sqrt(((x[inside] - previous[inside]) ** 2).sum(axis=1).mean()) / dp
        speed = np.sqrt((v[inside] ** 2).sum(axis=1).mean())
        print(f"  {t:5.2f}  {displacement:17.4f}  {drift:10.4f}  {measures}  {speed:15.2e}"
              f"  {particle_scale_speed(x[inside], v[inside], 4 * dp):20.2e}")
        previous = x


if __name__ == "__main__":
    main()
