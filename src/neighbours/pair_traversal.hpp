#pragma once
// The traversals every pair term runs over (docs/solver.md, "Pair terms and traversals"): the
// physics of a pair is written once, in the term; how the pairs are visited lives here.
//
// A pair term T provides, in its pair arithmetic T::S, T::width values per pair:
//   x, y                      the state's position views (the list's cell order)
//   Real cutoff() const
//   struct Own                what particle i loads once, its position first: xi, yi
//   Own own(int i) const
//   void pair(const Own& i, PairIndex j, const Separation<S>& d, S (&to_i)[width],
//             S (&to_j)[width]) const
//                             the pair's shares of i and j, branch-free and finite for every
//                             pair the traversal may mask out (r = 0 included); to_j is used only
//                             by the symmetric sweep, and a gather's compiler drops it
//   static constexpr bool zero_beyond_cutoff
//                             true when pair() itself gives exactly 0 at and beyond cutoff() (a
//                             kernel-weighted sum): the sweep then skips its own range test
// and, by traversal:
//   gather:  void gathered(int i, const Own&, const Real (&sum)[width]) const    writes i
//   sweep:   void given(PairIndex j, const S (&share)[width], bool inside) const
//                             adds j's share; touches j's sums only under `if (inside)`, so that
//                             the vectoriser masks the store (neighbours/pair_loop.hpp)
//            void swept(int i, const Real (&sum)[width]) const                    adds i's sum
//
// gather_pairs() sums, for every particle of a range, its partners within the cut-off in one
// segment of the cell list (all of them: each pair is evaluated from both sides when the two
// particles are in the same segment). sweep_pairs() evaluates each pair of one segment once and
// gives it to both particles, in the row phases of neighbours/row_phases.hpp: half the work,
// no atomics, and the same order on every thread count. Both fix the order in which a particle
// receives its terms by the cell list alone, so results are bitwise the same on every backend
// and thread count. The sweep is for CPU threads; on a GPU the gather runs (force stages pick).
#include "neighbours/pair_loop.hpp"
#include "neighbours/row_phases.hpp"

namespace capsph {

namespace detail {

// Particle i's walk over one segment's candidate runs, summing its share of every pair.
template <class Term>
struct GatherWalk : LaneWalk<GatherWalk<Term>> {
  using S = typename Term::S;
  using Index = LaneIndex<S>;
  static constexpr int width = Term::width;
  const Term& t;
  typename Term::Own own;
  Index self;  // i, or -1 when i is not in the walked segment
  S cutoff2;
  S lanes[width][simd_lanes] = {};

  KOKKOS_FORCEINLINE_FUNCTION void term(const Index j, const int lane, const bool valid) {
    const Separation<S> d = separation<S>(*this, own.xi, own.yi, t.x, t.y, j);
    // & rather than &&: no branch, so the block vectorises.
    const bool in = valid & (d.r2 < cutoff2) & (j != self);
    S to_i[width], to_j[width];
    t.pair(own, j, d, to_i, to_j);
    for (int c = 0; c < width; ++c) lanes[c][lane] += in ? to_i[c] : S(0);
  }
};

// Particle i's half of the search in one segment: each pair once, j's share given at once.
template <class Term>
struct SweepWalk : GivingLaneWalk<SweepWalk<Term>> {
  using S = typename Term::S;
  static constexpr int width = Term::width;
  const Term& t;
  typename Term::Own own;
  S cutoff2;
  S lanes[width][simd_lanes] = {};
  S to_i_lanes[width][simd_lanes] = {}, to_j_lanes[width][simd_lanes] = {};

  // The shares alone; they are summed and given in give(), lane by lane, for the lanes inside
  // the run only (so `valid` needs no test here).
  KOKKOS_FORCEINLINE_FUNCTION void term(const PairIndex j, const int lane, const bool) {
    const Separation<S> d = separation<S>(*this, own.xi, own.yi, t.x, t.y, j);
    S to_i[width], to_j[width];
    t.pair(own, j, d, to_i, to_j);
    if constexpr (Term::zero_beyond_cutoff) {
      for (int c = 0; c < width; ++c) {
        to_i_lanes[c][lane] = to_i[c];
        to_j_lanes[c][lane] = to_j[c];
      }
    } else {
      const bool in = d.r2 < cutoff2;
      for (int c = 0; c < width; ++c) {
        to_i_lanes[c][lane] = in ? to_i[c] : S(0);
        to_j_lanes[c][lane] = in ? to_j[c] : S(0);
      }
    }
  }
  KOKKOS_FORCEINLINE_FUNCTION void give(const PairIndex j, const int lane, const bool inside) {
    S share[width];
    for (int c = 0; c < width; ++c) share[c] = to_j_lanes[c][lane];
    t.given(j, share, inside);
    for (int c = 0; c < width; ++c) lanes[c][lane] += inside ? to_i_lanes[c][lane] : S(0);
  }
};

template <class Walk, int width>
KOKKOS_FORCEINLINE_FUNCTION void sum_walk_lanes(const Walk& w, Real (&sum)[width]) {
  for (int c = 0; c < width; ++c) sum[c] = Real(sum_lanes(w.lanes[c]));
}

// gather_pairs' functor: particle first + k, or list(k), over the segment `partners`.
template <class Term, class MemorySpace>
struct Gather {
  Term term;
  CellListView<MemorySpace> partners;
  int first;
  bool same_segment;                           // i's own segment: skip the self pair
  Kokkos::View<const int*, MemorySpace> list;  // empty: the range; else its entries, -1 none

