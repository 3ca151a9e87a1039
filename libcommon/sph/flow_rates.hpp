#pragma once
/// @brief The rates of weakly compressible flow, and of heat conduction, for every particle, from
/// one pass of the pair loop over a cell-ordered float copy of the state. Each term is a piece of
/// pair_terms/ composed from a list (pair_terms/compose.hpp):
///  - continuity (seed Eq. 4):  drho_i/dt = sum_j m_j v_ij . grad_i W_ij  (all particles);
///  - momentum (seed Eq. 5, with the densities the seed's typesetting lost):
///      dv_i/dt = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij + g  (fluid only:
///      dynamic boundary particles, Crespo et al. 2007, solve continuity and the equation of
///      state but not momentum);
///  - optional Morris laminar viscosity with a per-particle nu and density diffusion
///    (viscosity.hpp, density_diffusion.hpp);
///  - per particle, the neighbour count and max_j |h v_ij . r_ij / (r^2 + eta^2)| for the
///    acoustic-viscous time-step criterion;
///  - heat conduction (seed Eq. 8, pair_terms/heat_conduction.hpp), alone or with the flow.
#include <cstdint>
#include <string>
#include <vector>

#include "sph/density_diffusion.hpp"
#include "sph/kernels.hpp"
#include "sph/neighbour_search.hpp"
#include "sph/viscosity.hpp"

