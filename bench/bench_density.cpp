// One summation-density pass, rho_i = sum_j m_j W(r_ij) (kernels/density), on a state in cell
// order with its cell list built, as in the solver's step: by the gather loop (the GPU's) and
// by the symmetric row sweep (the CPU threads').
#include "lattice_setup.hpp"
#include "density/symmetric_density.hpp"

namespace {

using namespace capsph;
using namespace capsph::bench;

// Times pass(lattice) on the lattice of st's size and counts the density pass's pairs.
template <class Pass>
void run_density(benchmark::State& st, const Pass& pass) {
  Lattice lat = make_lattice(static_cast<int>(st.range(0)));
  run_timed(st, [&] { pass(lat); });
  set_counters(st, lat.state.size(),
               count_pairs(lat.cells, lat.state, lat.kernel.support(), PairPass::density_pass),
               lat.cells);
}

void summation_density(benchmark::State& st) {
  run_density(st, [](Lattice& lat) {
    compute_summation_density<Exec>(lat.kernel, lat.cells.view(), lat.state);
  });
}

void summation_density_symmetric(benchmark::State& st) {
  if (skipped_off_cpu_threads(st)) return;
  run_density(st, [](Lattice& lat) {
    compute_symmetric_density<Exec>(lat.kernel, lat.cells.view(), lat.state);
  });
}

// The same pass with float pair sums (mixed and float precision).
void summation_density_float(benchmark::State& st) {
  using Density = SummationDensity<GaussianKernel, Space, AllParticlesContribute, float>;
  run_density(st, [](Lattice& lat) {
    const Density density{lat.kernel,     lat.cells.view(), lat.state.x, lat.state.y,
                          lat.state.mass, lat.state.rho,    {}};
    Kokkos::parallel_for("capsph::density", Kokkos::RangePolicy<Exec>(0, lat.state.size()),
                         density);
  });
}

}  // namespace

BENCHMARK(summation_density)->Apply(lattice_sizes);
BENCHMARK(summation_density_float)->Apply(lattice_sizes);
BENCHMARK(summation_density_symmetric)->Apply(lattice_sizes);
