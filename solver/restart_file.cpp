#include "restart_file.h"

#include <fmt/format.h>

#include <cstring>

namespace overtop::solver {

namespace {
constexpr char kMagic[17] = "OVERTOP-RESTART\n";  // 16 bytes: a file that is not one says so at once
constexpr std::uint32_t kByteOrderMark = 0x01020304;
}  // namespace

std::uint64_t fnv1a_64(std::string_view bytes) {
  Fnv1a64 h;
  h.add(bytes.data(), bytes.size());
  return h.value;
}

// Written into one buffer sized at once: the solver's state is the whole run's memory again, and
// a writer joined to a header afterwards held it three times while a checkpoint was encoded.
std::string encode_restart(std::uint64_t case_hash, std::string_view solver_state, std::string_view app_state) {
  StateWriter w;
  w.reserve(16 + sizeof kRestartFormatVersion + sizeof kByteOrderMark + sizeof case_hash + 2 * sizeof(std::uint64_t) +
            solver_state.size() + app_state.size() + sizeof(std::uint64_t));
  w.put_raw(std::string_view(kMagic, 16));
  w.put(kRestartFormatVersion);
  w.put(kByteOrderMark);
  w.put(case_hash);
  w.put_string(solver_state);
  w.put_string(app_state);
  const std::uint64_t sum = fnv1a_64(w.bytes());
  w.put(sum);
  return std::move(w).release();
}

RestartContents decode_restart(std::string_view bytes, std::uint64_t expected_case_hash) {
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kMagic, 16) != 0)
    throw RestartError("not an Overtop restart file (no OVERTOP-RESTART header)");
  if (bytes.size() < 16 + 4 + 4 + 8 + 8) throw RestartError("restart file truncated in its header");
  StateReader header(bytes.substr(16));
  const auto version = header.get<std::uint32_t>();
  const auto order = header.get<std::uint32_t>();
  if (order != kByteOrderMark) throw RestartError("restart file written on a machine of another byte order");
  if (version != kRestartFormatVersion)
    throw RestartError(fmt::format("restart file of format version {}, this overtop reads version {}; "
                                   "rerun the case from the start",
                                   version, kRestartFormatVersion));
  std::uint64_t stored_sum = 0;
  std::memcpy(&stored_sum, bytes.data() + bytes.size() - sizeof stored_sum, sizeof stored_sum);
  if (fnv1a_64(bytes.substr(0, bytes.size() - sizeof stored_sum)) != stored_sum)
    throw RestartError("restart file damaged (checksum mismatch: truncated or overwritten)");
  RestartContents c;
  c.case_hash = header.get<std::uint64_t>();
  if (c.case_hash != expected_case_hash)
    throw RestartError(fmt::format("restart file made by another preset (preset hash {:016x}, this one {:016x}): "
                                   "resume with the run folder's own resolved.json and no --set",
                                   c.case_hash, expected_case_hash));
  StateReader body(bytes.substr(16 + 4 + 4 + 8, bytes.size() - (16 + 4 + 4 + 8) - sizeof stored_sum));
  c.solver_state = body.get_string();
  c.app_state = body.get_string();
  if (!body.at_end()) throw RestartError("restart file has bytes after its last section");
  return c;
}

}  // namespace overtop::solver
