#include "app/run/run_folder.h"

#include <fstream>
#include <system_error>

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

fs::path prepare_explicit(const fs::path& folder, bool overwrite) {
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec)) refuse(folder, "exists and is not a folder");
    const bool empty = fs::is_empty(folder, ec);
    if (ec) refuse(folder, "cannot be read (" + ec.message() + ")");
    if (!empty && !overwrite) refuse(folder, "exists and is not empty (give --overwrite to write into it)");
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
