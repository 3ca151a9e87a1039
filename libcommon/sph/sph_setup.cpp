// From the options to the solver's settings and initial particles: a scene, or the particles
// of a seed (or SPH) checkpoint.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.hpp"
#include "core/format.hpp"
#include "core/units.hpp"
#include "io/checkpoint.hpp"
#include "materials/material.hpp"
#include "sph/particle_io.hpp"
#include "sph/sph_stage.hpp"

namespace solidus::sph {

namespace fs = std::filesystem;

namespace {


std::vector<double> numbers(const std::string& text, const std::string& option) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw InputError(option + ": '" + text + "' is not a list of numbers");
    }
  }
  return v;
}

std::array<double, 3> vector_option(const std::string& text, int dim, const std::string& option) {
  const auto v = numbers(text, option);
  // In 2D a third number is accepted only as 0: anything else would be dropped silently.
  if ((v.size() != std::size_t(dim) && v.size() != 3) || (dim == 2 && v.size() == 3 && v[2] != 0.0))
    throw InputError(option + ": '" + text + "' needs " + std::to_string(dim) + " numbers" +
                     (dim == 2 ? " (a 2D run lies in the x-y plane)" : ""));
  return {v[0], v[1], v.size() == 3 && dim == 3 ? v[2] : 0.0};
}

Box box_option(const std::string& text, int dim, const std::string& option) {
  const auto v = numbers(text, option);
  if (v.size() != std::size_t(2 * dim))
    throw InputError(option + ": '" + text + "' needs " + std::to_string(2 * dim) + " numbers (x0 y0" +
                     (dim == 3 ? " z0 x1 y1 z1)" : " x1 y1)"));
  Box b;
  for (int a = 0; a < dim; ++a) {
    b.lo[a] = v[std::size_t(a)];
    b.hi[a] = v[std::size_t(dim + a)];
    if (!(b.hi[a] > b.lo[a]))
      throw InputError(option + ": '" + text + "' has its upper corner not above its lower corner");
  }
  return b;
}

ParticleArrays particles_from_seed(const fs::path& input, const std::string& species, double* h, int* dim) {
  io::CheckpointReader r(input, {io::Stage::seed, io::Stage::sph});
  r.require_complete();
  *dim = r.dimension();  // an SPH checkpoint's particles may be a 2D run's
  const auto set = r.read_particles(-1, species);
  if (set.size() == 0) throw InputError(input.string() + ": species '" + species + "' has no particles");
  ParticleArrays p = particles_from_set(set);
  *h = *std::max_element(set.smoothing_length.begin(), set.smoothing_length.end());
  if (!(*h > 0.0)) throw InputError(input.string() + ": particles have no positive smoothing_length");
  give_walls_the_fluid_lattice_volume(p);
  return p;
}

}  // namespace

