// The benchmarks' shared fixture: lattice, pair counts, counters, the timed loop, the sizes.
#include "lattice_setup.hpp"

#include "forces/partner_data.hpp"
#include "neighbours/pair_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace capsph::bench {

namespace {

struct CountingVisitor {
  int i;
  bool with_self;
  long long count = 0;
  KOKKOS_INLINE_FUNCTION void operator()(const int j, Real, Real, Real) {
    if (with_self || j != i) ++count;
  }
};

// Over both segments of the list built by kind.
struct CountPairs {
  CellListView<Space> fluid, solid;
  Kokkos::View<const Real*, Space> x, y;
  Kokkos::View<const int*, Space> kind;
  Real cutoff2;
  bool force_pass;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, long long& pairs) const {
    if (force_pass && kind(i) != static_cast<int>(ParticleKind::fluid)) return;
    CountingVisitor visit{i, !force_pass};
    for_each_neighbour(fluid, x, y, x(i), y(i), cutoff2, visit);
    for_each_neighbour(solid, x, y, x(i), y(i), cutoff2, visit);
    pairs += visit.count;
  }
};

}  // namespace

Lattice make_lattice(const int count, const LatticeOptions& options) {
  const Real spacing = lattice_spacing;
  const int side = static_cast<int>(std::lround(std::sqrt(static_cast<double>(count))));
  Lattice lattice;
  lattice.kernel = GaussianKernel(Real(1.3) * spacing);
  const Real support = lattice.kernel.support();
  const Real cutoff = options.max_cutoff > 0 ? options.max_cutoff : support;
  lattice.grid = make_cell_grid(Box{0, 0, side * spacing, side * spacing}, cutoff, false, false,
                                support / columns_per_support, support / cells_per_support);

  ParticleState<Kokkos::HostSpace> host(static_cast<std::size_t>(side) * side);
  // A cellular (Taylor-Green) flow of 1 cm/s and period 16 L0: smooth as a real flow, so that
  // approaching pairs (about half) come in patches and the viscosity's branch stays predictable.
  const Real u0 = Real(0.01), wave = 2 * Real(3.14159265358979323846) / (16 * spacing);
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) {
      const int k = r * side + c;
      const bool solid = r < options.solid_rows;
      host.x(k) = (c + Real(0.5)) * spacing;
      host.y(k) = (r + Real(0.5)) * spacing;
      host.vx(k) = solid ? 0 : u0 * std::sin(wave * host.x(k)) * std::cos(wave * host.y(k));
      host.vy(k) = solid ? 0 : -u0 * std::cos(wave * host.x(k)) * std::sin(wave * host.y(k));
      host.rho(k) = rest_density;
      host.mass(k) = rest_density * spacing * spacing;
      host.material(k) = solid ? 1 : 0;
      host.kind(k) = static_cast<int>(solid ? ParticleKind::solid : ParticleKind::fluid);
      host.group(k) = solid ? 0 : -1;
      host.id(k) = k;
    }
  deep_copy_state(lattice.state, host);
  lattice.n_fluid = side * (side - std::min(side, options.solid_rows));
  lattice.cells.build_by_kind(lattice.grid, lattice.state);
  if (options.cell_order) {
    lattice.cells.reorder(lattice.state);
    lattice.cells.build_by_kind(lattice.grid, lattice.state);
  }
  lattice.contacts.build(lattice.cells.view(Segment::fluid), lattice.state.x, lattice.state.y,
                         lattice.n_fluid, static_cast<int>(lattice.state.size()), cutoff);
  return lattice;
}

long long count_pairs(const CellList<Exec>& cells, const ParticleState<Space>& state,
                      const Real cutoff, const PairPass pass) {
  long long pairs = 0;
  Kokkos::parallel_reduce(
      "capsph::bench::count_pairs", Kokkos::RangePolicy<Exec>(0, static_cast<int>(state.size())),
      CountPairs{cells.view(Segment::fluid), cells.view(Segment::solid), state.x, state.y,
                 state.kind, cutoff * cutoff, pass == PairPass::force_pass},
      pairs);
  return pairs;
}

void set_counters(benchmark::State& st, const std::size_t particles, const long long pairs,
                  const CellList<Exec>& cells, const char* rate_name) {
  // State plus neighbour structures (the reorder scratch included once it exists).
  const double bytes_per_particle =
      static_cast<double>(ParticleState<Space>::bytes_per_particle()) +
      static_cast<double>(PartnerData<Space>::bytes_per_particle()) +
      cells.bytes_per_particle(particles);
  using benchmark::Counter;
  st.counters["particles"] = Counter(static_cast<double>(particles));
  st.counters[rate_name] =
      Counter(static_cast<double>(particles), Counter::kIsIterationInvariantRate);
  if (pairs >= 0)
    st.counters["pairs/s"] =
        Counter(static_cast<double>(pairs), Counter::kIsIterationInvariantRate);
  st.counters["bytes/particle"] = Counter(bytes_per_particle);
}

void run_timed(benchmark::State& st, const std::function<void()>& timed,
               const std::function<void()>& untimed) {
  for (auto _ : st) {
    if (untimed) untimed();
    Kokkos::fence();
    const auto start = std::chrono::steady_clock::now();
    timed();
    Kokkos::fence();
    const auto stop = std::chrono::steady_clock::now();
    st.SetIterationTime(std::chrono::duration<double>(stop - start).count());
  }
}

void lattice_sizes(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(1000, 1000000)->UseManualTime()->Unit(benchmark::kMillisecond);
}

}  // namespace capsph::bench
