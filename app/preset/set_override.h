#pragma once
// `--set key.path=value` (and the members of --sweep and --nu-s): a path and a JSON value,
// written into the preset document before it is read, so that an override passes every check
// the file does.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/preset/problem.h"

namespace overtop::app {

struct Override {
  std::vector<std::string> path;  // key.path split at dots
  nlohmann::json value;           // the value as JSON if it parses, else the string itself
  std::string flag;  // the command-line flag it came from ("--set", "--sweep", …): its problems name it
};

/// Splits "a.b.0.c=value"; a problem (and nullopt) when there is no '=', an empty segment, a
/// number out of a double's range or a value with a repeated key.
std::optional<Override> parse_override(const std::string& argument, const std::string& flag,
                                       std::vector<Problem>& problems);

/// Writes the override into `doc` and returns the pointer of the highest node it created or
/// replaced: problems at or under it are the flag's, not the file's. Objects missing on the way
/// are created, so that unknown keys are caught (and suggested) by the reader.
std::optional<std::string> apply_override(nlohmann::json& doc, const Override& o, std::vector<Problem>& problems);

}  // namespace overtop::app