namespace {

bool valid_species(const std::string& name) {
  return !name.empty() && name != "." && name != ".." &&
         std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'; });
}

// A seed input brings its own particles: the options that describe a scene would be ignored.
void refuse_scene_options_with_input(const SphOptions& o) {
  const SphOptions d;
  const std::pair<bool, const char*> given[] = {
      {o.dimension != d.dimension, "--dimension"},       {o.dp != d.dp, "--dp"},
      {o.h_factor != d.h_factor, "--h-factor"},          {!o.fluid_blocks.empty(), "--fluid-block"},
      {!o.boundary_tanks.empty(), "--boundary-tank"},    {!o.boundary_plates.empty(), "--boundary-plate"},
      {!o.plate_motions.empty(), "--plate-motion"},      {o.wall_layers != d.wall_layers, "--wall-layers"},
      {o.velocity != d.velocity, "--velocity"},          {o.drop_height != d.drop_height, "--drop-height"},
      {o.hydrostatic != d.hydrostatic, "--hydrostatic"}, {o.temperature_C != d.temperature_C, "--temperature-C"},
      {!o.block_temperatures_C.empty(), "--block-temperature-C"},
      {o.wall_temperature_C.has_value(), "--wall-temperature-C"}};
  for (const auto& [differs, name] : given)
    if (differs)
      throw InputError(std::string(name) + ": describes a scene, not used with --input (the particles, their spacing "
                       "and smoothing length come from " + o.input.string() + ")");
}

// The density of --material at temperature t.
double material_density(const fs::path& file, double t) {
  try {
    return materials::load_material(file).density(t);
  } catch (const InputError& e) {
    throw InputError(std::string("--material: ") + e.what());
  }
}

// A material file for heat, its H(T) by the model asked for; errors name the option.
ThermalMaterial thermal_material(const fs::path& file, materials::EnthalpyModel model, const char* option) {
  try {
    auto table = std::make_shared<const materials::Material>(materials::load_material(file));
    std::shared_ptr<const materials::EnthalpyRelation> enthalpy = table->enthalpy(model);
    return {std::move(table), std::move(enthalpy)};
  } catch (const InputError& e) {
    throw InputError(std::string(option) + ": " + e.what());
  }
}

// Heat on with --material: the materials, the walls' part, and each particle's enthalpy from its
// temperature (a seed input's too: H follows from T by this run's relation, so that T(H) = T).
// Solidification with heat and flow on: its settings, and a scene's fluid at the material's density
// of its temperature (mass and density scaled alike, so that each particle keeps its volume and
// its ratio to the reference density: the hydrostatic start holds).
void set_up_solidification(const SphOptions& o, SphSetup& s, bool from_scene) {
  PhaseChangeSettings& ph = s.settings.phase;
  ph.on = o.solidification && o.flow;
  if (!ph.on) return;
  if (o.viscosity != SphOptions{}.viscosity)
    throw InputError("--viscosity: with solidification the liquid's viscosity is --liquid-viscosity (or the material's mu)");
  ph.liquid_viscosity = o.liquid_viscosity;
  ph.solid_viscosity = o.solid_viscosity > 0.0 ? o.solid_viscosity : s.settings.terms.h * o.sound_speed / (8.0 * o.cfl);
  ph.rigid_solid_fraction = o.rigid_solid_fraction;
  ph.shrinkage = o.shrinkage;
  ph.cavitation_pressure = o.cavitation_pressure;
  TaitEos eos = s.settings.eos;
  double beyond_tension_limit = 0.0;  // Pa: the least -B a particle's p_cav lies beyond (0: none)
  ParticleArrays& p = s.particles;
  const materials::Material& mat = *s.settings.heat.fluid.table;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    if (ph.shrinkage && from_scene) {
      const double rho_ref = phase_reference_density(mat, p.temperature[i]), r = rho_ref / p.rho_ref[i];
      p.rho[i] *= r;
      p.rho_prev[i] *= r;
      p.mass[i] *= r;
      p.rho_ref[i] = rho_ref;
    }
    eos.rho_ref = ph.shrinkage ? phase_reference_density(mat, p.temperature[i]) : p.rho_ref[i];
    if (o.cavitation_pressure <= -eos.b()) beyond_tension_limit = std::min(beyond_tension_limit, -eos.b());
  }
  // Tait's pressure never falls below -B = -c0^2 rho_ref / 7: a cavitation pressure beyond it is
  // never reached, and no void opens. Asked for, that is an error; as the default (a scene with a
  // low sound speed, where only heat matters), a note.
  if (beyond_tension_limit < 0.0) {
    const std::string what = "--cavitation-pressure: " + format_g(o.cavitation_pressure) +
                             " Pa lies beyond the equation of state's tension limit -B = " +
                             format_g(beyond_tension_limit) + " Pa at --sound-speed " + format_g(o.sound_speed) + " m/s";
    if (o.cavitation_pressure != SphOptions{}.cavitation_pressure)
      throw InputError(what + ": raise the sound speed or the pressure");
    // A material that does not shrink on freezing opens no void whatever the pressure: no note.
    if (ph.shrinkage && mat.density(mat.solidus) > mat.density(mat.liquidus))
      std::fprintf(stderr, "solidus-sph: note: %s: no void opens (raise the sound speed for shrinkage porosity)\n", what.c_str());
  }
}

