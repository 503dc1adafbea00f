#include "render/probe_readout.h"

#include <cctype>

#include <fmt/format.h>

namespace overtop::render {

namespace {

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

std::string typeset_unit(std::string unit) {
  replace_all(unit, "^2", "²");
  replace_all(unit, "^3", "³");
  // The probes' CSV units are plain ASCII ("m3/m", "m2/s"); a digit right after a letter there
  // is an exponent.
  for (std::size_t i = 1; i < unit.size(); ++i) {
    const char c = unit[i], before = unit[i - 1];
    if ((c == '2' || c == '3') && std::isalpha(static_cast<unsigned char>(before))) {
      unit.replace(i, 1, c == '2' ? "²" : "³");
      i += 1;
    }
  }
  return unit;
}

std::string column_symbol(const std::string& column) {
  struct Symbol {
    const char* column;
    const char* symbol;
  };
  // The solver's probe columns (probes/*.cpp columns()), as a coastal engineer writes them.
  static constexpr Symbol kSymbols[] = {{"eta", "η"},          {"volume", "V"},          {"discharge", "q"},
                                        {"pressure", "p"},     {"runup", "R"},           {"runup_max", "R max"},
                                        {"front_x", "front x"}, {"column_height", "column h"}};
  for (const Symbol& s : kSymbols)
    if (column == s.column) return s.symbol;
  return column;
}

std::string column_symbol(const std::string& probe, const std::string& column) {
  std::string symbol = column_symbol(column);
  if (!probe.empty() && symbol.size() > probe.size() + 1 && symbol.compare(0, probe.size() + 1, probe + " ") == 0)
    symbol.erase(0, probe.size() + 1);
  return symbol;
}

std::vector<std::string> probe_readouts(const std::vector<solver::ProbeReading>& readings) {
  std::vector<std::string> items;
  bool has_eta = false;
  for (std::size_t k = 0; k < readings.size(); ++k) {
    const solver::ProbeReading& r = readings[k];
    const bool first = k == 0 || readings[k - 1].name != r.name;
    if (first) has_eta = false;
    if (r.label == "eta") has_eta = true;
    if (r.label == "surface_y" && has_eta) continue;
    const std::string symbol = r.label.empty() ? std::string() : column_symbol(r.name, r.label);
    std::string part = symbol.empty() ? std::string() : symbol + " = ";
    part += fmt::format("{:.3g}", r.value);
    if (!r.unit.empty()) part.append(" ").append(typeset_unit(r.unit));
    if (first) items.push_back(r.name.empty() ? part : r.name + ": " + part);
    else items.back().append(", ").append(part);
  }
  return items;
}

}  // namespace overtop::render
