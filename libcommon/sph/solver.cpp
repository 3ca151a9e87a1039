#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"

namespace solidus::sph {

WallThermal wall_thermal_from_string(const std::string& s) {
  if (s == "conducting") return WallThermal::conducting;
  if (s == "insulated") return WallThermal::insulated;
  if (s == "fixed") return WallThermal::fixed;
  throw InputError("--wall-thermal: '" + s + "' is not one of conducting, insulated, fixed");
}

Outflow outflow_from_string(const std::string& s) {
  if (s == "stop") return Outflow::stop;
  if (s == "remove") return Outflow::remove;
  throw InputError("--outflow: '" + s + "' is not one of stop, remove");
}

namespace {

// A minimum over particles and the first particle attaining it: merged over threads, the
// result is the same for any thread count.
struct Min {
  double value = std::numeric_limits<double>::infinity();
  std::size_t at = 0;
  void take(double v, std::size_t i) {
    if (v < value || (v == value && i < at)) value = v, at = i;
  }
};

}  // namespace

FlowSolver::FlowSolver(SolverSettings settings, ParticleArrays particles, SolverHistory history)
    : s_(std::move(settings)), p_(std::move(particles)), h_(history) {
  s_.guard.dim = s_.terms.dim;
  if (s_.terms.cells_per_support < 1 || s_.terms.cells_per_support > 4)
    throw InputError("--cells-per-support: expected 1..4, got " + std::to_string(s_.terms.cells_per_support));
  grid_ = CellGrid(s_.guard.domain, 2.0 * s_.terms.h / s_.terms.cells_per_support, s_.terms.dim);
  if (p_.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
    throw InputError("particles: more than 2^32 - 1 particles");
  total_ = p_.size();
  for (const std::uint64_t id : p_.id) id_end_ = std::max(id_end_, std::int64_t(id) + 1);
  if (!s_.comm.alone()) {
    // Every process was given every particle: each keeps its box's.
    boxes_.emplace(s_.comm, grid_, s_.terms.cells_per_support);
    boxes_->distribute(p_);
  }
  owned_ = p_.size();
  const std::size_t n = p_.size();
  for (auto* a : {&ax_, &ay_, &az_, &drho_, &visc_max_}) a->assign(n, 0.0);
  if (s_.integrator == Integrator::symplectic)
    for (auto* a : {&x0_, &y0_, &z0_, &vx0_, &vy0_, &vz0_, &rho0_}) a->assign(n, 0.0);
  view_.resize(n);
  rates_.resize(n);
  if (!s_.flow && !s_.heat.on()) throw InputError("--flow: off, and no --material for heat: nothing to solve");
  using Over = IntegratedField::Over;
  if (s_.flow)
    fields_ = {{&ParticleArrays::rho, &ParticleArrays::rho_prev, &FlowSolver::drho_, &FlowSolver::rho0_, Over::all, true},
               {&ParticleArrays::vx, &ParticleArrays::vx_prev, &FlowSolver::ax_, &FlowSolver::vx0_, Over::moving, false},
               {&ParticleArrays::vy, &ParticleArrays::vy_prev, &FlowSolver::ay_, &FlowSolver::vy0_, Over::moving, false},
               {&ParticleArrays::vz, &ParticleArrays::vz_prev, &FlowSolver::az_, &FlowSolver::vz0_, Over::moving, false}};
  if (s_.heat.on()) {
    dh_.assign(n, 0.0);
    if (s_.integrator == Integrator::symplectic) h0_.assign(n, 0.0);
    // Walls that are insulated or fixed keep their enthalpy: only the fluid's is stepped.
    fields_.push_back({&ParticleArrays::enthalpy, nullptr, &FlowSolver::dh_, &FlowSolver::h0_,
                       s_.heat.walls != WallThermal::conducting ? Over::fluid : Over::all, false});
    if (!s_.flow && !(s_.comm.min(thermal_limit(nullptr)) < std::numeric_limits<double>::infinity()))
      throw InputError("--flow: off, and no particle conducts (every conductivity is 0): nothing to solve");
  }
  if (s_.phase.on) {
    if (!s_.flow || !s_.heat.on()) throw InputError("solidification: needs the flow and heat (--material) on");
    if (!(s_.phase.solid_viscosity > 0.0)) throw InputError("--solid-viscosity: expected a positive viscosity");
    if (!(s_.phase.rigid_solid_fraction > 0.0 && s_.phase.rigid_solid_fraction <= 1.0))
      throw InputError("--rigid-solid-fraction: expected a fraction in (0, 1]");
    // The liquid's viscosity is looked up in the step loop: a material without one is refused here.
    (void)liquid_viscosity(*s_.heat.fluid.table, s_.phase, s_.heat.fluid.table->liquidus, s_.eos.rho_ref);
    update_phase();
  }
  if (s_.rest.on()) {
    if (!s_.flow || !s_.heat.on()) throw InputError("--rest-speed: heat-only stepping at rest needs the flow and heat on");
    if (!s_.motions.empty()) throw InputError("--rest-speed: walls with a prescribed motion never let the flow rest");
    if (s_.rest.steps < 1) throw InputError("--rest-steps: expected at least 1");
    if (!(s_.rest.density_change > 0.0)) throw InputError("--rest-density-change: expected a positive fraction");
  }
}

void FlowSolver::update_regime() {
  const std::size_t n = p_.size();
  if (h_.heat_only) {
    // Shrinkage or expansion since the rest would drive a flow: back to full physics.
    bool wake = false;
    for (std::size_t i = 0; i < n && !wake; ++i)
      wake = p_.kind[i] == Kind::fluid && std::abs(p_.rho_ref[i] - p_.rest_rho_ref[i]) > s_.rest.density_change * p_.rest_rho_ref[i];
    if (s_.comm.any(wake)) {
      h_.heat_only = false;
      h_.calm_steps = 0;
    }
    return;
  }
  double v2_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (moves(i)) v2_max = std::max(v2_max, p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]);
  v2_max = s_.comm.max(v2_max);
  h_.calm_steps = v2_max < s_.rest.speed * s_.rest.speed ? h_.calm_steps + 1 : 0;
  if (h_.calm_steps < s_.rest.steps) return;
  // At rest: what little speed is left is dropped (at most the rest speed), so that positions
  // held still and velocities agree.
  h_.heat_only = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.kind[i] == Kind::fluid) p_.vx[i] = p_.vy[i] = p_.vz[i] = p_.vx_prev[i] = p_.vy_prev[i] = p_.vz_prev[i] = 0.0;
    p_.rest_rho_ref[i] = p_.rho_ref[i];
  }
}

