#include "sph/time_stepping.hpp"

#include "core/error.hpp"

namespace solidus::sph {

Integrator integrator_from_string(const std::string& s) {
  if (s == "verlet") return Integrator::verlet;
  if (s == "symplectic") return Integrator::symplectic;
  throw InputError("--integrator: '" + s + "' is not one of verlet, symplectic");
}

std::string to_string(Integrator i) { return i == Integrator::verlet ? "verlet" : "symplectic"; }

std::string to_string(DtCriterion c) {
  switch (c) {
    case DtCriterion::force: return "force";
    case DtCriterion::acoustic_viscous: return "acoustic-viscous";
    case DtCriterion::viscous: return "viscous";
    case DtCriterion::thermal: return "thermal";
  }
  return "?";
}

DtChoice choose_dt(const DtCriteria& c, double cfl) {
  DtChoice out;
  if (c.force <= c.acoustic_viscous) {
    out.dt = cfl * c.force;
    out.binding = DtCriterion::force;
  } else {
    out.dt = cfl * c.acoustic_viscous;
    out.binding = DtCriterion::acoustic_viscous;
  }
  if (c.viscous < out.dt) {
    out.dt = c.viscous;
    out.binding = DtCriterion::viscous;
  }
  if (c.thermal < out.dt) {
    out.dt = c.thermal;
    out.binding = DtCriterion::thermal;
  }
  return out;
}

}  // namespace solidus::sph
