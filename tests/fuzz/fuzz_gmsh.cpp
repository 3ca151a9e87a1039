// libFuzzer target: the Gmsh MSH 4.1 reader (meshing::read_gmsh) and the quality summary that
// solidus-mesh prints of what it accepts. Contract: InputError or a valid tetrahedral mesh.
// Seeds: tests/fuzz/corpus/gmsh (hand-written MSH 4.1 files).
#include <cstddef>
#include <cstdint>

#include "core/error.hpp"
#include "fuzz_input_file.hpp"
#include "meshing/generators.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = solidus::fuzz::write_input_file(data, size, ".msh");
  try {
    (void)solidus::meshing::assess(solidus::meshing::read_gmsh(path));
  } catch (const solidus::InputError&) {
  }
  return 0;
}
