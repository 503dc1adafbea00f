// overtop: run, compare and check SPH presets, or watch one in a window (gui). Exit codes:
// 0 done, 1 run failed, 2 bad input (command line, preset, --set, output folder, gui script),
// 3 gui without a display, 130 interrupted by Ctrl-C (SIGINT), 143 by SIGTERM.
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

#ifdef OVERTOP_HAS_MPI
#include "app/cluster/mpi_session.h"
#include "app/cluster/spread_compare.h"
#endif
#include "app/compare/plan.h"
#include "app/compare/run.h"
#ifdef OVERTOP_HAS_GUI
#include "app/gui/session.h"
#include "app/gui/window.h"
#endif
#include "app/run/interrupt.h"
#include "app/preset/json_reader.h"
#include "app/preset/preset_loader.h"
#include "app/run/profile_table.h"
#include "app/run/run_case.h"
#include "app/run/run_folder.h"

namespace {

using namespace overtop::app;

constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNoDisplay = 3;

// 128 + the signal, as a shell reports a process killed by it; SIGINT when the flag was set otherwise.
int exit_interrupted() { return 128 + (interrupt_signal() ? interrupt_signal() : SIGINT); }

// Idle OpenMP threads must sleep, not spin: two cores are shared with llvmpipe and x264
// (DESIGN §3). But a step is a dozen parallel regions back to back, and a thread put to sleep at
// the end of each was woken for the next one: 15 % of a two-thread step (docs/performance.md).
// So a thread spins about 0.1 ms (libgomp's 10 000 spins) before it sleeps. libgomp reads both
// once, before main, so set them and re-execute.
void ensure_passive_openmp(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY")) return;
  setenv("OMP_WAIT_POLICY", "passive", 1);
  setenv("GOMP_SPINCOUNT", "10000", 0);  // a user's own spin count stays
  execv("/proc/self/exe", argv);  // returns only on failure: then carry on as we are
}

// How `compare` runs under mpirun with more than one rank; empty `run`: in this process alone.
struct Spread {
  int rank = 0;
  std::function<CompareOutcome(const ComparePlan&, const CompareOptions&)> run;
};

int exit_code(RunStatus status) {
  switch (status) {
    case RunStatus::Completed: return 0;
    case RunStatus::Interrupted: return exit_interrupted();
    case RunStatus::Failed: return kExitFailed;
  }
  return kExitFailed;
}

int check_presets(const std::vector<std::string>& files, const std::vector<std::string>& sets) {
  const ImmediateInterrupts immediate;  // check writes nothing: Ctrl-C ends it where it is
  int bad = 0;
  for (const std::string& f : files) {
    LoadResult r = load_preset(f, sets);
    if (r.ok()) {
      std::cout << f << ": ok (" << r.preset->spec.name << ")\n";
      std::cerr << format_warnings(r.warnings);
    } else {
      std::cerr << format_problems(r.problems);
      ++bad;
    }
  }
  return bad ? kExitBadInput : 0;
}

int run_preset(const std::string& file, const std::vector<std::string>& sets, const RunOptions& options) {
  LoadResult r = [&] {
    const ImmediateInterrupts immediate;  // nothing written yet; its data files may be large
    return load_preset(file, sets);
  }();
  if (!r.ok()) {
    std::cerr << format_problems(r.problems);
    return kExitBadInput;
  }
  std::cerr << format_warnings(r.warnings);
  RunOutcome outcome;
  try {
    outcome = run_case(*r.preset, options);
  } catch (const RunFolderError& e) {
    std::cerr << "overtop: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "overtop: run failed: " << e.what() << "\n";
    return kExitFailed;
  }
  if (!options.quiet || outcome.status != RunStatus::Completed)
    std::cerr << "overtop: " << status_name(outcome.status) << (outcome.message.empty() ? "" : ": ")
              << outcome.message << "; results in " << outcome.folder.string() << "\n";
  if (options.profile) std::cout << format_profile_table(outcome.profile) << std::flush;
  return exit_code(outcome.status);
}

// Under mpirun every rank plans the same compare; rank 0 alone speaks (`speaks`).
int compare_preset(const CompareRequest& request, const CompareOptions& options, const Spread& spread) {
  const bool speaks = spread.rank == 0;
  ComparePlanResult planned = [&] {
    const ImmediateInterrupts immediate;  // nothing written yet
    return plan_compare(request);
  }();
  if (!planned.ok()) {
    if (speaks) std::cerr << format_problems(planned.problems);
    return kExitBadInput;
  }
  if (speaks) std::cerr << format_warnings(planned.warnings);
  CompareOutcome outcome;
  try {
    outcome = spread.run ? spread.run(*planned.plan, options) : run_compare(*planned.plan, options);
  } catch (const RunFolderError& e) {
    if (speaks) std::cerr << "overtop: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "overtop: compare failed: " << e.what() << "\n";
    return kExitFailed;
  }
  if (!speaks) return exit_code(outcome.status);
  if (!options.quiet || outcome.status != RunStatus::Completed)
    std::cerr << "overtop: compare " << status_name(outcome.status) << (outcome.message.empty() ? "" : ": ")
              << outcome.message << "; results in " << outcome.folder.string() << "\n";
  return exit_code(outcome.status);
}

#ifdef OVERTOP_HAS_GUI
int gui(const GuiOptions& options) {
  GuiOutcome outcome;
  try {
    outcome = run_gui(options);
  } catch (const NoDisplayError& e) {
    std::cerr << "overtop gui: " << e.what() << "; `overtop run PRESET` renders the same frames headless into a video\n";
    return kExitNoDisplay;
  } catch (const std::exception& e) {
    std::cerr << "overtop gui: " << e.what() << "\n";
    return kExitFailed;
  }
  if (!outcome.message.empty()) {
    std::cerr << outcome.message;
    if (outcome.message.back() != '\n') std::cerr << "\n";
  }
  if (outcome.exit_code == 0 && interrupt_flag().load()) return exit_interrupted();
  return outcome.exit_code;
}
#endif

std::string command_line(int argc, char** argv) {
  std::string line = "overtop";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = a.find_first_of(" \t'\"$`\\*?;&|<>(){}[]") == std::string::npos && !a.empty();
    line += " " + (plain ? a : "'" + a + "'");
  }
  return line;
}

}  // namespace

