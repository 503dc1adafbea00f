#include "app/preset/set_override.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "app/preset/json_reader.h"

namespace overtop::app {

using nlohmann::json;

std::optional<Override> parse_override(const std::string& argument, const std::string& flag,
                                       std::vector<Problem>& problems) {
  std::size_t eq = argument.find('=');
  Override o;
  o.flag = flag;
  if (eq != std::string::npos && eq > 0) {
    std::string key = argument.substr(0, eq);
    std::size_t start = 0;
    while (true) {
      std::size_t dot = key.find('.', start);
      o.path.push_back(key.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  bool ok = !o.path.empty();
  for (const std::string& segment : o.path) ok = ok && !segment.empty();
  if (!ok) {
    problems.push_back({flag, "", "key.path=value", json_quoted(argument)});
    return std::nullopt;
  }
  std::string text = argument.substr(eq + 1);
  std::string pointer;
  for (const std::string& segment : o.path) pointer = child_pointer(pointer, segment);
  // A number past the range of a double is no JSON value either, but it is not a string.
  char* end = nullptr;
  errno = 0;
  const double number = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0' && errno == ERANGE && std::isinf(number)) {
    problems.push_back({flag, pointer, "a number within the range of a double (magnitude below 1.8e308)",
                        text + " (out of range)"});
    return std::nullopt;
  }
  std::vector<Problem> json_problems;
  std::optional<json> parsed = parse_json(text, flag, json_problems);
  if (parsed && !json_problems.empty()) {  // valid JSON with a repeated key: refused as in a file
    for (Problem& p : json_problems) problems.push_back({flag, pointer + p.pointer, p.expected, p.found});
    return std::nullopt;
  }
  o.value = parsed ? *parsed : json(text);  // not JSON: the value is the string itself
  return o;
}

namespace {

bool is_index(const std::string& segment) {
  return segment.find_first_not_of("0123456789") == std::string::npos && segment.size() < 10;
}

}  // namespace

std::optional<std::string> apply_override(json& doc, const Override& o, std::vector<Problem>& problems) {
  json* node = &doc;
  std::string pointer;
  std::optional<std::string> created;
  for (std::size_t i = 0; i < o.path.size(); ++i) {
    const std::string& segment = o.path[i];
    const bool last = i + 1 == o.path.size();
    if (node->is_object()) {
      pointer = child_pointer(pointer, segment);
      if (!node->contains(segment)) {
        if (!created) created = pointer;
        (*node)[segment] = json::object();
      }
      node = &(*node)[segment];
    } else if (node->is_array()) {
      if (!is_index(segment) || std::stoul(segment) >= node->size()) {
        std::string range = node->empty() ? "none, the array is empty"
                                          : "0 to " + std::to_string(node->size() - 1);
        problems.push_back({o.flag, pointer, "an array index (" + range + ")", json_quoted(segment)});
        return std::nullopt;
      }
      pointer = child_pointer(pointer, std::stoul(segment));
      node = &(*node)[std::stoul(segment)];
    } else {
      problems.push_back({o.flag, pointer, "an object or array to hold " + json_quoted(segment),
                          describe(*node)});
      return std::nullopt;
    }
    if (last) *node = o.value;
  }
  return created.value_or(pointer);
}

}  // namespace overtop::app
