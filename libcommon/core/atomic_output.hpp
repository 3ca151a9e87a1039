#pragma once
// Output that appears at its target path only when complete: the data is written to a
// temporary file beside the target (same directory, so the rename is atomic on POSIX),
// flushed, and renamed into place by commit(). If commit() is never reached (an exception,
// an early return) the destructor removes the temporary file and the target is untouched; a
// signal that ends the process removes it too (core/interrupt.hpp).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace solidus {

class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  // The same with a temporary file of a fixed name (in the target's directory), which a later
  // run can find: io::CheckpointWriter's ".<name>.tmp".
  AtomicOutput(std::filesystem::path target, std::filesystem::path temporary);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  AtomicOutput(AtomicOutput&& other) noexcept;
  ~AtomicOutput();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporary() const { return temporary_; }
  // fsyncs the temporary file and renames it onto the target.
  void commit();
  bool committed() const { return committed_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  bool committed_ = false;
  int interrupt_slot_ = -1;  // register_temporary's slot
};

// InputError unless `target` can be written: a file name in an existing, writable directory.
// `option` ("--timing") prefixes the message; AtomicOutput checks its target the same way.
void check_output_path(const std::filesystem::path& target, const std::string& option);

// Refuses (InputError, before anything is written) an output that is the same file as one of
// `others` — an input it would destroy or another output it would replace — however the two
// paths are spelt ("in.h5", "./in.h5", a link). `output_option` and each other's option name
// the clash: "x.csv: --table is the same file as --input (x.csv)". Empty paths are skipped.
void refuse_same_file(const std::filesystem::path& output, const std::string& output_option,
                      const std::vector<std::pair<std::filesystem::path, std::string>>& others);

// Writes `text` to `target` atomically (used for the XDMF and CSV files beside checkpoints).
void write_text_atomically(const std::filesystem::path& target, const std::string& text);

}  // namespace solidus
