#pragma once
// One thing wrong with the input (preset file, --set argument, output folder), reported to
// the user as `FILE: /json/pointer: expected …, found …`. Problems are collected, not
// thrown, so that every one of them is reported at once (pbrt's deferred errors).
#include <string>
#include <vector>

namespace overtop::app {

struct Problem {
  std::string file;      // as the user wrote it, or "--set"
  std::string pointer;   // JSON pointer ("/solver/cfl"), "line 3, column 5", or empty
  std::string expected;  // "a number > 0 (m)"
  std::string found;     // "-0.01"
};

/// One line, no trailing newline: `file: pointer: expected …, found …` (pointer left out when empty).
inline std::string format_problem(const Problem& p) {
  std::string line = p.file + ": ";
  if (!p.pointer.empty()) line += p.pointer + ": ";
  return line + "expected " + p.expected + ", found " + p.found;
}

/// Every problem, one per line, each ending in a newline.
inline std::string format_problems(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) text += format_problem(p) + "\n";
  return text;
}

/// The same for warnings, which do not stop a run: each line starts with "warning: ".
inline std::string format_warnings(const std::vector<Problem>& warnings) {
  std::string text;
  for (const Problem& p : warnings) text += "warning: " + format_problem(p) + "\n";
  return text;
}

}  // namespace overtop::app
