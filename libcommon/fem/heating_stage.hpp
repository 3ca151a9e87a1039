#pragma once
// The solidus-heat stage as a library function (GDAL style): reads a Stage::mesh checkpoint
// and a material file, runs the resistance-heating simulation and writes a Stage::heat
// checkpoint: the mesh, nodal temperature / liquid fraction / potential and element Joule
// density snapshots, series "probes", "energy", "control", and the resume state /state/heat
// (written with each snapshot). A step that does not converge stops the run: the checkpoint
// is committed with its snapshots so far, status "stopped: ...", and the state of the last
// completed step. --resume continues a run from its /state/heat. The stage owns the step loop
// and the run control (snapshot schedule, stopped-run commit, resume checks:
// cli/run_control.hpp); HeatingSimulation takes the steps.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli/tool.hpp"
#include "fem/heating_simulation.hpp"

namespace solidus::fem {

struct HeatStageOptions {
  std::filesystem::path input, output, material;
  std::filesystem::path resume;  // a heat checkpoint to continue (same options)
  std::int64_t max_steps = 0;    // stop after this step (0: at the programme's end)
  std::string enthalpy_model = "tabulated";
  double initial_C = 20.0;
  std::string programme = "ramp 20 1350; ramp 1 1430; hold 30";
  double fixed_voltage = 0.0;
  double end_time = 0.0;
  double dt = 0.2, dt_min = 1e-3;
  std::string scheme = "backward-euler";  // or crank-nicolson
  double newton_tolerance_K = 1e-5;
  int newton_max_iterations = 30;
  // Losses.
  std::string radiation_tags = "lateral";  // tags separated by spaces or commas
  double emissivity = 0.85;
  double ambient_C = 20.0;
  std::string contact_tags = "grip_low grip_high";
  double contact_h = 5000.0;  // W/(m^2 K)
  double grip_C = 20.0;
  std::string convection_tags;
  double convection_h = 0.0;
  double convection_ambient_C = 20.0;
  // Electrodes and control.
  std::string electrode_high = "grip_high", electrode_low = "grip_low";
  std::string control_output = "power";
  double kp = 80.0, ki = 100.0, kd = 0.0;
  double max_voltage = 10.0, max_current = 20000.0;
  std::string control_point = "0.005,0,0.0625";
  std::vector<std::string> probes{"centre:0,0,0.0625", "surface:0.005,0,0.0625"};
  double snapshot_interval = 10.0;
};

// Splits a list of tags separated by spaces or commas.
std::vector<std::string> split_tags(const std::string& text);

// Builds the in-memory settings (SI, K) from the options; InputError on bad values.
HeatingSettings heating_settings(const HeatStageOptions& o);

void run_heat_stage(const HeatStageOptions& o, const cli::ToolContext& ctx);

}  // namespace solidus::fem
