#include "analysis/interface_particles.hpp"

#include "neighbours/pair_loop.hpp"
#include "smoothing/smoothing_kernel.hpp"

namespace capsph {

namespace {

template <class Kernel>
struct FluidNumberDensity {
  Kernel kernel;
  const ParticleState<Kokkos::HostSpace>& s;
  Real sum = 0;
  void operator()(const int j, Real, Real, const Real r2) {
    if (s.kind(j) == static_cast<int>(ParticleKind::fluid)) sum += kernel.value(std::sqrt(r2));
  }
};

}  // namespace

std::vector<char> find_interface_particles(const ParticleState<Kokkos::HostSpace>& state,
                                           const CellGrid& grid, SmoothingKernelKind kind, Real h,
                                           Real spacing, Real fraction) {
  // The cell list wraps periodic positions in place: work on a copy.
  ParticleState<Kokkos::HostSpace> s;
  deep_copy_state(s, state);
  CellList<Kokkos::DefaultHostExecutionSpace> cells;
  cells.build(grid, s);
  std::vector<char> flag(s.size(), 0);
  with_smoothing_kernel(kind, h, [&](auto kernel) {
    const Real bulk = lattice_kernel_sum(kernel, spacing) / (spacing * spacing);
    const Real support2 = kernel.support() * kernel.support();
    const auto view = cells.view();
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind(i) != static_cast<int>(ParticleKind::fluid)) continue;
      FluidNumberDensity<decltype(kernel)> acc{kernel, s};
      for_each_neighbour(view, s.x, s.y, s.x(i), s.y(i), support2, acc);
      flag[i] = acc.sum < fraction * bulk;
    }
    return 0;
  });
  return flag;
}

}  // namespace capsph
