#pragma once
// The one command-line convention every Solidus tool follows (CLI11):
//   --help       every option with its unit and default
//   --config F   the same options from an INI/TOML file (command line wins)
//   --version    tool name, version and source revision
//   --quiet      no progress on stderr
//   --debug      let exceptions escape (developers)
// Exit codes: 0 success, 1 failure during the run (RunError or any other exception),
// 2 bad input or usage (CLI11 parse errors, InputError). One-line messages on stderr,
// prefixed by the tool name. SIGINT, SIGTERM and SIGHUP end the tool by that signal, with no
// temporary file left; the SPH and heating stages first keep their checkpoint as stopped
// (core/interrupt.hpp).
#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <functional>
#include <optional>
#include <set>
#include <string>

#include "core/progress.hpp"

namespace solidus::cli {

struct ToolInfo {
  std::string name;         // "solidus-heat"
  std::string description;  // one paragraph for --help
};

struct ToolContext {
  std::string tool;
  std::string config;  // the complete resolved configuration (INI), for the checkpoint header
  bool quiet = false;
  Progress* progress = nullptr;
};

// Where OMP_WAIT_POLICY is not set, sets it to passive and runs the program again (OpenMP reads
// it once, as the program loads): threads that spin at the step loop's barriers made a 2-thread
// run 12x slower than one thread on a 2-core machine doing other work, where sleeping costs ~3 %
// on a quiet one (docs/performance.md). A tool's main() calls it first; setting the variable
// (active) keeps OpenMP's default. Returns only if it did not run the program again.
void wait_passively_unless_told(char** argv);

// Parses argv with the options `add_options` declares, then calls `run`.
// Returns the process exit code; main() is `return solidus::cli::run_tool(...)`.
int run_tool(int argc, char** argv, const ToolInfo& info,
             const std::function<void(CLI::App&)>& add_options,
             const std::function<void(const ToolContext&)>& run);

// The value of `key` in a configuration as ToolContext::config holds it ("key=value" lines;
// strings keep their quotes); nullopt when the key is absent.
std::optional<std::string> config_value(const std::string& config, const std::string& key);

// Refuses (InputError) a --resume whose options differ from those of the run it continues:
// `stored` is that checkpoint's config attribute, `current` this run's configuration. Keys
// in `may_change` (the output, the end of the run, threads) are not compared, nor keys only
// one of the two has. An empty `current` (the stage called as a library) checks nothing.
void check_resumed_options(const std::string& stored, const std::string& current,
                           const std::set<std::string>& may_change, const std::string& resume_file);

// A point option "x,y,z" (or "x y z") in metres; InputError naming `option` otherwise.
Eigen::Vector3d parse_point(const std::string& text, const std::string& option);

// Virtual thermocouples, --probe NAME:x,y,z (the heat and SPH stages).
// Parses "name:x,y,z" (m); InputError naming `option`, also for a name check_probe_name refuses.
std::pair<std::string, Eigen::Vector3d> parse_probe(const std::string& text, const std::string& option);

// A probe name becomes a column of the probe series (an HDF5 dataset name beside "time" and
// "control", or "step" in the SPH stage's run series): InputError naming `option` unless it is of [A-Za-z0-9_.-]+ and not one of those.
void check_probe_name(const std::string& name, const std::string& option);
// check_probe_name for each, and no name twice.
void check_probe_names(const std::vector<std::pair<std::string, Eigen::Vector3d>>& probes, const std::string& option);


// CLI11 validators for common physical options; each refuses inf and nan.
CLI::Validator positive();      // finite, > 0
CLI::Validator non_negative();  // finite, >= 0
CLI::Validator finite();        // any finite number
CLI::Validator celsius();       // a temperature in degC: finite, >= -273.15

}  // namespace solidus::cli
