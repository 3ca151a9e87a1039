#pragma once
// Small helpers for tests: a fresh temporary directory and running a command.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace solidus::test {

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "solidus-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Runs a shell command; returns its exit status and captures stdout+stderr into *output.
inline int run_command(const std::string& cmd, std::string* output = nullptr) {
  std::string full = cmd + " 2>&1";
  FILE* p = ::popen(full.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::string out;
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  if (output) *output = out;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// h5diff of one object (group or dataset) in two files: 0 when equal, 1 when they differ
// (the differences in *output).
inline int h5diff(const std::filesystem::path& a, const std::filesystem::path& b, const std::string& object,
                  std::string* output = nullptr) {
  return run_command("h5diff " + a.string() + " " + b.string() + " " + object + " " + object, output);
}

}  // namespace solidus::test
