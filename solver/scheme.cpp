#include "scheme.h"

#include "isph_scheme.h"
#include "wcsph_scheme.h"

namespace overtop::solver {

std::unique_ptr<Scheme> make_scheme(const CaseSpec& spec, const State& initial) {
  if (spec.solver.scheme == SchemeKind::Isph) return std::make_unique<IsphScheme>(spec, initial);
  return std::make_unique<WcsphScheme>(spec, initial);
}

}  // namespace overtop::solver
