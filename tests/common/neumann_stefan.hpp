#pragma once
// Neumann's similarity solution of two-phase solidification (shared/spec/REFERENCE-DATA.md §1):
// a wall at x = 0 held at T_w below the melting point T_m, solid 0 < x < s(t), liquid beyond,
// initially at T_i > T_m; equal densities, constant properties. With nu = sqrt(alpha_s/alpha_l),
// lambda solves
//   k_s (T_m - T_w) e^{-l^2} / (sqrt(pi alpha_s) erf l)
//     - k_l (T_i - T_m) e^{-nu^2 l^2} / (sqrt(pi alpha_l) erfc(nu l)) = rho L l sqrt(alpha_s),
// s(t) = 2 lambda sqrt(alpha_s t). Solved here by bisection (the left side falls, the right
// rises in l), independently of any Solidus code; the tests check it against the reference's
// tabulated values before comparing a run with it. Temperatures in any one unit (K or degC).
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace solidus::test {

struct NeumannStefan {
  double rho = 7000.0, k_s = 30.0, k_l = 30.0, c_s = 700.0, c_l = 800.0, latent = 260e3;
  double t_melt = 1450.0, t_wall = 1300.0, t_initial = 1500.0;

  double alpha_s() const { return k_s / (rho * c_s); }
  double alpha_l() const { return k_l / (rho * c_l); }
  double lambda() const {
    const double as = alpha_s(), al = alpha_l(), nu = std::sqrt(as / al), pi = std::numbers::pi;
    auto f = [&](double l) {
      return k_s * (t_melt - t_wall) * std::exp(-l * l) / (std::sqrt(pi * as) * std::erf(l)) -
             k_l * (t_initial - t_melt) * std::exp(-nu * nu * l * l) / (std::sqrt(pi * al) * std::erfc(nu * l)) -
             rho * latent * l * std::sqrt(as);
    };
    double lo = 1e-9, hi = 5.0;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double front(double t) const { return 2.0 * lambda() * std::sqrt(alpha_s() * t); }  // m
  double temperature(double x, double t) const {
    const double l = lambda(), nu = std::sqrt(alpha_s() / alpha_l());
    if (x <= front(t)) return t_wall + (t_melt - t_wall) * std::erf(x / (2.0 * std::sqrt(alpha_s() * t))) / std::erf(l);
    return t_initial - (t_initial - t_melt) * std::erfc(x / (2.0 * std::sqrt(alpha_l() * t))) / std::erfc(nu * l);
  }
};

// REFERENCE-DATA §1's tabulated values of the steel-like example at t = 10 s.
inline constexpr double neumann_lambda = 0.372653;
inline constexpr double neumann_front_10s_mm = 5.8317;
struct TablePoint {
  double x_mm, t_C;
};
inline const std::vector<TablePoint>& neumann_table_10s() {
  static const std::vector<TablePoint> t{{0.5, 1313.454}, {1, 1326.881}, {2, 1353.543},
                                         {3, 1379.773},   {5, 1430.143}, {10, 1470.864}};
  return t;
}

// Where a profile sampled at increasing x first rises through `level`, interpolated linearly
// between the two samples that bracket it; NaN if it never does.
inline double first_crossing(const std::vector<double>& x, const std::vector<double>& t, double level) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (t[i - 1] < level && t[i] >= level) return x[i - 1] + (level - t[i - 1]) * (x[i] - x[i - 1]) / (t[i] - t[i - 1]);
  return std::nan("");
}

// The profile's value at x, linear between samples (x increasing, inside the samples' range).
inline double interpolate(const std::vector<double>& x, const std::vector<double>& t, double at) {
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] >= at) return t[i - 1] + (at - x[i - 1]) * (t[i] - t[i - 1]) / (x[i] - x[i - 1]);
  throw std::out_of_range("interpolate: beyond the profile");
}

}  // namespace solidus::test
