"""The dam break's surge front: read from a solidus-sph run, and measured against the
experiments (dam_break_experiments) as every dam-break study measures it."""
import numpy as np

from .checkpoint_input import fail, fluid_snapshots
from .dam_break_experiments import A, G, compared


def front_curve(path):
    """The front of a solidus-sph run of the case: T = t sqrt(2g/a) and Z = x/a of the furthest
    fluid particle, at each snapshot."""
    T, Z = [], []
    for t, x, _ in fluid_snapshots(path):
        T.append(t * np.sqrt(2 * G / A))
        Z.append(x.max() / A)
    return np.array(T), np.array(Z)


def front(path, timing_csv):
    """front_curve(path) and the run's --timing CSV (column -> value)."""
    try:
        with open(timing_csv) as t:
            head, values = t.read().split("\n")[:2]
            timing = {c: v for c, v in zip(head.split(","), values.split(","))}
            timing = {c: (v if c == "pair_loop_build" else float(v)) for c, v in timing.items()}
            timing["wall_time"] = timing["wall_time_s"]
    except (OSError, ValueError, KeyError) as e:
        fail(f"{timing_csv}: not solidus-sph's --timing CSV ({e})")
    return (*front_curve(path), timing)


def errors(T, Z, ref, max_z=np.inf):
    """Relative errors of the front at the reference points: NaN where the run does not reach
    a point's T (so that a short run shows, instead of comparing its last front)."""
    r = compared(ref, max_z)
    return np.interp(r[:, 0], T, Z, left=np.nan, right=np.nan) / r[:, 1] - 1.0


def front_speed(T, Z, max_z=np.inf):
    """dZ/dT, the least-squares slope over T = 2.3-3.1 (where the experiments' front runs at a
    steady speed), of the points short of the tank's end wall."""
    m = (T >= 2.3) & (T <= 3.1) & (Z < max_z)
    return np.polyfit(T[m], Z[m], 1)[0]
