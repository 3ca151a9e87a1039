"""PySPH's WCSPH scheme on the Solidus 3D dam break, timed for a fixed number of steps.

The reference side of docs/performance.md, "PySPH comparison": the same scene as
solidus-sph (same particles, Wendland C2 kernel, h/dp, CFL number of the adaptive time
step), run by Debian's python3-pysph (1.0~b1) so that the two throughputs can be put
side by side. Only the steps are timed: PySPH generates and compiles its kernels
(Cython, cached in ~/.pysph) and builds its first neighbour lists before the clock starts.

Sample runs (run with Debian's /usr/bin/python3, which is the one that has pysph):

    # built-in scene: column a x a x 2a (x, y, z) in a tank 4a long, a deep
    OMP_NUM_THREADS=2 PYTHONPATH=pipelines /usr/bin/python3 \
        -m solidus_studies.benchmark_pysph_dam_break --openmp --dp 0.005 --steps 100 --result-json /tmp/pysph/r.json -d /tmp/pysph/out
    # exactly the particles of a Solidus checkpoint (kind 0 fluid, 1 boundary)
    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.benchmark_pysph_dam_break --openmp \
        --from-checkpoint seed.h5 ...

The scene (SI units, z up, gravity -z): fluid on a cubic lattice of spacing dp with
particle centres at (i + 1/2) dp inside 0 < x < a, 0 < y < a, 0 < z < 2a; dynamic
boundary particles (Crespo et al. 2007: continuity and equation of state, no momentum;
PySPH's WCSPH scheme treats its "solids" exactly so) on the same lattice, in
--boundary-layers layers outside the open-topped tank 0 < x < 4a, 0 < y < a,
0 < z < --tank-height; the lattice rule is solidus-sph's (libcommon/sph/scene.hpp), so the
particles are the same as its scene's. Fluid density starts hydrostatic (Tait's law
inverted), and so does the wall beside and under the column, as in solidus-sph; elsewhere
the walls are at rho0. Mass rho0 dp^3.

What PySPH's WCSPHScheme computes per force evaluation: Tait EOS (gamma = 7) for every
particle; continuity for fluid (sources fluid + boundary) and boundary (sources fluid);
momentum with Monaghan's artificial viscosity and gravity; XSPH (eps = 0.5, always on in
this scheme) for the fluid. The neighbour pairs a particle gathers are counted as the
issue defines them, once per force evaluation: every particle j within the kernel support
r < 2h of particle i over the sources of i's equations (self included, as PySPH's
neighbour lists hold it). The mean neighbour counts exclude self: 'fluid' is over fluid
particles and all sources, 'all' over every particle and all sources (solidus-sph's
definition, whose boundary particles gather from boundary particles too).
"""

import json
import math
import os
import time

import numpy as np

from compyle.config import get_config

from pysph.base.kernels import WendlandQuintic
from pysph.base.utils import get_particle_array_wcsph
from pysph.solver.application import Application
from pysph.sph.integrator import EPECIntegrator, PECIntegrator
from pysph.sph.scheme import WCSPHScheme

GRAVITY = 9.80665  # m/s^2, standard gravity (solidus-sph's default)

# Force evaluations per step of each PySPH integrator (PEC: predict, evaluate, correct;
# EPEC: evaluate, predict, evaluate, correct).
INTEGRATORS = {'pec': (PECIntegrator, 1), 'epec': (EPECIntegrator, 2)}


def tait_density(pressure, rho0, c0, gamma=7.0):
    """Density at which Tait's law p = rho0 c0^2 / gamma ((rho/rho0)^gamma - 1) gives p."""
    b = rho0 * c0 * c0 / gamma
    return rho0 * (1.0 + pressure / b) ** (1.0 / gamma)


def lattice(lo, length, dp, pad=0):
    """Coordinates lo + (i + 1/2) dp, i = -pad .. round(length / dp) + pad - 1: the block of
    `length` (exactly represented when a whole number of dp) and `pad` layers either side,
    solidus-sph's lattice rule (libcommon/sph/scene.hpp)."""
    n = int(round(length / dp))
    return lo + (np.arange(-pad, n + pad) + 0.5) * dp