void FlowSolver::remove_outflow() {
  const std::size_t n = owned_;
  // A position that is not a number is the guard's (a blow-up), not an outflow.
  auto leaves = [&](std::size_t i) {
    return p_.kind[i] == Kind::fluid && std::isfinite(p_.x[i] + p_.y[i] + p_.z[i]) &&
           !s_.guard.domain.contains(p_.x[i], p_.y[i], p_.z[i], s_.terms.dim);
  };
  std::int64_t leaving = 0;
#pragma omp parallel for schedule(static) reduction(+ : leaving)
  for (std::size_t i = 0; i < n; ++i) leaving += leaves(i) ? 1 : 0;
  const std::int64_t everywhere = s_.comm.sum(leaving);
  if (everywhere == 0) return;
  // What they carry, summed reproducibly (the same on any number of processes).
  parallel::ReproducibleSums carried(2);
  const bool heat = s_.heat.on();
  auto terms = [&](auto&& take) {
    for (std::size_t i = 0; i < n; ++i)
      if (leaves(i)) {
        take(0, p_.mass[i]);
        if (heat) take(1, p_.mass[i] * p_.enthalpy[i]);
      }
  };
  terms([&](std::size_t k, double t) { carried.bound(k, t); });
  carried.agree_bounds(s_.comm);
  terms([&](std::size_t k, double t) { carried.add(k, t); });
  const std::vector<double>& q = carried.finish(s_.comm);
  h_.outflow_particles += everywhere;
  h_.outflow_mass += q[0];
  h_.outflow_enthalpy += q[1];
  std::vector<std::uint32_t> stay;
  stay.reserve(n - std::size_t(leaving));
  for (std::size_t i = 0; i < n; ++i)
    if (!leaves(i)) stay.push_back(std::uint32_t(i));
  if (boxes_) {
    for (std::size_t k = 0; k < stay.size(); ++k) work_[k] = work_[stay[k]];
    work_.resize(stay.size());
  }
  p_.permute(stay);
  owned_ = p_.size();
  total_ -= std::size_t(everywhere);
}

void FlowSolver::update_phase() {
  const PhaseChangeSettings& ph = s_.phase;
  const materials::Material& mat = *s_.heat.fluid.table;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.kind[i] != Kind::fluid) continue;
    const double t = p_.temperature[i], fs = solid_fraction(mat, t);
    p_.solid_fraction[i] = fs;
    if (ph.shrinkage) p_.rho_ref[i] = phase_reference_density(mat, t);
    p_.nu[i] = mushy_viscosity(liquid_viscosity(mat, ph, t, p_.rho_ref[i]), ph.solid_viscosity, fs);
    const bool rigid = fs >= ph.rigid_solid_fraction;
    // A particle that sets comes to rest: it holds no momentum the integrator could carry on.
    if (rigid && !p_.rigid[i]) p_.vx[i] = p_.vy[i] = p_.vz[i] = p_.vx_prev[i] = p_.vy_prev[i] = p_.vz_prev[i] = 0.0;
    p_.rigid[i] = rigid ? 1 : 0;
    TaitEos eos = s_.eos;
    eos.rho_ref = p_.rho_ref[i];
    p_.void_fraction[i] = void_fraction(p_.rho[i], p_.rho_ref[i], cavitation_density(eos, ph.cavitation_pressure));
  }
}

