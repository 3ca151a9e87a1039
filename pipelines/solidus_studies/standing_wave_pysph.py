"""PySPH's WCSPH scheme on the standing wave of tests/sph/test_standing_wave.cpp: the same
particles (fluid lattice stretched to the surface H + A cos(pi x / L), hydrostatic densities
below it, masses scaled with the stretch; three layers of dynamic wall particles), Wendland C2,
h = 1.3 dp, c0 = 10 m/s, alpha = 0.1, CFL 0.2. A code-to-code check: is the short period the
model's or solidus-sph's? What differs: PySPH's scheme always adds XSPH (eps = 0.5), and its
integrator is predict-evaluate-correct; its walls start at rho0.

    PYTHONPATH=pipelines /usr/bin/python3 -m solidus_studies.standing_wave_pysph --openmp \
        -d /tmp/pysph-wave [--dp 0.0025] [--amplitude 0.005] [--length 0.2]

Prints the period (from the first to the fourth zero crossing of the fluid's centre of mass
along x, as the C++ test measures it) against linear theory. About 1 min on 2 threads.
"""
import math

import numpy as np

from pysph.base.kernels import WendlandQuintic
from pysph.base.utils import get_particle_array_wcsph
from pysph.solver.application import Application
from pysph.sph.integrator import PECIntegrator
from pysph.sph.scheme import WCSPHScheme

GRAVITY = 9.80665  # m/s^2, solidus-sph's default
RHO0, C0, H_FACTOR, DEPTH, WALL_LAYERS = 1000.0, 10.0, 1.3, 0.1, 3


class StandingWave(Application):
    def add_user_options(self, group):
        group.add_argument('--dp', type=float, default=0.0025, help='particle spacing, m [0.0025]')
        group.add_argument('--amplitude', type=float, default=0.005, help='A, m [0.005]')
        group.add_argument('--length', type=float, default=0.2, help='tank length L, m [0.2]')

    def consume_user_options(self):
        o = self.options
        self.k = math.pi / o.length
        self.theory = 2 * math.pi / math.sqrt(GRAVITY * self.k * math.tanh(self.k * DEPTH))
        self.h0 = H_FACTOR * o.dp
        self.series = []

    def create_scheme(self):
        return WCSPHScheme(['fluid'], ['boundary'], dim=2, rho0=RHO0, c0=C0, h0=1.0, hdx=H_FACTOR,
                           gy=-GRAVITY, alpha=0.1, beta=0.0, gamma=7.0, hg_correction=False,
                           tensile_correction=False)

    def configure_scheme(self):
        self.scheme.configure(h0=self.h0)
        self.scheme.configure_solver(kernel=WendlandQuintic(dim=2), integrator_cls=PECIntegrator,
                                     dt=0.2 * self.h0 / C0, adaptive_timestep=True, cfl=0.2, n_damp=0,
                                     pfreq=10 ** 9, tf=3.0 * self.theory)

    def create_particles(self):
        o = self.options
        dp, L, A = o.dp, o.length, o.amplitude
        nx, ny = int(round(L / dp)), int(round(DEPTH / dp))
        x, y = np.meshgrid((np.arange(nx) + 0.5) * dp, (np.arange(ny) + 0.5) * dp)
        x, y = x.ravel(), y.ravel()
        stretch = 1.0 + A * np.cos(self.k * x) / DEPTH
        y = y * stretch
        b = C0 ** 2 * RHO0 / 7.0
        rho = RHO0 * (1.0 + RHO0 * GRAVITY * (DEPTH * stretch - y) / b) ** (1.0 / 7.0)
        fluid = get_particle_array_wcsph(name='fluid', x=x, y=y, m=RHO0 * dp * dp * stretch, rho=rho,
                                         h=np.full_like(x, self.h0))
        # The open tank of solidus-sph's --boundary-tank "0 0 L 2H": layers outside [0, L] x [0, 2H].
        i, j = np.meshgrid(np.arange(-WALL_LAYERS, nx + WALL_LAYERS),
                           np.arange(-WALL_LAYERS, int(round(2 * DEPTH / dp))))
        bx, by = ((i + 0.5) * dp).ravel(), ((j + 0.5) * dp).ravel()
        wall = (bx < 0) | (bx > L) | (by < 0)
        bx, by = bx[wall], by[wall]
        boundary = get_particle_array_wcsph(name='boundary', x=bx, y=by, m=np.full_like(bx, RHO0 * dp * dp),
                                            rho=np.full_like(bx, RHO0), h=np.full_like(bx, self.h0))
        self.scheme.setup_properties([fluid, boundary])
        return [fluid, boundary]

    def pre_step(self, solver):
        f = [pa for pa in self.particles if pa.name == 'fluid'][0]
        self.series.append((solver.t, float(np.sum(f.m * f.x) / np.sum(f.m)) - 0.5 * self.options.length))

    def report(self):
        t, x = np.array(self.series).T
        s = np.sign(x)
        i = np.nonzero(s[1:] != s[:-1])[0]
        zeros = t[i] + (t[i + 1] - t[i]) * x[i] / (x[i] - x[i + 1])
        if zeros.size < 4:
            raise SystemExit('standing_wave_pysph: the centre of mass crossed L/2 only %d times' % zeros.size)
        period = 2.0 * (zeros[3] - zeros[0]) / 3.0
        o = self.options
        print('PySPH standing wave, dp = %g m, h = %g dp, A = %g m, L = %g m: period %.4f s, linear '
              'theory %.4f s (%+.2f %%)' % (o.dp, H_FACTOR, o.amplitude, o.length, period, self.theory,
                                           100 * (period / self.theory - 1)))


if __name__ == '__main__':
    app = StandingWave()
    app.run()
    app.report()
