#pragma once
// Particle state as a structure of arrays: one plain 1-D Kokkos View per component.
//
// The field list is written once, in visit_fields() below; resizing, permuting, copying and output
// all go through it, so a new field is one line there.
#include "core/types.hpp"

#include <Kokkos_Core.hpp>

#include <cstddef>
#include <string>

namespace capsph {

template <class F, class... States>
void visit_fields(F&& f, States&... s);

template <class MemorySpace>
struct ParticleState {
  using memory_space = MemorySpace;
  using RealView = Kokkos::View<Real*, MemorySpace>;
  using IntView = Kokkos::View<int*, MemorySpace>;

  RealView x, y;    // position (m)
  RealView vx, vy;  // velocity (m/s); for solids, the prescribed velocity
  RealView ax, ay;  // acceleration of the last force evaluation (m/s^2)
  RealView rho;     // density (kg/m^3)
  RealView p;       // pressure (Pa), from the equation of state
  RealView mass;    // mass per unit depth (kg/m)
  // Wall particles: unit normal of the wall surface (into the fluid) and the particle's depth
  // below it, for the Morris no-slip condition; zero for every other particle.
  RealView surface_nx, surface_ny, surface_depth;
  IntView material;  // index into the scene's material table
  IntView kind;      // ParticleKind: fluid or prescribed solid
  IntView group;     // motion group of a solid particle (-1: none)
  IntView id;        // id given at creation, kept through every permutation

  template <class F>
  void for_each_field(F&& f) {
    visit_fields(f, *this);
  }
  template <class F>
  void for_each_field(F&& f) const {
    visit_fields(f, *this);
  }

  ParticleState() = default;
  explicit ParticleState(std::size_t n) { resize(n); }

  std::size_t size() const { return x.extent(0); }

  // Allocates unset fields and resizes all, keeping the first min(old, n) entries.
  void resize(std::size_t n) {
    for_each_field([n](const char* name, auto& view) {
      using View = std::decay_t<decltype(view)>;
      if (!view.data() && view.extent(0) == 0)
        view = View(Kokkos::view_alloc(std::string("capsph::") + name), n);
      else
        Kokkos::resize(view, n);
    });
  }

  // Bytes of particle state per particle (the sum of one element of every field).
  static std::size_t bytes_per_particle() {
    std::size_t bytes = 0;
    ParticleState dummy;
    dummy.for_each_field([&bytes](const char*, const auto& view) {
      bytes += sizeof(typename std::decay_t<decltype(view)>::value_type);
    });
    return bytes;
  }
};

// The field list, written once: calls f(name, states.field...) for every field, so one visitor
// can walk several states in step (copying, comparing). States may be const.
template <class F, class... States>
void visit_fields(F&& f, States&... s) {
  f("x", s.x...);
  f("y", s.y...);
  f("vx", s.vx...);
  f("vy", s.vy...);
  f("ax", s.ax...);
  f("ay", s.ay...);
  f("rho", s.rho...);
  f("p", s.p...);
  f("mass", s.mass...);
  f("surface_nx", s.surface_nx...);
  f("surface_ny", s.surface_ny...);
  f("surface_depth", s.surface_depth...);
  f("material", s.material...);
  f("kind", s.kind...);
  f("group", s.group...);
  f("id", s.id...);
}

// Copies every field of src into dst, across memory spaces if needed.
template <class DstSpace, class SrcSpace>
void deep_copy_state(ParticleState<DstSpace>& dst, const ParticleState<SrcSpace>& src) {
  dst.resize(src.size());
  visit_fields([](const char*, auto& d, const auto& s) { Kokkos::deep_copy(d, s); }, dst, src);
}

// A host copy of the whole state: always a separate copy (a snapshot), also for host spaces.
template <class MemorySpace>
ParticleState<Kokkos::HostSpace> create_host_copy(const ParticleState<MemorySpace>& state) {
  ParticleState<Kokkos::HostSpace> host(state.size());
  deep_copy_state(host, state);
  return host;
}

}  // namespace capsph
