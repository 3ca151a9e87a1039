#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "materials/material.hpp"

namespace solidus::materials {

// ---------------------------------------------------------------- PiecewiseLinear

PiecewiseLinear::PiecewiseLinear(std::vector<double> t, std::vector<double> v)
    : t_(std::move(t)), v_(std::move(v)) {
  if (t_.size() != v_.size() || t_.empty())
    throw InputError("piecewise-linear table needs equal, non-zero numbers of temperatures and values");
  for (std::size_t i = 1; i < t_.size(); ++i)
    if (!(t_[i] > t_[i - 1])) throw InputError("piecewise-linear table: temperatures must increase");
}

double PiecewiseLinear::operator()(double t) const {
  if (t_.empty()) throw RunError("property table is empty");
  if (t <= t_.front()) return v_.front();
  if (t >= t_.back()) return v_.back();
  const auto it = std::upper_bound(t_.begin(), t_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin());
  const double w = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
  return v_[i - 1] + w * (v_[i] - v_[i - 1]);
}

// ---------------------------------------------------------------- seed, Eqs. 9–10

SeedEnthalpy::SeedEnthalpy(double cps, double cpl, double ts, double tl, double l)
    : cps_(cps), cpl_(cpl), ts_(ts), tl_(tl), l_(l) {
  if (!(cps > 0) || !(cpl > 0)) throw InputError("seed enthalpy: c_p,s and c_p,l must be > 0");
  if (!(tl > ts)) throw InputError("seed enthalpy: liquidus must be above solidus");
  if (!(l >= 0)) throw InputError("seed enthalpy: latent heat must be >= 0");
  hs_ = cps_ * ts_;
  hl_ = hs_ + l_;
}

double SeedEnthalpy::enthalpy(double t) const {
  if (t <= ts_) return cps_ * t;
  if (t <= tl_) return hs_ + l_ / (tl_ - ts_) * (t - ts_);
  return hl_ + cpl_ * (t - tl_);
}

double SeedEnthalpy::temperature(double h) const {
  if (h <= hs_) return h / cps_;
  if (h <= hl_) return l_ > 0 ? ts_ + (h - hs_) / (l_ / (tl_ - ts_)) : ts_;
  return tl_ + (h - hl_) / cpl_;
}

double SeedEnthalpy::heat_capacity(double t) const {
  if (t < ts_) return cps_;
  if (t < tl_) return l_ / (tl_ - ts_);
  return cpl_;
}

// ---------------------------------------------------------------- tabulated

TabulatedEnthalpy::TabulatedEnthalpy(const PiecewiseLinear& cp, double ts, double tl, double l) {
  if (cp.empty()) throw InputError("tabulated enthalpy: the c_p table is empty");
  if (!(tl > ts)) throw InputError("tabulated enthalpy: liquidus must be above solidus");
  // Knots: the table's temperatures plus T_s and T_l, where the latent part switches on and off.
  std::set<double> knots(cp.temperatures().begin(), cp.temperatures().end());
  knots.insert(ts);
  knots.insert(tl);
  t_.assign(knots.begin(), knots.end());
  const double latent_rate = l / (tl - ts);
  // Capacity just right of each knot and the slope over the interval that starts there.
  auto capacity_right_of = [&](std::size_t j) {
    const double mid = j + 1 < t_.size() ? 0.5 * (t_[j] + t_[j + 1]) : t_[j] + 1.0;
    return cp(t_[j]) + ((mid > ts && mid < tl) ? latent_rate : 0.0);
  };
  c_.resize(t_.size());
  h_.resize(t_.size());
  for (std::size_t j = 0; j < t_.size(); ++j) c_[j] = capacity_right_of(j);
  // H(0 K) = 0 with c_p held at its first table value below the table.
  h_[0] = cp(t_[0]) * t_[0] + (t_[0] > ts ? latent_rate * (std::min(t_[0], tl) - ts) : 0.0);
  for (std::size_t j = 0; j + 1 < t_.size(); ++j) {
    const double dt = t_[j + 1] - t_[j];
    const double c_end = cp(t_[j + 1]) + ((0.5 * (t_[j] + t_[j + 1]) > ts && 0.5 * (t_[j] + t_[j + 1]) < tl) ? latent_rate : 0.0);
    h_[j + 1] = h_[j] + 0.5 * (c_[j] + c_end) * dt;  // exact for a linear capacity
  }
}

namespace {
// Interval index j with t_[j] <= t < t_[j+1]; -1 below the first knot; last index above.
long interval_of(const std::vector<double>& knots, double x) {
  const auto it = std::upper_bound(knots.begin(), knots.end(), x);
  return static_cast<long>(it - knots.begin()) - 1;
}
}  // namespace

double TabulatedEnthalpy::enthalpy(double t) const {
  const long j = interval_of(t_, t);
  if (j < 0) return h_[0] / t_[0] * t;  // constant c_p below the table
  const std::size_t i = static_cast<std::size_t>(j);
  const double x = t - t_[i];
  if (i + 1 >= t_.size()) return h_[i] + c_[i] * x;
  const double slope = ((h_[i + 1] - h_[i]) / (t_[i + 1] - t_[i]) - c_[i]) * 2.0 / (t_[i + 1] - t_[i]);
  return h_[i] + c_[i] * x + 0.5 * slope * x * x;
}

double TabulatedEnthalpy::temperature(double h) const {
  const long j = interval_of(h_, h);
  if (j < 0) return h / (h_[0] / t_[0]);
  const std::size_t i = static_cast<std::size_t>(j);
  const double dh = h - h_[i];
  if (i + 1 >= t_.size()) return t_[i] + dh / c_[i];
  const double len = t_[i + 1] - t_[i];
  const double slope = ((h_[i + 1] - h_[i]) / len - c_[i]) * 2.0 / len;
  // Solve c x + slope/2 x^2 = dh in the cancellation-free form.
  const double disc = std::max(c_[i] * c_[i] + 2.0 * slope * dh, 0.0);
  const double x = 2.0 * dh / (c_[i] + std::sqrt(disc));
  return t_[i] + std::min(x, len);
}

double TabulatedEnthalpy::heat_capacity(double t) const {
  const long j = interval_of(t_, t);
  if (j < 0) return h_[0] / t_[0];
  const std::size_t i = static_cast<std::size_t>(j);
  if (i + 1 >= t_.size()) return c_[i];
  const double len = t_[i + 1] - t_[i];
  const double slope = ((h_[i + 1] - h_[i]) / len - c_[i]) * 2.0 / len;
  return c_[i] + slope * (t - t_[i]);
}

}  // namespace solidus::materials
