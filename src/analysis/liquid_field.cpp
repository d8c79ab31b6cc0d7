#include "analysis/liquid_field.hpp"

#include "neighbours/pair_loop.hpp"

namespace capsph {

namespace {
template <class Kernel>
struct SumKernel {
  Kernel kernel;
  Real sum = 0;
  void operator()(int, Real, Real, const Real r2) { sum += kernel.value(std::sqrt(r2)); }
};
}  // namespace

LiquidField::LiquidField(const ParticleState<Kokkos::HostSpace>& state, const CellGrid& grid,
                         SmoothingKernelKind kernel, Real h, Real spacing)
    : kernel_(kernel), h_(h), spacing_(spacing) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < state.size(); ++i)
    n += state.kind(i) == static_cast<int>(ParticleKind::fluid);
  fluid_.resize(n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.kind(i) != static_cast<int>(ParticleKind::fluid)) continue;
    visit_fields([&](const char*, auto& dst, const auto& src) { dst(k) = src(i); }, fluid_, state);
    ++k;
  }
  cells_.build(grid, fluid_);
  scale_ =
      with_smoothing_kernel(kernel, h, [&](auto w) { return 1 / lattice_kernel_sum(w, spacing); }) *
      spacing * spacing;
}

Real LiquidField::colour(Real x, Real y) const {
  return with_smoothing_kernel(kernel_, h_, [&](auto w) {
    SumKernel<decltype(w)> acc{w};
    const Real support = w.support();
    for_each_neighbour(cells_.view(), fluid_.x, fluid_.y, x, y, support * support, acc);
    return acc.sum * scale_;
  });
}

}  // namespace capsph
