#pragma once
// Typed reading of a JSON document that remembers every key it was asked for, so that any key
// nobody asked for can be reported as "unknown key" with the closest known one suggested
// (pbrt-v4's "unused parameter"). Every value read, given or defaulted, is also written to a
// resolved copy of the document, so a run folder's resolved.json shows what the run used.
// Problems are collected, never thrown.
#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/problem.h"
#include "solver/enum_names.h"

namespace overtop::app {

/// Deepest nesting parse_json accepts; a preset needs about 5 levels. Deeper input is refused
/// before parsing, because dump() and any recursive walk would overflow the stack on it.
inline constexpr int kMaxJsonDepth = 64;

/// Parses `text`. On failure adds one Problem naming `file` (with line and column for syntax
/// errors) and returns nullopt. A key repeated in one object is a Problem at its JSON pointer
/// (one per repeat); the document is still returned, so that its other problems are found too.
std::optional<nlohmann::json> parse_json(std::string_view text, const std::string& file,
                                         std::vector<Problem>& problems);

/// JSON pointer of a child (RFC 6901 escaping: "~" → "~0", "/" → "~1").
std::string child_pointer(const std::string& parent, std::string_view key);
std::string child_pointer(const std::string& parent, std::size_t index);

/// A value as messages show it after "found": `a string "abc"`, `a number 3`, `an array [1]` …
/// (shortened when long).
std::string describe(const nlohmann::json& value);

/// A string in JSON quotes: json_quoted("abc") == "\"abc\"".
std::string json_quoted(std::string_view text);

/// Closest of `candidates` to `word` by edit distance (a swap of neighbours counts as one),
/// or empty when none is close enough to be a likely typo.
std::string closest_key(std::string_view word, const std::vector<std::string>& candidates);

class JsonObject;

/// One document being read. Not copyable: the objects it hands out point into it.
class JsonReader {
 public:
  /// `file` is how problems name the document.
  JsonReader(std::string file, const nlohmann::json& document);
  JsonReader(const JsonReader&) = delete;
  JsonReader& operator=(const JsonReader&) = delete;

  /// The top-level object (a problem if the document is not an object).
  JsonObject root();

  /// Adds a problem at `pointer` of this document.
  void add_problem(std::string pointer, std::string expected, std::string found);

  /// Turns every key present but never asked for into an "unknown key" problem. Call once,
  /// after everything has been read.
  void report_unknown_keys();

  const std::vector<Problem>& problems() const { return problems_; }
  /// The document as read: every value asked for, given or defaulted.
  const nlohmann::json& resolved() const { return resolved_; }

 private:
  friend class JsonObject;
  struct ObjectRecord {
    const nlohmann::json* node;      // null when the object is absent or not an object
    std::string pointer;
    std::vector<std::string> known;  // keys asked for, in the order asked
  };
  std::size_t add_record(const nlohmann::json* node, std::string pointer);

  std::string file_;
  const nlohmann::json& document_;
  nlohmann::json resolved_ = nlohmann::json::object();
  std::deque<ObjectRecord> objects_;  // deque: JsonObjects keep indices, records never move
  std::vector<Problem> problems_;
};

using Point = std::array<double, 2>;

/// A view of one JSON object inside a JsonReader. Each getter marks its key as known, returns
/// the value (or `fallback` when the key is absent or has the wrong type, with a problem in the
/// latter case) and writes what it returns into the resolved document.
class JsonObject {
 public:
  const std::string& pointer() const;
  std::string pointer(std::string_view key) const { return child_pointer(pointer(), key); }
  /// Whether `key` is present; marks it known.
  bool has(std::string_view key);
  /// Whether `key` holds a string (for keys that take a name or an object).
  bool is_string(std::string_view key);
  /// Whether `key` holds null (for optional keys that `--set key=null` switches back off).
  bool is_null(std::string_view key);
  /// Like has(), but a problem "expected <expected>, found nothing" when absent (unless this
  /// object is itself absent or not an object).
  bool require(std::string_view key, std::string_view expected);
  /// Marks `key` known; a problem if present. For keys that only some variants accept.
  void forbid(std::string_view key, std::string_view reason);

  double number(std::string_view key, double fallback);
  std::optional<double> optional_number(std::string_view key);  // absent: not written
  int integer(std::string_view key, int fallback);
  bool boolean(std::string_view key, bool fallback);
  std::string string(std::string_view key, const std::string& fallback);
  Point point(std::string_view key, Point fallback);             // [x, y]
  std::optional<Point> optional_point(std::string_view key);     // absent: not written
  std::vector<Point> points(std::string_view key);               // [[x, y], …]; absent: empty

  /// One of `names`: returns its index, or `fallback` (an index) when absent or wrong.
  std::size_t choice_index(std::string_view key, const std::vector<std::string>& names,
                           std::size_t fallback);
  /// An array of strings each one of `names` (e.g. open_sides); absent: empty.
  std::vector<std::size_t> choice_list(std::string_view key, const std::vector<std::string>& names);

  template <class E>
  E choice(std::string_view key, E fallback, const std::vector<std::pair<std::string, E>>& options) {
    std::vector<std::string> names;
    std::size_t fallback_index = 0;
    for (std::size_t i = 0; i < options.size(); ++i) {
      names.push_back(options[i].first);
      if (options[i].second == fallback) fallback_index = i;
    }
    return options[choice_index(key, names, fallback_index)].second;
  }

  /// One of an enum's names (solver/enum_names.h).
  template <class E, std::size_t N>
  E choice(std::string_view key, E fallback, const std::array<solver::EnumName<E>, N>& table) {
    std::vector<std::pair<std::string, E>> options;
    for (const solver::EnumName<E>& e : table) options.emplace_back(std::string(e.name), e.value);
    return choice(key, fallback, options);
  }

  /// A nested object; absent gives an empty one, so its getters return their fallbacks.
  JsonObject object(std::string_view key);
  /// An array of objects; absent gives none. Non-object elements are problems and come back
  /// as empty objects, so indices still match the file.
  std::vector<JsonObject> objects(std::string_view key);

  /// A problem at this object's `key`.
  void add_problem(std::string_view key, std::string expected, std::string found);

 private:
  friend class JsonReader;
  JsonObject(JsonReader* reader, std::size_t record, nlohmann::json* out)
      : reader_(reader), record_(record), out_(out) {}
  const nlohmann::json* find(std::string_view key);  // marks known; null when absent
  void type_problem(std::string_view key, std::string_view expected, const nlohmann::json& found);

  JsonReader* reader_;
  std::size_t record_;
  nlohmann::json* out_;  // this object in the resolved document
};

}  // namespace overtop::app
