#pragma once
// A file that is either its old content or its complete new one, never a truncated mix: the text
// goes to a temporary beside it, is flushed to the disk, and renamed over it. A run folder's
// summary.json, resolved.json and reports are written so, so that a full disk or a kill
// mid-write leaves no 0-byte summary.json.
#include <filesystem>
#include <string_view>

namespace overtop::app {

/// Writes `text` to `path` atomically. Throws std::runtime_error "cannot write 'PATH': REASON"
/// (strerror of the call that failed) and leaves `path` as it was.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace overtop::app
