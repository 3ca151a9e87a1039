// solidus-info FILE... — says what Solidus checkpoints hold (stage, provenance chain, mesh,
// particles, snapshots and time range, series). Describes every readable file; each one that
// is not a valid checkpoint gets one line on stderr, and the exit code is then 2.
#include <iostream>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/describe.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> files;
  bool verbose = false;
  return solidus::cli::run_tool(
      argc, argv,
      {"solidus-info",
       "Describe Solidus checkpoints: stage, provenance, mesh, particles, snapshots, series, and a "
       "pores checkpoint's porosity. Every readable file is described; a file that is not a valid "
       "checkpoint is reported in one line and the exit code is then 2."},
      [&](CLI::App& app) {
        // No ExistingFile check: a missing file is reported like any other bad one, after the
        // files before it and without hiding those after it.
        app.add_option("files", files, "Checkpoint files (.h5) to describe")->required();
        app.add_flag("--verbose,-v", verbose, "Also list every snapshot and the stored configuration");
      },
      [&](const solidus::cli::ToolContext&) {
        std::size_t bad = 0;
        for (const auto& f : files) {
          try {
            std::cout << solidus::io::describe(solidus::io::CheckpointReader(f), verbose) << std::flush;
          } catch (const solidus::InputError& e) {
            ++bad;
            std::cerr << "solidus-info: " << e.what() << std::endl;
          }
        }
        if (bad > 0)
          throw solidus::InputError(std::to_string(bad) + " of " + std::to_string(files.size()) +
                                    " files are not readable checkpoints (see above)");
      });
}