void FlowSolver::count_wall_heat(double dt, bool with_sources) {
  const bool each = !wall_heat_by_id_.empty(), sources = with_sources && !source_by_id_.empty();
  // Sum 0: the heat rate of the walls; 1: the coupled solver's sources (this process's particles).
  parallel::ReproducibleSums& sums = wall_sums_;
  sums.reset();
  auto terms = [&](auto&& take) {
    for (std::size_t i = 0; i < owned_; ++i) {
      if (p_.kind[i] != Kind::fluid) take(0, p_.mass[i] * dh_[i]);
      else if (sources) take(1, source_by_id_[p_.id[i]]);
    }
  };
  terms([&](std::size_t k, double t) { sums.bound(k, t); });
  sums.agree_bounds(s_.comm);
  terms([&](std::size_t k, double t) { sums.add(k, t); });
  const std::vector<double>& q = sums.finish(s_.comm);
  if (each)
    for (std::size_t i = 0; i < owned_; ++i)
      if (p_.kind[i] != Kind::fluid) wall_heat_by_id_[p_.id[i]] += dt * p_.mass[i] * dh_[i];
  h_.wall_heat += dt * q[0];
  if (sources) h_.source_heat += dt * q[1];
}

namespace {
std::uint64_t largest_id(const ParticleArrays& p) {
  std::uint64_t top = 0;
  for (const auto id : p.id) top = std::max(top, id);
  return top;
}
}  // namespace

void FlowSolver::set_wall_temperatures(const std::vector<double>& by_id) {
  if (!s_.heat.on()) throw std::logic_error("FlowSolver::set_wall_temperatures: heat is off");
  if (boxes_) throw std::logic_error("FlowSolver::set_wall_temperatures: a coupled solver runs on one process");
  for (std::size_t i = 0, n = p_.size(); i < n; ++i) {
    if (p_.kind[i] == Kind::fluid || p_.id[i] >= by_id.size() || std::isnan(by_id[p_.id[i]])) continue;
    p_.temperature[i] = by_id[p_.id[i]];
    p_.enthalpy[i] = material_of(i).enthalpy->enthalpy(p_.temperature[i]);
  }
}

void FlowSolver::set_heat_source(std::vector<double> by_id) {
  if (!s_.heat.on()) throw std::logic_error("FlowSolver::set_heat_source: heat is off");
  if (boxes_) throw std::logic_error("FlowSolver::set_heat_source: a coupled solver runs on one process");
  if (by_id.size() <= largest_id(p_)) by_id.resize(largest_id(p_) + 1, 0.0);
  source_by_id_ = std::move(by_id);
}

std::vector<double> FlowSolver::take_wall_heat_by_id() {
  std::vector<double> out(largest_id(p_) + 1, 0.0);
  if (wall_heat_by_id_.empty()) wall_heat_by_id_ = out;  // counted from now on
  else out.swap(wall_heat_by_id_);
  return out;
}

const ThermalMaterial& FlowSolver::material_of(std::size_t i) const {
  return p_.kind[i] == Kind::fluid ? s_.heat.fluid : s_.heat.wall;
}

bool FlowSolver::conducts(std::size_t i) const {
  return p_.kind[i] == Kind::fluid || s_.heat.walls != WallThermal::insulated;
}

void FlowSolver::fill_heat_view() {
  const std::size_t n = p_.size();
  // Only differences enter Eq. 8: relative to the minimum, float keeps ~1e-5 K of a 100 K span.
  double t_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < owned_; ++i) t_min = std::min(t_min, p_.temperature[i]);
  t_min = s_.comm.min(t_min);  // of every process's particles, as on one
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t m = cells_.order[k];
    const double t = p_.temperature[m];
    view_.temperature[k] = float(t - t_min);
    view_.conductivity[k] = conducts(m) ? float(s_.heat.conduction_factor * material_of(m).table->conductivity(t)) : 0.0f;
  }
}

double FlowSolver::thermal_limit(std::size_t* at, double* at_rest) const {
  const double ch2 = s_.heat.dt_factor * s_.terms.h * s_.terms.h;
  const std::size_t n = owned_;
  Min limit, rest;
#pragma omp parallel
  {
    Min mine, mine_at_rest;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (!conducts(i)) continue;
      const ThermalMaterial& mat = material_of(i);
      const double t = p_.temperature[i], k = s_.heat.conduction_factor * mat.table->conductivity(t);
      if (!(k > 0.0)) continue;
      const double dt = ch2 * p_.rho[i] * mat.enthalpy->heat_capacity(t) / k;
      mine.take(dt, i);
      if (!moves(i)) mine_at_rest.take(dt, i);
    }
#pragma omp critical
    {
      limit.take(mine.value, mine.at);
      rest.take(mine_at_rest.value, mine_at_rest.at);
    }
  }
  if (at) *at = limit.at;
  if (at_rest) *at_rest = rest.value;
  return limit.value;
}

void FlowSolver::update_temperatures() {
  const bool walls_too = s_.heat.walls == WallThermal::conducting;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (walls_too || p_.kind[i] == Kind::fluid) p_.temperature[i] = material_of(i).enthalpy->temperature(p_.enthalpy[i]);
}

std::optional<BlowUp> FlowSolver::check() const {
  return agree(check_state(p_, s_.guard, h_.step, h_.time));
}

