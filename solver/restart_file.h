#pragma once
// A restart file: what a run needs to continue exactly where it was — the solver's state and the
// program's own (output schedule, CSV lengths, ...) — behind a header that says what the file is
// (magic, format version, byte order), which case made it (a hash the caller computes from its
// preset) and a checksum, so that a file of another case, another version or a damaged one is
// refused with the reason instead of continuing a different run.
#include <cstdint>
#include <string>
#include <string_view>

#include "state_archive.h"

namespace overtop::solver {

/// Bumped whenever what any save_state writes changes: an older file is then refused.
inline constexpr std::uint32_t kRestartFormatVersion = 3;  // 2: the absorber's filter state (issue 25); 3: grid cells a quarter reach wide, half tall

struct RestartContents {
  std::uint64_t case_hash = 0;
  std::string solver_state;  // Simulation::save_state
  std::string app_state;     // the caller's own, opaque here
};

/// The whole file: header, both states, checksum.
std::string encode_restart(std::uint64_t case_hash, std::string_view solver_state, std::string_view app_state);

/// Checks the header and the checksum, and that the file was made for `expected_case_hash`;
/// throws RestartError saying which check failed.
RestartContents decode_restart(std::string_view bytes, std::uint64_t expected_case_hash);

/// FNV-1a, 64 bits: the checksum, and what callers may hash their preset with.
std::uint64_t fnv1a_64(std::string_view bytes);

}  // namespace overtop::solver
