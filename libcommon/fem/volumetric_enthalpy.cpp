#include "fem/volumetric_enthalpy.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace solidus::fem {

VolumetricEnthalpy::VolumetricEnthalpy(const materials::Material& material, const materials::EnthalpyRelation& h,
                                       double t_min, double t_max, double spacing) {
  std::vector<double> knots{t_min, t_max};
  if (material.solidus > t_min && material.solidus < t_max) knots.push_back(material.solidus);
  if (material.liquidus > t_min && material.liquidus < t_max) knots.push_back(material.liquidus);
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  t_.push_back(knots.front());
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::ceil((knots[k + 1] - knots[k]) / spacing)));
    for (int i = 1; i <= n; ++i) t_.push_back(i == n ? knots[k + 1] : knots[k] + (knots[k + 1] - knots[k]) * i / n);
  }
  // Gauss-Legendre, 3 points: exact for rho*c of degree <= 5 on each interval, and never
  // evaluates at an interval end, where the seed relation's c_p jumps.
  static const double xg[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  static const double wg[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  e_.assign(t_.size(), 0.0);
  for (std::size_t i = 0; i + 1 < t_.size(); ++i) {
    const double mid = 0.5 * (t_[i] + t_[i + 1]), half = 0.5 * (t_[i + 1] - t_[i]);
    double sum = 0.0;
    for (int q = 0; q < 3; ++q) {
      const double t = mid + half * xg[q];
      sum += wg[q] * material.density(t) * h.heat_capacity(t);
    }
    const double de = sum * half;
    if (!(de > 0.0))
      throw InputError(material.source.string() + ": rho*c_p must be positive (at " + std::to_string(mid) + " K)");
    e_[i + 1] = e_[i] + de;
  }
}

std::size_t VolumetricEnthalpy::interval(double t) const {
  if (t <= t_.front()) return 0;
  if (t >= t_.back()) return t_.size() - 2;
  return static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
}

double VolumetricEnthalpy::capacity(double t) const {
  const std::size_t i = interval(t);
  return (e_[i + 1] - e_[i]) / (t_[i + 1] - t_[i]);
}

double VolumetricEnthalpy::value(double t) const {
  const std::size_t i = interval(t);
  return e_[i] + (t - t_[i]) * (e_[i + 1] - e_[i]) / (t_[i + 1] - t_[i]);
}

double VolumetricEnthalpy::temperature(double e) const {
  std::size_t i;
  if (e <= e_.front()) i = 0;
  else if (e >= e_.back()) i = e_.size() - 2;
  else i = static_cast<std::size_t>(std::upper_bound(e_.begin(), e_.end(), e) - e_.begin()) - 1;
  return t_[i] + (e - e_[i]) * (t_[i + 1] - t_[i]) / (e_[i + 1] - e_[i]);
}

double VolumetricEnthalpy::secant(double a, double b) const {
  if (std::abs(a - b) < 1e-9) return capacity(0.5 * (a + b));
  return (value(a) - value(b)) / (a - b);
}

}  // namespace solidus::fem
