// One summation-density pass, rho_i = sum_j m_j W(r_ij) (kernels/density), on a state in cell
// order with its cell list built, as in the solver's step.
#include "lattice_setup.hpp"
#include "density/summation_density.hpp"

namespace {

using namespace capsph;
using namespace capsph::bench;

void summation_density(benchmark::State& st) {
  Lattice lat = make_lattice(static_cast<int>(st.range(0)));
  run_timed(st, [&] { compute_summation_density<Exec>(lat.kernel, lat.cells.view(), lat.state); });
  set_counters(st, lat.state.size(),
               count_pairs(lat.cells, lat.state, lat.kernel.support(), PairPass::density_pass),
               lat.cells);
}

}  // namespace

BENCHMARK(summation_density)->Apply(lattice_sizes);
