#include "scheme.h"

#include "wcsph_scheme.h"

namespace overtop::solver {

std::unique_ptr<Scheme> make_scheme(const CaseSpec& spec, const State& initial) {
  return std::make_unique<WcsphScheme>(spec, initial);
}

}  // namespace overtop::solver
