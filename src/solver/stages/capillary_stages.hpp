#pragma once
// The pair force's stage, with its own cut-off (docs/walls.md): between fluid pairs and between a
// fluid particle and its solid partners (kernels/forces/cohesion_pairs.hpp). The wall force and
// the interfacial viscous force are self-owned terms (scene/repulsive_wall_term.cpp,
// scene/interfacial_term.cpp).
#include "forces/cohesion_pairs.hpp"
#include "forces/force_stage.hpp"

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

}  // namespace capsph