def dam_break_scene(a, dp, tank_length, tank_height, layers):
    """Fluid and boundary positions of the built-in dam break (see the module doc)."""
    xf, yf, zf = np.meshgrid(lattice(0.0, a, dp), lattice(0.0, a, dp),
                             lattice(0.0, 2.0 * a, dp), indexing='ij')
    fluid = np.stack([xf.ravel(), yf.ravel(), zf.ravel()], axis=1)

    # The tank's walls: `layers` lattice layers outside every face but the (open) top.
    zb = lattice(0.0, tank_height, dp, layers)[:-layers]
    xb, yb, zb = np.meshgrid(lattice(0.0, tank_length, dp, layers),
                             lattice(0.0, a, dp, layers), zb, indexing='ij')
    pts = np.stack([xb.ravel(), yb.ravel(), zb.ravel()], axis=1)
    inside = ((pts[:, 0] > 0.0) & (pts[:, 0] < tank_length) &
              (pts[:, 1] > 0.0) & (pts[:, 1] < a) & (pts[:, 2] > 0.0))
    return fluid, pts[~inside]


def read_solidus_checkpoint(path, step=None, dimension=3):
    """Fluid and boundary particles of a Solidus checkpoint (docs/checkpoint-format.md) of a
    `dimension`-D scene: its mass must be in kg (3D) or kg/m (2D, per metre of depth), the
    unit PySPH's scheme of that dimension takes, so a checkpoint of the other dimension is
    refused rather than run with masses off by a factor of a length.

    Returns {kind: dict(x, y, z, m, rho, h)} for kind 'fluid' (0) and 'boundary' (1, and
    2 = fixed to an FE node, which moves with the FE solid: a boundary here)."""
    import h5py
    if not os.path.isfile(path):
        raise SystemExit('%s: no such file (expected a Solidus checkpoint with particles)' % path)
    try:
        f = h5py.File(path, 'r')
    except OSError:
        raise SystemExit('%s: not an HDF5 file (expected a Solidus checkpoint with particles)' % path)
    units = {'position/x': 'm', 'position/y': 'm', 'position/z': 'm',
             'mass': 'kg' if dimension == 3 else 'kg/m', 'density': 'kg/m^3',
             'smoothing_length': 'm'}
    with f:
        if 'data' not in f:
            raise SystemExit('%s: no /data group: not a Solidus checkpoint' % path)
        steps = sorted(f['data'].keys(), key=int)
        if not steps:
            raise SystemExit('%s: /data holds no step' % path)
        key = steps[0] if step is None else str(step)
        if key not in f['data']:
            raise SystemExit('%s: no step %s in /data (has %s)' % (path, key, steps))
        if 'particles' not in f['data'][key]:
            raise SystemExit('%s: step %s holds no particles (a %s checkpoint; expected an SPH '
                             'or seed one)' % (path, key, f.attrs.get('stage', 'non-particle')))
        species = f['data'][key]['particles']
        out = {'fluid': [], 'boundary': []}
        if len(species) == 0:
            raise SystemExit('%s: step %s holds no particles' % (path, key))
        for name in species:
            sp = species[name]
            for record, unit in units.items():
                if record not in sp:
                    raise SystemExit('%s: no %s in species %s' % (path, record, name))
                got = sp[record].attrs.get('unit')
                got = got.decode() if isinstance(got, bytes) else got
                if got != unit:
                    raise SystemExit("%s: %s/%s is in '%s', expected '%s' (a %dD run's)"
                                     % (path, name, record, got, unit, dimension))
            kind = sp['kind'][()]
            rec = dict(x=sp['position/x'][()], y=sp['position/y'][()],
                       z=sp['position/z'][()], m=sp['mass'][()],
                       rho=sp['density'][()], h=sp['smoothing_length'][()])
            for label, mask in (('fluid', kind == 0), ('boundary', kind != 0)):
                if mask.any():
                    out[label].append({k: v[mask] for k, v in rec.items()})
    merged = {}
    for label, parts in out.items():
        if not parts:
            raise SystemExit('%s: step %s has no %s particles' % (path, key, label))
        merged[label] = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return merged


