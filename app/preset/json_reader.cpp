#include "app/preset/json_reader.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

namespace overtop::app {
namespace {

using nlohmann::json;

std::string dump(const json& value) {
  // replace: a --set string taken verbatim from the command line may not be valid UTF-8.
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

// Keeps messages one readable line; never cuts a UTF-8 sequence in half.
std::string shorten(std::string text) {
  constexpr std::size_t kMaxChars = 60;
  if (text.size() <= kMaxChars) return text;
  std::size_t cut = kMaxChars;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "...";
}

// 1-based line and column of the byte at `offset` (0-based), columns counted in bytes as
// nlohmann counts them.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, offset - line_start + 1};
}

std::string at_line_column(std::string_view text, std::size_t offset) {
  auto [line, column] = line_column(text, offset);
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Offset of the first bracket that opens level kMaxJsonDepth + 1, or npos. A plain scan that
// skips strings: cheap, and it never recurses, so any depth is safe to look at.
std::size_t too_deep_at(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return std::string_view::npos;
}

// nlohmann's what() is "[json.exception.parse_error.101] parse error at line 1, column 5: <reason>";
// keep only the reason, since the position is reported in our own format.
std::string parser_reason(const std::string& what) {
  std::string text = what;
  if (auto bracket = text.find("] "); text.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
    text = text.substr(bracket + 2);
  if (text.rfind("parse error", 0) == 0) {
    if (auto colon = text.find(": "); colon != std::string::npos) text = text.substr(colon + 2);
  }
  return text;
}

// Optimal string alignment distance: Levenshtein plus adjacent swaps ("shceme" → "scheme" is 1).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

bool to_point(const json& value, Point& point) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
    return false;
  point = {value[0].get<double>(), value[1].get<double>()};
  return std::isfinite(point[0]) && std::isfinite(point[1]);
}

std::string list_names(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + json_quoted(name);
  return text;
}

// nlohmann keeps the last of two equal keys without a word; a parser callback sees every key and
// refuses the second, at its JSON pointer. Tracks the pointer of each open object and array.
class DuplicateKeys {
 public:
  DuplicateKeys(const std::string& file, std::vector<Problem>& problems) : file_(file), problems_(problems) {}

  bool operator()(int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        open_.push_back({open_.empty() ? std::string() : child_of_top(), event == json::parse_event_t::object_start, {}, {}, 0});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        open_.pop_back();
        break;
      case json::parse_event_t::key: {
        Open& top = open_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second)
          problems_.push_back({file_, child_pointer(top.pointer, top.key), "each key once in an object",
                               json_quoted(top.key) + " a second time (which would silently replace the first)"});
        break;
      }
      case json::parse_event_t::value:
        if (!open_.empty() && !open_.back().object) ++open_.back().index;
        break;
    }
    return true;
  }

  /// The pointer of the value being read now: where a number too large for a double is (the
  /// parser throws before its callback sees the value).
  std::string pointer_being_read() const {
    if (open_.empty()) return "";
    const Open& top = open_.back();
    return top.object ? child_pointer(top.pointer, top.key) : child_pointer(top.pointer, top.index);
  }

 private:
  struct Open {
    std::string pointer;
    bool object;
    std::string key;            // object: the key being read
    std::set<std::string> keys;  // object: keys seen so far
    std::size_t index = 0;       // array: the element being read
  };
  // The pointer of the value starting now inside the innermost open container.
  std::string child_of_top() {
    Open& top = open_.back();
    return top.object ? child_pointer(top.pointer, top.key) : child_pointer(top.pointer, top.index++);
  }

  const std::string& file_;
  std::vector<Problem>& problems_;
  std::vector<Open> open_;
};

}  // namespace