std::optional<BlowUp> FlowSolver::agree(std::optional<BlowUp> local) const {
  if (!boxes_) return local;
  const std::vector<std::int64_t> found = s_.comm.all_gather({local ? 1 : 0});
  const auto first = std::find(found.begin(), found.end(), 1);
  if (first == found.end()) return std::nullopt;
  std::vector<char> bytes;
  if (local) {
    bytes.assign(local->criterion.begin(), local->criterion.end());
    bytes.push_back('\n');
    bytes.insert(bytes.end(), local->message.begin(), local->message.end());
  }
  bytes = s_.comm.broadcast(std::move(bytes), int(first - found.begin()));
  const auto cut = std::find(bytes.begin(), bytes.end(), '\n');
  return BlowUp{std::string(bytes.begin(), cut), std::string(cut == bytes.end() ? cut : cut + 1, bytes.end())};
}

FlowSolver::IdBlock FlowSolver::particles_in_id_blocks() const {
  IdBlock b;
  b.total = std::int64_t(total_);
  if (boxes_) {
    b.particles = boxes_->in_id_blocks(p_, id_end_, b.total);
    const std::vector<std::int64_t> sizes = s_.comm.all_gather({std::int64_t(b.particles.size())});
    for (int q = 0; q < s_.comm.rank(); ++q) b.first_row += sizes[std::size_t(q)];
    return b;
  }
  b.particles = p_;
  b.particles.permute(id_order(b.particles));
  return b;
}

void FlowSolver::size_scratch() {
  const std::size_t n = p_.size();
  for (auto* a : {&ax_, &ay_, &az_, &drho_, &visc_max_}) a->resize(n, 0.0);
  if (s_.integrator == Integrator::symplectic)
    for (auto* a : {&x0_, &y0_, &z0_, &vx0_, &vy0_, &vz0_, &rho0_}) a->resize(n, 0.0);
  if (s_.heat.on()) {
    dh_.resize(n, 0.0);
    if (s_.integrator == Integrator::symplectic) h0_.resize(n, 0.0);
  }
  view_.resize(n);
  rates_.resize(n);
  work_.resize(owned_, 0);
}

void FlowSolver::attach_halo() {
  if (!boxes_) return;
  p_.resize(owned_);  // the previous evaluation's halo
  boxes_->attach_halo(p_);
  size_scratch();
}

void FlowSolver::drop_halo() {
  if (boxes_) p_.resize(owned_);
}

void FlowSolver::mark_gathering_particles() {
  const std::size_t n = p_.size(), nc = cells_.cell_count();
  // Cells holding a fluid or moving particle, then grown by `reach` cells along each axis in
  // turn (a box dilation, separable): a cell is marked when such a particle may be within 2h.
  cell_active_.assign(nc, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t m = cells_.order[k];
    if (moves(m) || p_.motion[m] >= 0) cell_active_[cells_.cell[k]] = 1;
  }
  const int reach = s_.terms.cells_per_support;
  const int len[3] = {cells_.nx(), cells_.ny(), s_.terms.dim == 3 ? cells_.nz() : 1};
  const std::size_t stride[3] = {1, std::size_t(len[0]), std::size_t(len[0]) * std::size_t(len[1])};
  cell_near_.resize(nc);
  for (int a = 0; a < (s_.terms.dim == 3 ? 3 : 2); ++a) {
    const std::uint8_t* in = cell_active_.data();
    std::uint8_t* out = cell_near_.data();
    const std::size_t st = stride[a];
    const std::ptrdiff_t la = len[a];
#pragma omp parallel for schedule(static)
    for (std::size_t c = 0; c < nc; ++c) {
      const std::ptrdiff_t pos = std::ptrdiff_t(c / st % std::size_t(la));
      const std::ptrdiff_t lo = std::max<std::ptrdiff_t>(0, pos - reach), hi = std::min<std::ptrdiff_t>(la - 1, pos + reach);
      std::uint8_t any = 0;
      for (std::ptrdiff_t q = lo; q <= hi; ++q) any |= in[std::ptrdiff_t(c) + (q - pos) * std::ptrdiff_t(st)];
      out[c] = any;
    }
    cell_active_.swap(cell_near_);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t m = cells_.order[k];
    view_.gathers[k] = (moves(m) || p_.motion[m] >= 0) ? 1 : cell_active_[cells_.cell[k]];
  }
}

void FlowSolver::fill_view() {
  const std::size_t n = p_.size();
  const double lx = s_.guard.domain.lo[0], ly = s_.guard.domain.lo[1],
               lz = s_.terms.dim == 3 ? s_.guard.domain.lo[2] : 0.0;
  const bool cavitates = s_.phase.on;
  const double p_cav = s_.phase.cavitation_pressure;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t m = cells_.order[k];
    TaitEos eos = s_.eos;  // of this particle's reference density
    eos.rho_ref = p_.rho_ref[m];
    const double b = eos.b(), inv_rho_ref = 1.0 / eos.rho_ref;
    view_.x[k] = float(p_.x[m] - lx);
    view_.y[k] = float(p_.y[m] - ly);
    view_.z[k] = float(p_.z[m] - lz);
    view_.vx[k] = float(p_.vx[m]);
    view_.vy[k] = float(p_.vy[m]);
    view_.vz[k] = float(p_.vz[m]);
    const double rho = p_.rho[m];
    // Tait with gamma = 7 by repeated squaring; the sound speed c0 (rho/rho_ref)^3.
    const double r = rho * inv_rho_ref, r2 = r * r, r3 = r2 * r;
    double pressure = eos.gamma == 7.0 ? b * (r3 * r3 * r - 1.0) : eos.pressure(rho);
    // Solidification: a melt that cannot be fed stops being pulled at the cavitation pressure.
    if (cavitates) pressure = std::max(pressure, p_cav);
    view_.rho[k] = float(rho);
    view_.p_over_rho2[k] = float(pressure / (rho * rho));
    view_.sound_speed[k] = float(eos.gamma == 7.0 ? eos.c0 * r3 : eos.sound_speed(rho));
    view_.mass[k] = float(p_.mass[m]);
    // A rigid solid acts on the flow as a wall of its own material (a dynamic boundary particle).
    view_.fluid[k] = moves(m) ? 1.0f : 0.0f;
    view_.nu[k] = float(p_.nu[m]);
    view_.halo[k] = m >= owned_ ? 1 : 0;
  }
}

