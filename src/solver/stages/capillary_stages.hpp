#pragma once
// The capillary terms, each its own stage with its own cut-off (docs/walls.md): the pair force
// between fluid pairs and a fluid particle's solid partners (kernels/forces/cohesion_pairs.hpp),
// the Monaghan-Kajtar wall force and the interfacial viscous force in either form, gathered by
// fluid particles over the solids.
#include "forces/cohesion_pairs.hpp"
#include "forces/force_stage.hpp"
#include "walls/interfacial_drag_pairs.hpp"
#include "walls/repulsive_wall_pairs.hpp"
#include "walls/smooth_interfacial_viscosity.hpp"

namespace capsph {

template <class ExecSpace, class Shape, class S>
class CohesionStage final : public ForceStage<ExecSpace> {
 public:
  CohesionStage(const Shape& shape, int num_materials) : shape_(shape), n_(num_materials) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    const CohesionPairs<Shape, typename ExecSpace::memory_space, S> pairs{
        shape_, ctx.pair_strength, n_, ctx.partners, s.x, s.y, s.ax, s.ay};
    fluid_pairs<ExecSpace>("capsph::pair_force", pairs, ctx);
    fluid_solid_pairs<ExecSpace>("capsph::pair_force_walls", pairs, ctx);
  }

 private:
  Shape shape_;
  int n_;
};

template <class ExecSpace, class S>
class RepulsiveWallStage final : public ForceStage<ExecSpace> {
 public:
  RepulsiveWallStage(Real k_over_beta, Real h) : k_over_beta_(k_over_beta), h_(h) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    fluid_solid_pairs<ExecSpace>("capsph::repulsive_wall",
                                 RepulsiveWallPairs<typename ExecSpace::memory_space, S>{
                                     k_over_beta_, h_, s.x, s.y, s.mass, s.ax, s.ay},
                                 ctx);
  }

 private:
  Real k_over_beta_, h_;
};

template <class ExecSpace, class S>
class InterfacialStage final : public ForceStage<ExecSpace> {
 public:
  InterfacialStage(Real eta, Real cutoff) : eta_(eta), cutoff_(cutoff) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    fluid_solid_pairs<ExecSpace>("capsph::interfacial_viscosity",
                                 InterfacialDragPairs<typename ExecSpace::memory_space, S>{
                                     eta_, cutoff_, s.x, s.y, s.vx, s.vy, s.mass, s.ax, s.ay},
                                 ctx);
  }

 private:
  Real eta_, cutoff_;
};

template <class ExecSpace>
class SmoothInterfacialStage final : public ForceStage<ExecSpace> {
 public:
  SmoothInterfacialStage(Real eta, Real cutoff, const InterfacialContact& contact)
      : eta_(eta), cutoff_(cutoff), contact_(contact) {}
  void run(const StageContext<ExecSpace>& ctx) const override {
    auto& s = ctx.state;
    fluid_solid_pairs<ExecSpace>("capsph::smooth_interfacial_viscosity",
                                 SmoothInterfacialViscosity<typename ExecSpace::memory_space>{
                                     s.x, s.y, s.vx, s.vy, s.mass, s.ax, s.ay, eta_, cutoff_,
                                     contact_.count, contact_.weight},
                                 ctx);
  }

 private:
  Real eta_, cutoff_;
  InterfacialContact contact_;
};

}  // namespace capsph
