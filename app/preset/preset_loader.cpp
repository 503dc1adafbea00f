#include "app/preset/preset_loader.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "app/io/csv_reader.h"
#include "app/preset/camera_view.h"
#include "app/preset/json_reader.h"
#include "app/preset/set_override.h"
#include "app/report/overtopping_report.h"
#include "render/colormap.h"
#include "solver/probes/probe.h"
#include "solver/probes/wave_gauge.h"
#include "solver/snapshot.h"
#include "solver/spec_check.h"
#include "solver/structure.h"

namespace overtop::app {
namespace {

using nlohmann::json;
using solver::Vec2;

const std::string kSetFile = "--set";

Vec2 vec(const Point& p) { return Vec2(p[0], p[1]); }

std::string point_text(const Point& p) {
  std::string text = "[";  // += rather than "[" + …: GCC 12 -Wrestrict false positive (bug 105329)
  text += fmt::format("{:.12g}", p[0]);  // 12 digits: no rounding noise (0.10500000000000001)
  text += ", ";
  text += fmt::format("{:.12g}", p[1]);
  return text + "]";
}

bool is_under(const std::string& pointer, const std::string& root) {
  return pointer == root || pointer.rfind(root + "/", 0) == 0;
}

// The pointers of problems already reported, to tell in O(log n) whether a later problem lies
// at, under or above one of them (a preset with 1e5 bad points would otherwise take minutes).
class ReportedPointers {
 public:
  explicit ReportedPointers(const std::vector<Problem>& problems) {
    for (const Problem& p : problems) pointers_.insert(p.pointer);
  }
  bool covers(const std::string& path) const {
    if (pointers_.count("")) return true;  // the whole document was refused
    for (std::size_t cut = path.size(); cut != std::string::npos && cut > 0; cut = path.rfind('/', cut - 1))
      if (pointers_.count(path.substr(0, cut))) return true;  // at or under a reported one
    const auto below = pointers_.lower_bound(path + "/");
    return below != pointers_.end() && below->rfind(path + "/", 0) == 0;  // above a reported one
  }

