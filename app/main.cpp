// `rstation`: the command line. CLI11 is included here only (it is slow to compile).
#include "app/commands.hpp"
#include "app/render_commands.hpp"
#include "app/dynamics_command.hpp"
#include "app/report_command.hpp"
#include "app/gears_command.hpp"
#include "app/exchange_command.hpp"
#include "app/cad_command.hpp"
#include "app/workspace_command.hpp"
#include "app/interference_command.hpp"
#include "app/edit_command.hpp"
#include "app/size_command.hpp"
#include "app/simulate_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace {

/// Adds the scene argument, --set and --json every scene command takes.
void addSceneOptions(CLI::App* cmd, rs::app::SceneOptions& o) {
  cmd->add_option("scene", o.scene, "scene file (YAML)")->required();
  cmd->add_option("--set", o.sets, "MODULE=LEVEL: run a module at kinematic, high, intermediate or low level");
  cmd->add_flag("--json", o.json, "print one JSON object");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"RStation: a workbench for designing robots"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "rstation 0.1.0");

  rs::app::SceneOptions info_opts, check_opts;
  rs::app::FkOptions fk_opts;
  rs::app::IkCommandOptions ik_opts;

  auto* info = cli.add_subcommand("info", "modules, counts per level, loops and degrees of freedom");
  addSceneOptions(info, info_opts);
  auto* check = cli.add_subcommand("check", "load and compile a scene and every motion it names (joints, speed and position limits); exit 0 when sound");
  addSceneOptions(check, check_opts);

  auto* fk = cli.add_subcommand("fk", "forward kinematics: poses of frames for given joint coordinates");
  addSceneOptions(fk, fk_opts);
  fk->add_option("--q", fk_opts.q, "joint coordinates: all or the independent ones in the order `info` lists (rad, m), or \"NAME=VALUE ...\" by joint name (the rest at the assembly pose)");
  fk->add_flag("--deg", fk_opts.deg, "angles in degrees");
  fk->add_option("--frame", fk_opts.frame, "one frame (link, link.port, gateway or module.gateway); default every frame");

  auto* ik = cli.add_subcommand("ik", "inverse kinematics of a frame to a target pose");
  addSceneOptions(ik, ik_opts);
  ik->add_option("--frame", ik_opts.frame, "frame to move (link, link.port, gateway or module.gateway)")->required();
  ik->add_option("--target", ik_opts.target,
                 "\"x y z roll pitch yaw\" (m, rad; deg with --deg), as fk prints it; \"x y z\" with the position only")
      ->required();
  ik->add_option("--seed", ik_opts.seed, "starting coordinates, as --q (default: the assembly configuration)");
  ik->add_flag("--position-only", ik_opts.position_only,
               "reach the position, leave the orientation free (the default when the chain to the frame has fewer than 6 DoF)");
  ik->add_flag("--full-pose", ik_opts.full_pose, "reach position and orientation even on a chain of fewer than 6 DoF");
  ik->add_flag("--deg", ik_opts.deg, "angles in degrees");
  ik->add_option("--restarts", ik_opts.restarts, "random restarts allowed (default 50)");

  rs::app::DynamicsOptions dyn_opts;
  auto* dyn = cli.add_subcommand("dynamics", "inverse dynamics along a motion, on the main joints at every level");
  addSceneOptions(dyn, dyn_opts);
  dyn->add_option("--motion", dyn_opts.motion, "a motion the scene names");
  dyn->add_option("--traj", dyn_opts.traj, "CSV: t, then one column per joint (NAME or NAME_deg)");
  dyn->add_option("--profile", dyn_opts.profile, "YAML: point-to-point segments with quintic time scaling");
  dyn->add_option("--level", dyn_opts.level, "every module at this level (then --set)");
  dyn->add_option("--samples", dyn_opts.samples, "evenly spaced samples (default 101)");
  dyn->add_option("--payload", dyn_opts.payload,
                  "carry this payload of the scene (`payloads:`) over the whole motion, or none, instead of what the motion names");
  dyn->add_option("--csv", dyn_opts.csv,
                 "write \"t [s]\", then q_, qd_, qdd_, tau_ per main joint (tau_motor_ per motor), each header \"NAME [UNIT]\"");

  rs::app::RenderCommandOptions render_opts;
  auto* render = cli.add_subcommand("render", "draw the scene at a pose (or a sequence of poses) to PNG");
  addSceneOptions(render, render_opts);
  render->add_option("--q", render_opts.q,
                     "joint coordinates as fk's --q (by position or NAME=VALUE); \"a b c; d e f\" for a numbered sequence");
  render->add_flag("--deg", render_opts.deg, "angles in degrees");
  render->add_option("--camera", render_opts.camera,
                     "iso, front, side, top (fitted to the scene) or \"ex ey ez tx ty tz [ux uy uz]\" (default iso)");
  render->add_option("--size", render_opts.size, "WIDTHxHEIGHT in pixels (default 1280x720)");
  render->add_option("--show", render_opts.show, "frames, ports, labels, legend (comma-separated)");
  render->add_option("--color-by", render_opts.color_by, "module or level (default module)");
  render->add_option("--highlight", render_opts.highlight, "links drawn in red (full names, comma-separated)");
  render->add_flag("--stand-in", render_opts.stand_in, "draw a procedural shape for a mesh that cannot be loaded");
  render->add_flag("--no-grid", render_opts.no_grid, "leave out the ground grid");
  render->add_flag("--opaque", render_opts.opaque, "main links at the low level opaque (default: X-ray over their gear trains)");
  render->add_option("--samples", render_opts.samples, "multisampling samples (default 4; 0: none)");
  render->add_option("-o,--output", render_opts.output, "PNG file (OUT_0000.png, ... for a sequence)")->required();
  render->add_option("--motion", render_opts.motion, "a motion the scene names: a numbered PNG sequence along it");
  render->add_option("--frames", render_opts.frames, "frames along the motion (default 30 per second)");
  render->add_option("--level", render_opts.level, "every module at this level (then --set)");

  rs::app::PlotCommandOptions plot_opts;
  auto* plot = cli.add_subcommand("plot", "line plot of CSV columns to PNG");
  plot->add_option("csv", plot_opts.csv, "CSV file: a header row (\"t [s]\", ...), then numbers")->required();
  plot->add_option("--y", plot_opts.y, "columns to plot, comma-separated")->required();
  plot->add_option("--y2", plot_opts.y2, "columns for a second panel below, comma-separated");
  plot->add_option("--x", plot_opts.x, "abscissa column (default t)");
  plot->add_option("--title", plot_opts.title, "figure title");
  plot->add_option("--size", plot_opts.size, "WIDTHxHEIGHT in pixels (default 800x500)");
  plot->add_flag("--json", plot_opts.json, "print one JSON object");
  plot->add_option("-o,--output", plot_opts.output, "PNG file")->required();

  rs::app::SceneOptions gears_opts;
  auto* gears = cli.add_subcommand("gears", "gear loops: carriers, joints and coefficients; actuated-to-main coupling");
  addSceneOptions(gears, gears_opts);

  rs::app::InterferenceOptions interference_opts;
  auto* interference =
      cli.add_subcommand("interference", "clearance of every pair of bodies that may not touch, at a pose or along a motion");
  addSceneOptions(interference, interference_opts);
  interference->add_option("--q", interference_opts.q, "pose as fk's --q: by position or NAME=VALUE (default: assembly)");
  interference->add_flag("--deg", interference_opts.deg, "--q angles in degrees");
  interference->add_option("--motion", interference_opts.motion, "a motion the scene names, checked densely");
  interference->add_option("--margin", interference_opts.margin,
                           "design margin [m]: closer pairs are reported (default " +
                               std::to_string(static_cast<int>(rs::kDefaultDesignMargin * 1000 + 0.5)) +
                               " mm, as the editor and the report)");
  interference->add_option("--allow", interference_opts.allow, "LINK_A:LINK_B may touch (repeatable)");
  interference->add_option("-o,--output", interference_opts.output, "PNG of the pose, offending links red");
  interference->add_option("--size", interference_opts.size, "image size WxH (default 800x600)");

  rs::app::WorkspaceCommandOptions ws_opts;
  auto* ws = cli.add_subcommand("workspace", "reachable set of a frame by sampling: volume, reach, manipulability, singular surfaces");
  addSceneOptions(ws, ws_opts);
  ws->add_option("--frame", ws_opts.frame, "frame to sample (link or link.port; default: the tool port of the last link)");
  ws->add_option("--samples", ws_opts.samples, "configurations drawn (default 1000000)");
  ws->add_option("--voxel", ws_opts.voxel, "voxel edge [m] (default: reach / 64)");
  ws->add_option("--threads", ws_opts.threads, "worker threads (default: every core)");
  ws->add_option("--seed", ws_opts.seed, "sampling seed (default 1)");
  ws->add_option("--level", ws_opts.level, "every module at this level (default kinematic; then --set)");
  ws->add_option("--size", ws_opts.size, "picture size WIDTHxHEIGHT (default 1600x1200)");
  ws->add_flag("--exclude-self-collision", ws_opts.exclude_self_collision,
              "drop samples where bodies that may not touch overlap (FCL, as rstation interference)");
  ws->add_option("-o,--output", ws_opts.output, "PNG: iso view and three sections, coloured by manipulability");

  rs::app::ImportCommandOptions import_opts;
  auto* import_cmd = cli.add_subcommand("import", "URDF to a scene file (one module, the high level; low when mimic joints become belts)");
  import_cmd->add_option("urdf", import_opts.urdf, "URDF file")->required();
  import_cmd->add_option("-o,--output", import_opts.output, "scene file to write (YAML)")->required();
  import_cmd->add_option("--package-path", import_opts.package_paths,
                         "directory searched for package:// and relative meshes (repeatable)");
  import_cmd->add_flag("--allow-missing-meshes", import_opts.allow_missing_meshes, "a mesh not found only warns");
  import_cmd->add_flag("--accept-unphysical-inertia", import_opts.accept_unphysical_inertia,
                       "an inertia that is not physical only warns (published data, as inertia_check: warn)");
  import_cmd->add_option("--flange", import_opts.flange,
                         "link of the flange gateway (default: the end of the longest chain not on a gripper)");

  rs::app::ExportCommandOptions export_opts;
  auto* export_cmd = cli.add_subcommand("export", "the compiled tree to URDF or MJCF; lists what the format cannot hold");
  addSceneOptions(export_cmd, export_opts);
  export_cmd->add_option("--format", export_opts.format, "urdf or mjcf")->required();
  export_cmd->add_option("--level", export_opts.level, "every module at this level (default high; then --set)");
  export_cmd->add_option("-o,--output", export_opts.output, "file to write")->required();

  rs::app::ImportCadOptions cad_opts;
  auto* import_cad = cli.add_subcommand(
      "import-cad", "a STEP or IGES part: its solids, unit and exact mass properties from the B-rep; its triangles as binary STL");
  import_cad->add_option("part", cad_opts.input, "STEP (.step, .stp) or IGES (.iges, .igs) file")->required();
  import_cad->add_option("-o,--output", cad_opts.output, "binary STL to write, in metres (every solid at its placement)");
  import_cad->add_option("--density", cad_opts.density, "density [kg/m³] for the masses (default 1000)");
  import_cad->add_option("--deflection", cad_opts.deflection,
                         "largest distance of the triangles from the surface [m] (default: a thousandth of the part's diagonal)");
  import_cad->add_option("--angle", cad_opts.angle_deg, "largest angle between the surface normals along a triangle edge [deg] (default 20)");
  import_cad->add_flag("--split", cad_opts.split, "one STL per solid (an assembly's parts): MESH_1.stl, MESH_2.stl, ...");
  import_cad->add_flag("--json", cad_opts.json, "print one JSON object");

  rs::app::ReportOptions report_opts;
  auto* report = cli.add_subcommand("report", "the analysis report: pictures, torque plots per level, timing, CSVs");
  report->add_option("scene", report_opts.scene, "scene file (YAML)")->required();
  report->add_option("-o,--output", report_opts.output, "directory to write (default: report)");
  report->add_option("--motion", report_opts.motion, "a motion the scene names");
  report->add_option("--profile", report_opts.profile, "YAML point-to-point profile");
  report->add_option("--traj", report_opts.traj, "CSV of time and joint positions");
  report->add_option("--samples", report_opts.samples, "samples of the motion for the plots (default 201)");

  rs::app::SizeOptions size_opts;
  auto* size = cli.add_subcommand("size", "size motors, reducers and bearings per axis from the catalogue over a task set");
  addSceneOptions(size, size_opts);
  size->add_option("--motions", size_opts.motions, "motions the scene names, comma-separated (default: all of them, each once)");
  size->add_option("--duty", size_opts.duty, "duty cycle file: cycle: [{motion, repetitions, dwell}], required_life_h");
  size->add_option("--level", size_opts.level, "every module at this level (default intermediate; then --set)");
  size->add_option("--catalog", size_opts.catalog, "catalogue folder (default: the shipped assets/catalog)");
  size->add_option("--by", size_opts.by, "mass or cost: what the smallest passing pair minimises (default mass)");
  size->add_option("--step", size_opts.step, "seconds between dynamics samples (default 0.005)");
  size->add_option("-o,--output", size_opts.output, "folder for the pictures: torque–speed diagrams, ratio sweeps, bearing loads");

  rs::app::SimulateOptions sim_opts;
  auto* sim = cli.add_subcommand("simulate", "the virtual plant: the drives elastic from the catalogue, simulated along a motion under joint control");
  addSceneOptions(sim, sim_opts);
  sim->add_option("--motion", sim_opts.motion, "a motion the scene names")->required();
  sim->add_option("--controller", sim_opts.controller, "pd or computed-torque (default computed-torque)");
  sim->add_option("--ff-level", sim_opts.ff_level, "level of the feed-forward's inverse dynamics (default: the plant's own)");
  sim->add_option("--level", sim_opts.level, "every module at this level (then --set)");
  sim->add_option("--rate", sim_opts.rate, "controller rate [Hz] (default 1000)");
  sim->add_option("--duration", sim_opts.duration, "simulated time from the motion's start [s] (default: the motion and 0.5 s)");
  sim->add_option("--bandwidth", sim_opts.bandwidth, "PD bandwidth [Hz] (default 10)");
  sim->add_option("--tolerance", sim_opts.tolerance, "settling tolerance of the tool point [mm] (default 0.1)");
  sim->add_option("--frame", sim_opts.frame, "tool frame (default: as workspace's)");
  sim->add_flag("--rigid", sim_opts.rigid, "no elastic transmission (every level rigid)");
  sim->add_flag("--elastic-high", sim_opts.elastic_high, "drives of high-level modules elastic too");
  sim->add_option("--integrator", sim_opts.integrator, "rk4 (fixed step from the fastest mode, the default) or bdf (CVODE, for stiff plants)");
  sim->add_option("--rtol", sim_opts.rtol, "BDF relative tolerance (default 1e-8)");
  sim->add_option("--atol", sim_opts.atol, "BDF absolute tolerance of positions [rad, m] (default 1e-9; of rates: × --rate)");
  sim->add_option("--csv", sim_opts.csv, "write t, q, q_ref, motor, tau and the tool errors per sample");

  rs::app::ModesOptions modes_opts;
  auto* modes = cli.add_subcommand("modes", "natural frequencies and damping of the elastic drives at a pose, the motors held");
  addSceneOptions(modes, modes_opts);
  modes->add_option("--q", modes_opts.q, "pose as fk's --q (default: the assembly pose)");
  modes->add_flag("--deg", modes_opts.deg, "--q angles in degrees");
  modes->add_option("--motion", modes_opts.motion, "take the first pose of this motion");
  modes->add_option("--level", modes_opts.level, "every module at this level (then --set)");
  modes->add_flag("--elastic-high", modes_opts.elastic_high, "drives of high-level modules elastic too");
  modes->add_option("-o,--output", modes_opts.output,
                    "PNG: the first six mode shapes as exaggerated deformed poses; with --map, the frequency map");
  modes->add_option("--size", modes_opts.size, "size of each mode's picture WIDTHxHEIGHT (default 640x480; the map's 1200x900)");
  modes->add_option("--payload", modes_opts.payload, "carry this scene payload (default none)");
  modes->add_flag("--map", modes_opts.map,
                  "the first natural frequency over a grid of poses of two joints (the section through the base axis)");
  modes->add_option("--map-joints", modes_opts.map_joints, "J1,J2: the joints --map steps (default the second and third main joints)");
  modes->add_option("--map-grid", modes_opts.map_grid, "poses per joint of --map, within its limits (default 24)");

  rs::app::EditOptions edit_opts;
  auto* edit = cli.add_subcommand("edit", "the interactive workbench (a window; --headless: scripted, offscreen)");
  edit->add_option("scene", edit_opts.scene, "scene file (YAML) to open");
  edit->add_flag("--headless", edit_opts.headless, "no window: an offscreen (OSMesa) frame, input from --script");
  edit->add_option("--script", edit_opts.script, "scripted input, run frame by frame (headless or in the window)");
  edit->add_option("--screenshot", edit_opts.screenshot, "PNG of the last frame");
  edit->add_option("--size", edit_opts.size, "WIDTHxHEIGHT of the window or frame (default 1280x720)");
  edit->add_option("--frames", edit_opts.frames, "frames to run (then quit); benchmark with --report-fps");
  edit->add_option("--set", edit_opts.sets, "MODULE=LEVEL: set a module's level after opening (an undoable edit)");
  edit->add_flag("--report-fps", edit_opts.report_fps, "print frame-time statistics of the frames run");
  edit->add_flag("--orbit", edit_opts.orbit, "benchmark frames orbit the camera (headless or in the window): the viewport redrawn each frame");
  edit->add_option("--samples", edit_opts.samples, "viewport multisampling samples (default 4; 0: none)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "rstation: error: " << e.what() << "\n" << "run 'rstation --help' for usage\n";
    return rs::app::kBadInput;
  }

  if (*info) return rs::app::runInfo(info_opts, std::cout, std::cerr);
  if (*check) return rs::app::runCheck(check_opts, std::cout, std::cerr);
  if (*fk) return rs::app::runFk(fk_opts, std::cout, std::cerr);
  if (*ik) return rs::app::runIk(ik_opts, std::cout, std::cerr);
  if (*report) return rs::app::runReport(report_opts, std::cout, std::cerr);
  if (*render) return rs::app::runRender(render_opts, std::cout, std::cerr);
  if (*plot) return rs::app::runPlot(plot_opts, std::cout, std::cerr);
  if (*dyn) return rs::app::runDynamics(dyn_opts, std::cout, std::cerr);
  if (*gears) return rs::app::runGears(gears_opts, std::cout, std::cerr);
  if (*import_cmd) return rs::app::runImport(import_opts, std::cout, std::cerr);
  if (*export_cmd) return rs::app::runExport(export_opts, std::cout, std::cerr);
  if (*import_cad) return rs::app::runImportCad(cad_opts, std::cout, std::cerr);
  if (*interference) return rs::app::runInterference(interference_opts, std::cout, std::cerr);
  if (*ws) return rs::app::runWorkspace(ws_opts, std::cout, std::cerr);
  if (*edit) return rs::app::runEdit(edit_opts, std::cout, std::cerr);
  if (*size) return rs::app::runSize(size_opts, std::cout, std::cerr);
  if (*sim) return rs::app::runSimulate(sim_opts, std::cout, std::cerr);
  if (*modes) return rs::app::runModes(modes_opts, std::cout, std::cerr);
  return rs::app::kBadInput;
}
