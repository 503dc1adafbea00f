#pragma once
// A preset file (plus --set overrides) to the plain specs the solver and renderer take.
// Everything wrong is collected and returned at once — unreadable file, JSON syntax, unknown
// keys, wrong types, bad enums, out-of-range values, impossible geometry (solver::check) — so
// that a run never starts on a wrong preset. Keys and defaults: cases/README.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/output_spec.h"
#include "app/preset/overtopping_formulas.h"
#include "app/preset/probe_reference.h"
#include "app/preset/problem.h"
#include "solver/spec.h"

namespace overtop::app {

/// Larger presets are refused unread; real ones are a few kB.
inline constexpr std::uintmax_t kMaxPresetBytes = 16u << 20;

struct Preset {
  solver::CaseSpec spec;
  OutputSpec output;
  OvertoppingFormulasSpec formulas;  // inputs of the empirical overtopping formulas (app only)
  std::vector<ProbeReference> references;  // measured data the probes' compare charts draw
  nlohmann::json resolved;  // every key with the value used, defaults filled in (resolved.json)
  std::filesystem::path source;
};

struct LoadResult {
  std::optional<Preset> preset;   // set exactly when problems is empty
  std::vector<Problem> problems;  // in file order; --set ones name "--set" as their file
  std::vector<Problem> warnings;  // with a preset only: where the run departs from the drawing
  bool ok() const { return preset.has_value(); }
};

/// Reads `file` and applies `set_overrides` ("key.path=value"; the value is parsed as JSON
/// if it parses, else taken as a string; array elements by index: "walls.0.layers=4").
/// Problems name the file as it was given; problems at or under a key an override wrote name
/// the override's command-line flag instead: flags[i] for set_overrides[i] ("--sweep", …),
/// "--set" where flags is shorter.
LoadResult load_preset(const std::filesystem::path& file, const std::vector<std::string>& set_overrides,
                       const std::vector<std::string>& flags = {});

/// The same for preset text already in memory; `file` is the name problems give it, and its
/// stem is the default `name`.
LoadResult load_preset_text(std::string_view text, const std::string& file,
                            const std::vector<std::string>& set_overrides,
                            const std::vector<std::string>& flags = {});

}  // namespace overtop::app
