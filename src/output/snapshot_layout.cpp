#include "output/snapshot_layout.hpp"

#include "state/particle_state.hpp"

#include <algorithm>
#include <stdexcept>

namespace capsph {

namespace {

struct VectorRule {
  const char* name;
  const char* x;
  const char* y;
};
// Pairs of components that ParaView should see as one vector (Glyph, Stream Tracer, |v|).
constexpr VectorRule vector_rules[] = {
    {"velocity", "vx", "vy"},
    {"acceleration", "ax", "ay"},
    {"surface_normal", "surface_nx", "surface_ny"},
};
// Fields the solver computes for every particle but that mean different things for fluid and
// for solid particles: the wall particles' density and pressure (a dynamic boundary's, or the
// pressure extrapolated from the fluid, docs/walls.md) would set the colour range of the fluid's.
// Each is written twice, NaN where the other kind is: ParaView leaves NaN out of a data range and
// draws it in its NaN colour.
constexpr const char* split_by_kind[] = {"rho", "p"};
constexpr const char* solid_prefix = "solid_";

bool has(const std::vector<std::pair<std::string, bool>>& fields, const std::string& name) {
  return std::any_of(fields.begin(), fields.end(), [&](const auto& f) { return f.first == name; });
}

}  // namespace

std::vector<SnapshotDataset> snapshot_layout(
    const std::vector<std::pair<std::string, bool>>& fields) {
  for (const char* needed : {"x", "y", "kind"})
    if (!has(fields, needed))
      throw std::logic_error(std::string("snapshot layout: the state has no field '") + needed +
                             "'");
  std::vector<SnapshotDataset> layout;
  layout.push_back({snapshot_geometry_name,
                    std::string("/") + snapshot_geometry_name,
                    SnapshotValues::vector,
                    {"x", "y"},
                    false});
  for (const auto& field : fields) {
    // Not a structured binding: C++17 lambdas cannot capture those (clang refuses).
    const std::string& name = field.first;
    const bool integer = field.second;
    if (name == "x" || name == "y") continue;
    const auto rule = std::find_if(std::begin(vector_rules), std::end(vector_rules),
                                   [&](const VectorRule& r) { return name == r.x || name == r.y; });
    if (rule != std::end(vector_rules) && has(fields, rule->x) && has(fields, rule->y)) {
      if (name == rule->x)
        layout.push_back({rule->name,
                          std::string("/fields/") + rule->name,
                          SnapshotValues::vector,
                          {rule->x, rule->y},
                          false});
      continue;
    }
    const bool split = !integer && std::find(std::begin(split_by_kind), std::end(split_by_kind),
                                             name) != std::end(split_by_kind);
    if (split) {
      layout.push_back({name, "/fields/" + name, SnapshotValues::fluid_only, {name}, false});
      const std::string solid = solid_prefix + name;
      layout.push_back({solid, "/fields/" + solid, SnapshotValues::solid_only, {name}, false});
      continue;
    }
    layout.push_back({name, "/fields/" + name, SnapshotValues::scalar, {name}, integer});
  }
  return layout;
}

const std::vector<SnapshotDataset>& particle_snapshot_layout() {
  static const std::vector<SnapshotDataset> layout = [] {
    std::vector<std::pair<std::string, bool>> fields;
    ParticleState<Kokkos::HostSpace>().for_each_field(
        [&fields](const char* name, const auto& view) {
          using T = typename std::decay_t<decltype(view)>::non_const_value_type;
          fields.emplace_back(name, std::is_integral_v<T>);
        });
    return snapshot_layout(fields);
  }();
  return layout;
}

std::vector<std::pair<std::string, std::vector<std::string>>> legend_entries(
    const SnapshotLegend& legend) {
  // Index order of ParticleKind (core/types.hpp).
  static_assert(static_cast<int>(ParticleKind::fluid) == 0 &&
                static_cast<int>(ParticleKind::solid) == 1);
  return {{"material", legend.material}, {"kind", {"fluid", "solid"}}, {"group", legend.group}};
}

}  // namespace capsph
