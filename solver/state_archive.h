#pragma once
// The binary form of a run's evolving state, for restart files: each class that holds state a
// later step reads writes it to a StateWriter and reads it back from a StateReader in the same
// order. Values are stored as their bytes (this machine's byte order; restart_file.h's header
// records it), vectors with their count first, sections with a four-letter tag, so that a file
// from another layout or a truncated one is refused with the section it failed in instead of
// read as numbers.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "types.h"

namespace overtop::solver {

/// A restart file that cannot be used: truncated, corrupt, another format or another case.
class RestartError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class T>
inline constexpr bool kStoredAsBytes =
    std::is_trivially_copyable_v<T> || std::is_same_v<T, Vec2>;  // Vec2: two packed doubles
static_assert(sizeof(Vec2) == 2 * sizeof(Real));

/// FNV-1a, 64 bits, fed in pieces: the same value as hashing the pieces joined.
struct Fnv1a64 {
  std::uint64_t value = 14695981039346656037ull;
  void add(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) {
      value ^= c[k];
      value *= 1099511628211ull;
    }
  }
};

class StateWriter {
 public:
  /// Digest only: the writer keeps no bytes, only the FNV-1a of what it was given, so that a
  /// state's digest costs no copy of the state (summary.json's state_fnv1a64 at 200k particles
  /// would otherwise hold ≈ 50 MB more at the run's end).
  static StateWriter digest_only() {
    StateWriter w;
    w.mode_ = Mode::Digest;
    return w;
  }
  /// Size only: counts what would be written, so that a writer can be sized once beforehand
  /// (grown by doubling, a 50 MB state held one and a half times that while it was copied over).
  static StateWriter size_only() {
    StateWriter w;
    w.mode_ = Mode::Size;
    return w;
  }
  template <class T>
  void put(const T& value) {
    static_assert(kStoredAsBytes<T>);
    append(&value, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& values) {
    static_assert(kStoredAsBytes<T> && !std::is_same_v<T, bool>);
    put<std::uint64_t>(values.size());
    if (!values.empty()) append(values.data(), values.size() * sizeof(T));
  }
  void put_string(std::string_view s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }
  /// Opens a section: `tag` is four characters naming what follows.
  void put_tag(const char (&tag)[5]) { append(tag, 4); }
  /// Bytes as they are, with no length before them (a file's magic).
  void put_raw(std::string_view s) { append(s.data(), s.size()); }
  void reserve(std::size_t n) { bytes_.reserve(n); }
  const std::string& bytes() const { return bytes_; }
  /// The bytes, moved out: a state of 200k particles is ≈ 50 MB, not to be copied once more.
  std::string release() && { return std::move(bytes_); }
  /// FNV-1a of everything written (digest_only writers).
  std::uint64_t digest() const { return digest_.value; }
  /// Bytes written so far, in any mode.
  std::size_t size() const { return size_; }

 private:
  enum class Mode { Bytes, Digest, Size };
  void append(const void* p, std::size_t n) {
    size_ += n;
    if (mode_ == Mode::Digest) digest_.add(p, n);
    else if (mode_ == Mode::Bytes) bytes_.append(static_cast<const char*>(p), n);
  }
  std::string bytes_;
  Fnv1a64 digest_;
  std::size_t size_ = 0;
  Mode mode_ = Mode::Bytes;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  void get(T& value) {
    static_assert(kStoredAsBytes<T>);
    std::memcpy(static_cast<void*>(&value), take(sizeof(T)), sizeof(T));
  }
  template <class T>
  T get() {
    T value{};
    get(value);
    return value;
  }
  /// Reads a vector written by put_vector; refuses a count the remaining bytes cannot hold, so
  /// a corrupt count never allocates.
  template <class T>
  void get_vector(std::vector<T>& values) {
    static_assert(kStoredAsBytes<T> && !std::is_same_v<T, bool>);
    const auto n = get<std::uint64_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T)) fail("a vector longer than the file");
    values.resize(static_cast<std::size_t>(n));
    if (n > 0) std::memcpy(static_cast<void*>(values.data()), take(values.size() * sizeof(T)), values.size() * sizeof(T));
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > bytes_.size() - pos_) fail("a string longer than the file");
    const char* p = take(static_cast<std::size_t>(n));
    return std::string(p, static_cast<std::size_t>(n));
  }
  /// Reads a section tag; refuses the file when it is not `tag` (`what` names the section).
  void expect_tag(const char (&tag)[5], std::string_view what) {
    section_ = what;
    if (bytes_.size() - pos_ < 4 || std::memcmp(bytes_.data() + pos_, tag, 4) != 0)
      fail("the section was not found where expected");
    pos_ += 4;
  }
  bool at_end() const { return pos_ == bytes_.size(); }
  std::size_t position() const { return pos_; }

  [[noreturn]] void fail(std::string_view why) const {
    throw RestartError("restart state, section " + std::string(section_.empty() ? "header" : section_) +
                       ", byte " + std::to_string(pos_) + ": " + std::string(why));
  }

 private:
  const char* take(std::size_t n) {
    if (n > bytes_.size() - pos_) fail("truncated (the file ends inside it)");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string section_;
};

}  // namespace overtop::solver
