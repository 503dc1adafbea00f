#include "app/preset/probe_reference.h"

#include <exception>

#include <fmt/format.h>

#include "app/io/csv_reader.h"

namespace overtop::app {

std::optional<ProbeReference> read_probe_reference(JsonObject obj, const std::string& probe,
                                                   const std::filesystem::path& preset_dir) {
  ProbeReference r;
  r.probe = probe;
  obj.require("file", "a CSV file relative to the preset");
  obj.require("time_column", "the header of the reference's time column");
  obj.require("value_column", "the header of the reference's value column");
  const std::string file = obj.string("file", "");
  r.time_column = obj.string("time_column", "");
  r.value_column = obj.string("value_column", "");
  r.time_scale = obj.number("time_scale", r.time_scale);
  r.value_scale = obj.number("value_scale", r.value_scale);
  r.label = obj.string("label", file);
  bool ok = true;
  for (const auto& [key, scale] : {std::pair{"time_scale", r.time_scale}, std::pair{"value_scale", r.value_scale}})
    if (!(scale > 0.0)) {
      obj.add_problem(key, "a positive number (probe units per reference unit)", fmt::format("{}", scale));
      ok = false;
    }
  if (file.empty()) return std::nullopt;
  r.file = std::filesystem::path(file).is_relative() ? preset_dir / file : std::filesystem::path(file);
  CsvColumns csv;
  try {
    csv = read_csv_columns(r.file);
  } catch (const CsvError& e) {
    std::string found = json_quoted(file);
    found.append(" (").append(e.detail()).append(")");
    obj.add_problem("file", "a readable CSV file of numbers relative to the preset", found);
    return std::nullopt;
  }
  for (const auto& [key, name] : {std::pair{"time_column", r.time_column}, std::pair{"value_column", r.value_column}}) {
    if (name.empty() || csv.columns.count(name)) continue;
    std::string found = json_quoted(name);
    found += "; the file has";
    for (const std::string& h : csv.header) {
      found += ' ';
      found += json_quoted(h);
    }
    obj.add_problem(key, "a column of " + json_quoted(file), found);
    ok = false;
  }
  if (!ok || r.time_column.empty() || r.value_column.empty()) return std::nullopt;
  if (csv.rows() == 0) {
    obj.add_problem("file", "a CSV file with at least one row of numbers", json_quoted(file) + " (a header only)");
    return std::nullopt;
  }
  for (double t : csv.columns[r.time_column]) r.times.push_back(t * r.time_scale);
  for (double v : csv.columns[r.value_column]) r.values.push_back(v * r.value_scale);
  return r;
}

}  // namespace overtop::app
