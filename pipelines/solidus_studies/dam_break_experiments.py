"""The dam break's reference data, the one copy the dam-break studies import: Martin & Moyce's
(1952) surge front and residual column height, and Koshizuka & Oka's (1996) surge front, for a
column of width a and height 2a.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.dam_break_experiments

prints how far the two experiments' fronts lie from each other for T >= 1 (each interpolated
linearly at the other's points) and how wide the band within 5 % of both is there: the figures
docs/verification/sph-dam-break.md quotes on why no run can meet the 5 % criterion against both by chance.
"""
import numpy as np

A, G = 0.1, 9.80665  # the case's column width [m] and solidus-sph's default gravity [m/s^2]

# Surge front Z = x/a against T = t sqrt(2g/a). MM: the points from T = 1 on (the criterion's
# range); MM_EARLY: the two before, which the gate's release holds back.
MM = np.array([[1.19, 1.44], [1.43, 1.67], [1.63, 1.89], [1.83, 2.11], [1.98, 2.33], [2.20, 2.56],
               [2.32, 2.78], [2.51, 3.00], [2.65, 3.22], [2.83, 3.44], [2.98, 3.67], [3.11, 3.89],
               [3.33, 4.11]])
MM_EARLY = np.array([[0.41, 1.11], [0.84, 1.22]])
KO = np.array([[0.0, 1.0], [0.381, 1.111], [0.769, 1.252], [1.153, 1.505], [1.537, 1.892],
               [1.935, 2.241], [2.323, 2.615], [2.719, 3.003], [3.096, 3.624]])
# Residual column height H = h/(2a) against tau = t sqrt(g/a).
MM_HEIGHT = np.array([[0.56, 0.94], [0.77, 0.89], [0.93, 0.83], [1.08, 0.78], [1.28, 0.72],
                      [1.46, 0.67], [1.66, 0.61], [1.84, 0.56], [2.00, 0.50], [2.21, 0.44],
                      [2.45, 0.39], [2.70, 0.33], [3.06, 0.28], [3.44, 0.22]])


def compared(ref, max_z=np.inf):
    """The reference points the criterion uses: T >= 1, and short of the tank's end wall."""
    return ref[(ref[:, 0] >= 1.0) & (ref[:, 1] < max_z)]


def main():
    mm, ko = compared(MM), compared(KO)
    # Only where both experiments have data: T up to Koshizuka & Oka's last point.
    T = np.unique(np.concatenate([mm[mm[:, 0] <= ko[-1, 0], 0], ko[:, 0]]))
    print("     T   Z M&M   Z K&O   K&O vs M&M   band within 5 % of both")
    mm_all = np.vstack([MM_EARLY, MM])
    for t in T:
        zm, zk = np.interp(t, mm_all[:, 0], mm_all[:, 1]), np.interp(t, KO[:, 0], KO[:, 1])
        lo, hi = 0.95 * max(zm, zk), 1.05 * min(zm, zk)
        width = f"{100 * (hi - lo) / (0.5 * (zm + zk)):.2f} %" if hi > lo else "none"
        print(f"{t:6.3f}  {zm:6.3f}  {zk:6.3f}  {100 * (zk / zm - 1):+9.1f} %   {width}")


if __name__ == "__main__":
    main()
