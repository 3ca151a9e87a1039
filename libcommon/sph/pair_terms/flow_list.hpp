#pragma once
// The list of pieces of one flow evaluation (flow_rates.hpp), chosen from the run's options:
// continuity, momentum with artificial viscosity, the Morris viscosity when some particle has
// nu > 0, the density diffusion when asked for, and the time step's viscous speed and the
// neighbour count. Each option is one line; flow_unit.cpp and flow_heat_unit.cpp compile it.
#include "sph/pair_terms/compose.hpp"
#include "sph/pair_terms/continuity.hpp"
#include "sph/pair_terms/density_diffusion.hpp"
#include "sph/pair_terms/laminar_viscosity.hpp"
#include "sph/pair_terms/pressure.hpp"
#include "sph/pair_terms/step_limits.hpp"

namespace solidus::sph {
namespace {

template <bool ScaledWalls, bool Laminar, DensityDiffusion Diffusion>
auto flow_pieces(const FlowTermsConfig& c, const PairView& v, FlowRates& r) {
  return std::tuple_cat(std::tuple{Continuity{v, r}, PressureWithArtificialViscosity<ScaledWalls>{v, r, c.artificial, float(c.h)}},
                        listed_if<Laminar>(LaminarViscosity{v, r}),
                        listed_if<Diffusion != DensityDiffusion::none>(DensityDiffusionRate<Diffusion>{v, r, c.diffusion_term}),
                        std::tuple{ViscousSpeed{r.visc_max, float(c.h)}, NeighbourCount{r.neighbours}});
}

/// Calls `run.template operator()<Dim, Kernel>(pieces)` with the flow's list for these options.
/// `laminar`: some particle has nu > 0. The walls' viscosity factor is the same for every pair:
/// chosen once, so that at the usual factor 1 the loop carries neither its load nor its multiply.
template <class F>
void with_flow_pieces(const FlowTermsConfig& c, bool laminar, const PairView& v, FlowRates& r, F&& run) {
  with_dim_and_kernel(c.dim, c.kernel, [&]<int Dim, class Kernel>() {
    with_flag(c.artificial.wall_factor != 1.0f, [&]<bool ScaledWalls>() {
      with_flag(laminar, [&]<bool Laminar>() {
        with_diffusion(c.diffusion, [&]<DensityDiffusion D>() {
          run.template operator()<Dim, Kernel>(flow_pieces<ScaledWalls, Laminar, D>(c, v, r));
        });
      });
    });
  });
}

}  // namespace
}  // namespace solidus::sph