std::optional<json> parse_json(std::string_view text, const std::string& file,
                               std::vector<Problem>& problems) {
  if (std::size_t at = too_deep_at(text); at != std::string_view::npos) {
    problems.push_back({file, at_line_column(text, at),
                        "JSON nested at most " + std::to_string(kMaxJsonDepth) + " levels deep",
                        "deeper nesting"});
    return std::nullopt;
  }
  DuplicateKeys duplicates(file, problems);
  try {
    json doc = json::parse(text, std::ref(duplicates));
    return doc;
  } catch (const json::parse_error& e) {
    // e.byte is the 1-based index of the last byte read, the one that broke the syntax.
    std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    problems.push_back({file, at_line_column(text, offset), "valid JSON", parser_reason(e.what())});
  } catch (const json::out_of_range& e) {  // 406: a number too large for a double ("1e400")
    // nlohmann gives no position: the JSON pointer from the keys read so far, and the line and
    // column of the literal, which its message quotes.
    std::string literal = parser_reason(e.what());
    if (auto q = literal.find('\''); q != std::string::npos)
      literal = literal.substr(q + 1, literal.rfind('\'') > q ? literal.rfind('\'') - q - 1 : std::string::npos);
    std::size_t at = std::string_view::npos;
    for (std::size_t from = 0; !literal.empty() && (at = text.find(literal, from)) != std::string_view::npos; from = at + 1) {
      const bool starts = at == 0 || std::string_view(",:[ \t\r\n").find(text[at - 1]) != std::string_view::npos;
      if (starts) break;
    }
    const std::string pointer = duplicates.pointer_being_read();
    const std::string place = at != std::string_view::npos ? at_line_column(text, at) : "";
    problems.push_back({file, pointer.empty() ? place : pointer + (place.empty() ? "" : " (" + place + ")"),
                        "a number within a double's range (|x| <= 1.8e+308)", literal.empty() ? parser_reason(e.what()) : literal});
  } catch (const json::exception& e) {
    problems.push_back({file, "", "valid JSON", parser_reason(e.what())});
  }
  return std::nullopt;
}

std::string child_pointer(const std::string& parent, std::string_view key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return parent + "/" + escaped;
}

std::string child_pointer(const std::string& parent, std::size_t index) {
  return parent + "/" + std::to_string(index);
}

std::string json_quoted(std::string_view text) { return dump(json(std::string(text))); }

std::string describe(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean " + dump(value);
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number " + dump(value);
    case json::value_t::string: return "a string " + shorten(dump(value));
    case json::value_t::array: return "an array " + shorten(dump(value));
    case json::value_t::object: return "an object " + shorten(dump(value));
    default: return shorten(dump(value));
  }
}

std::string closest_key(std::string_view word, const std::vector<std::string>& candidates) {
  // A typo changes about one letter in four; beyond that a suggestion is more confusing than
  // the full list.
  std::size_t allowed = std::max<std::size_t>(1, (word.size() + 2) / 4);
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& candidate : candidates) {
    // The distance is at least the difference in length; skipping those keeps a huge key cheap.
    std::size_t gap = word.size() > candidate.size() ? word.size() - candidate.size() : candidate.size() - word.size();
    if (gap > allowed) continue;
    std::size_t distance = edit_distance(word, candidate);
    if (distance < best_distance) {
      best = candidate;
      best_distance = distance;
    }
  }
  return best;
}

JsonReader::JsonReader(std::string file, const json& document)
    : file_(std::move(file)), document_(document) {}

std::size_t JsonReader::add_record(const json* node, std::string pointer) {
  objects_.push_back({node, std::move(pointer), {}});
  return objects_.size() - 1;
}

JsonObject JsonReader::root() {
  const json* node = &document_;
  if (!document_.is_object()) {
    add_problem("", "a JSON object at the top level", describe(document_));
    node = nullptr;
  }
  return JsonObject(this, add_record(node, ""), &resolved_);
}

void JsonReader::add_problem(std::string pointer, std::string expected, std::string found) {
  problems_.push_back({file_, std::move(pointer), std::move(expected), std::move(found)});
}