  KOKKOS_INLINE_FUNCTION void operator()(const int k) const {
    const int i = list.extent(0) > 0 ? list(k) : first + k;
    if (i < 0) return;
    const Real cutoff = term.cutoff();
    using Walk = GatherWalk<Term>;
    using Index = typename Walk::Index;
    Walk walk{{static_cast<int>(term.x.extent(0))},
              term,
              term.own(i),
              same_segment ? static_cast<Index>(i) : Index(-1),
              typename Term::S(cutoff * cutoff)};
    for_each_candidate_range(partners, walk.own.xi, walk.own.yi, cutoff, walk);
    Real sum[Term::width];
    sum_walk_lanes(walk, sum);
    term.gathered(i, walk.own, sum);
  }
};

// sweep_pairs' functor: one cell row of the segment.
template <class Term, class MemorySpace>
struct Sweep {
  Term term;
  CellListView<MemorySpace> cells;

  KOKKOS_INLINE_FUNCTION void row(const int r) const {
    const int nx = cells.grid.nx, end = cells.cell_begin((r + 1) * nx);
    const Real cutoff = term.cutoff();
    for (int i = cells.cell_begin(r * nx); i < end; ++i) {
      SweepWalk<Term> walk{{static_cast<int>(term.x.extent(0))},
                           term,
                           term.own(i),
                           typename Term::S(cutoff * cutoff)};
      for_each_forward_range(cells, i, walk.own.xi, walk.own.yi, cutoff, walk);
      Real sum[Term::width];
      sum_walk_lanes(walk, sum);
      term.swept(i, sum);
    }
  }
};

}  // namespace detail

// For the particles [first, last) (one segment of a list in cell order): the sum of their
// shares of every pair with the particles of segment `partners` within term.cutoff(), handed to
// term.gathered(). same_segment: the particles are partners' own (no self pair).
template <class ExecSpace, class Term>
void gather_pairs(const char* label, const Term& term,
                  const CellListView<typename ExecSpace::memory_space>& partners, const int first,
                  const int last, const bool same_segment) {
  if (last <= first) return;
  Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(0, last - first),
                       detail::Gather<Term, typename ExecSpace::memory_space>{
                           term, partners, first, same_segment, {}});
}

// The same for the particles of `list` (indices, -1 entries skipped: neighbours/
// contact_lists.hpp); same_segment: they are partners' own.
template <class ExecSpace, class Term>
void gather_pairs(const char* label, const Term& term,
                  const CellListView<typename ExecSpace::memory_space>& partners,
                  const Kokkos::View<const int*, typename ExecSpace::memory_space>& list,
                  const bool same_segment = false) {
  if (list.extent(0) == 0) return;
  Kokkos::parallel_for(label, Kokkos::RangePolicy<ExecSpace>(0, list.extent(0)),
                       detail::Gather<Term, typename ExecSpace::memory_space>{term, partners, 0,
                                                                              same_segment, list});
}

// Every pair of segment `cells` within term.cutoff() evaluated once: j's share by
// term.given(), i's summed share by term.swept(), in row phases (row_phases.hpp).
template <class ExecSpace, class Term>
void sweep_pairs(const char* label, const Term& term,
                 const CellListView<typename ExecSpace::memory_space>& cells) {
  // A particle binned in row r searches from where it is now, up to the skin's half above the
  // row: its writes reach cut-off + the whole skin above the row.
  sweep_rows_in_phases<ExecSpace>(
      label, cells.grid, term.cutoff() + 2 * cells.skin,
      detail::Sweep<Term, typename ExecSpace::memory_space>{term, cells});
}

}  // namespace capsph