bool FlowSolver::conducts_at_rest_apart() const {
  return s_.heat.on() && s_.heat.wall_conduction_interval > 0.0 && flowing();
}

std::int64_t FlowSolver::evaluate_rates() {
  attach_halo();
  const std::size_t n = p_.size();
  cells_.build(p_, grid_);
  fill_view();
  const bool heat = s_.heat.on();
  if (heat) fill_heat_view();
  if (!flowing()) {
    compute_heat_rates(s_.terms, cells_, view_, heat_rates_);
    std::int64_t pairs = 0;  // this process's particles' (the halo's rates are their owners')
#pragma omp parallel for schedule(static) reduction(+ : pairs)
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t m = cells_.order[k];
      dh_[m] = double(heat_rates_.dh_dt[k]);
      if (m < owned_) pairs += heat_rates_.neighbours[k];
    }
    add_heat_sources();
    return pairs;
  }
  mark_gathering_particles();
  if (heat)
    compute_flow_and_heat_rates(s_.terms, cells_, view_, rates_, heat_rates_, movers_, conducts_at_rest_apart());
  else
    compute_flow_rates(s_.terms, cells_, view_, rates_, movers_);
  const double gx = s_.gravity[0], gy = s_.gravity[1], gz = s_.terms.dim == 3 ? s_.gravity[2] : 0.0;
  std::int64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t m = cells_.order[k];
    const bool fluid = moves(m);
    ax_[m] = fluid ? double(rates_.ax[k]) + gx : 0.0;
    ay_[m] = fluid ? double(rates_.ay[k]) + gy : 0.0;
    az_[m] = fluid ? double(rates_.az[k]) + gz : 0.0;
    drho_[m] = double(rates_.drho[k]);
    visc_max_[m] = double(rates_.visc_max[k]);
    if (heat) dh_[m] = double(heat_rates_.dh_dt[k]);
    // The halo's rates are of partial neighbourhoods: their owners compute them.
    if (m < owned_) {
      pairs += rates_.neighbours[k];
      if (boxes_) work_[m] = rates_.neighbours[k];
    }
  }
  if (heat) add_heat_sources();
  return pairs;
}

DtCriteria FlowSolver::criteria(std::size_t* binding_particle) const {
  DtCriteria c;
  std::size_t thermal_at = 0;
  double rest = std::numeric_limits<double>::infinity();
  if (s_.heat.on()) c.thermal = thermal_limit(&thermal_at, &rest);
  if (conducts_at_rest_apart()) rest_limit_ = s_.comm.min(rest);
  if (!flowing()) {
    const double here = c.thermal;
    c.thermal = s_.comm.min(c.thermal);
    binding_here_ = here == c.thermal;
    if (binding_particle) *binding_particle = thermal_at;
    return c;
  }
  // Minima over particles in parallel; the first particle attaining a minimum is reported, so
  // the result is the same for any thread count.
  const double h = s_.terms.h;
  const std::size_t n = owned_;
  Min force, acoustic;
  double nu_max = 0.0;
#pragma omp parallel
  {
    Min f, a;
    double nu = 0.0;
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < n; ++i) {
      if (moves(i)) {
        const double acc = std::sqrt(ax_[i] * ax_[i] + ay_[i] * ay_[i] + az_[i] * az_[i]);
        if (acc > 0.0) f.take(std::sqrt(h / acc), i);
      }
      TaitEos eos = s_.eos;
      eos.rho_ref = p_.rho_ref[i];
      const double r = p_.rho[i] / eos.rho_ref;
      const double ci = eos.gamma == 7.0 ? eos.c0 * r * r * r : eos.sound_speed(p_.rho[i]);
      a.take(h / (ci + visc_max_[i]), i);
      nu = std::max(nu, p_.nu[i]);
    }
#pragma omp critical
    {
      force.take(f.value, f.at);
      acoustic.take(a.value, a.at);
      nu_max = std::max(nu_max, nu);
    }
  }
  // Over every process: each limit is a minimum, the same whatever the split.
  const double thermal_here = c.thermal;
  c.thermal = s_.comm.min(c.thermal);
  c.force = s_.comm.min(force.value);
  c.acoustic_viscous = s_.comm.min(acoustic.value);
  nu_max = s_.comm.max(nu_max);
  // The most viscous particle sets the explicit viscous limit.
  if (nu_max > 0.0) c.viscous = 0.125 * h * h / nu_max;
  const bool thermal_binds = choose_dt(c, s_.cfl).binding == DtCriterion::thermal;
  binding_here_ = thermal_binds ? thermal_here == c.thermal
                  : c.force <= c.acoustic_viscous ? force.value == c.force
                                                  : acoustic.value == c.acoustic_viscous;
  if (binding_particle) {
    *binding_particle = c.force <= c.acoustic_viscous ? force.at : acoustic.at;
    if (thermal_binds) *binding_particle = thermal_at;
  }
  return c;
}