namespace solidus::sph {

/// What the pair loop reads, in cell order, single precision. Positions are relative to the
/// domain's lower corner so that float keeps ~1e-7 of the domain size.
struct PairView {
  /// Entries past the last particle in every float array (at least the widest block, 16).
  static constexpr std::size_t padding = 16;
  std::vector<float> x, y, z, vx, vy, vz, rho, p_over_rho2, mass, sound_speed, fluid;
  std::vector<float> nu;  // kinematic viscosity, m^2/s (the Morris term is listed when some nu > 0)
  // Heat conduction: the temperature minus an offset the caller chooses (only differences
  // enter; with the evaluation's minimum, or a reference within ~100 K, float keeps ~1e-5 K
  // where T itself, ~1800 K, would keep 1.2e-4 K), K; the conductivity k, W/(m K) (0: the
  // particle does not conduct).
  std::vector<float> temperature, conductivity;
  // 0 for a boundary particle with neither fluid nor moving particles within its support: all
  // its pair terms are exactly zero (v_ij = 0 between fixed walls), so the loop skips it.
  std::vector<std::uint8_t> gathers;
  // 1 for a halo particle (another process's, domain_decomposition.hpp): its owner computes its
  // rates, so here it is only a neighbour and gathers nothing.
  std::vector<std::uint8_t> halo;
  void resize(std::size_t n);
  /// Fluid, or moving: a particle whose flow terms with a wall particle at rest need not vanish.
  /// Always inlined, as CellList::coords (the instruction-set builds call it).
  [[gnu::always_inline]] bool moves(std::size_t k) const { return fluid[k] != 0.0f || vx[k] != 0.0f || vy[k] != 0.0f || vz[k] != 0.0f; }
};

/// The particles that move — fluid, or any particle with a nonzero velocity — in cell order,
/// with a copy of their view: the rows that wall particles at rest gather from. Between two
/// particles at rest that are not fluid every flow term is exactly zero (v_ij = 0, and density
/// diffusion only takes fluid neighbours), so skipping those pairs changes no term; in the free
/// fall's substrate, spread over by the block, they were 32 % of all pairs.
struct Movers {
  std::vector<std::uint32_t> from;   // mover q is sorted particle from[q]
  std::vector<std::uint32_t> start;  // movers of cell c: [start[c], start[c+1])
  PairView view;
  void build(const CellList& cells, const PairView& all);
};

/// Rates in cell order (gravity not included).
struct FlowRates {
  std::vector<float> ax, ay, az, drho, visc_max;
  std::vector<std::int32_t> neighbours;
  void resize(std::size_t n);
};

/// Heat conduction's rates in cell order: dH/dt, W/kg (H the specific enthalpy), and the pairs
/// each particle gathered in a heat-only evaluation (with the flow: FlowRates::neighbours).
struct HeatRates {
  std::vector<float> dh_dt;
  std::vector<std::int32_t> neighbours;
  void resize(std::size_t n);
};

/// The builds of the pair loop: the same source compiled for SSE2 (4 float lanes, any x86-64),
/// AVX2 + FMA (8) and AVX-512 F/VL/DQ/BW (16). They differ in the last bits (lane count, fused
/// multiply-add); each is the same for any thread count.
enum class PairLoopBuild { baseline, avx2, avx512 };
std::string to_string(PairLoopBuild b);
/// Whether this processor (and this compilation) can run build `b`.
bool pair_loop_build_supported(PairLoopBuild b);
/// The widest supported build.
PairLoopBuild pair_loop_build();
/// "baseline" | "avx2" | "avx512" | "auto" (pair_loop_build()); InputError otherwise, or when
/// this processor cannot run the build named.
PairLoopBuild pair_loop_build_from_string(const std::string& s);

/// What every evaluation of the pair loop needs: the geometry, the grid and the build.
struct PairLoopConfig {
  int dim = 3;
  KernelType kernel = KernelType::wendland_c2;
  double h = 0.01;  // m
  /// Cells of the neighbour grid per kernel support 2h: 1 (cells of side 2h, the 3^dim around a
  /// particle: 3^(dim-1) rows of ~53 candidates in 3D, four 16-lane blocks each) or 2 (side h,
  /// 5^dim: fewer candidates but 25 rows of ~11, one block each). With the vector blocks the
  /// fewer, longer rows are faster (1.2-1.9x, docs/performance.md), hence the default 1.
  int cells_per_support = 1;
  /// Which build of the pair loop runs (default: the widest this processor has). Naming one
  /// that several machines share makes their results bitwise equal.
  PairLoopBuild build = pair_loop_build();
};

struct FlowTermsConfig : PairLoopConfig {
  ArtificialViscosity artificial;
  // The run's kinematic viscosity (nu = 0: off), which the solver copies to every particle's
  // PairView::nu; the pair loop itself reads the per-particle column.
  MorrisViscosity laminar;
  DensityDiffusion diffusion = DensityDiffusion::none;
  DensityDiffusionTerm diffusion_term;
};


/// One evaluation of every particle's rates with the build config.build. `view` and `rates` are
/// indexed like cells.order; `movers` is rebuilt from them (kept by the caller so that its
/// arrays are not allocated anew every step). InputError if this processor cannot run that build.
void compute_flow_rates(const FlowTermsConfig& config, const CellList& cells, const PairView& view,
                        FlowRates& rates, Movers& movers);

/// Heat conduction alone (no flow term): `heat` gets dH/dt of every particle with k > 0 and 0
/// for the others. Returns the pairs gathered.
std::int64_t compute_heat_rates(const PairLoopConfig& config, const CellList& cells, const PairView& view,
                                HeatRates& heat);

/// The flow and heat conduction in one pass of the pair loop. Each term keeps its own sums, so
/// the rates are bitwise those of compute_flow_rates() and compute_heat_rates(), but for a wall
/// particle at rest that conducts: it gathers whole rows instead of the movers only, which sums
/// its continuity in another lane order (and counts its pairs with other walls at rest). With
/// `at_rest_from_movers` it gathers from the movers only (the flow's rates are then bitwise
/// compute_flow_rates()'), and its heat leaves out every pair between two particles at rest:
/// the caller conducts those apart.
void compute_flow_and_heat_rates(const FlowTermsConfig& config, const CellList& cells, const PairView& view,
                                 FlowRates& rates, HeatRates& heat, Movers& movers, bool at_rest_from_movers = false);

}  // namespace solidus::sph
