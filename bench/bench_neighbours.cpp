// Neighbour search: CellList::build (keys, counting sort, sort inside cells) on a state in cell
// order, as the solver calls it every step, and CellList::reorder (all fields permuted into cell
// order) from the lattice's creation order, the largest permutation a run meets. pairs/s only
// puts their cost on the scale of a density pass (its pair count).
#include "lattice_setup.hpp"

namespace {

using namespace capsph;
using namespace capsph::bench;

void set_neighbour_counters(benchmark::State& st, const Lattice& lat) {
  set_counters(st, lat.state.size(),
               count_pairs(lat.cells, lat.state, lat.kernel.support(), PairPass::density_pass),
               lat.cells);
}

void cell_list_build(benchmark::State& st) {
  Lattice lat = make_lattice(static_cast<int>(st.range(0)));
  run_timed(st, [&] { lat.cells.build(lat.grid, lat.state); });
  set_neighbour_counters(st, lat);
}

void cell_list_reorder(benchmark::State& st) {
  LatticeOptions creation_order;
  creation_order.cell_order = false;
  Lattice lat = make_lattice(static_cast<int>(st.range(0)), creation_order);
  ParticleState<Space> initial;
  deep_copy_state(initial, lat.state);
  run_timed(
      st, [&] { lat.cells.reorder(lat.state); },
      [&] {  // back to creation order, and the list for it
        deep_copy_state(lat.state, initial);
        lat.cells.build(lat.grid, lat.state);
      });
  set_neighbour_counters(st, lat);
}

}  // namespace

BENCHMARK(cell_list_build)->Apply(lattice_sizes);
BENCHMARK(cell_list_reorder)->Apply(lattice_sizes);
