// libFuzzer target: the case file (--config) as every tool reads it: cli::run_tool's checks of
// the file, CLI11's INI/TOML reader and the options' validators, with solidus-sph's options
// (the case files of cases/dam-break, hydrostatic-tank, free-fall). The stage itself is not
// run. Contract: exit code 0 (parsed) or 2 (a one-line message), never a crash or another
// exception. Seeds: tests/fuzz/corpus/config (the cases' .ini files).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

#include "cli/tool.hpp"
#include "fuzz_input_file.hpp"
#include "sph/sph_stage.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = solidus::fuzz::write_input_file(data, size, ".ini").string();
  // The messages of refused files would drown libFuzzer's own output.
  std::cerr.rdbuf(nullptr);
  std::string tool = "solidus-sph", config = "--config", quiet = "--quiet";
  char* argv[] = {tool.data(), config.data(), const_cast<char*>(path.c_str()), quiet.data(), nullptr};
  solidus::sph::SphOptions options;
  const int code = solidus::cli::run_tool(
      4, argv, {"solidus-sph", "fuzz target"},
      [&](CLI::App& app) { solidus::sph::add_sph_options(app, options); },
      [](const solidus::cli::ToolContext&) {});
  if (code != 0 && code != 2) std::abort();  // exit 1 is a failure of the run, which never started
  return 0;
}
