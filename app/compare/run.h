#pragma once
// `overtop compare`: the members of a ComparePlan run in lockstep in one process — at each
// output instant every member is advanced (on member threads where cores allow), recorded into
// its own run folder (runs/<slug>/, as `overtop run` writes it) and handed to ONE render
// thread that draws them side by side into compare.mp4 — then the charts (charts/*.png) and
// report.md / report.json are written from the members' folders.
#include <filesystem>
#include <optional>
#include <string>

#include "app/compare/plan.h"
#include "app/run/run_case.h"

namespace overtop::app {

struct CompareOptions {
  std::filesystem::path base = "out";          // default parent: out/<name>-compare/
  std::optional<std::filesystem::path> out;    // --out
  bool overwrite = false;
  bool quiet = false;
  int threads = 0;          // OpenMP threads in all (0: omp_get_max_threads())
  // Members advanced at the same time, each with threads / parallel OpenMP threads. 0 chooses:
  // as many as there are threads (see compare_run.cpp for the measurement behind it).
  int parallel = 0;
  std::string command;      // the command line, for report.md
};

struct CompareOutcome {
  std::filesystem::path folder;
  RunStatus status = RunStatus::Failed;  // the worst of the members'
  std::string message;
  int frames = 0;
};

/// Throws RunFolderError for an unusable folder (bad input, nothing run). Failures after the
/// folder exists are reported in the outcome and the reports, with what was written kept.
CompareOutcome run_compare(const ComparePlan& plan, const CompareOptions& options);

}  // namespace overtop::app