void FlowSolver::add_heat_sources() {
  if (source_by_id_.empty()) return;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (p_.kind[i] == Kind::fluid) dh_[i] += source_by_id_[p_.id[i]] / p_.mass[i];
}

std::int64_t FlowSolver::conduct_at_rest() {
  const double dt = h_.wall_conduction_lag;
  h_.wall_conduction_lag = 0.0;
  attach_halo();
  const std::size_t n = p_.size();
  cells_.build(p_, grid_);
  fill_view();
  fill_heat_view();
  // The movers take no part: every pair with one was stepped with the flow (a zero conductivity
  // makes the pair's term zero, and the particle gather nothing).
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k)
    if (view_.moves(k)) view_.conductivity[k] = 0.0f;
  const std::int64_t pairs = compute_heat_rates(s_.terms, cells_, view_, heat_rates_);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t m = cells_.order[k];
    dh_[m] = double(heat_rates_.dh_dt[k]);
  }
  drop_halo();
  // Forward Euler over the lag (stable: the lag is at most the thermal limit of these particles).
  const bool walls_step = s_.heat.walls == WallThermal::conducting;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < owned_; ++i)
    if (p_.kind[i] == Kind::fluid || walls_step) p_.enthalpy[i] += dt * dh_[i];
  count_wall_heat(dt, false);
  update_temperatures();
  if (s_.phase.on) update_phase();
  return boxes_ ? s_.comm.sum(pairs) : pairs;
}

std::optional<BlowUp> FlowSolver::advance(StepReport& report, double until, bool land) {
  if (s_.reorder_every > 0 && h_.step % s_.reorder_every == 0) {
    if (boxes_) {  // the boxes follow the work, and the particles their boxes
      boxes_->rebalance(p_, work_);
      owned_ = p_.size();
      work_.assign(owned_, 0);
    }
    p_.permute(space_filling_order(p_, grid_));
  }
  report = StepReport{};
  report.pairs = evaluate_rates();
  report.force_evaluations = 1;
  std::size_t binding_particle = 0;
  DtChoice choice = choose_dt(criteria(&binding_particle), s_.cfl);
  const bool lands = (h_.heat_only || land) && until > h_.time && until - h_.time <= choice.dt;
  if (lands) choice.dt = until - h_.time;
  report.dt = choice.dt;
  report.binding = choice.binding;
  if (!(choice.dt >= s_.guard.dt_floor && std::isfinite(choice.dt))) {
    // The time step is every process's: the one holding the binding particle names it.
    std::optional<BlowUp> bad;
    if (!boxes_ || binding_here_)
      bad = check_dt(choice.dt, s_.guard, p_, binding_particle, h_.step, h_.time, to_string(choice.binding));
    bad = agree(bad);
    drop_halo();
    if (!bad)  // no process could name the particle (criteria that are not numbers)
      bad = BlowUp{"time step collapse", "blow-up: time step collapse: dt = " + std::to_string(choice.dt) + " s (" +
                                             to_string(choice.binding) + " criterion) at step " + std::to_string(h_.step)};
    return bad;
  }
  const bool apart = conducts_at_rest_apart();
  if (s_.integrator == Integrator::verlet)
    verlet_step(choice.dt);
  else
    symplectic_step(choice.dt, report);
  ++h_.step;
  if (lands) h_.time = until;  // exactly, not to the rounding of time + (until - time)
  report.heat_only = h_.heat_only;
  drop_halo();
  if (boxes_) report.pairs = s_.comm.sum(report.pairs);
  if (s_.outflow == Outflow::remove && flowing()) remove_outflow();
  if (s_.rest.on()) update_regime();
  if (apart) h_.wall_conduction_lag += choice.dt;
  if (h_.wall_conduction_lag > 0.0) {
    // Stepped apart once the next step would take the lag past the interval or the particles'
    // own limit; at once at a snapshot or the end, before heat-only stepping (which takes every
    // pair), or with the interval set to 0 on a resume.
    const double cap = conducts_at_rest_apart() ? std::min(s_.heat.wall_conduction_interval, rest_limit_) : 0.0;
    if (h_.wall_conduction_lag + choice.dt > cap || h_.time >= until) report.pairs += conduct_at_rest();
  }
  return agree(check_state(p_, s_.guard, h_.step, h_.time));
}

void FlowSolver::update_derived_state(double t) {
  if (s_.flow) {
    move_boundaries(p_, s_.motions, t);
    clamp_boundary_density(p_);
  }
  if (s_.heat.on()) update_temperatures();
  if (s_.phase.on) update_phase();
}