void set_up_heat(const SphOptions& o, SphSetup& s, bool from_scene) {
  HeatSettings& heat = s.settings.heat;
  heat.walls = wall_thermal_from_string(o.wall_thermal);
  heat.dt_factor = o.thermal_dt_factor;
  heat.wall_conduction_interval = o.wall_conduction_interval;
  if (o.material.empty()) {
    const SphOptions d;
    const std::pair<bool, const char*> heat_only[] = {{!o.wall_material.empty(), "--wall-material"},
                                                     {o.wall_thermal != d.wall_thermal, "--wall-thermal"},
                                                     {o.enthalpy_model != d.enthalpy_model, "--enthalpy-model"},
                                                     {o.thermal_dt_factor != d.thermal_dt_factor, "--thermal-dt-factor"},
                                                     {o.wall_conduction_interval != d.wall_conduction_interval, "--wall-conduction-interval"},
                                                     {o.conduction_correction != d.conduction_correction, "--conduction-correction"},
                                                     {o.liquid_viscosity != d.liquid_viscosity, "--liquid-viscosity"},
                                                     {o.solid_viscosity != d.solid_viscosity, "--solid-viscosity"},
                                                     {o.rigid_solid_fraction != d.rigid_solid_fraction, "--rigid-solid-fraction"},
                                                     {o.shrinkage != d.shrinkage, "--shrinkage"},
                                                     {o.cavitation_pressure != d.cavitation_pressure, "--cavitation-pressure"}};
    for (const auto& [given, name] : heat_only)
      if (given) throw InputError(std::string(name) + ": describes heat conduction or solidification, which need --material FILE");
    return;
  }
  const materials::EnthalpyModel model = materials::enthalpy_model_from_string(o.enthalpy_model);
  heat.fluid = thermal_material(o.material, model, "--material");
  heat.wall = o.wall_material.empty() ? heat.fluid : thermal_material(o.wall_material, model, "--wall-material");
  ParticleArrays& p = s.particles;
  if (o.conduction_correction) {
    // The lattice's spacing: the scene's, or a seed input's from its fluid's median volume m/rho.
    const double dp = from_scene ? o.dp : lattice_spacing(p, s.settings.terms.dim);
    heat.conduction_factor = 1.0 / lattice_conduction_moment(s.settings.terms.dim, s.settings.terms.kernel,
                                                             s.settings.terms.h, dp);
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    p.enthalpy[i] = (p.kind[i] == Kind::fluid ? heat.fluid : heat.wall).enthalpy->enthalpy(p.temperature[i]);
  // The guard's band: the initial temperatures (also on a resume, whose setup starts from the
  // scene or seed before the state replaces the particles: the band is the same).
  const auto [t_lo, t_hi] = std::minmax_element(p.temperature.begin(), p.temperature.end());
  if (t_lo != p.temperature.end()) {
    const double margin = 0.01 * (*t_hi - *t_lo) + 1.0;
    s.settings.guard.temperature_lo = *t_lo - margin;
    s.settings.guard.temperature_hi = *t_hi + margin;
  }
  set_up_solidification(o, s, from_scene);
}

}  // namespace

