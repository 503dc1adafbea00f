// A key given twice in one JSON object: nlohmann keeps the last without a word, so a preset
// could run with a value its author did not see. Every repeat is refused at its JSON pointer,
// beside the document's other problems.
#include <gtest/gtest.h>

#include <string>

#include "app/preset/preset_loader.h"

namespace overtop::app {
namespace {

std::string problems(const std::string& text) { return format_problems(load_preset_text(text, "d.json", {}).problems); }

const std::string kBody = R"("dr0": 0.01, "duration": 0.1,
  "domain": {"min": [-0.05, -0.05], "max": [0.65, 0.45]},
  "walls": [{"points": [[0, 0.4], [0, 0], [0.6, 0], [0.6, 0.4]]}],
  "probes": [{"name": "front", "type": "surge_front", "position": [0, 0]}])";

TEST(DuplicateKeys, EveryRepeatIsRefusedAtItsPointer) {
  const std::string fluid = R"("fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.3]}}])";
  EXPECT_EQ(problems("{" + kBody + ", " + fluid + "}"), "");
  // The same key in sibling objects is no repeat.
  EXPECT_EQ(problems("{" + kBody + R"(, "fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.3]}},
                                                   {"box": {"min": [0.3, 0], "max": [0.4, 0.1]}}]})"),
            "");
  const std::string repeat = "\" a second time (which would silently replace the first)\n";
  // Top level, nested object, object inside an array (index counted past scalars and arrays), and
  // a key with "/" escaped as in RFC 6901; each repeat once, in file order.
  EXPECT_EQ(problems("{" + kBody + ", " + fluid + R"(, "dr0": 0.02})"),
            "d.json: /dr0: expected each key once in an object, found \"dr0" + repeat);
  EXPECT_EQ(problems("{" + kBody + R"(, "fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.3], "min": [0.1, 0]}}]})"),
            "d.json: /fluid/0/box/min: expected each key once in an object, found \"min" + repeat);
  EXPECT_EQ(problems("{" + kBody + ", " + fluid +
                     R"(, "output": {"range": [0, 1], "fps": 10, "fps": 20, "fps": 30}})"),
            "d.json: /output/fps: expected each key once in an object, found \"fps" + repeat +
                "d.json: /output/fps: expected each key once in an object, found \"fps" + repeat);
  EXPECT_EQ(problems("{" + kBody + R"(, "fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.3]}},
                                                   {"box": {"min": [0.3, 0], "max": [0.4, 0.1]}, "box": {"min": [0.3, 0], "max": [0.4, 0.1]}}]})"),
            "d.json: /fluid/1/box: expected each key once in an object, found \"box" + repeat);
  const std::string escaped = problems("{" + kBody + ", " + fluid + R"(, "metrics": {"a/b": 1, "a/b": 2}})");
  EXPECT_EQ(escaped.rfind("d.json: /metrics/a~1b: expected each key once in an object, found \"a/b" + repeat, 0), 0u)
      << escaped;
}

}  // namespace
}  // namespace overtop::app
