// solidus-heat: resistance heating of a meshed specimen (FEM, enthalpy formulation) with a PID
// controller driving the control thermocouple along a heating programme.
//   solidus-heat -i mesh.h5 -o heat.h5 --material cases/materials/c45.csv
//                --programme "ramp 20 1350; ramp 1 1430; hold 30"
//   solidus-heat --config cases/gleeble-c45/heat.ini
#include "cli/tool.hpp"
#include "fem/heating_stage.hpp"

int main(int argc, char** argv) {
  solidus::cli::wait_passively_unless_told(argv);
  solidus::fem::HeatStageOptions o;
  return solidus::cli::run_tool(
      argc, argv,
      {"solidus-heat",
       "Transient nonlinear heat conduction with Joule heating on a tetrahedral mesh (seed Eq. 11, "
       "latent heat through the enthalpy). A PID controller sets the power so that the control "
       "thermocouple follows the programme. Writes a heat checkpoint with temperature snapshots, "
       "probe, energy-balance and control series, and the state for --resume. A step that does not converge "
       "stops the run (exit 1), keeping its snapshots and last state."},
      [&](CLI::App& app) {
        using solidus::cli::celsius;
        using solidus::cli::non_negative;
        using solidus::cli::positive;
        app.add_option("-i,--input", o.input, "Input mesh checkpoint (stage mesh)")->required();
        app.add_option("-o,--output", o.output, "Output heat checkpoint (.h5)")->required();
        app.add_option("--material", o.material, "Material file (docs/materials.md)")->required();
        app.add_option("--resume", o.resume,
                       "Continue the run stored in this heat checkpoint from its /state/heat (written with "
                       "each snapshot; the same options but for a longer --programme or --end-time, a larger --max-steps, "
                       "and --dt-min and the Newton settings for a step that did not converge: others are refused); the output "
                       "then holds the whole run, bitwise as an uninterrupted run would. A run that was killed (SIGKILL, a lost "
                       "node, a full disk) leaves OUTPUT.partial, complete up to its last snapshot: resume that")
            ->check(CLI::ExistingFile);
        app.add_option("--max-steps", o.max_steps,
                       "Stop at this step number [1] (0: at the programme's end); the last state is kept")
            ->capture_default_str()->check(solidus::cli::non_negative());
        app.add_option("--enthalpy-model", o.enthalpy_model,
                       "seed (Eqs. 9-10, constant c_p,s / c_p,l) | tabulated (integrated c_p table)")
            ->capture_default_str()->check(CLI::IsMember({"seed", "tabulated"}));
        app.add_option("--initial-C", o.initial_C, "Uniform initial temperature [degC]")->capture_default_str()
            ->check(celsius());
        app.add_option("--programme", o.programme,
                       "Control-thermocouple programme: 'ramp RATE[degC/s] TARGET[degC]', 'hold S[s]', "
                       "'off S[s]' (power off), separated by ';' (not with --fixed-voltage)")->capture_default_str();
        app.add_option("--fixed-voltage", o.fixed_voltage,
                       "Open loop: constant voltage across the electrodes [V] (0: use the controller)")
            ->capture_default_str()->check(non_negative());
        app.add_option("--end-time", o.end_time, "End time with --fixed-voltage [s]")->capture_default_str()
            ->check(non_negative());
        app.add_option("--dt", o.dt, "Time step [s] (cut in half when a step does not converge)")
            ->capture_default_str()->check(positive());
        app.add_option("--dt-min", o.dt_min, "Smallest time step before the run fails [s]")->capture_default_str()
            ->check(positive());
        app.add_option("--scheme", o.scheme, "backward-euler | crank-nicolson")->capture_default_str()
            ->check(CLI::IsMember({"backward-euler", "crank-nicolson"}));
        app.add_option("--newton-tolerance-K", o.newton_tolerance_K,
                       "Nonlinear tolerance: largest temperature update [K]")->capture_default_str()->check(positive());
        app.add_option("--newton-max-iterations", o.newton_max_iterations, "Nonlinear iterations per step [1]")
            ->capture_default_str()->check(solidus::cli::positive());
        app.add_option("--radiation-tags", o.radiation_tags, "Boundary tags that radiate (separated by spaces or commas; each once)")->capture_default_str();
        app.add_option("--emissivity", o.emissivity, "Surface emissivity [1]")->capture_default_str()
            ->check(solidus::cli::finite())->check(CLI::Range(0.0, 1.0));
        app.add_option("--ambient-C", o.ambient_C, "Radiation ambient (chamber wall) temperature [degC]")
            ->capture_default_str()->check(celsius());
        app.add_option("--contact-tags", o.contact_tags, "Boundary tags in contact with the grips (separated by spaces or commas; each once)")
            ->capture_default_str();
        app.add_option("--contact-h", o.contact_h, "Specimen-grip heat transfer coefficient [W/(m^2 K)]")
            ->capture_default_str()->check(non_negative());
        app.add_option("--grip-C", o.grip_C, "Grip (water-cooled copper) temperature [degC]")->capture_default_str()
            ->check(celsius());
        app.add_option("--convection-tags", o.convection_tags, "Boundary tags with convection (separated by spaces or commas, each once; none by default)")
            ->capture_default_str();
        app.add_option("--convection-h", o.convection_h, "Convection coefficient [W/(m^2 K)]")->capture_default_str()
            ->check(non_negative());
        app.add_option("--convection-ambient-C", o.convection_ambient_C, "Convection fluid temperature [degC]")
            ->capture_default_str()->check(celsius());
        app.add_option("--electrode-high", o.electrode_high, "Boundary tag held at the applied voltage")
            ->capture_default_str();
        app.add_option("--electrode-low", o.electrode_low, "Boundary tag held at 0 V")->capture_default_str();
        app.add_option("--control-output", o.control_output,
                       "What the PID outputs: power [W] | voltage [V] | current [A]")->capture_default_str()
            ->check(CLI::IsMember({"power", "voltage", "current"}));
        app.add_option("--kp", o.kp, "Proportional gain [output unit / K]")->capture_default_str()->check(non_negative());
        app.add_option("--ki", o.ki, "Integral gain [output unit / (K s)]")->capture_default_str()->check(non_negative());
        app.add_option("--kd", o.kd, "Derivative gain [output unit * s / K]")->capture_default_str()->check(non_negative());
        app.add_option("--max-voltage", o.max_voltage, "Voltage limit of the transformer [V]")->capture_default_str()
            ->check(positive());
        app.add_option("--max-current", o.max_current, "Current limit [A]")->capture_default_str()->check(positive());
        app.add_option("--control-point", o.control_point,
                       "Control thermocouple position x,y,z [m] (Gleeble: welded on the surface at mid-span)")
            ->capture_default_str();
        app.add_option("--probe", o.probes, "Virtual thermocouple NAME:x,y,z [m] (repeatable; NAME of letters, digits, _ . -, not time or control)")->capture_default_str();
        app.add_option("--snapshot-interval", o.snapshot_interval,
                       "Simulated time between temperature snapshots [s] (first and last always kept)")
            ->capture_default_str()->check(positive());
      },
      [&](const solidus::cli::ToolContext& ctx) { solidus::fem::run_heat_stage(o, ctx); });
}
