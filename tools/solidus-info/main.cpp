// solidus-info FILE... — says what Solidus checkpoints hold (stage, provenance chain, mesh,
// particles, snapshots and time range, series). Exit 2 on a file that is not a valid checkpoint.
#include <iostream>

#include "cli/tool.hpp"
#include "io/describe.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> files;
  bool verbose = false;
  return solidus::cli::run_tool(
      argc, argv,
      {"solidus-info", "Describe Solidus checkpoints: stage, provenance, mesh, particles, snapshots, series."},
      [&](CLI::App& app) {
        app.add_option("files", files, "Checkpoint files (.h5) to describe")->required()->check(CLI::ExistingFile);
        app.add_flag("--verbose,-v", verbose, "Also list every snapshot and the stored configuration");
      },
      [&](const solidus::cli::ToolContext&) {
        for (const auto& f : files) std::cout << solidus::io::describe(solidus::io::CheckpointReader(f), verbose);
      });
}
