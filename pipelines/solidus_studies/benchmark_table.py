"""Turns the runs of pysph_vs_solidus.sh (one CSV row per timed run) into the markdown table
of docs/performance.md, "PySPH comparison": for each code, scene size and thread count the
best of the repeats (the least disturbed by other work on the machine), both throughputs and
the ratio solidus-sph / PySPH, by wall time and by CPU time.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.benchmark_table runs.csv > table.md

Throughputs, from the columns of the CSV:
  particle-steps/s       = n_total * steps / wall_s      (fluid + boundary particles)
  pair evaluations/s     = pairs_per_force_evaluation * force_evaluations_per_step * steps / wall_s
where pairs_per_force_evaluation counts, for every particle, the particles within r < 2h
over the sources of its equations (self included), as the issue defines it.
"""

import csv
import sys
from collections import defaultdict

GOAL_RATIO = 5.0        # issue #5: at least five times PySPH's particle-steps per second
GOAL_PAIRS = 2e8        # issue #5: at least 2e8 neighbour-pair evaluations per second


def best_runs(rows, column='wall_s'):
    """{(code, scene, threads): the row with the least `column`}."""
    best = {}
    for r in rows:
        key = (r['code'], r['scene'], int(r['threads']))
        if key not in best or float(r[column]) < float(best[key][column]):
            best[key] = r
    return best


def throughputs(r):
    wall = float(r['wall_s'])
    steps = int(r['steps'])
    n_total = int(r['n_fluid']) + int(r['n_boundary'])
    pairs = float(r['pairs_per_force_evaluation'])
    evals = int(r['force_evaluations_per_step'])
    return n_total * steps / wall, pairs * evals * steps / wall


def fmt(x, digits=3):
    return '%.*g' % (digits, x) if x is not None else '—'


def main(path):
    with open(path, newline='') as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit('%s: no runs' % path)
    best = best_runs(rows)
    best_cpu = best_runs(rows, 'cpu_s')
    repeats = defaultdict(int)
    for r in rows:
        repeats[(r['code'], r['scene'], int(r['threads']))] += 1

    scenes = sorted({(int(r['n_fluid']), r['scene']) for r in rows})
    threads = sorted({int(r['threads']) for r in rows})
    print('| scene | particles (fluid + boundary) | threads | mean neighbours, fluid '
          '| PySPH particle-steps/s | solidus-sph particle-steps/s | ratio (goal ≥ %g) '
          '| ratio of CPU times | PySPH pair evals/s | solidus-sph pair evals/s (goal ≥ %.0e) |'
          % (GOAL_RATIO, GOAL_PAIRS))
    print('| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |')
    mismatched = []
    for _, scene in scenes:
        for t in threads:
            p = best.get(('pysph', scene, t))
            s = best.get(('solidus-sph', scene, t))
            ref = p or s
            if ref is None:
                continue
            n = '%s + %s' % (ref['n_fluid'], ref['n_boundary'])
            if p and s and (p['n_fluid'], p['n_boundary']) != (s['n_fluid'], s['n_boundary']):
                mismatched.append(scene)
                n = 'PySPH %s + %s, solidus-sph %s + %s' % (
                    p['n_fluid'], p['n_boundary'], s['n_fluid'], s['n_boundary'])
            p_ps, p_pairs = throughputs(p) if p else (None, None)
            s_ps, s_pairs = throughputs(s) if s else (None, None)
            ratio = s_ps / p_ps if (p and s) else None
            cpu_ratio = None
            if p and s:
                pc, sc = best_cpu[('pysph', scene, t)], best_cpu[('solidus-sph', scene, t)]
                if float(pc['cpu_s']) > 0 and float(sc['cpu_s']) > 0:  # not so for tiny runs
                    cpu_ratio = float(pc['cpu_s']) / float(sc['cpu_s'])
            nb = ' / '.join(fmt(float(r['mean_neighbours_fluid'])) for r in (p, s) if r)
            print('| %s | %s | %d | %s | %s | %s | %s | %s | %s | %s |' % (
                scene, n, t, nb, fmt(p_ps), fmt(s_ps),
                ('%.2f' % ratio) if ratio is not None else '—',
                ('%.2f' % cpu_ratio) if cpu_ratio is not None else '—',
                fmt(p_pairs), fmt(s_pairs)))
    print()
    print('Best of %s runs per cell (least wall time; the ratio of CPU times, PySPH / '
          'solidus-sph for the same steps, from the runs with the least CPU time: on a loaded '
          'machine the steadier measure of the work for 1 thread, inflated by OpenMP threads '
          'spinning at barriers for 2). Mean neighbours: particles within '
          'r < 2h of a fluid particle, self excluded, PySPH / solidus-sph (mean of the first '
          'and last step timed). Pair evaluations: the pairs each code\'s loops evaluate per '
          'force evaluation within r < 2h — PySPH: fluid from fluid + boundary (self '
          'included) and boundary from fluid; solidus-sph: fluid from every particle, '
          'boundary from fluid and moving particles (those at rest skip each other: zero '
          'terms), self excluded.'
          % '/'.join(str(v) for v in sorted(set(repeats.values()))))
    if mismatched:
        print()
        print('**The two codes ran different particle counts in %s: their ratio there does '
              'not compare like with like.**' % ', '.join(sorted(set(mismatched))))

if __name__ == '__main__':
    if len(sys.argv) != 2:
        raise SystemExit('usage: python3 -m solidus_studies.benchmark_table runs.csv')
    main(sys.argv[1])
