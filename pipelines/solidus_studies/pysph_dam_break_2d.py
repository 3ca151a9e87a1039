"""PySPH's WCSPH scheme on solidus-sph's 2D dam break: surge front and residual column height.

A code-to-code cross-check for docs/verification/sph-dam-break-cross-checks.md, not a check against the experiments: does
another SPH code, on exactly the same particles, lead Martin & Moyce's front as solidus-sph
does? PySPH (Debian's python3-pysph 1.0~b1) reads the initial snapshot of a solidus-sph run
(cases/dam-break/dam-break-2d.ini), and runs it with the same Wendland C2 kernel, h, sound
speed, artificial viscosity alpha and CFL number of the adaptive step (Monaghan & Kos), its
walls dynamic boundary particles too (continuity and equation of state, no momentum). What
differs: PySPH's WCSPH scheme always adds XSPH (eps = 0.5) to the fluid's motion, and its
integrator is predict-evaluate-correct.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.pysph_dam_break_2d --openmp \
        --from-checkpoint runs/dam-break-2d.h5 --tf 0.35 --csv runs/pysph-front.csv -d runs/pysph

(dam_break_pysph runs it so, on each of its solidus-sph runs.)

Writes --csv: t [s], front x [m] (the furthest fluid particle), column height y [m] (the
top of the fluid 2-4 dp from the left wall that is connected to the floor: column_top), every
--sample-interval of simulated time. The artificial viscosity is the scheme's --alpha (default 0.1, the case file's); give
--sound-speed and --alpha if the case file changes them.
"""

import math
import os

import numpy as np

from pysph.base.kernels import WendlandQuintic
from pysph.solver.application import Application
from pysph.sph.integrator import PECIntegrator
from pysph.sph.scheme import WCSPHScheme

from .benchmark_pysph_dam_break import one_smoothing_length, read_solidus_checkpoint, wcsph_arrays
from .dam_break_column_height import column_top

GRAVITY = 9.80665  # m/s^2, solidus-sph's default


class DamBreak2DCrossCheck(Application):
    def add_user_options(self, group):
        group.add_argument('--from-checkpoint', required=True,
                           help='solidus-sph output of the 2D dam break; its first snapshot '
                                'gives the particles, masses, densities and h')
        group.add_argument('--sound-speed', type=float, default=20.0,
                           help='c0, m/s [default 20, the case file\'s]')
        group.add_argument('--courant', type=float, default=0.2,
                           help='CFL number of the adaptive step, 1 [default 0.2]')
        group.add_argument('--rho0', type=float, default=1000.0,
                           help='reference density, kg/m^3 [default 1000]')
        group.add_argument('--sample-interval', type=float, default=0.005,
                           help='simulated time between rows of --csv, s [default 0.005]')
        group.add_argument('--csv', required=True, help='output CSV: t_s, front_m, height_m')

    def consume_user_options(self):
        o = self.options
        # 2D: masses per metre of depth (kg/m), as PySPH's 2D scheme takes them.
        self.source = read_solidus_checkpoint(o.from_checkpoint, dimension=2)
        self.h0 = one_smoothing_length(self.source, o.from_checkpoint)
        if np.abs(self.source['fluid']['z']).max() > 0.0:
            raise SystemExit('%s: not a 2D scene (z is not 0)' % o.from_checkpoint)
        self.dp = math.sqrt(float(self.source['fluid']['m'][0]) / o.rho0)
        self.rows = []
        self.next_sample = 0.0

    def create_scheme(self):
        return WCSPHScheme(['fluid'], ['boundary'], dim=2, rho0=1000.0, c0=1.0, h0=1.0,
                           hdx=1.3, gy=-GRAVITY, alpha=0.1, beta=0.0, gamma=7.0,
                           hg_correction=False, tensile_correction=False)

    def configure_scheme(self):
        o = self.options
        self.scheme.configure(rho0=o.rho0, c0=o.sound_speed, h0=self.h0,
                              hdx=self.h0 / self.dp)
        self.scheme.configure_solver(
            kernel=WendlandQuintic(dim=2), integrator_cls=PECIntegrator,
            dt=o.courant * self.h0 / o.sound_speed, adaptive_timestep=True,
            cfl=o.courant, n_damp=0, pfreq=10 ** 9)

    def create_particles(self):
        arrays = wcsph_arrays(self.source)
        self.scheme.setup_properties(arrays)
        return arrays

    def _sample(self, t):
        fluid = [pa for pa in self.particles if pa.name == 'fluid'][0]
        self.rows.append((t, float(fluid.x.max()), column_top(fluid.x, fluid.y, self.dp)))

    def pre_step(self, solver):
        if solver.t + 1e-12 >= self.next_sample:
            self._sample(solver.t)
            self.next_sample += self.options.sample_interval

    def post_process(self, info_fname):
        o = self.options
        self._sample(self.solver.t)
        tmp = o.csv + '.tmp'
        with open(tmp, 'w') as f:
            f.write('t_s,front_m,height_m\n')
            for r in self.rows:
                f.write('%.6f,%.6f,%.6f\n' % r)
        os.replace(tmp, o.csv)


if __name__ == '__main__':
    app = DamBreak2DCrossCheck()
    app.run()
    app.post_process(app.info_filename)
