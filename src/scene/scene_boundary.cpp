#include "scene/scene_boundary.hpp"
#include "scene/physics_table.hpp"

namespace capsph::detail {

const char* wall_model_name(WallModel model) {
  switch (model) {
    case WallModel::dynamic:
      return "dynamic";
    case WallModel::extrapolated:
      return "extrapolated";
    case WallModel::repulsive:
      return "repulsive";
  }
  return "?";
}

const char* wall_viscous_name(WallViscous viscous) {
  return viscous == WallViscous::free_slip ? "free_slip" : "no_slip";
}

void read_boundary(const Table& top, Scene& scene) {
  const Table t = top.table("boundary", "[boundary]", {"model", "viscous"});
  const Table physics = physics_table(top);
  // Without [boundary] a scene keeps the model its other tables imply: Monaghan-Kajtar walls
  // alone when [repulsive_wall] is on, dynamic solids otherwise.
  const bool wall_force = scene.term("repulsive_wall") != nullptr;
  const std::string implied = wall_force ? "repulsive" : "dynamic";
  const std::string model = t.choice("model", {"dynamic", "extrapolated", "repulsive"}, implied);
  WallTreatment& w = scene.boundary;
  w.model = model == "extrapolated" ? WallModel::extrapolated
            : model == "repulsive"  ? WallModel::repulsive
                                    : WallModel::dynamic;
  const bool repulsive = w.model == WallModel::repulsive;
  const std::string viscous =
      t.choice("viscous", {"no_slip", "free_slip"}, repulsive ? "free_slip" : "no_slip");
  w.viscous = viscous == "free_slip" ? WallViscous::free_slip : WallViscous::no_slip;

  const bool summation_given = physics.has("density_summation");
  if (repulsive) {
    if (!wall_force)
      t.fail("model",
             "the repulsive wall model needs [repulsive_wall] (its force is then the "
             "only one that keeps the fluid out of the solids)");
    if (w.viscous == WallViscous::no_slip)
      t.fail("viscous",
             "the repulsive wall model takes the solids out of the viscous sums, so "
             "its walls are free_slip; use model = \"dynamic\" or \"extrapolated\" for "
             "no_slip walls");
    if (summation_given && !scene.density_from_fluid_only)
      physics.fail("density_summation",
                   "the repulsive wall model (" +
                       std::string(t.has("model") ? "[boundary]" : "implied by [repulsive_wall]") +
                       ") leaves solids out of the density sums: "
                       "give \"fluid_only\" or no density_summation, or choose [boundary] model = "
                       "\"dynamic\" or \"extrapolated\"");
    scene.density_from_fluid_only = true;
  }
  if (w.model == WallModel::extrapolated) {
    if (summation_given && scene.density_from_fluid_only)
      physics.fail("density_summation",
                   "the extrapolated wall model fills the fluid's density sums with the solids: "
                   "give \"all\" or no density_summation");
    scene.density_from_fluid_only = false;
  }
}

}  // namespace capsph::detail