void JsonReader::report_unknown_keys() {
  for (const ObjectRecord& record : objects_) {
    if (!record.node) continue;
    for (const auto& [key, value] : record.node->items()) {
      if (std::find(record.known.begin(), record.known.end(), key) != record.known.end()) continue;
      std::string suggestion = closest_key(key, record.known);
      std::string expected =
          suggestion.empty() ? (record.known.empty() ? "no key here"
                                                     : "a known key (one of " + list_names(record.known) + ")")
                             : "a known key (did you mean " + json_quoted(suggestion) + "?)";
      add_problem(child_pointer(record.pointer, key), expected, shorten(json_quoted(key)));
    }
  }
}

const std::string& JsonObject::pointer() const { return reader_->objects_[record_].pointer; }

const json* JsonObject::find(std::string_view key) {
  auto& record = reader_->objects_[record_];
  if (std::find(record.known.begin(), record.known.end(), key) == record.known.end())
    record.known.emplace_back(key);
  if (!record.node) return nullptr;
  auto it = record.node->find(key);
  return it == record.node->end() ? nullptr : &*it;
}

void JsonObject::add_problem(std::string_view key, std::string expected, std::string found) {
  reader_->add_problem(pointer(key), std::move(expected), std::move(found));
}

void JsonObject::type_problem(std::string_view key, std::string_view expected, const json& found) {
  add_problem(key, std::string(expected), describe(found));
}

bool JsonObject::has(std::string_view key) { return find(key) != nullptr; }

bool JsonObject::is_string(std::string_view key) {
  const json* value = find(key);
  return value && value->is_string();
}

bool JsonObject::is_null(std::string_view key) {
  const json* value = find(key);
  return value && value->is_null();
}

bool JsonObject::require(std::string_view key, std::string_view expected) {
  if (has(key)) return true;
  // Inside an object that is itself missing or wrong, that one problem says it all.
  if (reader_->objects_[record_].node) add_problem(key, std::string(expected), "nothing");
  return false;
}

void JsonObject::forbid(std::string_view key, std::string_view reason) {
  if (const json* value = find(key))
    add_problem(key, "no " + json_quoted(key) + " (" + std::string(reason) + ")", describe(*value));
}

double JsonObject::number(std::string_view key, double fallback) {
  double result = optional_number(key).value_or(fallback);
  (*out_)[std::string(key)] = result;
  return result;
}

std::optional<double> JsonObject::optional_number(std::string_view key) {
  const json* value = find(key);
  if (!value) return std::nullopt;
  if (!value->is_number() || !std::isfinite(value->get<double>())) {
    type_problem(key, "a number", *value);
    return std::nullopt;
  }
  double result = value->get<double>();
  (*out_)[std::string(key)] = result;
  return result;
}

int JsonObject::integer(std::string_view key, int fallback) {
  int result = fallback;
  if (const json* value = find(key)) {
    // 3.0 is accepted as 3: people and scripts write integers as floats.
    double x = value->is_number() ? value->get<double>() : 0.5;
    if (!value->is_number() || x != std::floor(x) || std::abs(x) > std::numeric_limits<int>::max())
      type_problem(key, "an integer", *value);
    else
      result = static_cast<int>(x);
  }
  (*out_)[std::string(key)] = result;
  return result;
}

bool JsonObject::boolean(std::string_view key, bool fallback) {
  bool result = fallback;
  if (const json* value = find(key)) {
    if (value->is_boolean()) result = value->get<bool>();
    else type_problem(key, "true or false", *value);
  }
  (*out_)[std::string(key)] = result;
  return result;
}

std::string JsonObject::string(std::string_view key, const std::string& fallback) {
  std::string result = fallback;
  if (const json* value = find(key)) {
    if (value->is_string()) result = value->get<std::string>();
    else type_problem(key, "a string", *value);
  }
  (*out_)[std::string(key)] = result;
  return result;
}

Point JsonObject::point(std::string_view key, Point fallback) {
  Point result = optional_point(key).value_or(fallback);
  (*out_)[std::string(key)] = result;
  return result;
}

