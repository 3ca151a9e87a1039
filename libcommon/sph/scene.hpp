#pragma once
/// @brief Scenes built from a simple description (command line or case file): fluid blocks on a
/// lattice of spacing dp, open-topped boundary tanks and filled boundary plates of dynamic
/// particles, an initial velocity or a drop height, hydrostatic initial density.
///
/// Lattice: a block [lo, hi] holds the particles lo + (i + 1/2) dp, i = 0 .. round((hi-lo)/dp) - 1
/// per axis, so its volume is exactly represented. A tank's inner box [lo, hi] is the space the
/// fluid may fill; its walls are `wall_layers` lattice layers outside every face except the top
/// (the face opposite to gravity), on the same lattice as the fluid so wall and fluid fit.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sph/boundaries.hpp"
#include "sph/eos.hpp"
#include "sph/particles.hpp"

namespace solidus::sph {

struct PlateMotion {
  int plate = 0;  // index into SceneSpec::boundary_plates
  PrescribedMotion motion;
};

struct SceneSpec {
  int dim = 3;
  double dp = 0.01;  // m
  std::vector<Box> fluid_blocks, boundary_tanks, boundary_plates;
  int wall_layers = 0;  // 0: enough layers to cover the kernel support, ceil(2h/dp)
  std::array<double, 3> velocity{0, 0, 0};  // m/s, initial fluid velocity
  double drop_height = 0.0;                 // m, fluid blocks start this far above (against gravity)
  bool hydrostatic = true;                  // initial fluid (and tank wall) density from rho g depth
  std::vector<PlateMotion> plate_motions;
  // K: every particle's temperature, unless one of the two below gives another. Enthalpy is
  // left 0 (the stage computes it from the temperature when heat is on).
  double temperature = 293.15;
  std::vector<double> block_temperatures;  // K, one per fluid block (empty: `temperature`)
  std::optional<double> wall_temperature;  // K, of tank and plate particles
};

/// The up axis: opposite to the largest gravity component (y in 2D, z in 3D by default).
int up_axis(const std::array<double, 3>& gravity, int dim);

/// Builds the particles; ids are 0..N-1 in build order (fluid first). Returns the motions
/// table the particles' `motion` index refers to. InputError for gravity with its largest
/// component positive, for bodies that overlap (fluid blocks, plates and tank walls), and for
/// more particles than fit in memory.
ParticleArrays build_scene(const SceneSpec& spec, double h, const TaitEos& eos,
                           const std::array<double, 3>& gravity, std::vector<PrescribedMotion>& motions);

/// The particles' bounding box grown by `margin` on every side (2D: z left at 0).
Box bounding_box(const ParticleArrays& p, int dim, double margin);

/// The spacing of the lattice the fluid particles came from: their median volume m/rho to the
/// power 1/dim (a seed input's, whose spacing is not an option). Needs a fluid particle.
double lattice_spacing(const ParticleArrays& p, int dim);

}  // namespace solidus::sph
