#include "cli/tool.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "core/interrupt.hpp"
#include "core/version.hpp"

namespace solidus::cli {

namespace {

// The --config file named on the command line, if any ("--config F" or "--config=F").
std::string config_file_in(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) return argv[i + 1];
    if (a.rfind("--config=", 0) == 0) return a.substr(9);
  }
  return {};
}

std::string trimmed(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// What CLI11 lets through silently in a config file, refused with the file and line: a key
// given twice (CLI11 keeps the first and drops the rest, a repeated option's values too), a
// line that is not "key = value", a [section] (our options have none), binary content, and a
// list over several lines; and a key that names no option, whose CLI11 error (with
// allow_config_extras(error)) does not name the file.
void check_config_file(const std::string& file, const CLI::App& app) {
  require_regular_file(file, "a configuration file of 'key = value' lines");
  std::ifstream in(file, std::ios::binary);
  if (!in) return;  // CLI11 reports a missing file
  std::map<std::string, int> first_line;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = file + ":" + std::to_string(number) + ": ";
    if (line.find('\0') != std::string::npos)
      throw InputError(file + ": not a text file of 'key = value' lines");
    const std::string t = trimmed(line);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    if (t[0] == '[')
      throw InputError(where + "sections are not used; write the options as 'key = value' lines");
    const auto eq = t.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError(where + "expected 'key = value', got '" + t + "'");
    const std::string key = trimmed(t.substr(0, eq));
    const std::string value = trimmed(t.substr(eq + 1));
    if (!app.get_option_no_throw("--" + key) && !app.get_option_no_throw(key))  // an option, or a positional
      throw InputError(where + "unknown option '" + key + "' (see --help)");
    if (!value.empty() && value[0] == '[' && value.back() != ']')  // CLI11 reads a list on one line only
      throw InputError(where + "a list must be written on one line: " + key + " = [\"a\", \"b\"]");
    if (auto [it, fresh] = first_line.emplace(key, number); !fresh)
      throw InputError(where + "'" + key + "' is set again (first at line " + std::to_string(it->second) +
                       "); a repeatable option takes a list: " + key + " = [\"a\", \"b\"]");
  }
}

// An option given an empty value ("--threshold-C ''", "dp = \"\"") would be read as 0 or as
// nothing: refused, so that no option is ever set by accident.
void refuse_empty_values(const CLI::App& app) {
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0 || opt->get_expected_min() == 0) continue;  // not given, or a flag
    for (const auto& r : opt->results())
      if (trimmed(r).empty()) throw InputError(opt->get_name() + ": empty value (see --help)");
  }
}

// The resolved configuration as it is stored in a checkpoint, written so that `--config` can
// run it again: options with no value (an empty path or list) are left out, since CLI11 would
// read `x=""` as a value. So is `resume`: a resumed run's output equals the uninterrupted run's,
// which the rest remakes, and the file it continued is often gone (a pipeline's .stopped file).
std::string rerunnable_config(const CLI::App& app) {
  std::istringstream in(app.config_to_str(true, false));
  std::string out, line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq != std::string::npos) {
      const std::string value = line.substr(eq + 1);
      if (value == "\"\"" || value == "\"[]\"" || value == "[]" || trimmed(line.substr(0, eq)) == "resume") continue;
    }
    out += line + '\n';
  }
  return out;
}

}  // namespace

void wait_passively_unless_told(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY")) return;
  if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0) return;
  execv("/proc/self/exe", argv);  // returns only on failure: the run goes on with OpenMP's default
}

int run_tool(int argc, char** argv, const ToolInfo& info,
             const std::function<void(CLI::App&)>& add_options,
             const std::function<void(const ToolContext&)>& run) {
  // A file that HDF5 failed to write (disk full) makes its exit-time clean-up crash; every
  // file is closed explicitly, so the tool does without it.
  H5dont_atexit();
  CLI::App app(info.description, info.name);
  app.option_defaults()->always_capture_default();
  app.get_formatter()->column_width(40);
  app.set_config("--config", "", "Read options from an INI/TOML file (the command line wins)");
  app.allow_config_extras(CLI::config_extras_mode::error);
  app.set_version_flag("--version", info.name + " " + version() + " (" + source_revision() + ")");
  bool quiet = false, debug = false;
  app.add_flag("--quiet,-q", quiet, "No progress messages on stderr");
  app.add_flag("--debug", debug, "Let exceptions escape (for developers: core dump, debugger)");
  add_options(app);

  try {
    if (const std::string file = config_file_in(argc, argv); !file.empty()) check_config_file(file, app);
    app.parse(argc, argv);
    refuse_empty_values(app);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    std::cerr << info.name << ": " << e.what() << " (see --help)\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << info.name << ": " << e.what() << '\n';
    return 2;
  }

  install_interrupt_handlers();
  Progress progress(quiet);
  progress.set_prefix(info.name);
  ToolContext ctx{info.name, rerunnable_config(app), quiet, &progress};
  if (debug) {
    run(ctx);
    return 0;
  }
  try {
    run(ctx);
    // A signal that came while a stage finished its output: the output is complete, and the
    // process still ends by the signal, so that a script that was interrupted stops.
    if (interrupt_requested()) end_by_signal(interrupt_signal());
    return 0;
  } catch (const Interrupted& e) {  // the stage has committed what it keeps
    std::cerr << info.name << ": " << e.what() << '\n';
    end_by_signal(interrupt_signal());
  } catch (const InputError& e) {
    std::cerr << info.name << ": " << e.what() << '\n';
    return 2;
  } catch (const CLI::Error& e) {  // a validator used inside run()
    std::cerr << info.name << ": " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << info.name << ": " << e.what() << '\n';
    return 1;
  }
}

