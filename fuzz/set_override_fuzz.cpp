// libFuzzer: each input line as one `--set key.path=value` on a small valid preset (the
// tests' minimal dam break), through the same loader and checks as the command line.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "app/preset/preset_loader.h"

namespace {
constexpr const char* kPreset = R"({
  "name": "tiny_dam", "dr0": 0.01, "duration": 0.1,
  "domain": {"min": [-0.05, -0.05], "max": [0.65, 0.45]},
  "walls": [{"points": [[0, 0.4], [0, 0], [0.6, 0], [0.6, 0.4]]}],
  "fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.3]}}],
  "probes": [{"name": "front", "type": "surge_front", "position": [0, 0]}]
})";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> sets(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') sets.emplace_back();
    else sets.back() += static_cast<char>(data[i]);
  }
  const overtop::app::LoadResult r = overtop::app::load_preset_text(kPreset, "fuzz.json", sets);
  (void)overtop::app::format_problems(r.problems);
  return 0;
}
