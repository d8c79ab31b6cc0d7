// One summation-density pass, rho_i = sum_j m_j W(r_ij) (kernels/density/density_pairs.hpp), on
// the all-fluid lattice in cell order with its cell list built, as the solver's density stage
// runs it (solver/stages/density_stage.hpp): self terms, then the fluid pairs by the symmetric
// row sweep (the CPU threads'), or by the gather (the GPU's), in double and with float sums.
#include "kernel_launch.hpp"
#include "lattice_setup.hpp"
#include "density/density_pairs.hpp"

namespace {

using namespace capsph;
using namespace capsph::bench;

enum class Traversal { gather, sweep };

template <class S>
void run_density(benchmark::State& st, const Traversal traversal) {
  Lattice lat = make_lattice(static_cast<int>(st.range(0)));
  auto& s = lat.state;
  const DensityPairs<GaussianKernel, Space, S> pairs{lat.kernel, s.x, s.y, s.mass, s.rho};
  const auto fluid = lat.cells.view(Segment::fluid);
  run_timed(st, [&] {
    Kokkos::parallel_for("capsph::density_self", Kokkos::RangePolicy<Exec>(0, s.size()),
                         SelfDensity<Space>{s.mass, s.rho, lat.kernel.value(0.0)});
    if (traversal == Traversal::sweep)
      sweep_pairs<Exec>("capsph::density", pairs, fluid);
    else
      gather_pairs<Exec>("capsph::density", pairs, fluid, 0, lat.n_fluid, true);
  });
  set_counters(st, lat.state.size(),
               count_pairs(lat.cells, lat.state, lat.kernel.support(), PairPass::density_pass),
               lat.cells);
}

void summation_density(benchmark::State& st) { run_density<Real>(st, Traversal::gather); }
void summation_density_float(benchmark::State& st) { run_density<float>(st, Traversal::gather); }
void summation_density_symmetric(benchmark::State& st) {
  if (skipped_off_cpu_threads(st)) return;
  run_density<Real>(st, Traversal::sweep);
}

}  // namespace

BENCHMARK(summation_density)->Apply(lattice_sizes);
BENCHMARK(summation_density_float)->Apply(lattice_sizes);
BENCHMARK(summation_density_symmetric)->Apply(lattice_sizes);
