#pragma once
// Synthetic particle sets for the porosity tests and benchmark: a simple cubic lattice of
// spacing dp filling a cylinder (axis z) or a box, with spherical voids cut out (every particle
// whose centre lies inside a void sphere is removed) and optional channels (cylinders along x)
// that connect a void to the outside.
#include <Eigen/Core>

#include <cmath>
#include <vector>

#include "particles/particle_set.hpp"

namespace solidus::pores::synthetic {

struct SphereVoid {
  Eigen::Vector3d centre;
  double radius;
};

// A cylinder along x through `start`, of radius `radius`, from x = start.x() to +infinity.
struct Channel {
  Eigen::Vector3d start;
  double radius;
};

struct LatticeSpec {
  double dp = 1e-3;          // m
  double h_over_dp = 1.3;    // smoothing length / spacing
  double density = 7000.0;   // kg/m^3
  // Cylinder: radius and length (axis z from 0 to length, centred on x = y = 0); when
  // box_size is non-zero a box [0, box_size] is filled instead.
  double radius = 0.0, length = 0.0;
  Eigen::Vector3d box_size{0, 0, 0};
  std::vector<SphereVoid> voids;
  std::vector<Channel> channels;
  // Temperature field T = t0 + gradient . x (K, K/m).
  double t0 = 1700.0;
  Eigen::Vector3d gradient{0, 0, 0};
};

inline bool in_void(const LatticeSpec& s, const Eigen::Vector3d& x) {
  for (const auto& v : s.voids)
    if ((x - v.centre).norm() < v.radius) return true;
  for (const auto& c : s.channels) {
    const double dy = x.y() - c.start.y(), dz = x.z() - c.start.z();
    if (x.x() >= c.start.x() && dy * dy + dz * dz < c.radius * c.radius) return true;
  }
  return false;
}

// Particles at cell centres (i + 1/2) dp, so the lattice fills its shape's volume with one dp^3
// cell per particle.
inline particles::ParticleSet make_lattice(const LatticeSpec& s) {
  particles::ParticleSet p;
  const double dp = s.dp;
  const bool box = s.box_size.squaredNorm() > 0.0;
  const Eigen::Vector3d lo = box ? Eigen::Vector3d(0, 0, 0) : Eigen::Vector3d(-s.radius, -s.radius, 0);
  const Eigen::Vector3d hi = box ? s.box_size : Eigen::Vector3d(s.radius, s.radius, s.length);
  const auto n = [&](int d) { return static_cast<long>(std::floor((hi[d] - lo[d]) / dp + 1e-9)); };
  const double mass = s.density * dp * dp * dp;
  for (long k = 0; k < n(2); ++k)
    for (long j = 0; j < n(1); ++j)
      for (long i = 0; i < n(0); ++i) {
        const Eigen::Vector3d x = lo + dp * Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5);
        if (!box && x.x() * x.x() + x.y() * x.y() > s.radius * s.radius) continue;
        if (in_void(s, x)) continue;
        p.push_back(x.x(), x.y(), x.z(), mass, s.density, s.h_over_dp * dp);
        p.temperature.back() = s.t0 + s.gradient.dot(x);
      }
  for (std::size_t j = 0; j < p.size(); ++j) p.id[j] = j;
  return p;
}

}  // namespace solidus::pores::synthetic
