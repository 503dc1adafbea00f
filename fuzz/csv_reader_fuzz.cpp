// libFuzzer: any bytes as a reference or paddle CSV through the strict reader.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/io/csv_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)overtop::app::parse_csv_columns(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  } catch (const overtop::app::CsvError&) {
    // refused: what bad input should get
  }
  return 0;
}
