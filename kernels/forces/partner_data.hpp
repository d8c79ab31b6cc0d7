#pragma once
// What the pair loops read of a particle besides its state: its material's sound speed and
// dynamic viscosity (the momentum sums), whether it is fluid (1) or solid (0), its material id as
// a Real (exact; the pair force's strength table) and 1/m (the pair force: a multiply where a
// division would take four times as long). One Real each per particle, in the state's current
// (cell) order, filled from material, kind, mass and the material table after every reorder.
//
// Why copies rather than materials(material(j)) and kind(j) in the loop: GCC sizes a vectorised
// loop by its narrowest element type. One 32-bit load in the 8-candidate block loop asks for
// vectors of 16 ints, longer than the block, so GCC 12 falls back to 256-bit vectors and every
// double of the block takes two registers. With 64-bit data only, a block is one AVX-512 vector:
// the dam-break step runs 12 % faster (docs/performance.md, one AVX-512 vector per block). The cost
// is 32 bytes per particle and one pass over the particles per force evaluation.
#include "core/types.hpp"
#include "eos/material_params.hpp"

#include <Kokkos_Core.hpp>

#include <cstddef>

namespace capsph {

template <class MemorySpace>
struct PartnerData {
  Kokkos::View<Real*, MemorySpace> sound_speed, viscosity, fluid, material, inverse_mass;

  static constexpr std::size_t bytes_per_particle() { return 5 * sizeof(Real); }
};

template <class MemorySpace>
PartnerData<MemorySpace> allocate_partner_data(const std::size_t n) {
  using View = Kokkos::View<Real*, MemorySpace>;
  return {View("capsph::partner_sound_speed", n), View("capsph::partner_viscosity", n),
          View("capsph::partner_fluid", n), View("capsph::partner_material", n),
          View("capsph::partner_inverse_mass", n)};
}

template <class MemorySpace>
struct FillPartnerData {
  PartnerData<MemorySpace> out;
  MaterialTable<MemorySpace> materials;
  Kokkos::View<const int*, MemorySpace> material, kind;
  Kokkos::View<const Real*, MemorySpace> mass;
  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    const MaterialParams& m = materials(material(i));
    out.sound_speed(i) = m.sound_speed;
    out.viscosity(i) = m.viscosity;
    out.fluid(i) = kind(i) == static_cast<int>(ParticleKind::fluid) ? Real(1) : Real(0);
    out.material(i) = Real(material(i));
    out.inverse_mass(i) = 1 / mass(i);
  }
};

// Fills `out` (sized to the state) for the state's current order.
template <class ExecSpace, class State>
void fill_partner_data(const PartnerData<typename ExecSpace::memory_space>& out,
                       const MaterialTable<typename ExecSpace::memory_space>& materials,
                       const State& s) {
  using Space = typename ExecSpace::memory_space;
  Kokkos::parallel_for("capsph::partner_data", Kokkos::RangePolicy<ExecSpace>(0, s.size()),
                       FillPartnerData<Space>{out, materials, s.material, s.kind, s.mass});
}

// allocate_partner_data and fill_partner_data in one, for tests and benchmarks.
template <class ExecSpace, class State>
PartnerData<typename ExecSpace::memory_space> make_partner_data(
    const MaterialTable<typename ExecSpace::memory_space>& materials, const State& s) {
  const auto out = allocate_partner_data<typename ExecSpace::memory_space>(s.size());
  fill_partner_data<ExecSpace>(out, materials, s);
  return out;
}

}  // namespace capsph
