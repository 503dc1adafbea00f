// A number past a double's range inside a preset file ("dr0": 1e400) is refused at its JSON
// pointer and line/column, as every other bad value, not as JSON without a place.
#include <gtest/gtest.h>

#include <string>

#include "app/preset/preset_loader.h"

namespace overtop::app {

TEST(JsonOverflow, NumberPastADoubleIsRefusedAtItsPlace) {
  struct Case {
    std::string text, expected;
  };
  for (const Case& c : {
           Case{"{\n  \"name\": \"x\",\n  \"dr0\": 1e400\n}", "x.json: /dr0 (line 3, column 10): expected a number within a double's range (|x| <= 1.8e+308), found 1e400\n"},
           Case{"{\"dr0\": -1e999}", "x.json: /dr0 (line 1, column 9): expected a number within a double's range (|x| <= 1.8e+308), found -1e999\n"},
           Case{"{\"walls\": [{\"points\": [[0, 0], [1e500, 1]]}]}", "x.json: /walls/0/points/1/0 (line 1, column 33): expected a number within a double's range (|x| <= 1.8e+308), found 1e500\n"},
           Case{"{\"solver\": {\"cfl\": 0.2, \"c0\": 7e1000}}", "x.json: /solver/c0 (line 1, column 31): expected a number within a double's range (|x| <= 1.8e+308), found 7e1000\n"},
       }) {
    const LoadResult r = load_preset_text(c.text, "x.json", {});
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(format_problems(r.problems), c.expected) << c.text;
  }
}

}  // namespace overtop::app
