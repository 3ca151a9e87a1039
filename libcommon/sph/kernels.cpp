#include "sph/kernels.hpp"

#include "core/error.hpp"
#include "sph/density_diffusion.hpp"

namespace solidus::sph {

KernelType kernel_from_string(const std::string& name) {
  if (name == "wendland") return KernelType::wendland_c2;
  if (name == "cubic") return KernelType::cubic_spline;
  throw InputError("--kernel: '" + name + "' is not one of wendland, cubic");
}

std::string to_string(KernelType k) { return k == KernelType::wendland_c2 ? "wendland" : "cubic"; }

DensityDiffusion density_diffusion_from_string(const std::string& s) {
  if (s == "none") return DensityDiffusion::none;
  if (s == "molteni") return DensityDiffusion::molteni_colagrossi;
  if (s == "fourtakas") return DensityDiffusion::fourtakas;
  throw InputError("--density-diffusion: '" + s + "' is not one of none, molteni, fourtakas");
}

std::string to_string(DensityDiffusion d) {
  switch (d) {
    case DensityDiffusion::none: return "none";
    case DensityDiffusion::molteni_colagrossi: return "molteni";
    case DensityDiffusion::fourtakas: return "fourtakas";
  }
  return "?";
}

}  // namespace solidus::sph
