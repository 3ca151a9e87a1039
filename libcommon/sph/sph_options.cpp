// The options of solidus-sph (and of case files that tests parse): one declaration each, with
// its unit and default in its help text.
#include "cli/tool.hpp"
#include "sph/sph_stage.hpp"

namespace solidus::sph {

void add_sph_options(CLI::App& app, SphOptions& o) {
  auto* io = "Input and output";
  app.add_option("--output,-o", o.output, "Output SPH checkpoint (.h5); written atomically, XDMF beside it")
      ->required()->group(io);
  app.add_option("--input,-i", o.input,
                 "Seed checkpoint (solidus-seed), or an SPH one's last snapshot, whose particles to run instead "
                 "of a scene, in its dimension; fe_coupled particles are held fixed as boundary particles")
      ->check(CLI::ExistingFile)->group(io);
  app.add_option("--resume", o.resume,
                 "Continue the run stored in this SPH checkpoint from its last snapshot (the same options but for "
                 "a larger --end-time or --max-steps, --threads, --pair-loop and --timing: others are refused); "
                 "the output then holds the whole run. A run that was killed (SIGKILL, a lost node, a full disk) "
                 "leaves OUTPUT.partial, complete up to its last snapshot: resume that")
      ->check(CLI::ExistingFile)->group(io);
  app.add_option("--species", o.species,
                 "Particle species name, letters, digits, '_', '-' or '.' [default: fluid for a scene, steel for --input]")
      ->group(io);

  auto* sc = "Scene (when no --input)";
  app.add_option("--dimension", o.dimension, "2 (x-y plane, z = 0) or 3")->check(CLI::IsMember({2, 3}))
      ->capture_default_str()->group(sc);
  app.add_option("--dp", o.dp, "Particle spacing [m]")->check(cli::positive())->capture_default_str()->group(sc);
  app.add_option("--h-factor", o.h_factor,
                 "Smoothing length h = h-factor * dp [1], above 0.5 (the support 2h must reach the nearest neighbour)")
      ->check(cli::positive())
      ->capture_default_str()->group(sc);
  app.add_option("--fluid-block", o.fluid_blocks,
                 "Fluid block \"x0 y0 [z0] x1 y1 [z1]\" [m], filled on the dp lattice; repeatable")->group(sc);
  app.add_option("--boundary-tank", o.boundary_tanks,
                 "Open-topped tank of dynamic boundary particles around the inner box \"x0 y0 [z0] x1 y1 [z1]\" "
                 "[m]; repeatable")->group(sc);
  app.add_option("--boundary-plate", o.boundary_plates,
                 "Filled block of dynamic boundary particles \"x0 y0 [z0] x1 y1 [z1]\" [m]; repeatable, "
                 "numbered from 0")->group(sc);
  app.add_option("--plate-motion", o.plate_motions,
                 "Prescribed motion of a plate \"index vx vy vz ax ay az f\": r = r0 + v t + A sin(2 pi f t) "
                 "[m/s, m, Hz]; repeatable")->group(sc);
  app.add_option("--wall-layers", o.wall_layers, "Layers of tank wall particles [1] (0: ceil(2h/dp))")
      ->check(cli::non_negative())->capture_default_str()->group(sc);
  app.add_option("--velocity", o.velocity, "Initial fluid velocity \"vx vy [vz]\" [m/s]")->capture_default_str()->group(sc);
  app.add_option("--temperature-C", o.temperature_C,
                 "Temperature of the scene's particles [degC]: with --material where heat conduction starts "
                 "from, else carried unchanged (their enthalpy then written as 0)")
      ->check(cli::celsius())->capture_default_str()->group(sc);
  app.add_option("--block-temperature-C", o.block_temperatures_C,
                 "Temperature of a fluid block [degC], one per --fluid-block in their order [default: "
                 "--temperature-C]; repeatable")
      ->check(cli::celsius())->group(sc);
  app.add_option("--wall-temperature-C", o.wall_temperature_C,
                 "Temperature of the tanks' and plates' particles [degC] [default: --temperature-C]")
      ->check(cli::celsius())->group(sc);
  app.add_option("--drop-height", o.drop_height,
                 "Fluid blocks start this far above their given position, against gravity [m]")
      ->check(cli::non_negative())->capture_default_str()->group(sc);
  app.add_option("--hydrostatic", o.hydrostatic,
                 "Start fluid blocks at hydrostatic density (rho_ref g depth below the block top) [bool]")
      ->capture_default_str()->group(sc);
  app.add_option("--domain", o.domain,
                 "Domain box \"x0 y0 [z0] x1 y1 [z1]\" [m]; a particle leaving it stops the run, or with "
                 "--outflow remove a fluid particle leaves the scene [default: the particles' box grown by "
                 "--domain-margin]")->group(sc);
  app.add_option("--domain-margin", o.domain_margin,
                 "Default domain: the particles' box grown by this fraction of its largest extent plus 4 h [1]")
      ->check(cli::non_negative())->capture_default_str()->group(sc);
  app.add_option("--outflow", o.outflow,
                 "A fluid particle that leaves the domain box: stop (the run stops, a blow-up) or remove (it leaves "
                 "the scene, as steel running off a substrate's edge falls away; the series count what left: "
                 "outflow_particles, outflow_mass and, with heat, outflow_enthalpy)")
      ->check(CLI::IsMember({"stop", "remove"}))->capture_default_str()->group(sc);

  auto* ph = "Physics";
  app.add_option("--rho-ref", o.rho_ref,
                 "Reference density [kg/m^3] (0: for a scene 1000, or with --material its density at --temperature-C; "
                 "the fluid particles' mean for --input)")
      ->check(cli::non_negative())->capture_default_str()->group(ph);
  app.add_option("--sound-speed", o.sound_speed, "Speed of sound c0 of the Tait equation of state [m/s]")
      ->check(cli::positive())->capture_default_str()->group(ph);
  app.add_option("--gravity", o.gravity, "Gravity \"gx gy [gz]\" [m/s^2] [default: -9.80665 along y in 2D, z in 3D]")
      ->group(ph);
  app.add_option("--kernel", o.kernel, "Smoothing kernel: wendland (C2) or cubic (spline)")
      ->check(CLI::IsMember({"wendland", "cubic"}))->capture_default_str()->group(ph);
  app.add_option("--alpha", o.alpha, "Monaghan artificial viscosity alpha [1] (the time step does not shrink as it grows: at alpha 1 the dam break needs --cfl 0.1)")->check(cli::non_negative())
      ->capture_default_str()->group(ph);
  app.add_option("--beta", o.beta, "Monaghan artificial viscosity beta [1]")->check(cli::non_negative())
      ->capture_default_str()->group(ph);
  app.add_option("--wall-viscosity-factor", o.wall_viscosity_factor,
                 "Multiplies the artificial viscosity between fluid and boundary particles [1] (DualSPHysics' "
                 "ViscoBoundFactor): 1 brakes fluid sliding along a wall as fluid brakes fluid; 0 leaves the "
                 "walls' pressure only, which keeps the dam break's column from clinging to its wall")
      ->check(cli::non_negative())->capture_default_str()->group(ph);
  app.add_option("--viscosity", o.viscosity, "Kinematic viscosity nu, Morris laminar term [m^2/s] (0: off)")
      ->check(cli::non_negative())->capture_default_str()->group(ph);
  app.add_option("--density-diffusion", o.density_diffusion,
                 "Density diffusion: none, molteni (Molteni & Colagrossi 2009) or fourtakas (Fourtakas et al. 2019)")
      ->check(CLI::IsMember({"none", "molteni", "fourtakas"}))->capture_default_str()->group(ph);
  app.add_option("--delta", o.delta, "Density diffusion coefficient delta [1]")->check(cli::non_negative())
      ->capture_default_str()->group(ph);

  auto* ht = "Heat (docs/sph.md#heat)";
  app.add_option("--material", o.material,
                 "Material file of the fluid (docs/materials.md): turns heat conduction on (the enthalpy method, "
                 "seed Eqs. 7-10), k(T) and c_p(T) from its tables [default: no heat]")
      ->check(CLI::ExistingFile)->group(ht);
  app.add_option("--wall-material", o.wall_material,
                 "Material file of the walls (boundary and fe_coupled particles) [default: --material]")
      ->check(CLI::ExistingFile)->group(ht);
  app.add_option("--enthalpy-model", o.enthalpy_model,
                 "H(T): seed (Eqs. 9-10, constant c_p,s / c_p,l) | tabulated (integrated c_p table)")
      ->check(CLI::IsMember({"seed", "tabulated"}))->capture_default_str()->group(ht);
  app.add_option("--wall-thermal", o.wall_thermal,
                 "Walls in the heat exchange: conducting (with their own material), insulated (k = 0) or fixed "
                 "(they conduct but keep their temperature)")
      ->capture_default_str()->group(ht);
  app.add_option("--thermal-dt-factor", o.thermal_dt_factor,
                 "C of the thermal time-step limit dt <= C rho c_p h^2/k [1], c_p = dH/dT (latent heat included)")
      ->check(cli::positive())->capture_default_str()->group(ht);
  app.add_option("--wall-conduction-interval", o.wall_conduction_interval,
                 "Multi-rate conduction: while the flow is solved, conduct between particles at rest (walls, rigid "
                 "solids) apart, every this long, by the time since [s] (capped by their thermal limit; also at each "
                 "snapshot and the end); their pairs with moving fluid stay in every step (0: every pair every step)")
      ->check(cli::non_negative())->capture_default_str()->group(ht);
  app.add_option("--conduction-correction", o.conduction_correction,
                 "Scale Eq. 8 by the inverse of its moment on the particles' simple lattice, so that it conducts "
                 "exactly on it (Eq. 8 alone: 3.7 % too little at h = 1.3 dp in 2D) [bool]; a seed input's lattice "
                 "spacing from its particles' median volume")
      ->capture_default_str()->group(ht);
  app.add_option("--probe", o.probes,
                 "Virtual thermocouple \"NAME:x,y,z\" [m]: the kernel-interpolated temperature there, a column "
                 "probe_NAME [K] of the run series (NaN where no particle reaches); repeatable")
      ->group(ht);
  app.add_option("--flow", o.flow,
                 "Solve the flow [bool]; false: heat alone, every particle held where it is (needs --material)")
      ->capture_default_str()->group(ht);

  auto* so = "Solidification (with --material and the flow; docs/sph.md#solidification)";
  app.add_option("--solidification", o.solidification,
                 "Let the fluid's phase set its viscosity, rigidity and reference density [bool]")
      ->capture_default_str()->group(so);
  app.add_option("--liquid-viscosity", o.liquid_viscosity,
                 "Kinematic viscosity of the liquid [m^2/s] (0: the material's mu column at max(T, T_l) over rho)")
      ->check(cli::non_negative())->capture_default_str()->group(so);
  app.add_option("--solid-viscosity", o.solid_viscosity,
                 "Kinematic viscosity of the solid pseudo-fluid, reached log-linearly in the solid fraction "
                 "[m^2/s] (0: h c0/(8 CFL), the largest whose explicit limit does not bind the step)")
      ->check(cli::non_negative())->capture_default_str()->group(so);
  app.add_option("--rigid-solid-fraction", o.rigid_solid_fraction,
                 "Particles at or above this solid fraction are rigid: held at rest, out of the momentum "
                 "solve, a wall to the flow [1], in (0, 1]")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->group(so);
  app.add_option("--shrinkage", o.shrinkage,
                 "Reference density from the material's rho(max(T, T_s)), so that freezing steel contracts "
                 "[bool]; false: the scene's --rho-ref")
      ->capture_default_str()->group(so);
  app.add_option("--cavitation-pressure", o.cavitation_pressure,
                 "Gauge pressure below which the melt is not pulled further and unfed shrinkage is void [Pa] "
                 "(default: -1 atm, absolute zero under one atmosphere)")
      ->capture_default_str()->group(so);
  app.add_option("--rest-speed", o.rest_speed,
                 "Heat-only stepping at rest: once no fluid particle is faster than this for --rest-steps steps, "
                 "the flow is set at rest and heat alone is stepped at the thermal time step, until a reference "
                 "density moves by --rest-density-change [m/s] (0: off)")
      ->check(cli::non_negative())->capture_default_str()->group(so);
  app.add_option("--rest-steps", o.rest_steps, "Full steps under --rest-speed before heat-only stepping [1]")
      ->check(cli::positive())->capture_default_str()->group(so);
  app.add_option("--rest-density-change", o.rest_density_change,
                 "Relative change of a particle's reference density since the rest that returns to full physics [1]")
      ->check(cli::positive())->capture_default_str()->group(so);

  auto* ts = "Time stepping and stability";
  app.add_option("--integrator", o.integrator,
                 "verlet (one force evaluation per step), symplectic (two) or auto: verlet, symplectic with "
                 "solidification (Verlet's leapfrog step grows the viscous diffusion of the mushy zone)")
      ->check(CLI::IsMember({"auto", "verlet", "symplectic"}))->capture_default_str()->group(ts);
  app.add_option("--verlet-correction-every", o.verlet_correction_every,
                 "Steps between Verlet's first-order correction steps [1]")->check(cli::positive())
      ->capture_default_str()->group(ts);
  app.add_option("--cfl", o.cfl, "CFL number on the force and acoustic-viscous criteria [1]")
      ->check(cli::positive())->capture_default_str()->group(ts);
  app.add_option("--reorder-every", o.reorder_every,
                 "Steps between reorders of the particles along the Morton curve [1] (0: never)")
      ->check(cli::non_negative())->capture_default_str()->group(ts);
  app.add_option("--cells-per-support", o.cells_per_support,
                 "Neighbour-grid cells per kernel support 2h [1]: 1 (cells of side 2h, fastest with the vector pair loop), 2 (side h), 3 or 4")
      ->check(CLI::Range(1, 4))->capture_default_str()->group(ts);
  app.add_option("--pair-loop", o.pair_loop,
                 "Build of the pair loop: auto (the widest this processor runs), baseline (SSE2), avx2 or "
                 "avx512. The builds differ in the last bits; machines running the same build give "
                 "bitwise-equal results")
      ->capture_default_str()->group(ts);
  app.add_option("--max-density-deviation", o.max_density_deviation,
                 "Blow-up guard: stop when |rho/rho_ref - 1| exceeds this [1]")->check(cli::positive())
      ->capture_default_str()->group(ts);
  app.add_option("--dt-floor", o.dt_floor, "Blow-up guard: stop when dt falls below this [s]")
      ->check(cli::positive())->capture_default_str()->group(ts);

  auto* fe = "FE solid (hybrid: a seed input with a mesh and --material)";
  app.add_option("--fe-solid", o.fe_solid,
                 "Solve the FE solid around the particle region with the particles (the hybrid stage): auto (on for "
                 "a seed checkpoint with a mesh and --material), on, or off (the seed's FE-coupled particles are walls "
                 "at their seed temperature)")
      ->check(CLI::IsMember({"auto", "on", "off"}))->capture_default_str()->group(fe);
  app.add_option("--fe-dt", o.fe_dt, "FE time step, and the coupling's: the particles sub-step to each [s]")
      ->check(cli::positive())->capture_default_str()->group(fe);
  app.add_option("--fe-radiation-tags", o.fe_radiation_tags,
                 "Boundary tags that radiate (FE faces, and the particle region's faces from the particles)")
      ->capture_default_str()->group(fe);
  app.add_option("--fe-emissivity", o.fe_emissivity, "Emissivity of the radiating faces [1]")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->group(fe);
  app.add_option("--fe-ambient-C", o.fe_ambient_C, "Temperature the faces radiate to [degC]")
      ->capture_default_str()->group(fe);
  app.add_option("--fe-contact-tags", o.fe_contact_tags, "Boundary tags in contact with the grips")
      ->capture_default_str()->group(fe);
  app.add_option("--fe-contact-h", o.fe_contact_h, "Grip contact heat transfer coefficient [W/(m^2 K)]")
      ->check(cli::non_negative())->capture_default_str()->group(fe);
  app.add_option("--fe-grip-C", o.fe_grip_C, "Grip temperature [degC]")->capture_default_str()->group(fe);

  auto* rc = "Run control";
  app.add_option("--end-time", o.end_time, "Simulated time to reach [s]")->check(cli::non_negative())
      ->capture_default_str()->group(rc);
  app.add_option("--max-steps", o.max_steps, "Stop at this step number [1] (0: no limit)")
      ->check(cli::non_negative())->capture_default_str()->group(rc);
  app.add_option("--snapshot-interval", o.snapshot_interval, "Snapshot every this much simulated time [s] (0: off)")
      ->check(cli::non_negative())->capture_default_str()->group(rc);
  app.add_option("--snapshot-every", o.snapshot_every, "Snapshot every this many steps [1] (0: off)")
      ->check(cli::non_negative())->capture_default_str()->group(rc);
  app.add_option("--series-every", o.series_every, "Steps between rows of the run series [1]")
      ->check(cli::positive())->capture_default_str()->group(rc);
  app.add_option("--threads", o.threads, "OpenMP threads [1] (0: OpenMP's default); results do not depend on it")
      ->check(cli::non_negative())->capture_default_str()->group(rc);
  app.add_option("--timing", o.timing,
                 "Write this run's wall-clock figures (steps, pairs, wall time, throughputs, threads) to this CSV; "
                 "kept out of the checkpoint so that equal runs give identical files [default: none]")
      ->group(rc);
}

}  // namespace solidus::sph