namespace {
std::map<std::string, std::string> config_map(const std::string& config) {
  std::map<std::string, std::string> m;
  std::istringstream in(config);
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos || line.empty() || line[0] == '#') continue;
    m[trimmed(line.substr(0, eq))] = trimmed(line.substr(eq + 1));
  }
  return m;
}
}  // namespace

std::optional<std::string> config_value(const std::string& config, const std::string& key) {
  const auto m = config_map(config);
  if (auto it = m.find(key); it != m.end()) return it->second;
  return std::nullopt;
}

namespace {
// Two spellings of one file (`seed.h5`, `./seed.h5`, an absolute path) are the same input.
bool same_existing_file(const std::string& a, const std::string& b) {
  auto unquoted = [](std::string s) {
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    return s;
  };
  std::error_code ec;
  const std::filesystem::path pa = unquoted(a), pb = unquoted(b);
  if (pa.empty() || pb.empty() || !std::filesystem::is_regular_file(pa, ec) || !std::filesystem::is_regular_file(pb, ec))
    return false;
  return std::filesystem::equivalent(pa, pb, ec) && !ec;
}
}  // namespace

void check_resumed_options(const std::string& stored, const std::string& current,
                           const std::set<std::string>& may_change, const std::string& resume_file) {
  if (current.empty()) return;
  const auto before = config_map(stored), now = config_map(current);
  auto refuse = [&](const std::string& key, const std::string& old_value, const std::string& this_one) {
    std::string allowed;
    for (const auto& k : may_change)
      if (k != "quiet" && k != "debug") allowed += (allowed.empty() ? "--" : ", --") + k;
    throw InputError("--resume " + resume_file + ": the run was made with " + key + "=" + old_value + ", this one " +
                     this_one + "; a resumed run keeps its options (" +
                     (allowed.empty() ? std::string("none may change") : "only " + allowed + " may change") + ")");
  };
  auto empty = [](const std::string& v) { return v == "\"\"" || v == "\"[]\"" || v == "[]"; };
  // A stored configuration leaves out the options given no value (rerunnable_config), so a
  // key it lacks was empty in that run. Files written before that kept them as `key=""`:
  // there a missing key is an option that did not exist yet, and is not compared.
  const bool lists_empty_options =
      std::any_of(before.begin(), before.end(), [&](const auto& kv) { return empty(kv.second); });
  for (const auto& [key, value] : now) {
    if (may_change.count(key)) continue;
    const auto it = before.find(key);
    if (it == before.end() && lists_empty_options) continue;
    const std::string old_value = it == before.end() ? std::string("(none)") : it->second;
    if (old_value == value || same_existing_file(old_value, value)) continue;
    refuse(key, old_value, "has " + key + "=" + value);
  }
  // An option the first run gave and this one leaves out (empty) would change the run too.
  for (const auto& [key, old_value] : before)
    if (!may_change.count(key) && !now.count(key) && !empty(old_value)) refuse(key, old_value, "leaves --" + key + " out");
}

Eigen::Vector3d parse_point(const std::string& text, const std::string& option) {
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  Eigen::Vector3d x;
  std::string extra;
  if (!(in >> x[0] >> x[1] >> x[2]) || (in >> extra))
    throw InputError(option + ": '" + text + "' is not a point x,y,z in metres");
  return x;
}

namespace {
// A validator on the number an option's text parses to: `ok` decides, `expected` is the message.
CLI::Validator number_check(bool (*ok)(double), const std::string& expected, const std::string& name) {
  return CLI::Validator(
      [ok, expected](std::string& s) -> std::string {
        try {
          std::size_t used = 0;
          const double v = std::stod(s, &used);
          if (used == s.size() && std::isfinite(v) && ok(v)) return {};
        } catch (const std::exception&) {
        }
        return "expected " + expected + ", got '" + s + "'";
      },
      name);
}
}  // namespace

CLI::Validator positive() {
  return number_check([](double v) { return v > 0; }, "a finite number > 0", "> 0");
}

CLI::Validator non_negative() {
  return number_check([](double v) { return v >= 0; }, "a finite number >= 0", ">= 0");
}

CLI::Validator finite() {
  return number_check([](double) { return true; }, "a finite number", "finite");
}

CLI::Validator celsius() {
  return number_check([](double v) { return v >= -273.15; }, "a temperature in degC >= -273.15", ">= -273.15 degC");
}

std::pair<std::string, Eigen::Vector3d> parse_probe(const std::string& text, const std::string& option) {
  const auto colon = text.find(':');
  if (colon == std::string::npos || colon == 0)
    throw InputError(option + ": '" + text + "' is not NAME:x,y,z (metres)");
  const std::string name = text.substr(0, colon);
  check_probe_name(name, option);
  return {name, cli::parse_point(text.substr(colon + 1), option)};
}

void check_probe_name(const std::string& name, const std::string& option) {
  const bool plain = !name.empty() && name != "." && name != ".." &&
                     std::all_of(name.begin(), name.end(), [](unsigned char c) {
                       return std::isalnum(c) || c == '_' || c == '.' || c == '-';
                     });
  if (!plain)
    throw InputError(option + ": probe name '" + name + "' must be letters, digits, '_', '.' or '-'");
  if (name == "time" || name == "control" || name == "step")
    throw InputError(option + ": probe name '" + name + "' is taken (the probe series' '" + name + "' column)");
}

void check_probe_names(const std::vector<std::pair<std::string, Eigen::Vector3d>>& probes, const std::string& option) {
  for (std::size_t i = 0; i < probes.size(); ++i) {
    check_probe_name(probes[i].first, option);
    for (std::size_t j = 0; j < i; ++j)
      if (probes[j].first == probes[i].first)
        throw InputError(option + ": probe name '" + probes[i].first + "' is given twice");
  }
}

}  // namespace solidus::cli
