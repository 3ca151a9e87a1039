#include "hybrid/hybrid_solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"
#include "sph/kernels.hpp"
#include "sph/particle_io.hpp"

namespace solidus::hybrid {

namespace {
// W(r) of the run's kernel in 3D (the hybrid stage is 3D: its FE mesh is).
double kernel_value(const sph::SolverSettings& s, double r) {
  if (s.terms.kernel == sph::KernelType::wendland_c2) return double(sph::WendlandC2<3>(s.terms.h).value(float(r)));
  return double(sph::CubicSpline<3>(s.terms.h).value(float(r)));
}
}  // namespace

HybridSolver::HybridSolver(const mesh::TetMesh& mesh, const materials::Material& material,
                           const materials::EnthalpyRelation& enthalpy, fem::HeatingSettings fe, ParticleRegion region,
                           std::vector<fem::SurfaceLoss> losses, sph::SolverSettings sph, sph::ParticleArrays particles,
                           sph::SolverHistory history)
    : mesh_(mesh), material_(material), region_(std::move(region)), losses_(std::move(losses)),
      fe_(mesh, material, enthalpy, std::move(fe)) {
  if (sph.terms.dim != 3) throw std::invalid_argument("HybridSolver: the particle part must be 3D");
  if (sph.heat.walls != sph::WallThermal::fixed)
    throw std::invalid_argument("HybridSolver: the ghost walls must hold their temperature (WallThermal::fixed)");
  sph_ = std::make_unique<sph::FlowSolver>(std::move(sph), std::move(particles), history);
  fluid_enthalpy0_ = fluid_enthalpy();
  (void)sph_->take_wall_heat_by_id();  // counted per ghost from here on
}

double HybridSolver::fluid_enthalpy() const {
  const sph::ParticleArrays& p = sph_->particles();
  // In id order: the sum does not depend on the solver's memory order.
  std::vector<double> by_id(p.size(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.kind[i] == sph::Kind::fluid) by_id[p.id[i]] = p.mass[i] * p.enthalpy[i];
  double e = 0.0;
  for (const double v : by_id) e += v;
  return e;
}

void HybridSolver::set_particle_losses() {
  const sph::ParticleArrays& p = sph_->particles();
  const sph::SolverSettings& s = sph_->settings();
  const ParticleBins bins(p, 2.0 * s.terms.h);
  std::vector<double> source(p.size(), 0.0);  // W by id
  std::vector<std::pair<std::uint32_t, double>> near;
  for (const SurfacePoint& q : region_.surface) {
    near.clear();
    double sum_w = 0.0, sum_wt = 0.0;
    bins.for_each_near(q.x, [&](std::uint32_t m) {
      const double r = std::sqrt((p.x[m] - q.x[0]) * (p.x[m] - q.x[0]) + (p.y[m] - q.x[1]) * (p.y[m] - q.x[1]) +
                                 (p.z[m] - q.x[2]) * (p.z[m] - q.x[2]));
      const double w = p.mass[m] / p.rho[m] * kernel_value(s, r);
      if (!(w > 0.0)) return;
      near.emplace_back(m, w);
      sum_w += w;
      sum_wt += w * p.temperature[m];
    });
    if (!(sum_w > 0.0)) continue;  // no particle within reach (a sliver element): nothing lost here
    const double loss = q.area * fem::surface_flux(losses_[q.loss], sum_wt / sum_w);  // W out
    for (const auto& [m, w] : near) source[p.id[m]] -= loss * w / sum_w;
  }
  sph_->set_heat_source(std::move(source));
}

std::optional<sph::BlowUp> HybridSolver::advance(HybridReport& report, double until) {
  report = HybridReport{};
  const double t0 = fe_.time();
  const double t1 = std::min(until, t0 + fe_.next_dt());
  // 1. Ghosts at the FE temperature of t0, the particles' losses at t0.
  const std::vector<double>& t_fe = fe_.temperature();
  std::vector<double> ghost_t(region_.ghost_of_id.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t id = 0; id < ghost_t.size(); ++id) {
    const seeding::Location& g = region_.ghost_of_id[id];
    if (g.tet >= 0) ghost_t[id] = seeding::interpolate(mesh_.tets[std::size_t(g.tet)], g.weights, t_fe);
  }
  sph_->set_wall_temperatures(ghost_t);
  set_particle_losses();
  // 2. SPH to t1 exactly.
  while (sph_->time() < t1) {
    if (auto bad = sph_->advance(report.last, t1, true)) return bad;
    ++report.sph_steps;
    report.pairs += report.last.pairs;
    report.force_evaluations += report.last.force_evaluations;
  }
  // 3. The ghosts' heat to their nodes, and the FE step(s) to t1 (more than one if it cut its step).
  const std::vector<double> heat = sph_->take_wall_heat_by_id();
  std::vector<double> load(mesh_.node_count(), 0.0);
  const double dt = t1 - t0;
  for (std::size_t id = 0; id < region_.ghost_of_id.size() && id < heat.size(); ++id) {
    if (region_.ghost_of_id[id].tet < 0) continue;
    for (const auto& [node, share] : region_.sink_of_id[id]) load[node] += share * heat[id] / dt;
  }
  while (fe_.time() < t1 - fe_.end_tolerance()) report.fe = fe_.advance(&load, t1);
  return std::nullopt;
}

EnergyBalance HybridSolver::balance() const {
  EnergyBalance b;
  const io::Series& e = fe_.energy_series();
  const std::size_t last = e.rows() - 1;
  b.fe_enthalpy_change = e.column("enthalpy_change")[last];
  // The FE's balance: coupled + joule = enthalpy change + losses + its own error; the losses are the rest.
  for (std::size_t c = 0; c < e.names.size(); ++c)
    if (e.names[c].rfind("loss_", 0) == 0) b.fe_losses += e.columns[c][last];
  b.particle_enthalpy_change = fluid_enthalpy() - fluid_enthalpy0_;
  b.particle_losses = -sph_->history().source_heat;
  b.interface_heat = e.column("coupled_heat")[last];
  b.interface_heat_sph = sph_->history().wall_heat;
  return b;
}

io::Snapshot HybridSolver::snapshot(const std::string& species) const {
  io::Snapshot snap = fe_.snapshot();
  snap.step = sph_->step();
  // Nodes inside the particle region hold no FE equation: the particles' temperature there.
  const sph::ParticleArrays& p = sph_->particles();
  const sph::SolverSettings& s = sph_->settings();
  const ParticleBins bins(p, 2.0 * s.terms.h);
  std::vector<std::uint8_t> active(mesh_.node_count(), 0);
  for (std::size_t e = 0; e < mesh_.tet_count(); ++e)
    if (!region_.elements[e])
      for (auto n : mesh_.tets[e]) active[n] = 1;
  auto& t = snap.nodal.at("temperature").values;
  auto& fl = snap.nodal.at("liquid_fraction").values;
  for (std::size_t n = 0; n < mesh_.node_count(); ++n) {
    if (active[n]) continue;
    double sum_w = 0.0, sum_wt = 0.0;
    bins.for_each_near(mesh_.nodes[n], [&](std::uint32_t m) {
      const double r = (Eigen::Vector3d(p.x[m], p.y[m], p.z[m]) - mesh_.nodes[n]).norm();
      const double w = p.mass[m] / p.rho[m] * kernel_value(s, r);
      sum_w += w;
      sum_wt += w * p.temperature[m];
    });
    if (sum_w > 0.0) {
      t[n] = sum_wt / sum_w;
      fl[n] = material_.liquid_fraction(t[n]);
    }
  }
  snap.nodal["in_particle_region"] = io::Field{"1", std::vector<double>(active.size()), 1};
  for (std::size_t n = 0; n < active.size(); ++n) snap.nodal["in_particle_region"].values[n] = active[n] ? 0.0 : 1.0;
  snap.particles.emplace(species, sph::snapshot_particles(p, s.terms.h, s.eos, &s.phase));
  return snap;
}

io::SolverState HybridSolver::state() const {
  io::SolverState st;
  st.reals["fluid_enthalpy0"] = {fluid_enthalpy0_};
  return st;
}

void HybridSolver::restore(const io::SolverState& fe_state, const io::SolverState& hybrid_state,
                           const io::Series& probes, const io::Series& energy, const io::Series& control,
                           const std::string& what) {
  fe_.restore(fe_state, probes, energy, control, what);
  auto take = [&](const char* key) {
    auto it = hybrid_state.reals.find(key);
    if (it == hybrid_state.reals.end() || it->second.size() != 1)
      throw InputError(what + ": /state/hybrid/reals/" + key + " missing or not of length 1");
    return it->second[0];
  };
  fluid_enthalpy0_ = take("fluid_enthalpy0");
}

}  // namespace solidus::hybrid
