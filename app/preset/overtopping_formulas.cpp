#include "app/preset/overtopping_formulas.h"

#include <fmt/format.h>

#include "app/preset/json_reader.h"

namespace overtop::app {

void read_overtopping_formulas(JsonObject root, OvertoppingFormulasSpec& spec) {
  JsonObject formulas = root.object("overtopping_formulas");
  JsonObject w = formulas.object("weggel");
  WeggelFormulaSpec& s = spec.weggel;
  s.q0_star = w.optional_number("q0_star");
  if (s.q0_star && !(*s.q0_star > 0.0))
    w.add_problem("q0_star", "a number > 0 (Weggel's Q*0, read from SPM 1984 figs 7-24..7-34)",
                  fmt::format("{}", *s.q0_star));
  s.alpha = w.optional_number("alpha");
  if (s.alpha && !(*s.alpha > 0.0))
    w.add_problem("alpha", "a number > 0 (Weggel's alpha)", fmt::format("{}", *s.alpha));
  s.source = w.string("source", "");
  // A number with no source is a number nobody can check.
  if ((s.q0_star || s.alpha) && s.source.empty())
    w.add_problem("source", "where Q*0 and alpha were read (e.g. \"SPM 1984 fig 7-25, ds/H0' = 2, H0'/gT^2 = 0.002\")",
                  "nothing");
}

}  // namespace overtop::app