SphSetup setup_from(const SphOptions& o) {
  SphSetup s;
  SolverSettings& st = s.settings;
  const bool from_input = !o.input.empty();
  if (from_input) refuse_scene_options_with_input(o);
  if (!o.species.empty() && !valid_species(o.species))
    throw InputError("--species: '" + o.species + "' is not a name of letters, digits, '_', '-' or '.'");
  if (!from_input && !(o.h_factor > 0.5))
    throw InputError("--h-factor: " + format_g(o.h_factor) + " leaves every particle without neighbours (the support 2h "
                     "must reach the nearest particle at dp): expected more than 0.5");
  double h = o.h_factor * o.dp;
  int dim = o.dimension;
  if (from_input) {
    s.species = o.species.empty() ? "steel" : o.species;
    s.particles = particles_from_seed(o.input, s.species, &h, &dim);
  }
  st.terms.dim = dim;
  if (o.gravity.empty()) {
    st.gravity = {0, 0, 0};
    st.gravity[std::size_t(dim - 1)] = -units::standard_gravity;
  } else {
    st.gravity = vector_option(o.gravity, dim, "--gravity");
  }
  if (from_input) {
    double rho_ref = o.rho_ref;
    if (rho_ref <= 0.0) {
      double sum = 0.0;
      std::size_t count = 0;
      for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (s.particles.kind[i] == Kind::fluid) {
          sum += s.particles.rho[i];
          ++count;
        }
      if (count == 0) throw InputError(o.input.string() + ": no fluid particles to run");
      rho_ref = sum / double(count);
    }
    st.eos.rho_ref = rho_ref;
  } else {
    s.species = o.species.empty() ? "fluid" : o.species;
    // With a material, the scene's default is the material's density at the scene's temperature
    // (the walls keep it; solidification gives the fluid its own).
    st.eos.rho_ref = o.rho_ref > 0.0      ? o.rho_ref
                     : o.material.empty() ? 1000.0
                                          : material_density(o.material, units::celsius_to_kelvin(o.temperature_C));
  }
  st.eos.c0 = o.sound_speed;
  st.terms.h = h;
  st.terms.kernel = kernel_from_string(o.kernel);
  st.terms.artificial.alpha = float(o.alpha);
  st.terms.artificial.beta = float(o.beta);
  st.terms.artificial.wall_factor = float(o.wall_viscosity_factor);
  st.terms.laminar.nu = float(o.viscosity);
  st.terms.diffusion = density_diffusion_from_string(o.density_diffusion);
  DensityDiffusionTerm& dd = st.terms.diffusion_term;
  dd.coefficient = float(2.0 * o.delta * h * o.sound_speed);
  dd.set_hydrostatic(st.eos.rho_ref, st.eos.b(), st.eos.gamma, st.gravity.data(), 2.0 * h);
  st.integrator = integrator_from_string(o.integrator != "auto" ? o.integrator
                                         : o.solidification && o.flow && !o.material.empty() ? "symplectic" : "verlet");
  st.verlet_correction_every = o.verlet_correction_every;
  st.cfl = o.cfl;
  st.reorder_every = o.reorder_every;
  st.terms.cells_per_support = o.cells_per_support;
  st.terms.build = pair_loop_build_from_string(o.pair_loop);
  st.guard.max_density_deviation = o.max_density_deviation;
  st.guard.dt_floor = o.dt_floor;
  st.outflow = outflow_from_string(o.outflow);
  st.guard.dim = dim;

  if (!from_input) {
    SceneSpec spec;
    spec.dim = dim;
    spec.dp = o.dp;
    for (const auto& b : o.fluid_blocks) spec.fluid_blocks.push_back(box_option(b, dim, "--fluid-block"));
    for (const auto& b : o.boundary_tanks) spec.boundary_tanks.push_back(box_option(b, dim, "--boundary-tank"));
    for (const auto& b : o.boundary_plates) spec.boundary_plates.push_back(box_option(b, dim, "--boundary-plate"));
    for (const auto& m : o.plate_motions) {
      const auto v = numbers(m, "--plate-motion");
      if (v.size() != 8 || v[0] < 0 || v[0] != std::floor(v[0]) || v[7] < 0)
        throw InputError("--plate-motion: '" + m + "' needs \"index vx vy vz ax ay az f\" (index >= 0, f >= 0)");
      PlateMotion pm;
      pm.plate = int(v[0]);
      pm.motion.velocity = {v[1], v[2], dim == 3 ? v[3] : 0.0};
      pm.motion.amplitude = {v[4], v[5], dim == 3 ? v[6] : 0.0};
      pm.motion.frequency = v[7];
      spec.plate_motions.push_back(pm);
    }
    spec.wall_layers = o.wall_layers;
    spec.velocity = vector_option(o.velocity, dim, "--velocity");
    spec.drop_height = o.drop_height;
    spec.hydrostatic = o.hydrostatic;
    spec.temperature = units::celsius_to_kelvin(o.temperature_C);
    for (const double c : o.block_temperatures_C) spec.block_temperatures.push_back(units::celsius_to_kelvin(c));
    if (o.wall_temperature_C) spec.wall_temperature = units::celsius_to_kelvin(*o.wall_temperature_C);
    s.particles = build_scene(spec, h, st.eos, st.gravity, st.motions);
  }

  if (!o.domain.empty()) {
    st.guard.domain = box_option(o.domain, dim, "--domain");
  } else {
    const Box tight = bounding_box(s.particles, dim, 0.0);
    double extent = 0.0;
    for (int a = 0; a < dim; ++a) extent = std::max(extent, tight.hi[a] - tight.lo[a]);
    st.guard.domain = bounding_box(s.particles, dim, o.domain_margin * extent + 4.0 * h);
  }
  if (dim == 2) {
    st.guard.domain.lo[2] = st.guard.domain.hi[2] = 0.0;
  }
  // One material for every particle until the heat issue makes them depend on the phase.
  std::fill(s.particles.rho_ref.begin(), s.particles.rho_ref.end(), st.eos.rho_ref);
  std::fill(s.particles.nu.begin(), s.particles.nu.end(), o.viscosity);
  st.flow = o.flow;
  st.rest = {o.rest_speed, o.rest_steps, o.rest_density_change};
  set_up_heat(o, s, !from_input);
  return s;
}

}  // namespace solidus::sph