void FlowSolver::verlet_step(double dt) {
  const std::size_t n = owned_;  // the halo is its owners' to step
  const bool first_order = s_.verlet_correction_every <= 1 || h_.step % s_.verlet_correction_every == 0;
  // Positions first: they take the velocity at n.
  const double half_dt2 = 0.5 * dt * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!flowing() || !moves(i)) continue;
    p_.x[i] += dt * p_.vx[i] + half_dt2 * ax_[i];
    p_.y[i] += dt * p_.vy[i] + half_dt2 * ay_[i];
    p_.z[i] += dt * p_.vz[i] + half_dt2 * az_[i];
  }
  for (const IntegratedField& f : fields_) {
    if (!flowing() && f.value != &ParticleArrays::enthalpy) continue;
    std::vector<double>& q = p_.*f.value;
    const std::vector<double>& rate = this->*f.rate;
    if (!f.previous) {
#pragma omp parallel for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        if (f.steps(p_, i)) q[i] += dt * rate[i];
      continue;
    }
    std::vector<double>& q_prev = p_.*f.previous;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (!f.steps(p_, i)) continue;
      const double q_new = first_order ? q[i] + dt * rate[i] : q_prev[i] + 2.0 * dt * rate[i];
      q_prev[i] = q[i];
      q[i] = q_new;
    }
  }
  if (s_.heat.on()) count_wall_heat(dt);
  h_.time += dt;
  update_derived_state(h_.time);
}

void FlowSolver::symplectic_step(double dt, StepReport& report) {
  const std::size_t n = owned_;  // the halo is its owners' to step (and comes anew for the corrector)
  const double hdt = 0.5 * dt;
  // Predictor: half a step with the rates at n (positions first: they take the velocity at n).
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    x0_[i] = p_.x[i];
    y0_[i] = p_.y[i];
    z0_[i] = p_.z[i];
    if (!flowing() || !moves(i)) continue;
    p_.x[i] += hdt * p_.vx[i];
    p_.y[i] += hdt * p_.vy[i];
    p_.z[i] += hdt * p_.vz[i];
  }
  for (const IntegratedField& f : fields_) {
    if (!flowing() && f.value != &ParticleArrays::enthalpy) continue;
    std::vector<double>& q = p_.*f.value;
    std::vector<double>& q0 = this->*f.start;
    const std::vector<double>& rate = this->*f.rate;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      q0[i] = q[i];
      if (!f.steps(p_, i)) continue;
      q[i] += hdt * rate[i];
    }
  }
  update_derived_state(h_.time + hdt);
  report.pairs += evaluate_rates();
  report.force_evaluations = 2;
  // Corrector with the rates at n + 1/2; positions last: they take the velocities at n and n+1.
  for (const IntegratedField& f : fields_) {
    if (!flowing() && f.value != &ParticleArrays::enthalpy) continue;
    std::vector<double>& q = p_.*f.value;
    std::vector<double>* q_prev = f.previous ? &(p_.*f.previous) : nullptr;
    const std::vector<double>& q0 = this->*f.start;
    const std::vector<double>& rate = this->*f.rate;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (f.corrected_as_density) {
        const double eps = -rate[i] / q[i] * dt;
        q[i] = q0[i] * (2.0 - eps) / (2.0 + eps);
      } else {
        if (!f.steps(p_, i)) continue;
        q[i] = q0[i] + dt * rate[i];
      }
      if (q_prev) (*q_prev)[i] = q[i];
    }
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!flowing() || !moves(i)) continue;
    p_.x[i] = x0_[i] + hdt * (vx0_[i] + p_.vx[i]);
    p_.y[i] = y0_[i] + hdt * (vy0_[i] + p_.vy[i]);
    p_.z[i] = z0_[i] + hdt * (vz0_[i] + p_.vz[i]);
  }
  if (s_.heat.on()) count_wall_heat(dt);  // the corrector's rates, at n + 1/2
  h_.time += dt;
  update_derived_state(h_.time);
}

StateSummary FlowSolver::summary() const {
  StateSummary s;
  s.min_density = std::numeric_limits<double>::infinity();
  s.max_density = -std::numeric_limits<double>::infinity();
  parallel::ReproducibleSums energy(1);
  auto kinetic = [&](auto&& take) {
    for (std::size_t i = 0, n = p_.size(); i < n; ++i)
      if (p_.kind[i] == Kind::fluid)
        take(0, 0.5 * p_.mass[i] * (p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]));
  };
  for (std::size_t i = 0, n = p_.size(); i < n; ++i) {
    s.min_density = std::min(s.min_density, p_.rho[i]);
    s.max_density = std::max(s.max_density, p_.rho[i]);
    if (p_.kind[i] != Kind::fluid) continue;
    s.max_speed = std::max(s.max_speed, std::sqrt(p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]));
  }
  kinetic([&](std::size_t k, double t) { energy.bound(k, t); });
  energy.agree_bounds(s_.comm);
  kinetic([&](std::size_t k, double t) { energy.add(k, t); });
  s.kinetic_energy = energy.finish(s_.comm)[0];
  s.min_density = s_.comm.min(s.min_density);
  s.max_density = s_.comm.max(s.max_density);
  s.max_speed = s_.comm.max(s.max_speed);
  return s;
}

}  // namespace solidus::sph

