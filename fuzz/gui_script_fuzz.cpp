// libFuzzer: any bytes as a `gui --script` file through its parser.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/gui/script.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)overtop::app::parse_gui_script(std::string(reinterpret_cast<const char*>(data), size), "fuzz.txt");
  return 0;
}
