// libFuzzer target: io::CheckpointReader on an arbitrary file, then every read a later stage or
// solidus-info makes of it. The contract under test: whatever the bytes, the reader either
// returns data or throws InputError (any other exception, a crash or a sanitizer report is a
// finding), and no HDF5 object is left open once the reader is gone. Seeds:
// tests/fuzz/corpus/checkpoint (files written by solidus-mesh and solidus-sph).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include <hdf5.h>

#include "core/error.hpp"
#include "fuzz_input_file.hpp"
#include "io/checkpoint.hpp"

// Under AddressSanitizer (build-fuzz, build-asan): an allocation too large to make returns
// null, as glibc's malloc does, instead of aborting. libhdf5 1.10.8 asks for 0xe000000004000000
// bytes in H5C_protect on a corrupted metadata entry (corpus/checkpoint/
// libhdf5-allocation-size-too-big, docs/reliability.md) and reports the null as an error,
// which the reader turns into InputError. The environment's ASAN_OPTIONS still apply.
// fast_unwind_on_malloc=0: the frame-pointer unwinder stops at libhdf5 (built without frame
// pointers), and the suppression below needs the frames beyond it.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1:fast_unwind_on_malloc=0"; }
// libhdf5 then leaks 56 bytes (H5FL_blk_malloc under H5C_protect, opening the file) on that
// error path: a leak of libhdf5's own, suppressed for this target only (a leak of ours has our
// frames, not H5C_protect's, at its allocation).
extern "C" const char* __lsan_default_suppressions() { return "leak:H5C_protect\n"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = solidus::fuzz::write_input_file(data, size, ".h5");
  try {
    const solidus::io::CheckpointReader reader(path);
    (void)reader.tool();
    (void)reader.config();
    (void)reader.status();
    (void)reader.provenance();
    if (reader.has_mesh()) (void)reader.read_mesh();
    for (const auto& step : reader.steps()) (void)reader.read_snapshot(step.step);
    for (const auto& name : reader.series_names()) (void)reader.read_series(name);
    for (const char* solver : {"heat", "sph"})
      if (reader.has_state(solver)) (void)reader.read_state(solver);
  } catch (const solidus::InputError&) {
  }
  // A handle left open by an error path would keep the file (and its memory) for good.
  if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) != 0) std::abort();
  return 0;
}