std::optional<Point> JsonObject::optional_point(std::string_view key) {
  const json* value = find(key);
  if (!value) return std::nullopt;
  Point result;
  if (!to_point(*value, result)) {
    type_problem(key, "[x, y] (two numbers)", *value);
    return std::nullopt;
  }
  (*out_)[std::string(key)] = result;
  return result;
}

std::vector<Point> JsonObject::points(std::string_view key) {
  std::vector<Point> result;
  const json* value = find(key);
  if (!value) return result;
  if (!value->is_array()) {
    type_problem(key, "an array of points [[x, y], ...]", *value);
    return result;
  }
  for (std::size_t i = 0; i < value->size(); ++i) {
    Point p{0.0, 0.0};
    if (!to_point((*value)[i], p))
      reader_->add_problem(child_pointer(pointer(key), i), "[x, y] (two numbers)", describe((*value)[i]));
    result.push_back(p);  // kept even when wrong, so later indices still match the file
  }
  (*out_)[std::string(key)] = result;
  return result;
}

std::size_t JsonObject::choice_index(std::string_view key, const std::vector<std::string>& names,
                                     std::size_t fallback) {
  std::size_t result = fallback;
  if (const json* value = find(key)) {
    auto it = value->is_string() ? std::find(names.begin(), names.end(), value->get<std::string>())
                                 : names.end();
    if (it != names.end()) result = static_cast<std::size_t>(it - names.begin());
    else add_problem(key, "one of " + list_names(names), value->is_string() ? shorten(dump(*value)) : describe(*value));
  }
  (*out_)[std::string(key)] = names[result];
  return result;
}

std::vector<std::size_t> JsonObject::choice_list(std::string_view key,
                                                 const std::vector<std::string>& names) {
  std::vector<std::size_t> result;
  const json* value = find(key);
  json resolved = json::array();
  if (value && !value->is_array()) {
    type_problem(key, "an array of strings, each one of " + list_names(names), *value);
  } else if (value) {
    for (std::size_t i = 0; i < value->size(); ++i) {
      const json& item = (*value)[i];
      auto it = item.is_string() ? std::find(names.begin(), names.end(), item.get<std::string>())
                                 : names.end();
      if (it == names.end()) {
        reader_->add_problem(child_pointer(pointer(key), i), "one of " + list_names(names),
                             item.is_string() ? shorten(dump(item)) : describe(item));
        continue;
      }
      result.push_back(static_cast<std::size_t>(it - names.begin()));
      resolved.push_back(*it);
    }
  }
  (*out_)[std::string(key)] = resolved;
  return result;
}

JsonObject JsonObject::object(std::string_view key) {
  const json* value = find(key);
  if (value && !value->is_object()) {
    type_problem(key, "an object {...}", *value);
    value = nullptr;
  }
  json& out = (*out_)[std::string(key)];
  if (!out.is_object()) out = json::object();
  return JsonObject(reader_, reader_->add_record(value, pointer(key)), &out);
}

std::vector<JsonObject> JsonObject::objects(std::string_view key) {
  std::vector<JsonObject> result;
  const json* value = find(key);
  json& out = (*out_)[std::string(key)];
  out = json::array();
  if (!value) return result;
  if (!value->is_array()) {
    type_problem(key, "an array of objects [{...}, ...]", *value);
    return result;
  }
  // Size the resolved array first: the objects handed out point at its elements.
  for (std::size_t i = 0; i < value->size(); ++i) out.push_back(json::object());
  for (std::size_t i = 0; i < value->size(); ++i) {
    const json* item = &(*value)[i];
    std::string item_pointer = child_pointer(pointer(key), i);
    if (!item->is_object()) {
      reader_->add_problem(item_pointer, "an object {...}", describe(*item));
      item = nullptr;
    }
    result.push_back(JsonObject(reader_, reader_->add_record(item, item_pointer), &out[i]));
  }
  return result;
}

}  // namespace overtop::app
