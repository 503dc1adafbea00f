#pragma once
// Which runs `overtop compare` makes of one preset: surface viscosity off and on (the default),
// one run per listed ν_S (--nu-s), or one per value of any preset key (--sweep). Every member
// is the preset loaded through load_preset with the user's --set overrides and then its own,
// so each passes every check a run does, and all are checked before anything runs.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/preset/preset_loader.h"
#include "app/preset/problem.h"

namespace overtop::app {

/// The key whose sweep draws the overtopping chart and runs surface viscosity off and on for
/// every value.
inline constexpr const char* kCrestHeightKey = "structure.crest_height";

/// What the command line asked for.
struct CompareRequest {
  std::filesystem::path preset_file;
  std::vector<std::string> sets;   // --set, applied to every member first
  std::optional<std::string> nu_s;  // --nu-s "v1,v2,..." (m²/s; 0 means off)
  std::optional<std::string> sweep; // --sweep "key.path=v1,v2,..."
};

enum class CompareKind {
  SurfaceViscosityOnOff,  // default: off, then on with the preset's ν_S
  SurfaceViscositySweep,  // --nu-s
  KeySweep,               // --sweep
};

struct CompareMember {
  std::string label;                    // viewport label and chart legend entry
  std::string slug;                     // its run folder: runs/<slug>/
  std::vector<std::string> overrides;   // its own --set arguments, after the user's
  std::string swept_text;               // the swept value as given ("" for on/off)
  std::optional<double> swept_value;    // the same as a number, when it is one
  Preset preset;                        // loaded with the user's and its own overrides
};

struct ComparePlan {
  CompareKind kind = CompareKind::SurfaceViscosityOnOff;
  std::filesystem::path preset_file;
  std::vector<std::string> sets;
  std::string swept_key;               // "surface_viscosity.nu" or the --sweep key; "" for on/off
  Preset base;                         // the preset with the user's --set only (name, output)
  std::vector<CompareMember> members;  // in the order given; the first is the reference of ratios
  bool is_sweep() const { return kind != CompareKind::SurfaceViscosityOnOff; }
};

struct ComparePlanResult {
  std::optional<ComparePlan> plan;  // set exactly when problems is empty
  std::vector<Problem> problems;    // every problem of the request and of every member
  std::vector<Problem> warnings;    // every member's, each once
  bool ok() const { return plan.has_value(); }
};

/// Loads the preset and every member; nothing is run or written.
ComparePlanResult plan_compare(const CompareRequest& request);

/// "v1,v2,..." split at commas outside brackets, braces and quotes, each trimmed.
std::vector<std::string> split_values(const std::string& list);

/// A value for people: "0.3", "1.2·10⁻⁴" (three significant digits at most).
std::string format_value(double v);

/// Letters, digits, "_", "-" and "." only (a folder name), other characters as "_".
std::string folder_slug(const std::string& text);

}  // namespace overtop::app
