#include "seeding/lattice.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace solidus::seeding {

std::string to_string(LatticeType t) {
  return t == LatticeType::simple_cubic ? "sc" : "hcp";
}

LatticeType lattice_type_from_string(const std::string& s) {
  if (s == "sc") return LatticeType::simple_cubic;
  if (s == "hcp") return LatticeType::hexagonal_close_packed;
  throw InputError("--lattice: expected 'sc' or 'hcp', got '" + s + "'");
}

bool IndexBox::empty() const {
  return upper[0] < lower[0] || upper[1] < lower[1] || upper[2] < lower[2];
}

std::int64_t IndexBox::size() const {
  return empty() ? 0 : count(0) * count(1) * count(2);
}

Lattice::Lattice(LatticeType type, double spacing, const Eigen::Vector3d& origin)
    : type_(type), dp_(spacing), origin_(origin) {
  if (!(spacing > 0.0) || !std::isfinite(spacing)) {
    throw InputError("--dp: the lattice spacing must be a positive finite length in m");
  }
  if (type_ == LatticeType::simple_cubic) {
    step_ = Eigen::Vector3d(dp_, dp_, dp_);
  } else {
    step_ = Eigen::Vector3d(dp_, dp_ * std::sqrt(3.0) / 2.0, dp_ * std::sqrt(2.0 / 3.0));
  }
}

double Lattice::volume_per_point() const {
  return type_ == LatticeType::simple_cubic ? dp_ * dp_ * dp_ : dp_ * dp_ * dp_ / std::sqrt(2.0);
}

IndexBox Lattice::indices_covering(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper) const {
  IndexBox box;
  for (int a = 0; a < 3; ++a) {
    if (!(upper[a] >= lower[a])) return IndexBox{};
    // The HCP row/layer shifts move a point by less than one step along x and y: widen by one.
    const double lo = std::floor((lower[a] - origin_[a]) / step_[a]) - 1.0;
    const double hi = std::ceil((upper[a] - origin_[a]) / step_[a]) + 1.0;
    box.lower[a] = std::max<std::int64_t>(0, static_cast<std::int64_t>(lo));
    box.upper[a] = static_cast<std::int64_t>(hi);
  }
  return box;
}

}  // namespace solidus::seeding
