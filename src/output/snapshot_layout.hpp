#pragma once
// How the particle state appears in a snapshot file, as a ParaView user expects it
// (docs/output_format.md): positions as the (N, 3) geometry, each vector field as one (N, 3)
// array with z = 0, quantities of the fluid alone (density, pressure) apart from the solids'
// values so that walls do not stretch the fluid's colour range. The layout follows from the
// field list alone (visit_fields in state/particle_state.hpp): a field that no rule below names
// is written as it is, so a new field still shows up in ParaView without a change here.
#include <string>
#include <vector>

namespace capsph {

enum class SnapshotValues {
  scalar,      // one state field, every particle's value
  vector,      // two state fields (x and y components) as (N, 3) with z = 0
  fluid_only,  // one state field, NaN where the particle is a solid
  solid_only,  // one state field, NaN where the particle is fluid
};

struct SnapshotDataset {
  std::string name;  // array name shown in ParaView, e.g. "velocity"
  std::string path;  // dataset in the HDF5 file, e.g. "/fields/velocity"
  SnapshotValues values = SnapshotValues::scalar;
  std::vector<std::string> sources;  // the state fields it is made of, e.g. {"vx", "vy"}
  bool integer = false;              // int32 (otherwise float64)
  int components() const { return values == SnapshotValues::vector ? 3 : 1; }
};

// The geometry dataset ("/coordinates", (N, 3), from x and y), which is not an attribute.
inline constexpr const char* snapshot_geometry_name = "coordinates";

// The datasets of a snapshot of a state with these fields (name, integer?), in file order: the
// geometry first, then the attributes. Throws std::logic_error if the state lacks `x`, `y` or
// `kind` (the geometry and the fluid/solid split need them).
std::vector<SnapshotDataset> snapshot_layout(
    const std::vector<std::pair<std::string, bool>>& fields);

// The layout of the particle state as it is compiled (ParticleState's field list).
const std::vector<SnapshotDataset>& particle_snapshot_layout();

// Names of the values of the index fields, so a reader sees "water" rather than material 0:
// the scene's materials (index = `material`) and motion groups (index = `group`); the kinds
// come from ParticleKind.
struct SnapshotLegend {
  std::vector<std::string> material;
  std::vector<std::string> group;
};
// (field, names by value) for every index field: material, kind, group, in that order.
std::vector<std::pair<std::string, std::vector<std::string>>> legend_entries(
    const SnapshotLegend& legend);

}  // namespace capsph
