#include "sph/phase_change.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace solidus::sph {

double solid_fraction(const materials::Material& m, double t) { return 1.0 - m.liquid_fraction(t); }

double mushy_viscosity(double nu_liquid, double nu_solid, double fs) {
  if (fs <= 0.0) return nu_liquid;
  if (fs >= 1.0) return nu_solid;
  return nu_liquid * std::pow(nu_solid / nu_liquid, fs);
}

double liquid_viscosity(const materials::Material& m, const PhaseChangeSettings& s, double t, double rho_ref) {
  if (s.liquid_viscosity > 0.0) return s.liquid_viscosity;
  if (m.viscosity.empty())
    throw InputError(m.source.string() + ": no mu column for the liquid's viscosity (give --liquid-viscosity)");
  return m.viscosity(std::max(t, m.liquidus)) / rho_ref;
}

double phase_reference_density(const materials::Material& m, double t) { return m.density(std::max(t, m.solidus)); }

double cavitation_density(const TaitEos& eos, double cavitation_pressure) {
  if (cavitation_pressure <= -eos.b()) return 0.0;
  return eos.density(cavitation_pressure);
}

double void_fraction(double rho, double rho_ref, double cavitation_density) {
  return rho < cavitation_density ? 1.0 - rho / rho_ref : 0.0;
}

}  // namespace solidus::sph