def one_smoothing_length(source, path):
    """The smoothing length h [m] that every particle of read_solidus_checkpoint's `source`
    (read from `path`) has: the scheme takes one."""
    h = np.concatenate([source['fluid']['h'], source['boundary']['h']])
    if h.max() > h.min() * (1 + 1e-12):
        raise SystemExit('%s: smoothing_length varies; expected one h' % path)
    return float(h[0])


def wcsph_arrays(source):
    """PySPH's particle arrays 'fluid' and 'boundary' of read_solidus_checkpoint's `source`."""
    return [get_particle_array_wcsph(name=name, x=s['x'], y=s['y'], z=s['z'], m=s['m'],
                                     rho=s['rho'], h=s['h'])
            for name, s in ((name, source[name]) for name in ('fluid', 'boundary'))]


def count_neighbour_pairs(fluid_xyz, boundary_xyz, radius):
    """Ordered pairs (i, j), j != i, with |r_i - r_j| < radius, by kind of i and j:
    {'ff', 'fb', 'bf', 'bb'} (f = fluid, b = boundary; first letter i, the gatherer)."""
    from scipy.spatial import cKDTree
    # The kernels' test is r < 2h; query_ball_point's is r <= r_query: shrink it by a hair.
    r = radius * (1.0 - 1e-12)
    trees = {'f': cKDTree(fluid_xyz), 'b': cKDTree(boundary_xyz)}
    points = {'f': fluid_xyz, 'b': boundary_xyz}
    counts = {}
    for i in 'fb':
        for j in 'fb':
            n = int(trees[j].query_ball_point(points[i], r, return_length=True).sum())
            counts[i + j] = n - (len(points[i]) if i == j else 0)  # each point finds itself
    return counts


def pysph_pairs_per_evaluation(counts, n_fluid):
    """The pairs PySPH's WCSPH equations visit in one force evaluation: fluid particles
    gather from fluid and boundary (their neighbour lists hold themselves too), boundary
    particles from fluid only (continuity)."""
    return counts['ff'] + n_fluid + counts['fb'] + counts['bf']