int main(int argc, char** argv) {
  ensure_passive_openmp(argv);
  install_interrupt_handler();  // before any thread starts, so every thread inherits it
  Spread spread;
#ifdef OVERTOP_HAS_MPI
  MpiSession mpi(&argc, &argv);
  if (mpi.spread()) {
    spread.rank = mpi.rank();
    spread.run = [&mpi](const ComparePlan& plan, const CompareOptions& o) { return run_compare_spread(plan, o, mpi); };
  }
#endif

  CLI::App app{"Overtop: SPH simulation of coastal free-surface flows, rendered headless"};
  app.require_subcommand(1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("overtop: ") + e.what() + "; see overtop --help\n";
  });
  app.set_version_flag("--version", std::string("overtop ") + OVERTOP_VERSION);

  std::vector<std::string> sets;
  int threads = 0;
  RunOptions options;
  std::string out_dir;

  CLI::App* run = app.add_subcommand("run", "Run a preset into a run folder (out/<name>/)");
  std::string preset;
  std::string resume_dir;
  CLI::Option* preset_option = run->add_option("preset", preset, "Preset JSON file (see cases/)");
  CLI::Option* out_option = run->add_option("--out", out_dir, "Run folder (default out/<name>/, numbered if it exists)");
  CLI::Option* overwrite_option =
      run->add_flag("--overwrite", options.overwrite, "Allow --out to name a folder that is not empty");
  CLI::Option* resume_option = run->add_option(
      "--resume", resume_dir,
      "Continue the stopped run in this run folder from its restart.bin (preset: the folder's resolved.json); "
      "with --set duration=T, longer than the run's, a stopped or completed run goes on to T");
  resume_option->excludes(out_option)->excludes(overwrite_option);
  run->add_option("--set", sets, "Override a preset value: key.path=value (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 256));
  run->add_flag("--quiet", options.quiet, "No progress line");
  run->add_flag("--profile", options.profile, "Print wall seconds per solver stage at the end (also in summary.json)");

  CLI::App* check = app.add_subcommand("check", "Validate presets; print every problem; run nothing");
  std::vector<std::string> check_files;
  check->add_option("presets", check_files, "Preset JSON files")->required();
  check->add_option("--set", sets, "Override a preset value: key.path=value (repeatable)");

  CLI::App* compare = app.add_subcommand(
      "compare", "Run a preset with surface viscosity off and on (or a sweep) side by side into out/<name>-compare/");
  CompareRequest request;
  CompareOptions compare_options;
  std::string compare_preset_file, nu_s, sweep;
  compare->add_option("preset", compare_preset_file, "Preset JSON file (see cases/)")->required();
  compare->add_option("--out", out_dir, "Compare folder (default out/<name>-compare/, numbered if it exists)");
  compare->add_flag("--overwrite", compare_options.overwrite, "Allow --out to name a folder that is not empty");
  CLI::Option* nu_s_option =
      compare->add_option("--nu-s", nu_s, "One member per surface viscosity ν_S [m²/s], e.g. 0,0.0005,0.002 (0: off)");
  CLI::Option* sweep_option =
      compare->add_option("--sweep", sweep, "One member per value of a preset key: key.path=v1,v2,...");
  nu_s_option->excludes(sweep_option);
  compare->add_option("--set", sets, "Override a preset value in every member: key.path=value (repeatable)");
  compare->add_option("--threads", threads, "OpenMP threads in all (default: all cores)")->check(CLI::Range(1, 256));
  compare->add_option("--parallel", compare_options.parallel,
                      "Members advanced at the same time (default: one per thread)")
      ->check(CLI::Range(1, 256));
  compare->add_flag("--quiet", compare_options.quiet, "No progress line");

#ifdef OVERTOP_HAS_GUI
  CLI::App* gui_command = app.add_subcommand("gui", "Watch a preset in a window: play, pause, change the view, toggle surface viscosity");
  GuiOptions gui_options;
  std::string gui_script;
  gui_command->add_option("preset", gui_options.preset, "Preset JSON file to open (optional)");
  gui_command->add_option("--set", sets, "Override a preset value: key.path=value (repeatable)");
  gui_command->add_option("--script", gui_script, "Play UI actions from FILE, one a line (README: gui)");
  gui_command->add_option("--width", gui_options.width, "Window width in pixels, panels included")->check(CLI::Range(480, 7680));
  gui_command->add_option("--height", gui_options.height, "Window height in pixels")->check(CLI::Range(240, 4320));
  gui_command->add_option("--threads", threads, "OpenMP threads (default: all cores)")->check(CLI::Range(1, 256));
#endif

  // CLI11 would call a word that is no subcommand a missing subcommand; name it instead.
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  if (argc > 1 && argv[1][0] != '-' && std::find(names.begin(), names.end(), argv[1]) == names.end()) {
    const std::string suggestion = closest_key(argv[1], names);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    std::cerr << "overtop: unknown command " << json_quoted(argv[1]) << "; expected one of " << list
              << (suggestion.empty() ? "" : " (did you mean " + suggestion + "?)") << "; see overtop --help\n";
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with code 0; every other is bad input (README: exit 2),
    // not CLI11's own codes (105, 106, 109 …).
    return app.exit(e) == 0 ? 0 : kExitBadInput;
  }
  if (spread.run && !*compare) {  // one run on N ranks would be N runs of the same thing
    if (spread.rank == 0)
      std::cerr << "overtop: under mpirun only `compare` spreads over the ranks (its members); start `"
                << app.get_subcommands().front()->get_name() << "` without mpirun\n";
    return kExitBadInput;
  }
  if (threads > 0) omp_set_num_threads(threads);
  if (!out_dir.empty()) options.out = out_dir;

  if (*compare) {
    request.preset_file = compare_preset_file;
    request.sets = sets;
    if (*nu_s_option) request.nu_s = nu_s;
    if (*sweep_option) request.sweep = sweep;
    if (!out_dir.empty()) compare_options.out = out_dir;
    compare_options.threads = threads;
    compare_options.command = command_line(argc, argv);
    return compare_preset(request, compare_options, spread);
  }

#ifdef OVERTOP_HAS_GUI
  if (*gui_command) {
    gui_options.sets = sets;
    if (!gui_script.empty()) gui_options.script = gui_script;
    return gui(gui_options);
  }
#endif
  if (*check) return check_presets(check_files, sets);
  if (*run) {
    if (!*resume_option && !*preset_option) {
      std::cerr << "overtop: preset is required; see overtop --help\n";
      return kExitBadInput;
    }
    if (*resume_option) {
      options.resume = resume_dir;
      if (!*preset_option) preset = (std::filesystem::path(resume_dir) / "resolved.json").string();
    }
    return run_preset(preset, sets, options);
  }
  return kExitBadInput;
}
