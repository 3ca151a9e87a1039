#include "core/atomic_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <system_error>

#include "core/error.hpp"
#include "core/interrupt.hpp"

namespace solidus {
namespace fs = std::filesystem;

namespace {
// A unique name beside the target: same directory, so rename() cannot cross file systems.
fs::path temporary_beside(const fs::path& target) {
  std::random_device rd;
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on "." + std::string.
  std::string name(".");
  name += target.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += '-';
  name += std::to_string(rd() % 1000000u);
  name += ".tmp";
  return target.parent_path() / name;
}

// False when the data did not reach the disk (a write error the file system reports late).
bool fsync_path(const fs::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) return false;
  const bool ok = ::fsync(fd) == 0;
  return ::close(fd) == 0 && ok;
}
}  // namespace

void check_output_path(const fs::path& target, const std::string& option) {
  const std::string name = (option.empty() ? "" : option + " ") + target.string();
  if (target.empty()) throw InputError((option.empty() ? "output" : option) + ": path is empty (expected a file name)");
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir)) throw InputError(name + ": output directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(target)) throw InputError(name + ": output path is a directory, expected a file name");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError(name + ": output directory '" + dir.string() + "' is not writable");
}

AtomicOutput::AtomicOutput(fs::path target) : target_(std::move(target)) {
  check_output_path(target_, "");
  temporary_ = temporary_beside(target_);
  interrupt_slot_ = register_temporary(temporary_);
}

AtomicOutput::AtomicOutput(fs::path target, fs::path temporary)
    : target_(std::move(target)), temporary_(std::move(temporary)) {
  check_output_path(target_, "");
  interrupt_slot_ = register_temporary(temporary_);
}

AtomicOutput::AtomicOutput(AtomicOutput&& other) noexcept
    : target_(std::move(other.target_)),
      temporary_(std::move(other.temporary_)),
      committed_(other.committed_),
      interrupt_slot_(other.interrupt_slot_) {
  other.committed_ = true;  // the moved-from object must not remove anything
  other.interrupt_slot_ = -1;
}

AtomicOutput::~AtomicOutput() {
  if (!committed_ && !temporary_.empty()) {
    std::error_code ec;
    fs::remove(temporary_, ec);
  }
  unregister_temporary(interrupt_slot_);
}

void AtomicOutput::commit() {
  if (committed_) return;
  if (!fsync_path(temporary_))
    throw RunError(target_.string() + ": cannot write output (disk full?); nothing was written in its place");
  std::error_code ec;
  fs::rename(temporary_, target_, ec);
  if (ec)
    throw RunError(target_.string() + ": cannot rename temporary output into place: " +
                   ec.message());
  unregister_temporary(interrupt_slot_);
  interrupt_slot_ = -1;
  const fs::path dir = target_.parent_path().empty() ? fs::path(".") : target_.parent_path();
  fsync_path(dir);
  committed_ = true;
}

void refuse_same_file(const fs::path& output, const std::string& output_option,
                      const std::vector<std::pair<fs::path, std::string>>& others) {
  if (output.empty()) return;
  std::error_code ec;
  const fs::path a = fs::weakly_canonical(fs::absolute(output), ec);
  for (const auto& [path, option] : others) {
    if (path.empty()) continue;
    std::error_code ec2;
    const bool same = fs::exists(output) && fs::exists(path) ? fs::equivalent(output, path, ec2)
                                                            : a == fs::weakly_canonical(fs::absolute(path), ec2);
    if (same)
      throw InputError(output.string() + ": " + output_option + " is the same file as " + option + " (" +
                       path.string() + ")");
  }
}

void write_text_atomically(const fs::path& target, const std::string& text) {
  AtomicOutput out(target);
  {
    std::ofstream f(out.temporary(), std::ios::binary);
    f << text;
    f.close();
    if (!f) throw RunError(target.string() + ": cannot write file (disk full or file-size limit?)");
  }
  out.commit();
}

}  // namespace solidus
