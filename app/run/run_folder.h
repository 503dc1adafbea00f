#pragma once
// The folder a run writes into, created and proven writable before any thread starts, so that a
// long run never fails at its first write. Running the same preset twice just works: the
// default folder takes a numbered sibling instead of mixing two runs' files.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace overtop::app {

/// A folder that cannot be used. Bad input (exit code 2), like a bad preset; the message names
/// the folder and the reason.
class RunFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates and returns the run folder, or throws RunFolderError.
/// - Without `explicit_out`: `base/name`, or `base/name-2`, `base/name-3`, … when that exists
///   (claimed atomically, so two runs started together get different folders).
/// - With `explicit_out`: that folder, created if missing. If it exists and is not empty it is
///   refused unless `overwrite`. With `overwrite`, a previous run there (a folder with
///   resolved.json, or a compare's with report.json) loses the files a run writes — its frames,
///   probe CSVs, VTK files, video, charts, member folders — so none is taken for this run's;
///   anything else in the folder is kept (an --out pointed at the wrong place must not cost the
///   user their files).
/// Either way a probe file is written and removed, so that an unwritable place is refused now.
std::filesystem::path prepare_run_folder(const std::filesystem::path& base, const std::string& name,
                                         const std::optional<std::filesystem::path>& explicit_out,
                                         bool overwrite);

}  // namespace overtop::app
