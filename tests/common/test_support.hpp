#pragma once
// Small helpers for tests: a fresh temporary directory, running a command, and interrupting one.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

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
// (the differences in *output). h5diff itself exits 0 on datasets it cannot compare (other
// lengths, ranks or types: "Some objects are not comparable"), which is a difference here.
inline int h5diff(const std::filesystem::path& a, const std::filesystem::path& b, const std::string& object,
                  std::string* output = nullptr) {
  std::string out;
  int status = run_command("h5diff -c " + a.string() + " " + b.string() + " " + object + " " + object, &out);
  if (status == 0 && out.find("not comparable") != std::string::npos) status = 1;
  if (output) *output = out;
  return status;
}

// Starts args[0] with the arguments, signals at their default (a test runner started in the
// background ignores SIGINT, and its children would inherit that); returns the child's pid.
inline pid_t start_process(std::vector<std::string> args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// waitpid's status of the child.
inline int wait_process(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// True when `dir` holds a temporary output (AtomicOutput's ".<name>.<pid>-<n>.tmp").
inline bool has_temporary_output(const std::filesystem::path& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".tmp") return true;
  return false;
}

// Starts the command, waits until its temporary output appears in `dir` (it has started
// writing), then sends `signal` `delay` later; returns the wait status.
inline int interrupt_mid_run(std::vector<std::string> args, const std::filesystem::path& dir, int signal,
                             std::chrono::milliseconds delay = std::chrono::milliseconds(300)) {
  const pid_t pid = start_process(std::move(args));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!has_temporary_output(dir) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::this_thread::sleep_for(delay);
  ::kill(pid, signal);
  return wait_process(pid);
}

// What an interrupted run did wrong, or "" when it ended by `signal` and left no temporary
// output in `dir` (the interrupt tests' common check: ASSERT_EQ(ended_by_signal(...), "")).
inline std::string ended_by_signal(int status, int signal, const std::filesystem::path& dir) {
  if (!WIFSIGNALED(status))
    return "the run was not ended by the signal (finished before it, or exit status " +
           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  if (WTERMSIG(status) != signal)
    return "ended by signal " + std::to_string(WTERMSIG(status)) + ", not " + std::to_string(signal);
  if (has_temporary_output(dir)) return "a temporary output stayed in " + dir.string();
  return "";
}

}  // namespace solidus::test
