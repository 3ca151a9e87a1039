// libFuzzer target: the material-file parser (materials::load_material) and the enthalpy
// relations built from what it accepts. Contract: InputError or a usable material whose
// H(T) and T(H) can be evaluated. Seeds: tests/fuzz/corpus/material (cases/materials/c45.csv).
#include <cstddef>
#include <cstdint>

#include "core/error.hpp"
#include "fuzz_input_file.hpp"
#include "materials/material.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace materials = solidus::materials;
  const auto path = solidus::fuzz::write_input_file(data, size, ".csv");
  try {
    const materials::Material m = materials::load_material(path);
    for (const auto model : {materials::EnthalpyModel::seed, materials::EnthalpyModel::tabulated}) {
      try {
        const auto h = m.enthalpy(model);
        for (const double t : {m.solidus - 100.0, m.solidus, 0.5 * (m.solidus + m.liquidus), m.liquidus + 100.0})
          (void)h->temperature(h->enthalpy(t));
      } catch (const solidus::InputError&) {  // the file lacks what this model needs
      }
    }
    (void)m.liquid_fraction(m.solidus);
    if (!m.resistivity.empty()) (void)m.electrical_conductivity(m.liquidus);
  } catch (const solidus::InputError&) {
  }
  return 0;
}
