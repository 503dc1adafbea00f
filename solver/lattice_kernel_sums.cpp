#include "lattice_kernel_sums.h"

#include <cmath>

namespace overtop::solver {

LatticeKernelSums lattice_kernel_sums(const Kernel& kernel, Real dr0) {
  const int reach = static_cast<int>(std::ceil(kernel.support() / dr0)) + 1;
  const Real volume = dr0 * dr0;
  LatticeKernelSums s{0.0, 0.0};
  // Rows j > 0 lie above the particle: the top row sees only j <= 0.
  for (int j = -reach; j <= reach; ++j)
    for (int i = -reach; i <= reach; ++i) {
      const Real w = volume * kernel.value(dr0 * std::hypot(static_cast<Real>(i), static_cast<Real>(j)));
      s.bulk += w;
      if (j <= 0) s.top_row += w;
    }
  return s;
}

}  // namespace overtop::solver
