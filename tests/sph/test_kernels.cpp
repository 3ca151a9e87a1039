// Kernels against their defining properties: unit integral over the support (normalisation),
// gradient factor equal to dW/dr / r (finite differences), compact support 2h.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph/eos.hpp"
#include "sph/kernels.hpp"

using namespace solidus::sph;

namespace {
// Integral of W over the plane / space by the radial quadrature 2 pi r dr or 4 pi r^2 dr.
template <class K>
double integral(const K& k, int dim) {
  const int n = 200000;
  const double rmax = 2.0 * double(k.h), dr = rmax / n;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * dr;
    s += double(k.value(float(r))) * (dim == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r) * dr;
  }
  return s;
}
template <class K>
void check_gradient(const K& k) {
  for (double q : {0.1, 0.5, 0.9, 1.1, 1.5, 1.9}) {
    const double r = q * double(k.h), e = 1e-3 * double(k.h);
    const double dwdr = (double(k.value(float(r + e))) - double(k.value(float(r - e)))) / (2 * e);
    EXPECT_NEAR(double(k.gradient_factor(float(r))) * r, dwdr, 2e-3 * std::fabs(dwdr) + 1e-6) << "q = " << q;
  }
  EXPECT_EQ(k.value(2.0f * k.h * 1.0001f), 0.0f);
  EXPECT_EQ(k.gradient_factor(2.0f * k.h * 1.0001f), 0.0f);
}
}  // namespace

TEST(SphKernels, WendlandNormalised) {
  EXPECT_NEAR(integral(WendlandC2<2>(0.013), 2), 1.0, 1e-5);
  EXPECT_NEAR(integral(WendlandC2<3>(0.013), 3), 1.0, 1e-5);
}

TEST(SphKernels, CubicSplineNormalised) {
  EXPECT_NEAR(integral(CubicSpline<2>(0.013), 2), 1.0, 1e-5);
  EXPECT_NEAR(integral(CubicSpline<3>(0.013), 3), 1.0, 1e-5);
}

TEST(SphKernels, GradientIsDerivative) {
  check_gradient(WendlandC2<2>(0.01));
  check_gradient(WendlandC2<3>(0.01));
  check_gradient(CubicSpline<2>(0.01));
  check_gradient(CubicSpline<3>(0.01));
}

TEST(SphEos, TaitPressureAndInverse) {
  TaitEos eos;
  eos.rho_ref = 1000.0;
  eos.c0 = 20.0;
  EXPECT_DOUBLE_EQ(eos.b(), 400.0 * 1000.0 / 7.0);
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0), 0.0);
  // Linearised: p = c0^2 (rho - rho_ref) for small changes.
  EXPECT_NEAR(eos.pressure(1001.0), 400.0 * 1.0, 400.0 * 1.0 * 0.004);
  for (double p : {-1000.0, 0.0, 2943.0, 1e5}) EXPECT_NEAR(eos.pressure(eos.density(p)), p, 1e-9 * (1 + std::fabs(p)));
  EXPECT_NEAR(eos.sound_speed(1000.0), 20.0, 1e-12);
}
