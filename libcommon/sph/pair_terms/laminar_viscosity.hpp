#pragma once
// Morris, Fox & Zhu (1997) laminar viscosity with a kinematic viscosity nu per particle
// (PairView::nu; solidification makes it vary by 1e3-1e6 across the mushy zone), mu = rho nu:
//   dv_i/dt += sum_j m_j (mu_i + mu_j) / (rho_i rho_j) (r_ij . grad_i W_ij) / (r^2 + eta^2) v_ij,
// for fluid particles. Adds to FlowRates::ax, ay, az: listed after the pressure piece.
#include "sph/pair_terms/block.hpp"

namespace solidus::sph {
namespace {

struct LaminarViscosity {
  const PairView& v;
  FlowRates& out;

  struct Sums {
    VF ax{}, ay{}, az{};
  };
  struct Row {
    const float *m, *rho, *nu;
    float rho_i, mu_i;
  };
  bool gathers(std::size_t i) const { return v.fluid[i] != 0.0f; }
  bool allows_subset(std::size_t i) const { return !gathers(i); }
  Row row(std::size_t i, const PairView& src) const {
    return {src.mass.data(), src.rho.data(), src.nu.data(), v.rho[i], v.rho[i] * v.nu[i]};
  }
  [[gnu::always_inline]] void add(const PairBlock& g, std::size_t j, const Row& r, Sums& s) const {
    using simd::load;
    const VF rhoj = load<VF>(r.rho + j);
    const VF lf = MorrisViscosity::factor(load<VF>(r.m + j), r.rho_i, r.mu_i, rhoj, rhoj * load<VF>(r.nu + j), g.f_r2);
    s.ax += lf * g.dvx;
    s.ay += lf * g.dvy;
    s.az += lf * g.dvz;
  }
  void finish(std::size_t i, const Sums& s) const {
    out.ax[i] += lane_sum(s.ax);
    out.ay[i] += lane_sum(s.ay);
    out.az[i] += lane_sum(s.az);
  }
};

}  // namespace
}  // namespace solidus::sph
