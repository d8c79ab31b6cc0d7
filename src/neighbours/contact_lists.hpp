#pragma once
// Where fluid meets solid: the fluid particles within a cut-off of some solid particle, and the
// solid particles within it of some fluid particle, each in ascending order. They are the only
// ones a fluid-solid or solid-fluid gather has work for: in the dam break a fifteenth of the
// particles are wall, most of the fluid is nowhere near it and most of the wall nowhere near
// the fluid. Found from the solid side (each solid flags the fluid particles in its reach, and
// itself when there is one) and compacted by a scan, so the cost is that of the solids'
// neighbourhoods, not a search per fluid particle. Each list is as long as its segment, its tail
// past the count holding -1, so a gather launched over the whole length needs no count on the
// host.
#include "neighbours/pair_loop.hpp"

#include <Kokkos_Core.hpp>

namespace capsph {

namespace detail {

template <class MemorySpace>
struct FlagContacts {
  CellListView<MemorySpace> fluid;
  Kokkos::View<const Real*, MemorySpace> x, y;
  Kokkos::View<int*, MemorySpace> fluid_flag, solid_flag;
  int n_fluid;
  Real cutoff2;
  struct Mark {
    const FlagContacts& f;
    bool any = false;
    // Every solid writes the same 1: the result is the same set whatever the order.
    KOKKOS_INLINE_FUNCTION void operator()(const int j, Real, Real, Real) {
      Kokkos::atomic_or(&f.fluid_flag(j), 1);
      any = true;
    }
  };
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    Mark mark{*this};
    for_each_neighbour(fluid, x, y, x(i), y(i), cutoff2, mark);
    solid_flag(i - n_fluid) = mark.any ? 1 : 0;
  }
};

// list(k) = first + (the k-th flagged index).
template <class MemorySpace>
struct CompactFlagged {
  Kokkos::View<const int*, MemorySpace> flag;
  Kokkos::View<int*, MemorySpace> list;
  int first;
  KOKKOS_INLINE_FUNCTION void operator()(const int i, int& offset, const bool final) const {
    if (flag(i) == 0) return;
    if (final) list(offset) = first + i;
    ++offset;
  }
};

}  // namespace detail

template <class ExecSpace>
class ContactLists {
 public:
  using memory_space = typename ExecSpace::memory_space;
  using IntView = Kokkos::View<int*, memory_space>;

  // fluid: the fluid segment of a list in cell order (fluid particles [0, n_fluid), solids
  // [n_fluid, n)).
  void build(const CellListView<memory_space>& fluid,
             const Kokkos::View<const Real*, memory_space>& x,
             const Kokkos::View<const Real*, memory_space>& y, const int n_fluid, const int n,
             const Real cutoff) {
    const int n_solid = n - n_fluid;
    resize(fluid_flag_, fluid_, n_fluid);
    resize(solid_flag_, solid_, n_solid);
    Kokkos::deep_copy(ExecSpace(), fluid_flag_, 0);
    Kokkos::deep_copy(ExecSpace(), fluid_, -1);
    Kokkos::deep_copy(ExecSpace(), solid_, -1);
    if (n_solid == 0 || n_fluid == 0) return;
    Kokkos::parallel_for("capsph::contact_flags", Kokkos::RangePolicy<ExecSpace>(n_fluid, n),
                         detail::FlagContacts<memory_space>{fluid, x, y, fluid_flag_, solid_flag_,
                                                            n_fluid, cutoff * cutoff});
    Kokkos::parallel_scan("capsph::fluid_contacts", Kokkos::RangePolicy<ExecSpace>(0, n_fluid),
                          detail::CompactFlagged<memory_space>{fluid_flag_, fluid_, 0});
    Kokkos::parallel_scan("capsph::solid_contacts", Kokkos::RangePolicy<ExecSpace>(0, n_solid),
                          detail::CompactFlagged<memory_space>{solid_flag_, solid_, n_fluid});
  }
  // Fluid particles near a solid, ascending, then -1 up to the fluid count.
  Kokkos::View<const int*, memory_space> fluid() const { return fluid_; }
  // Solid particles near the fluid, ascending, then -1 up to the solid count.
  Kokkos::View<const int*, memory_space> solid() const { return solid_; }

  std::size_t bytes() const {
    return (fluid_flag_.extent(0) + fluid_.extent(0) + solid_flag_.extent(0) + solid_.extent(0)) *
           sizeof(int);
  }

 private:
  static void resize(IntView& flag, IntView& list, const int n) {
    if (static_cast<int>(flag.extent(0)) == n) return;
    flag = IntView("capsph::contact_flag", n);
    list = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, "capsph::contacts"), n);
  }
  IntView fluid_flag_, solid_flag_, fluid_, solid_;
};

}  // namespace capsph