namespace solidus::sph {

HeatSummary FlowSolver::heat_summary() const {
  HeatSummary s;
  s.min_temperature = std::numeric_limits<double>::infinity();
  s.max_temperature = -std::numeric_limits<double>::infinity();
  enum { enthalpy, mushy, fluid_mass, liquid_mass, void_volume, sums };
  parallel::ReproducibleSums total(sums);
  auto terms = [&](auto&& take) {
    for (std::size_t i = 0, n = p_.size(); i < n; ++i) {
      const double t = p_.temperature[i], m = p_.mass[i];
      take(enthalpy, m * p_.enthalpy[i]);
      const materials::Material& mat = *material_of(i).table;
      if (t > mat.solidus && t < mat.liquidus) take(mushy, m / p_.rho[i]);
      if (p_.kind[i] != Kind::fluid) continue;
      take(fluid_mass, m);
      take(liquid_mass, m * mat.liquid_fraction(t));
      take(void_volume, p_.void_fraction[i] * m / p_.rho[i]);
    }
  };
  for (std::size_t i = 0, n = p_.size(); i < n; ++i) {
    s.min_temperature = std::min(s.min_temperature, p_.temperature[i]);
    s.max_temperature = std::max(s.max_temperature, p_.temperature[i]);
  }
  terms([&](int k, double t) { total.bound(std::size_t(k), t); });
  total.agree_bounds(s_.comm);
  terms([&](int k, double t) { total.add(std::size_t(k), t); });
  const std::vector<double> sum = total.finish(s_.comm);
  s.min_temperature = s_.comm.min(s.min_temperature);
  s.max_temperature = s_.comm.max(s.max_temperature);
  s.total_enthalpy = sum[enthalpy];
  s.mushy_volume = sum[mushy];
  s.void_volume = sum[void_volume];
  s.liquid_fraction = sum[fluid_mass] > 0.0 ? sum[liquid_mass] / sum[fluid_mass] : 0.0;
  s.solid_fraction = sum[fluid_mass] > 0.0 ? 1.0 - s.liquid_fraction : 0.0;
  s.wall_heat = h_.wall_heat;
  return s;
}

}  // namespace solidus::sph

namespace solidus::sph {

double FlowSolver::probe_temperature(const std::array<double, 3>& x) const {
  const int dim = s_.terms.dim;
  const double h = s_.terms.h;
  // Reproducible sums: the same reading whatever the particles' order or process.
  auto weighted = [&](auto kernel) {
    const double reach2 = 4.0 * h * h;
    parallel::ReproducibleSums sums(2);  // sum V W, sum V W T
    // One scan over the particles; the few within the support are kept for the second pass.
    std::vector<std::pair<double, double>> terms;
    for (std::size_t i = 0, n = p_.size(); i < n; ++i) {
      const double dx = p_.x[i] - x[0], dy = p_.y[i] - x[1], dz = dim == 3 ? p_.z[i] - x[2] : 0.0;
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= reach2) continue;
      const double w = p_.mass[i] / p_.rho[i] * double(kernel.value(float(std::sqrt(r2))));
      terms.emplace_back(w, w * p_.temperature[i]);
      sums.bound(0, w);
      sums.bound(1, w * p_.temperature[i]);
    }
    sums.agree_bounds(s_.comm);
    for (const auto& [w, wt] : terms) sums.add(0, w), sums.add(1, wt);
    const std::vector<double> sum = sums.finish(s_.comm);
    return sum[0] > 0.0 ? sum[1] / sum[0] : std::numeric_limits<double>::quiet_NaN();
  };
  const bool wendland = s_.terms.kernel == KernelType::wendland_c2;
  if (dim == 2) return wendland ? weighted(WendlandC2<2>(h)) : weighted(CubicSpline<2>(h));
  return wendland ? weighted(WendlandC2<3>(h)) : weighted(CubicSpline<3>(h));
}

}  // namespace solidus::sph

namespace solidus::sph {

double lattice_conduction_moment(int dim, KernelType kernel, double h, double dp) {
  const double eta2 = 0.01 * h * h, volume = std::pow(dp, dim);
  const int reach = int(std::ceil(2.0 * h / dp));
  auto moment = [&](auto w) {
    double sum = 0.0;
    for (int a = -reach; a <= reach; ++a)
      for (int b = -reach; b <= reach; ++b)
        for (int c = dim == 3 ? -reach : 0; c <= (dim == 3 ? reach : 0); ++c) {
          const double r2 = dp * dp * double(a * a + b * b + c * c);
          if (r2 == 0.0 || r2 >= 4.0 * h * h) continue;
          sum += volume * double(w.gradient_factor(float(std::sqrt(r2)))) * r2 * r2 / (r2 + eta2);
        }
    return -sum / double(dim);
  };
  const bool wendland = kernel == KernelType::wendland_c2;
  if (dim == 2) return wendland ? moment(WendlandC2<2>(h)) : moment(CubicSpline<2>(h));
  return wendland ? moment(WendlandC2<3>(h)) : moment(CubicSpline<3>(h));
}

}  // namespace solidus::sph
