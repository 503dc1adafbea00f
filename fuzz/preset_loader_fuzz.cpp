// libFuzzer: any bytes as a preset file through the loader and solver::check (what `overtop
// check` does). It may refuse them, never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/preset/preset_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const overtop::app::LoadResult r = overtop::app::load_preset_text(text, "fuzz.json", {});
  (void)overtop::app::format_problems(r.problems);
  return 0;
}