class SolidusDamBreak(Application):
    def add_user_options(self, group):
        group.add_argument('--a', type=float, default=0.1,
                           help='column width a, m (height 2a, depth a) [default 0.1]')
        group.add_argument('--dp', type=float, default=0.005,
                           help='particle spacing, m [default 0.005]')
        group.add_argument('--hdx', type=float, default=1.3,
                           help='smoothing length over spacing h/dp, 1 [default 1.3]')
        group.add_argument('--courant', type=float, default=0.2,
                           help='CFL number of the adaptive step dt = courant min(h / '
                                'max(c0 + |h v.r/r^2|), sqrt(h/|a|)), 1 [default 0.2]; '
                                'give PySPH\'s --no-adaptive-timestep for a fixed '
                                'dt = courant h / c0 (do not use PySPH\'s --cfl)')
        group.add_argument('--c0', type=float, default=None,
                           help='speed of sound, m/s [default 10 sqrt(2 g a)]')
        group.add_argument('--rho0', type=float, default=1000.0,
                           help='reference density, kg/m^3 [default 1000]')
        group.add_argument('--tank-length', type=float, default=None,
                           help='tank length, m [default 4a]')
        group.add_argument('--tank-height', type=float, default=None,
                           help='tank wall height, m [default 2a]')
        group.add_argument('--boundary-layers', type=int, default=3,
                           help='layers of boundary particles, 1 [default 3]')
        group.add_argument('--from-checkpoint', default=None,
                           help='take the particles (and h, m, rho) from this Solidus '
                                'checkpoint instead of building the scene')
        group.add_argument('--checkpoint-step', type=int, default=None,
                           help='step of --from-checkpoint to read [default: first]')
        group.add_argument('--steps', type=int, default=100,
                           help='timed steps, 1 [default 100]')
        group.add_argument('--warmup-steps', type=int, default=2,
                           help='untimed steps before the clock starts, 1 [default 2]')
        group.add_argument('--integrator', choices=sorted(INTEGRATORS), default='pec',
                           help='PySPH integrator: pec (1 force evaluation per step) '
                                'or epec (2) [default pec]')
        group.add_argument('--result-json', default=None,
                           help='write the timing and counts to this JSON file')

    def consume_user_options(self):
        o = self.options
        if o.dp <= 0 or o.a <= 0 or o.hdx <= 0 or o.courant <= 0:
            raise SystemExit('--a, --dp, --hdx and --courant must be positive')
        if o.steps < 1 or o.warmup_steps < 1:
            raise SystemExit('--steps and --warmup-steps must be at least 1')
        self.c0 = o.c0 if o.c0 is not None else 10.0 * math.sqrt(2.0 * GRAVITY * o.a)
        self.tank_length = o.tank_length if o.tank_length is not None else 4.0 * o.a
        self.tank_height = o.tank_height if o.tank_height is not None else 2.0 * o.a
        if o.from_checkpoint:
            self.source = read_solidus_checkpoint(o.from_checkpoint, o.checkpoint_step)
            self.h0 = one_smoothing_length(self.source, o.from_checkpoint)
        else:
            self.source = None
            self.h0 = o.hdx * o.dp
        self.dt = o.courant * self.h0 / self.c0
        # The solver stops after warm-up + timed steps; tf is never the limit.
        self.options.max_steps = o.warmup_steps + o.steps
        self.step_times = {}
        self.pair_counts = []

    def create_scheme(self):
        # rho0, c0, h0 and hdx are set from the options in configure_scheme; alpha
        # (Monaghan's artificial viscosity) can be changed with the scheme's --alpha.
        return WCSPHScheme(['fluid'], ['boundary'], dim=3, rho0=1000.0, c0=1.0,
                           h0=1.0, hdx=1.3, gz=-GRAVITY, alpha=0.1, beta=0.0,
                           gamma=7.0, hg_correction=False, tensile_correction=False)

    def configure_scheme(self):
        o = self.options
        self.scheme.configure(rho0=o.rho0, c0=self.c0, h0=self.h0, hdx=o.hdx)
        integrator_cls, self.evals_per_step = INTEGRATORS[o.integrator]
        # PySPH's adaptive step is Monaghan & Kos' (1999), as solidus-sph's: the CFL number
        # times the least of the acoustic-viscous and the force criteria. self.dt is only
        # the first step (and the step with --no-adaptive-timestep).
        self.scheme.configure_solver(
            kernel=WendlandQuintic(dim=3), integrator_cls=integrator_cls,
            dt=self.dt, tf=1e30, adaptive_timestep=True, cfl=o.courant, n_damp=0,
            pfreq=10 ** 9)

    def create_particles(self):
        o = self.options
        if self.source is not None:
            arrays = wcsph_arrays(self.source)
        else:
            fluid, boundary = dam_break_scene(o.a, o.dp, self.tank_length,
                                              self.tank_height, o.boundary_layers)
            mass = o.rho0 * o.dp ** 3
            top = round(2.0 * o.a / o.dp) * o.dp  # the column's top on the lattice

            def hydrostatic(z):
                depth = np.maximum(top - z, 0.0)
                return tait_density(o.rho0 * GRAVITY * depth, o.rho0, self.c0)
            # Walls beside and under the column start at the pressure of the column above
            # them, as solidus-sph's do (so that the fluid does not first sink into them).
            reach = (o.boundary_layers + 0.5) * o.dp
            beside = ((boundary[:, 0] >= -reach) & (boundary[:, 0] <= o.a + reach) &
                      (boundary[:, 1] >= -reach) & (boundary[:, 1] <= o.a + reach))
            rho_b = np.where(beside, hydrostatic(boundary[:, 2]), o.rho0)
            arrays = []
            for name, xyz, rho in (('fluid', fluid, hydrostatic(fluid[:, 2])),
                                   ('boundary', boundary, rho_b)):
                arrays.append(get_particle_array_wcsph(
                    name=name, x=xyz[:, 0], y=xyz[:, 1], z=xyz[:, 2],
                    m=np.full(len(xyz), mass), rho=rho,
                    h=np.full(len(xyz), self.h0)))
        self.scheme.setup_properties(arrays)
        return arrays

    def _positions(self, name):
        pa = self.particles[0] if self.particles[0].name == name else self.particles[1]
        return np.stack([pa.x, pa.y, pa.z], axis=1)

    def post_step(self, solver):
        # solver.count is the number of steps finished before this one.
        done = solver.count + 1
        self.last_dt = solver.dt
        if done == self.options.warmup_steps or done == self.options.max_steps:
            stop = (time.perf_counter(), time.process_time())
            self.pair_counts.append(count_neighbour_pairs(
                self._positions('fluid'), self._positions('boundary'), 2.0 * self.h0))
            # Counting is not part of the timed work: the clocks restart after it.
            self.step_times[done] = (stop, (time.perf_counter(), time.process_time()))

    def report(self):
        o = self.options
        start = self.step_times[o.warmup_steps][1]
        stop = self.step_times[o.max_steps][0]
        wall = stop[0] - start[0]
        # CPU time of every thread of the process: on a loaded machine a less disturbed
        # measure of the work than wall time (for one thread; OpenMP threads that spin while
        # waiting at a barrier add to it).
        cpu = stop[1] - start[1]
        n_fluid = len(self._positions('fluid'))
        n_boundary = len(self._positions('boundary'))
        n_total = n_fluid + n_boundary
        # Pair counts: the mean of the two samples, at the start and the end of the clock.
        def mean_of(f):
            return float(np.mean([f(c) for c in self.pair_counts]))
        pysph_pairs = mean_of(lambda c: pysph_pairs_per_evaluation(c, n_fluid))
        all_pairs = mean_of(lambda c: c['ff'] + c['fb'] + c['bf'] + c['bb'])
        fluid_neighbours = mean_of(lambda c: (c['ff'] + c['fb']) / n_fluid)
        evals = o.steps * self.evals_per_step
        result = {
            'code': 'pysph',
            'pysph_version': __import__('pysph').__version__,
            'threads': int(os.environ.get('OMP_NUM_THREADS', '0')) or os.cpu_count(),
            'openmp': bool(get_config().use_openmp),
            'integrator': o.integrator,
            'force_evaluations_per_step': self.evals_per_step,
            'n_fluid': n_fluid, 'n_boundary': n_boundary, 'n_total': n_total,
            'dp_m': o.dp if self.source is None else None,
            'h_m': self.h0, 'c0_m_per_s': self.c0, 'alpha': self.scheme.alpha,
            'rho0_kg_per_m3': o.rho0, 'dt_first_s': self.dt,
            'dt_last_s': self.last_dt, 'adaptive_dt': bool(self.solver.adaptive_timestep),
            'steps_timed': o.steps, 'wall_s': wall, 'cpu_s': cpu,
            'particle_steps_per_s': n_total * o.steps / wall,
            'fluid_particle_steps_per_s': n_fluid * o.steps / wall,
            'mean_neighbours_fluid': fluid_neighbours,
            'mean_neighbours_all': all_pairs / n_total,
            'pairs_per_force_evaluation': pysph_pairs,
            'pair_evaluations_per_s': pysph_pairs * evals / wall,
        }
        print('pysph-result ' + json.dumps(result, sort_keys=True))
        if o.result_json:
            with open(o.result_json + '.tmp', 'w') as f:
                json.dump(result, f, indent=1, sort_keys=True)
            os.replace(o.result_json + '.tmp', o.result_json)
        return result


if __name__ == '__main__':
    app = SolidusDamBreak()
    app.run()
    app.report()