 private:
  std::set<std::string> pointers_;
};

// The same problem at many elements of one array (every point of a polyline, say) is shown for
// the first few elements and then counted, so the message stays readable and short.
std::vector<Problem> collapse_repeats(std::vector<Problem> problems) {
  constexpr std::size_t kShown = 5;
  auto group_of = [](const Problem& p) -> std::optional<std::string> {
    const std::size_t slash = p.pointer.rfind('/');
    if (slash == std::string::npos || slash + 1 == p.pointer.size()) return std::nullopt;
    if (!std::all_of(p.pointer.begin() + static_cast<std::ptrdiff_t>(slash) + 1, p.pointer.end(),
                     [](unsigned char c) { return std::isdigit(c) != 0; }))
      return std::nullopt;
    return p.file + '\n' + p.pointer.substr(0, slash) + '\n' + p.expected;
  };
  std::map<std::string, std::size_t> total, seen;
  for (const Problem& p : problems)
    if (auto g = group_of(p)) ++total[*g];
  std::vector<Problem> kept;
  for (Problem& p : problems) {
    const auto g = group_of(p);
    if (!g || total[*g] <= kShown + 1) {
      kept.push_back(std::move(p));
      continue;
    }
    const std::size_t n = ++seen[*g];
    if (n > kShown) continue;
    const std::string array = p.pointer.substr(0, p.pointer.rfind('/'));
    const std::string expected = p.expected;
    const std::string file = p.file;
    kept.push_back(std::move(p));
    if (n == kShown)
      kept.push_back({file, array, expected,
                      fmt::format("the same at {} more elements of this array (the first {} are above)",
                                  total[*g] - kShown, kShown)});
  }
  return kept;
}

// Problems the loader itself finds in a value it read (ranges that are not the solver's business).
void need(JsonObject& obj, std::string_view key, bool ok, const std::string& expected, double found) {
  if (!ok) obj.add_problem(key, expected, fmt::format("{}", found));
}

bool is_safe_name(const std::string& name) {
  if (name.empty() || name[0] == '.' || name.size() > 100) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  return true;
}

// One function per block; each reads exactly the keys DESIGN §4 (and cases/README.md) lists
// for it, so anything else is an unknown key.
void read_domain(JsonObject root, solver::CaseSpec& spec) {
  root.require("domain", "an object {\"min\": [x, y], \"max\": [x, y]} (m)");
  JsonObject domain = root.object("domain");
  domain.require("min", "[x, y] (m)");
  domain.require("max", "[x, y] (m)");
  spec.domain.min = vec(domain.point("min", {0.0, 0.0}));
  spec.domain.max = vec(domain.point("max", {0.0, 0.0}));
  std::vector<std::size_t> sides = root.choice_list("open_sides", {"left", "right", "top", "bottom"});
  for (std::size_t side : sides) {
    bool* flags[] = {&spec.open_sides.left, &spec.open_sides.right, &spec.open_sides.top, &spec.open_sides.bottom};
    *flags[side] = true;
  }
}

void read_geometry(JsonObject root, solver::CaseSpec& spec) {
  for (JsonObject wall : root.objects("walls")) {
    solver::WallSpec w;
    for (const Point& p : wall.points("points")) w.points.push_back(vec(p));
    w.layers = wall.integer("layers", w.layers);
    spec.walls.push_back(w);
  }
  root.require("fluid", "an array of fluid blocks [{\"box\": {...}} or {\"polygon\": [...]}, ...]");
  for (JsonObject block : root.objects("fluid")) {
    solver::FluidSpec f;
    if (block.has("box")) {
      JsonObject box = block.object("box");
      box.require("min", "[x, y] (m)");
      box.require("max", "[x, y] (m)");
      f.box = solver::Box{vec(box.point("min", {0.0, 0.0})), vec(box.point("max", {0.0, 0.0}))};
    }
    if (block.has("polygon"))
      for (const Point& p : block.points("polygon")) f.polygon.push_back(vec(p));
    spec.fluid.push_back(f);
  }
}

void read_solver(JsonObject root, solver::SolverSpec& s) {
  using namespace solver;
  JsonObject obj = root.object("solver");
  s.scheme = obj.choice("scheme", s.scheme, kSchemeNames);
  s.kernel = obj.choice("kernel", s.kernel, kKernelNames);
  s.h_over_dr0 = obj.number("h_over_dr0", s.h_over_dr0);
  s.integrator = obj.choice("integrator", s.integrator, kIntegratorNames);
  s.verlet_euler_every = obj.integer("verlet_euler_every", s.verlet_euler_every);
  s.cfl = obj.number("cfl", s.cfl);
  s.c0 = obj.number("c0", s.c0);
  s.rho0 = obj.number("rho0", s.rho0);
  s.nu_water = obj.number("nu_water", s.nu_water);
  s.dt_max = obj.number("dt_max", s.dt_max);
  JsonObject diffusion = obj.object("density_diffusion");
  s.density_diffusion.enabled = diffusion.boolean("enabled", s.density_diffusion.enabled);
  s.density_diffusion.delta = diffusion.number("delta", s.density_diffusion.delta);
  s.viscosity = obj.choice("viscosity", s.viscosity, kViscosityNames);
  s.alpha = obj.number("alpha", s.alpha);
  JsonObject ppe = obj.object("ppe");
  s.ppe.source = ppe.choice("source", s.ppe.source, kPpeSourceNames);
  s.ppe.mix = ppe.number("mix", s.ppe.mix);
  s.ppe.tolerance = ppe.number("tolerance", s.ppe.tolerance);
  s.ppe.max_iterations = ppe.integer("max_iterations", s.ppe.max_iterations);
  s.ppe.dirichlet_threshold = ppe.number("dirichlet_threshold", s.ppe.dirichlet_threshold);
  s.ppe.preconditioner = ppe.choice("preconditioner", s.ppe.preconditioner, kPreconditionerNames);
  s.ppe.free_surface = ppe.choice("free_surface", s.ppe.free_surface, kFreeSurfacePressureNames);
  JsonObject shifting = obj.object("shifting");
  s.shifting.enabled = shifting.boolean("enabled", s.shifting.enabled);
  s.shifting.coefficient = shifting.number("coefficient", s.shifting.coefficient);
  JsonObject correction = obj.object("kernel_correction");
  s.kernel_correction.enabled = correction.boolean("enabled", s.kernel_correction.enabled);
  s.kernel_correction.min_determinant = correction.number("min_determinant", s.kernel_correction.min_determinant);
}

void read_physics(JsonObject root, solver::CaseSpec& spec) {
  using namespace solver;
  JsonObject turbulence = root.object("turbulence");
  spec.turbulence.model = turbulence.choice("model", spec.turbulence.model, kTurbulenceNames);
  spec.turbulence.cs = turbulence.number("cs", spec.turbulence.cs);
  spec.turbulence.wall_damping = turbulence.choice("wall_damping", spec.turbulence.wall_damping, kWallDampingNames);
  spec.turbulence.van_driest_a = turbulence.number("van_driest_a", spec.turbulence.van_driest_a);

  SurfaceViscositySpec& sv = spec.surface_viscosity;
  JsonObject obj = root.object("surface_viscosity");
  sv.enabled = obj.boolean("enabled", sv.enabled);
  sv.nu = obj.optional_number("nu");
  sv.coefficient = obj.optional_number("coefficient");
  sv.reference_depth = obj.number("reference_depth", sv.reference_depth);
  sv.criterion = obj.choice("criterion", sv.criterion, kSurfaceCriterionNames);
  // "ramp_lattice" (issue 26) replaces the absolute "ramp"; then the resolved preset has no "ramp".
  // null, as `--set surface_viscosity.ramp_lattice=null` gives, is the same as absent.
  const bool lattice_off = obj.is_null("ramp_lattice");
  if (const std::optional<Point> lattice = lattice_off ? std::nullopt : obj.optional_point("ramp_lattice")) {
    if (obj.has("ramp")) {
      obj.add_problem("ramp_lattice", "\"ramp\" or \"ramp_lattice\", not both", "both");
      obj.point("ramp", {sv.ramp_full, sv.ramp_none});
    }
    sv.ramp_relative = true;
    sv.ramp_lattice_full = (*lattice)[0];
    sv.ramp_lattice_none = (*lattice)[1];
  } else {
    Point ramp = obj.point("ramp", {sv.ramp_full, sv.ramp_none});
    sv.ramp_full = ramp[0];
    sv.ramp_none = ramp[1];
  }
  sv.divergence_threshold = obj.number("divergence_threshold", sv.divergence_threshold);

  JsonObject wave = root.object("initial_wave");
  spec.initial_wave_amplitude = wave.number("amplitude", spec.initial_wave_amplitude);
  spec.initial_wave_length = wave.number("length", spec.initial_wave_length);
  spec.initial_wave_x0 = wave.number("x0", spec.initial_wave_x0);

  JsonObject metrics = root.object("metrics");
  spec.noise_window_start = metrics.number("noise_window_start", spec.noise_window_start);
}

void read_probes(JsonObject root, const std::filesystem::path& preset_dir, solver::CaseSpec& spec,
                 std::vector<ProbeReference>& references) {
  using solver::ProbeType;
  for (JsonObject obj : root.objects("probes")) {
    solver::ProbeSpec probe;
    obj.require("name", "a name (it names probes/<name>.csv)");
    probe.name = obj.string("name", "");
    if (!probe.name.empty() && !is_safe_name(probe.name))
      obj.add_problem("name", "a name of letters, digits, \"_\", \"-\" or \".\" (it names probes/<name>.csv)",
                      json_quoted(probe.name));
    obj.require("type", "one of \"surge_front\", \"pressure\", \"wave_gauge\", \"overtopping_gate\", \"runup\"");
    probe.type = obj.choice("type", ProbeType::Pressure, solver::kProbeTypeNames);
    const std::string a = "a " + std::string(solver::name_of(solver::kProbeTypeNames, probe.type)) + " probe";
    const bool at_point = probe.type == ProbeType::Pressure || probe.type == ProbeType::SurgeFront;
    const bool at_x = probe.type == ProbeType::WaveGauge || probe.type == ProbeType::OvertoppingGate;
    if (at_point) {
      obj.require("position", "[x, y] (m) for " + a);
      probe.position = vec(obj.point("position", {0.0, 0.0}));
    } else {
      obj.forbid("position", a + (at_x ? " takes \"x\"" : " takes neither \"position\" nor \"x\""));
    }
    if (probe.type == ProbeType::OvertoppingGate && spec.structure) {
      // At the crest's landward edge unless the preset says otherwise, so that a sweep of
      // structure.crest_height (which moves a sloping crest) keeps the gate on the crest.
      probe.x = obj.number("x", solver::crest_landward_edge(*spec.structure)[0]);
    } else if (at_x) {
      obj.require("x", "a number (m) for " + a + (probe.type == ProbeType::OvertoppingGate
                                                     ? " (or a \"structure\" block: x is then its crest's landward edge)"
                                                     : ""));
      probe.x = obj.number("x", 0.0);
    } else {
      obj.forbid("x", a + (at_point ? " takes \"position\"" : " takes neither \"position\" nor \"x\""));
    }
    if (probe.type == ProbeType::SurgeFront) probe.direction = obj.number("direction", probe.direction);
    else obj.forbid("direction", "only a surge_front probe takes it");
    if (obj.has("reference"))
      if (auto r = read_probe_reference(obj.object("reference"), probe.name, preset_dir)) references.push_back(std::move(*r));
    spec.probes.push_back(probe);
  }
}

// A paddle displacement series: CSV with a header line, columns time (s) and displacement of the
// face from rest (m); relative paths are taken from the preset's folder.
void read_paddle_file(JsonObject& obj, const std::filesystem::path& preset_dir, solver::WaveSpec& w) {
  std::filesystem::path path(w.file);
  if (path.is_relative()) path = preset_dir / path;
  const std::string expected = "a CSV file of two columns (time [s], displacement [m]) relative to the preset";
  CsvColumns csv;
  try {
    csv = read_csv_columns(path);
  } catch (const CsvError& e) {
    obj.add_problem("file", expected, json_quoted(w.file) + " (" + e.detail() + ")");
    return;
  }
  if (csv.header.size() != 2) {
    obj.add_problem("file", expected, json_quoted(w.file) + " (" + std::to_string(csv.header.size()) + " columns)");
    return;
  }
  w.file_time = csv.columns[csv.header[0]];
  w.file_displacement = csv.columns[csv.header[1]];
}

// DESIGN §4 `waves` and `damping_zone`, and the Mansard & Funke gauges.
void read_waves(JsonObject root, const std::filesystem::path& preset_dir, solver::CaseSpec& spec) {
  using solver::WaveType;
  solver::WaveSpec& w = spec.waves;
  JsonObject obj = root.object("waves");
  w.type = obj.choice("type", w.type, solver::kWaveTypeNames);
  if (w.type == WaveType::None) {
    for (const char* key : {"height", "period", "depth", "ramp_time", "absorption", "absorption_drift_time",
                            "paddle_x", "paddle_top", "paddle_layers", "start_time", "gamma", "seed",
                            "components", "frequency_range", "synthesis", "file"})
      obj.forbid(key, "no wavemaker without a \"type\"");
  } else {
    const bool spectral = w.type == WaveType::Jonswap;
    std::string kind = "\"";  // += : GCC 12 -Wrestrict false positive (bug 105329)
    kind += obj.string("type", "");
    kind += "\" waves";
    if (w.type != WaveType::File) {
      obj.require("height", spectral ? "Hm0 (m)" : "the wave height H (m)");
      w.height = obj.number("height", w.height);
    } else {
      obj.forbid("height", "\"file\" waves take the paddle motion from the file");
    }
    if (w.type == WaveType::Regular || spectral) {
      obj.require("period", spectral ? "the peak period Tp (s)" : "the period T (s)");
      w.period = obj.number("period", w.period);
    } else {
      obj.forbid("period", kind + " take no period");
    }
    obj.require("depth", "the still-water depth at the paddle (m)");
    w.depth = obj.number("depth", w.depth);
    obj.require("paddle_x", "the rest position of the paddle face (m)");
    w.paddle_x = obj.number("paddle_x", w.paddle_x);
    w.paddle_top = obj.number("paddle_top", w.paddle_top);
    w.paddle_layers = obj.integer("paddle_layers", w.paddle_layers);
    w.start_time = obj.number("start_time", w.start_time);
    if (w.type == WaveType::Regular || spectral) w.ramp_time = obj.number("ramp_time", w.ramp_time);
    else obj.forbid("ramp_time", kind + " take no ramp");
    w.absorption = obj.boolean("absorption", w.absorption);
    w.absorption_drift_time = obj.number("absorption_drift_time", w.absorption_drift_time);
    if (spectral) {
      w.gamma = obj.number("gamma", w.gamma);
      const int seed = obj.integer("seed", static_cast<int>(w.seed));
      need(obj, "seed", seed >= 0, "an integer >= 0", seed);
      w.seed = static_cast<std::uint64_t>(std::max(seed, 0));
      w.synthesis = obj.choice("synthesis", w.synthesis, solver::kWaveSynthesisNames);
      w.components = obj.integer("components", w.components);
      Point range = obj.point("frequency_range", {w.f_min_over_fp, w.f_max_over_fp});
      w.f_min_over_fp = range[0];
      w.f_max_over_fp = range[1];
    } else {
      for (const char* key : {"gamma", "seed", "components", "frequency_range", "synthesis"})
        obj.forbid(key, "only \"jonswap\" waves take it");
    }
    if (w.type == WaveType::File) {
      obj.require("file", "a CSV file of the paddle displacement (time [s], displacement [m])");
      w.file = obj.string("file", "");
      if (!w.file.empty()) read_paddle_file(obj, preset_dir, w);
    } else {
      obj.forbid("file", "only \"file\" waves take it");
    }
  }

  solver::DampingZoneSpec& z = spec.damping_zone;
  const bool zone = root.has("damping_zone");
  JsonObject dz = root.object("damping_zone");
  z.enabled = dz.boolean("enabled", zone);
  if (zone) {
    dz.require("from_x", "where the zone starts (m)");
    dz.require("to_x", "where it is strongest, the far end (m)");
  }
  z.from_x = dz.number("from_x", z.from_x);
  z.to_x = dz.number("to_x", z.to_x);
  z.strength = dz.number("strength", z.strength);

  solver::ReflectionAnalysisSpec& r = spec.reflection;
  JsonObject ra = root.object("reflection_analysis");
  std::vector<std::string> gauges;
  for (const solver::ProbeSpec& p : spec.probes)
    if (p.type == solver::ProbeType::WaveGauge) gauges.push_back(p.name);
  if (root.has("reflection_analysis")) ra.require("gauges", "three wave-gauge names");
  for (std::size_t g : ra.choice_list("gauges", gauges)) r.gauges.push_back(gauges[g]);
  r.from_t = ra.number("from_t", r.from_t);
  r.depth = ra.number("depth", r.depth);
}

// DESIGN §4 `structure`: the seawall the case builder lays as a wall polyline (cases/README.md).
void read_structure(JsonObject root, solver::CaseSpec& spec) {
  using solver::StructureKind;
  if (!root.has("structure")) return;
  JsonObject obj = root.object("structure");
  solver::StructureSpec s;
  obj.require("type", "\"vertical\" or \"sloping\"");
  s.kind = obj.choice("type", s.kind, solver::kStructureNames);
  obj.require("toe_x", "the x of the structure's toe (m)");
  s.toe_x = obj.number("toe_x", s.toe_x);
  obj.require("bed_level", "the y of the bed at the toe (m)");
  s.bed_level = obj.number("bed_level", s.bed_level);
  obj.require("crest_height", "the crest's height above still water Rc (m)");
  s.crest_height = obj.number("crest_height", s.crest_height);
  if (s.kind == StructureKind::SlopingWall) obj.require("slope", "cot(alpha) of the seaward face (3 for 1:3)");
  s.slope = obj.number("slope", s.slope);
  obj.require("crest_width", "the crest's horizontal width (m)");
  s.crest_width = obj.number("crest_width", s.crest_width);
  // Defaults to the fluid's still level, so that the resolved preset states the one the
  // structure and the run-up gauge use.
  s.still_water_level = obj.number("still_water_level", solver::still_water_level(spec));
  obj.require("basin_floor", "the y of the collection basin's floor (m)");
  s.basin_floor = obj.number("basin_floor", s.basin_floor);
  obj.require("basin_length", "the collection basin's length behind the landward drop (m)");
  s.basin_length = obj.number("basin_length", s.basin_length);
  spec.structure = s;
}

// Issue 25 `return_pump`: on by default in a case that measures overtopping into a basin (a
// structure and an overtopping_gate), so that the still water level holds; off otherwise.
void read_return_pump(JsonObject root, solver::CaseSpec& spec) {
  bool gate = false;
  for (const solver::ProbeSpec& p : spec.probes) gate = gate || p.type == solver::ProbeType::OvertoppingGate;
  const bool overtopping = gate && spec.structure && spec.structure->basin_length > 0.0;
  JsonObject obj = root.object("return_pump");
  solver::ReturnPumpSpec& pump = spec.return_pump;
  pump.enabled = obj.boolean("enabled", overtopping);
  const Point zone = obj.point("x", {pump.x_from, pump.x_to});
  pump.x_from = zone[0];
  pump.x_to = zone[1];
  if (obj.has("x") && !(zone[0] == 0.0 && zone[1] == 0.0) && !(zone[1] - zone[0] >= spec.dr0))
    obj.add_problem("x", "[from, to] with to - from at least dr0 (m, where the returned water lands), or [0, 0] for the default",
                    fmt::format("[{}, {}]", zone[0], zone[1]));
  if (pump.enabled && !spec.structure)
    obj.add_problem("enabled", "false, or a \"structure\" whose collection basin the pump empties", "true");
}

// The description's first clause (up to "; " or the end of its first sentence): what a caption
// under a frame has room for.
std::string first_clause(const std::string& text) {
  std::size_t end = text.size();
  for (const char* stop : {"; ", ". ", ": "}) end = std::min(end, text.find(stop));
  std::string clause = text.substr(0, end);
  if (!clause.empty() && clause.back() == '.') clause.pop_back();
  return clause;
}

void read_output(JsonObject root, const solver::CaseSpec& spec, OutputSpec& out) {
  const double duration = spec.duration;
  JsonObject obj = root.object("output");
  out.fps = obj.number("fps", out.fps);
  need(obj, "fps", out.fps > 0.0, "a number > 0 (frames per video second)", out.fps);
  out.playback = obj.number("playback", out.playback);
  need(obj, "playback", out.playback > 0.0, "a number > 0 (simulated seconds per video second)", out.playback);
  // The output instants drive snapshots, CSV rows and frames: at most a million. Blamed on fps
  // only when it asks for more than 1e4 per simulated second (an interval under 0.1 ms, a typo);
  // otherwise the duration is what is too long.
  constexpr double kMaxInstants = 1e6, kMaxInstantsPerSecond = 1e4;
  if (out.fps > 0.0 && out.playback > 0.0 && duration > 0.0 && duration / out.interval() > kMaxInstants) {
    const std::string instants = fmt::format("{:.3g} instants", std::ceil(duration / out.interval()));
    if (1.0 / out.interval() > kMaxInstantsPerSecond)
      obj.add_problem("fps", "at most 1e+06 output instants (duration x fps / playback)",
                      fmt::format("{} ({})", out.fps, instants));
    else
      root.add_problem("duration", "at most 1e+06 output instants (duration x output.fps / output.playback)",
                       fmt::format("{} s ({} at {} fps, {} s per video second)", duration, instants, out.fps,
                                   out.playback));
  }
  // `size` names a video size (HD 720p, full HD 1080p); `width` and `height` give any other.
  if (obj.has("size")) {
    const std::vector<std::pair<std::string, std::pair<int, int>>> sizes{{"720p", {1280, 720}}, {"1080p", {1920, 1080}}};
    const auto [w, h] = obj.choice("size", std::pair{out.width, out.height}, sizes);
    out.width = w;
    out.height = h;
    for (const char* key : {"width", "height"})
      obj.forbid(key, "\"size\" gives the width and height; give either \"size\" or \"width\" and \"height\"");
  } else {
    for (const char* key : {"width", "height"}) {
      int& size = std::string_view(key) == "width" ? out.width : out.height;
      size = obj.integer(key, size);
      // yuv420p halves the chroma planes, so H.264 needs even sizes.
      need(obj, key, size >= 16 && size <= 7680 && size % 2 == 0, "an even integer in [16, 7680] (pixels)", size);
    }
  }
  out.render.width = out.width;
  out.render.height = out.height;

  std::vector<std::pair<std::string, solver::Field>> fields;
  for (int f = 0; f < solver::kFieldCount; ++f) {
    auto field = static_cast<solver::Field>(f);
    fields.emplace_back(solver::field_name(field), field);
  }
  out.render.field = obj.choice("field", out.render.field, fields);
  out.render.colormap = obj.choice("colormap", out.render.colormap, render::kColormapNames);
  if (std::optional<Point> range = obj.optional_point("range")) {
    if (!((*range)[0] < (*range)[1]))
      obj.add_problem("range", "[min, max] with min < max (in the field's unit)",
                      point_text(*range));
    out.range_given = true;
    out.render.range.min = static_cast<float>((*range)[0]);
    out.render.range.max = static_cast<float>((*range)[1]);
  }
  out.render.overlay = obj.boolean("overlay", out.render.overlay);
  out.render.style = obj.choice("style", out.render.style, render::kDrawStyleNames);
  read_camera_view(obj, spec, out.render);
  out.title = obj.string("title", out.title);
  out.caption = obj.string("caption", first_clause(spec.description));
  // Charts name "<probe>.<column>", the columns its CSV has (the probe's own list, so the two
  // never disagree).
  std::vector<std::string> names;
  std::vector<OutputSpec::ChartSeries> columns;
  for (const solver::ProbeSpec& ps : spec.probes)
    if (const auto probe = solver::make_probe(ps, spec))
      for (const solver::ProbeColumn& c : probe->columns()) {
        names.push_back(ps.name + "." + c.name);
        columns.push_back({ps.name, c.name, c.unit});
      }
  for (std::size_t k : obj.choice_list("charts", names)) out.charts.push_back(columns[k]);
  out.video = obj.boolean("video", out.video);
  out.png = obj.boolean("png", out.png);
  out.vtk = obj.boolean("vtk", out.vtk);
  out.checkpoint_every = obj.number("checkpoint_every", out.checkpoint_every);
  need(obj, "checkpoint_every", out.checkpoint_every >= 0.0 && std::isfinite(out.checkpoint_every),
       "a number >= 0 (simulated seconds between restart files; 0: only at Ctrl-C/SIGTERM)", out.checkpoint_every);
}

void read_preset(JsonObject root, const std::string& default_name, const std::filesystem::path& preset_dir,
                 Preset& preset) {
  solver::CaseSpec& spec = preset.spec;
  spec.name = root.string("name", default_name);
  if (!is_safe_name(spec.name))
    root.add_problem("name", "a name of letters, digits, \"_\", \"-\" or \".\" (it names the run folder)",
                     json_quoted(spec.name));
  spec.description = root.string("description", spec.description);
  spec.dr0 = root.number("dr0", spec.dr0);
  spec.duration = root.number("duration", spec.duration);
  spec.gravity = vec(root.point("gravity", {spec.gravity.x(), spec.gravity.y()}));
  read_domain(root, spec);
  read_geometry(root, spec);
  read_structure(root, spec);
  read_solver(root, spec.solver);
  read_physics(root, spec);
  read_probes(root, preset_dir, spec, preset.references);
  read_waves(root, preset_dir, spec);
  read_return_pump(root, spec);
  read_output(root, spec, preset.output);
  read_overtopping_formulas(root, preset.formulas);
}

// The particle-count limit in solver::check is fixed; on a machine with less memory than it
// assumes, refuse what would not fit (half the RAM, leaving room for the renderer and encoder).
std::optional<Problem> memory_problem(const solver::CaseSpec& spec, const std::string& file) {
  const double pages = static_cast<double>(sysconf(_SC_PHYS_PAGES));
  const double page_size = static_cast<double>(sysconf(_SC_PAGESIZE));
  if (pages <= 0 || page_size <= 0) return std::nullopt;
  const double limit = 0.5 * pages * page_size;
  const double count = solver::estimated_particle_count(spec);
  const double bytes = count * solver::kBytesPerParticle;
  if (bytes <= limit) return std::nullopt;
  return Problem{file, "/dr0",
                 fmt::format("a spacing whose particles fit in half this machine's memory ({:.3g} GB)", limit / 1e9),
                 fmt::format("{} (about {:.3g} particles, {:.3g} GB)", spec.dr0, count, bytes / 1e9)};
}

// An analysis window (start time) that the file places inside its own duration.
struct AnalysisWindow {
  const char* pointer;
  const char* key;  // as --set takes it
  double* start;
  bool closed;  // start may equal the duration
};

// `--set duration=…` alone shortens a preset: an analysis window that would then start past the
// end is moved to the same fraction of the run, with a warning naming it, rather than refused as
// if the file were wrong. A window the --set also gives, or one the file itself puts past its own
// duration, is left for check() to refuse.
void fit_windows_to_duration(const std::string& file, double file_duration, const std::vector<std::string>& roots,
                             solver::CaseSpec& spec, json& resolved, std::vector<Problem>& warnings) {
  auto overridden = [&](const std::string& pointer) {
    return std::any_of(roots.begin(), roots.end(), [&](const std::string& r) { return is_under(pointer, r); });
  };
  const double d = spec.duration;
  if (!overridden("/duration") || !(file_duration > 0.0) || !(d > 0.0) || !std::isfinite(d) || d >= file_duration)
    return;
  for (const AnalysisWindow& w :
       {AnalysisWindow{"/metrics/noise_window_start", "metrics.noise_window_start", &spec.noise_window_start, true},
        AnalysisWindow{"/reflection_analysis/from_t", "reflection_analysis.from_t", &spec.reflection.from_t, false}}) {
    const double start = *w.start;
    const bool outside = w.closed ? start > d : start >= d;
    const bool file_fits = w.closed ? start <= file_duration : start < file_duration;
    if (!outside || !file_fits || overridden(w.pointer)) continue;
    *w.start = start * d / file_duration;
    resolved[json::json_pointer(w.pointer)] = *w.start;
    warnings.push_back({file, w.pointer, fmt::format("a start within the run's {} s (--set duration)", d),
                        fmt::format("{} s; moved to {:.4g} s, the same fraction of the file's {} s (--set {}=... "
                                    "to choose another)",
                                    start, *w.start, file_duration, w.key)});
  }
}

// resolved.json lives in the run folder, not beside the preset: the data files it names (probe
// references, a paddle file) are written there as absolute paths, so that it loads back as a preset.
void absolute_data_paths(const Preset& preset, json& resolved) {
  auto absolute = [](const std::filesystem::path& p) {
    std::error_code ec;
    const std::filesystem::path a = std::filesystem::absolute(p, ec);
    return (ec ? p : a).lexically_normal().string();
  };
  for (const ProbeReference& r : preset.references)
    for (std::size_t i = 0; i < preset.spec.probes.size(); ++i)
      if (preset.spec.probes[i].name == r.probe)
        resolved["probes"][i]["reference"]["file"] = absolute(r.file);
  const solver::WaveSpec& w = preset.spec.waves;
  if (w.type == solver::WaveType::File && !w.file.empty()) {
    std::filesystem::path p(w.file);
    if (p.is_relative()) p = preset.source.parent_path() / p;
    resolved["waves"]["file"] = absolute(p);
  }
}

}  // namespace

LoadResult load_preset_text(std::string_view text, const std::string& file,
                            const std::vector<std::string>& set_overrides, const std::vector<std::string>& flags) {
  LoadResult result;
  std::vector<Override> overrides;
  std::optional<json> doc = parse_json(text, file, result.problems);
  for (std::size_t i = 0; i < set_overrides.size(); ++i)
    if (auto o = parse_override(set_overrides[i], i < flags.size() ? flags[i] : kSetFile, result.problems))
      overrides.push_back(*o);
  if (!doc) return result;

  // The file's own duration, before any --set: what its analysis windows were placed in.
  double file_duration = solver::CaseSpec{}.duration;
  if (doc->is_object() && doc->contains("duration") && (*doc)["duration"].is_number())
    file_duration = (*doc)["duration"].get<double>();
  std::vector<std::string> override_roots, root_flags;
  if (doc->is_object())
    for (const Override& o : overrides)
      if (auto root = apply_override(*doc, o, result.problems)) {
        override_roots.push_back(*root);
        root_flags.push_back(o.flag);
      }

  Preset preset;
  preset.source = file;
  JsonReader reader(file, *doc);
  read_preset(reader.root(), std::filesystem::path(file).stem().string(),
              std::filesystem::path(file).parent_path(), preset);
  reader.report_unknown_keys();
  std::vector<Problem> found = reader.problems();
  json resolved = reader.resolved();
  std::vector<Problem> window_warnings;
  fit_windows_to_duration(file, file_duration, override_roots, preset.spec, resolved, window_warnings);

  // A value the reader already refused was replaced by its default; what check() says about
  // it (or about what contains it) would be noise.
  const ReportedPointers already_reported(reader.problems());
  std::vector<solver::SpecProblem> spec_problems = solver::check(preset.spec);
  for (const solver::SpecProblem& p : spec_problems)
    if (!already_reported.covers(p.path)) found.push_back({file, p.path, p.expected, p.found});
  if (spec_problems.empty())
    if (auto p = memory_problem(preset.spec, file)) found.push_back(*p);

  for (Problem& p : found)
    for (std::size_t i = 0; i < override_roots.size(); ++i)
      if (is_under(p.pointer, override_roots[i])) p.file = root_flags[i];
  result.problems.insert(result.problems.end(), found.begin(), found.end());
  result.problems = collapse_repeats(std::move(result.problems));

  if (result.problems.empty()) {
    result.warnings = std::move(window_warnings);
    for (const solver::SpecProblem& w : solver::fill_warnings(preset.spec))
      result.warnings.push_back({file, w.path, w.expected, w.found});
    if (const std::optional<ExpectedWindow> w = expected_overtopping_window(preset.spec); w && w->waves < 20)
      result.warnings.push_back(
          {file, "/duration",
           fmt::format("a duration whose overtopping window holds at least 20 waves (T_m02 = {:.3g} s of the target "
                       "spectrum: about {:.4g} s more)",
                       w->mean_period, (20 - w->waves) * w->mean_period),
           fmt::format("{} waves in the window {:.4g}–{:.4g} s", w->waves, w->start, w->end)});
    absolute_data_paths(preset, resolved);
    preset.resolved = std::move(resolved);
    result.preset = std::move(preset);
  }
  return result;
}

LoadResult load_preset(const std::filesystem::path& file, const std::vector<std::string>& set_overrides,
                       const std::vector<std::string>& flags) {
  const std::string name = file.string();
  auto refuse = [&](std::string expected, std::string found) {
    LoadResult result;
    result.problems.push_back({name, "", std::move(expected), std::move(found)});
    return result;
  };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (status.type() == std::filesystem::file_type::not_found) return refuse("an existing preset file", "no such file");
  if (ec) return refuse("a readable preset file", ec.message());
  if (std::filesystem::is_directory(status)) return refuse("a preset file", "a directory");
  if (std::filesystem::is_regular_file(status)) {
    const std::uintmax_t size = std::filesystem::file_size(file, ec);
    if (!ec && size > kMaxPresetBytes)
      return refuse("a file of at most 16 MiB", "a file of " + std::to_string(size) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) return refuse("a readable preset file", std::strerror(errno));
  // Read in chunks and stop past the limit: a pipe or a device has no size to check up front.
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxPresetBytes) return refuse("a file of at most 16 MiB", "a larger one");
  }
  if (in.bad()) return refuse("a readable preset file", std::strerror(errno));
  return load_preset_text(text, name, set_overrides, flags);
}

}  // namespace overtop::app
