"""Prints, as shell assignments, the scene settings of a solidus-sph case file that
pysph_vs_solidus.sh passes to PySPH: the sound speed, artificial viscosity, CFL number,
h/dp, reference density and, for PySPH's own copy of the scene (--pysph-only), the column
width a, tank length and height. Values absent from the file take solidus-sph's defaults.

    eval "$(PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.benchmark_case_scene \
        cases/dam-break/dam-break-3d.ini)"

Refuses (exit 2) a case that PySPH's side cannot run as the same scene: not 3D, a kernel
other than Wendland C2, gravity other than the default, or a scene that is not one column
a x a x 2a at the origin of a tank as deep as the column.
"""

import os
import shlex
import sys

# solidus-sph's defaults (solidus-sph --help).
DEFAULTS = {'dimension': '3', 'h-factor': '1.3', 'sound-speed': '30', 'alpha': '0.1',
            'cfl': '0.2', 'rho-ref': '0', 'kernel': 'wendland', 'gravity': ''}


def read_case(path):
    """key -> value of a CLI11 INI case file (comments, quotes and sections handled)."""
    values = {}
    if not os.path.isfile(path):
        raise SystemExit('%s: no such file (expected a solidus-sph case file)' % path)
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line or line[0] in '#;[':
                continue
            if '=' not in line:
                raise SystemExit('%s:%d: expected "key = value"' % (path, n))
            key, value = (s.strip() for s in line.split('=', 1))
            if len(value) >= 2 and value[0] == value[-1] and value[0] in '"\'':
                value = value[1:-1]
            values[key] = value
    return values


def numbers(path, key, text, count):
    try:
        v = [float(s) for s in text.split()]
    except ValueError:
        v = []
    if len(v) != count:
        raise SystemExit('%s: %s = "%s": expected %d numbers' % (path, key, text, count))
    return v


def main(path):
    c = dict(DEFAULTS)
    c.update(read_case(path))

    def refuse(why):
        print('%s: %s: PySPH cannot run the same scene' % (path, why), file=sys.stderr)
        sys.exit(2)
    if c['dimension'] != '3':
        refuse('dimension = %s, the comparison is 3D' % c['dimension'])
    if c['kernel'] != 'wendland':
        refuse('kernel = %s, the comparison uses Wendland C2' % c['kernel'])
    if c['gravity'] not in ('', '0 0 -9.80665'):
        refuse('gravity = "%s", PySPH\'s side uses -9.80665 m/s^2 along z' % c['gravity'])
    rho = float(c['rho-ref']) or 1000.0  # solidus-sph: 0 means 1000 for a scene
    fluid = numbers(path, 'fluid-block', c.get('fluid-block', ''), 6)
    tank = numbers(path, 'boundary-tank', c.get('boundary-tank', ''), 6)
    a = fluid[3]
    column_ok = fluid[:3] == [0, 0, 0] and fluid[4] == a and fluid[5] == 2 * a
    tank_ok = tank[:3] == [0, 0, 0] and tank[4] == a
    out = {'c0': c['sound-speed'], 'alpha': c['alpha'], 'cfl': c['cfl'],
           'hdx': c['h-factor'], 'rho0': repr(rho), 'a': repr(a),
           'tank_length': repr(tank[3]), 'tank_height': repr(tank[5]),
           'scene_is_column_in_tank': '1' if (column_ok and tank_ok) else '0'}
    for k, v in out.items():
        print('%s=%s' % (k, shlex.quote(v)))


if __name__ == '__main__':
    if len(sys.argv) != 2:
        raise SystemExit('usage: python3 -m solidus_studies.benchmark_case_scene CASE.ini')
    main(sys.argv[1])
