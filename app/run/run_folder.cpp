#include "app/run/run_folder.h"

#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

namespace overtop::app {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void refuse(const fs::path& folder, const std::string& reason) {
  throw RunFolderError("output folder " + folder.string() + ": " + reason);
}

// Writes and removes a small file: permissions, read-only mounts and full disks all show here.
void prove_writable(const fs::path& folder) {
  const fs::path probe = folder / ".overtop-write-test";
  {
    std::ofstream out(probe, std::ios::binary);
    out << "overtop\n";
    out.flush();
    if (!out) refuse(folder, "cannot write a file in it");
  }
  std::error_code ec;
  fs::remove(probe, ec);
  if (ec) refuse(folder, "cannot remove a file from it (" + ec.message() + ")");
}

void create_parents(const fs::path& folder) {
  std::error_code ec;
  const fs::path parent = folder.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) refuse(folder, "cannot create " + parent.string() + " (" + ec.message() + ")");
  }
}

// The files a run or a compare writes, by name: what --overwrite clears of a previous run so that
// its frames, a probe it had and this run has not, or its member folders are not taken for this
// run's. Only in a folder an earlier run marked with resolved.json (a run) or report.json (a
// compare), and only these names: anything else the user keeps there stays.
bool is_run_output(const fs::path& relative) {
  const std::string first = relative.begin()->string();
  const std::string ext = relative.extension().string();
  const auto depth = std::distance(relative.begin(), relative.end());
  if (depth == 1)
    for (const char* name : {"resolved.json", "summary.json", "diagnostics.csv", "overtopping.md", "video.mp4",
                             "particles.pvd", "compare.mp4", "report.md", "report.json", "restart.bin",
                             "last_checkpoint.bin", "paddle.csv"})
      if (first == name) return true;
  // A resumed run's later videos: video_2.mp4, video_3.mp4, ...
  if (depth == 1 && first.rfind("video_", 0) == 0 && ext == ".mp4") return true;
  if (depth != 2) return false;
  const std::string file = relative.filename().string();
  return (first == "frames" && file.rfind("frame_", 0) == 0 && ext == ".png") ||
         (first == "probes" && ext == ".csv") || (first == "vtk" && ext == ".vtp") ||
         (first == "charts" && ext == ".png");
}

void clear_previous_run(const fs::path& folder) {
  std::error_code ec;
  if (!fs::exists(folder / "resolved.json", ec) && !fs::exists(folder / "report.json", ec)) return;
  std::vector<fs::path> doomed;
  for (auto it = fs::recursive_directory_iterator(folder, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (it.depth() > 1) {
      it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec) && is_run_output(fs::relative(it->path(), folder, ec))) doomed.push_back(it->path());
  }
  if (ec) refuse(folder, "cannot be read to clear the previous run (" + ec.message() + ")");
  for (const fs::path& p : doomed)
    if (!fs::remove(p, ec) && ec) refuse(folder, "cannot remove the previous run's " + p.string() + " (" + ec.message() + ")");
  for (const char* sub : {"frames", "probes", "vtk", "charts"})
    if (fs::is_directory(folder / sub, ec) && fs::is_empty(folder / sub, ec)) fs::remove(folder / sub, ec);
  // A compare's members are run folders of their own.
  if (fs::is_directory(folder / "runs", ec)) {
    for (const auto& member : fs::directory_iterator(folder / "runs", ec))
      if (member.is_directory(ec)) {
        clear_previous_run(member.path());
        if (fs::is_empty(member.path(), ec)) fs::remove(member.path(), ec);
      }
    if (fs::is_empty(folder / "runs", ec)) fs::remove(folder / "runs", ec);
  }
}

fs::path prepare_explicit(const fs::path& folder, bool overwrite) {
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) refuse(folder, "exists and is not a folder");
    const bool empty = fs::is_empty(folder, ec);
    if (ec) refuse(folder, "cannot be read (" + ec.message() + ")");
    if (!empty && !overwrite) refuse(folder, "exists and is not empty (give --overwrite to write into it)");
    if (!empty) clear_previous_run(folder);
  } else {
    create_parents(folder);
    fs::create_directory(folder, ec);
    if (ec) refuse(folder, "cannot be created (" + ec.message() + ")");
  }
  prove_writable(folder);
  return folder;
}

fs::path prepare_numbered(const fs::path& base, const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    refuse(base / name, "the case name " + name + " cannot name a folder");
  create_parents(base / name);
  // create_directory reports whether it made the folder, so a folder another run has just
  // claimed is skipped rather than shared.
  constexpr int kMaxSiblings = 9999;
  for (int n = 1; n <= kMaxSiblings; ++n) {
    const fs::path folder = base / (n == 1 ? name : name + "-" + std::to_string(n));
    std::error_code ec;
    if (fs::create_directory(folder, ec)) {
      prove_writable(folder);
      return folder;
    }
    // A file of that name is skipped like a folder: the name is taken either way.
    if (ec && ec != std::errc::file_exists) refuse(folder, "cannot be created (" + ec.message() + ")");
  }
  refuse(base / name, "it and " + std::to_string(kMaxSiblings - 1) + " numbered siblings all exist");
}

}  // namespace

fs::path prepare_run_folder(const fs::path& base, const std::string& name,
                            const std::optional<fs::path>& explicit_out, bool overwrite) {
  return explicit_out ? prepare_explicit(*explicit_out, overwrite) : prepare_numbered(base, name);
}

}  // namespace overtop::app
