"""One CSV row of pysph_vs_solidus.sh for a solidus-sph run, from its log and its checkpoint.

The wall time is solidus-sph's own (its closing progress line: time stepping only, the
initial snapshot and the final commit excluded, as PySPH's compile and start-up are
excluded on the other side); the CPU time is that of the whole run less that of a 1-step
run of the same scene, scaled from steps - 1 to steps. The particle counts come from the checkpoint's first
snapshot; the fluid particles' mean neighbour count is counted here, by the same function
as for PySPH, on the first and the last snapshot, so both codes' figures mean the same.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.benchmark_solidus_row --log run.log --checkpoint run.h5 --scene dp0.005 --threads 2 \
        --repeat 1 --load 1.3 --cpu-s 12.3 --cpu-1step-s 0.9 [--force-evaluations-per-step 1]
"""

import argparse
import re

import numpy as np

from .benchmark_pysph_dam_break import count_neighbour_pairs

SUMMARY = re.compile(r'(\d+) steps to t = (\S+) s in (\S+) s: (\S+) particle-steps/s, '
                     r'(\S+) pairs/s, (\S+) neighbours')


def snapshot_positions(f, step_key):
    """(fluid xyz, boundary xyz, h) of one snapshot, every species merged by kind."""
    fluid, boundary, h = [], [], []
    for sp in f['data'][step_key]['particles'].values():
        xyz = np.stack([sp['position/x'][()], sp['position/y'][()], sp['position/z'][()]],
                       axis=1)
        kind = sp['kind'][()]
        fluid.append(xyz[kind == 0])
        boundary.append(xyz[kind != 0])
        h.append(sp['smoothing_length'][()])
    h = np.concatenate(h)
    return np.concatenate(fluid), np.concatenate(boundary), float(h.max())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--log', required=True)
    ap.add_argument('--checkpoint', required=True)
    ap.add_argument('--scene', required=True)
    ap.add_argument('--threads', type=int, required=True)
    ap.add_argument('--repeat', type=int, required=True)
    ap.add_argument('--load', default='')
    ap.add_argument('--cpu-s', type=float, required=True,
                    help='user + system time of the run, s')
    ap.add_argument('--cpu-1step-s', type=float, required=True,
                    help='user + system time of the same run stopped after 1 step, s')
    ap.add_argument('--force-evaluations-per-step', type=int, default=1,
                    help='1 for solidus-sph --integrator verlet, 2 for symplectic')
    o = ap.parse_args()

    try:
        with open(o.log) as f:
            found = [SUMMARY.search(line) for line in f]
    except OSError as e:
        raise SystemExit('%s: cannot read the run\'s log (%s)' % (o.log, e.strerror))
    found = [m for m in found if m]
    if not found:
        raise SystemExit('%s: no "<n> steps to t = ... neighbours" line: did solidus-sph finish?'
                         % o.log)
    m = found[-1]
    steps, wall, pairs_per_s = int(m.group(1)), float(m.group(3)), float(m.group(5))
    mean_neighbours_all = float(m.group(6))

    import h5py
    try:
        f = h5py.File(o.checkpoint, 'r')
    except OSError:
        raise SystemExit('%s: no such file or not HDF5 (expected the run\'s solidus-sph checkpoint)'
                         % o.checkpoint)
    with f:
        keys = sorted(f['data'].keys(), key=int)
        counts = []
        for key in (keys[0], keys[-1]):
            fluid, boundary, h = snapshot_positions(f, key)
            c = count_neighbour_pairs(fluid, boundary, 2.0 * h)
            counts.append((c['ff'] + c['fb']) / len(fluid))
    n_fluid, n_boundary = len(fluid), len(boundary)
    evals = o.force_evaluations_per_step
    pairs_per_eval = pairs_per_s * wall / (steps * evals)
    # CPU time per step from the difference of the two runs, scaled to the timed steps.
    cpu = (o.cpu_s - o.cpu_1step_s) * steps / (steps - 1) if steps > 1 else float('nan')
    print(','.join(str(v) for v in [
        'solidus-sph', o.scene, o.threads, o.repeat, n_fluid, n_boundary, steps, evals,
        repr(wall), repr(cpu), repr(float(np.mean(counts))), repr(mean_neighbours_all),
        repr(pairs_per_eval), o.load]))


if __name__ == '__main__':
    main()
