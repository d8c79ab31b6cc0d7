#pragma once
// The scene: everything a run needs, in SI units, as read from a TOML scene file
// (docs/scene_reference.md documents every key, its unit and default).
//
// The reader (scene_reader.hpp) fills and validates this; the particle builder turns blocks and
// walls into particles; the solver reads only this struct, never the TOML.
#include "core/box.hpp"
#include "core/precision.hpp"
#include "core/types.hpp"
#include "smoothing/smoothing_kernel_kind.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace capsph {

class PhysicsTerm;  // scene/physics_term.hpp

using Vec2 = std::array<Real, 2>;

// Where a value came from, for error messages that name file, line and key.
struct SourceLocation {
  std::string file;
  int line = 0;
  std::string key;  // dotted path, e.g. "block[2].max"
};

struct Material {
  std::string name;
  Real density = 1000;           // rest density rho0 (kg/m^3)
  Real viscosity = 0;            // dynamic viscosity mu (Pa s), used by the Morris laminar term
  Real sound_speed = 0;          // numerical sound speed c (m/s) of the Tait EOS
  Real eos_exponent = 7;         // Tait gamma
  Real background_pressure = 0;  // added to the EOS pressure (Pa)
};

// "circles": the union of a list of circles, inline or read from a CSV file (circle_file.hpp).
enum class BlockShape { rectangle, disc, polygon, circles };
// How a shape is filled (shape_layout.hpp): the scene's square lattice, or layers that follow
// the surface (rings in a circle), each (k + 1/2) L0 below it, as a flat wall's rows are.
enum class BlockFill { lattice, conforming };

struct CircleShape {
  Vec2 center{0, 0};
  Real radius = 0;
  int line = 0;  // its line in the CSV file (0: given inline)
};

// A region of particles on the lattice or on surface-conforming layers.
struct Block {
  std::string name;
  BlockShape shape = BlockShape::rectangle;
  ParticleKind kind = ParticleKind::fluid;
  int material = 0;                  // index into Scene::materials
  Vec2 min{0, 0}, max{0, 0};         // rectangle corners (m)
  Vec2 center{0, 0};                 // disc centre (m)
  Real radius = 0;                   // disc radius (m)
  std::vector<Vec2> vertices;        // polygon, counter-clockwise (m)
  std::vector<CircleShape> circles;  // the circles of a "circles" block (m)
  std::string circles_file;  // the CSV file they came from, as the scene names it ("": inline)
  BlockFill fill = BlockFill::lattice;
  int layers = 0;              // conforming fill: the outer layers only (0: all)
  bool around_solids = false;  // fluid: leave out sites within L0 of a solid particle
  Vec2 velocity{0, 0};         // initial velocity (m/s)
  int group = -1;              // motion group (solids only; -1: fixed)
  SourceLocation where;
};

// A solid wall of `layers` lattice layers laid outside the inner rectangle [min, max] on the
// named sides (a tank: left, right, bottom).
struct Wall {
  std::string name;
  int material = 0;
  Vec2 min{0, 0}, max{0, 0};  // inner (fluid-side) rectangle (m)
  int layers = 3;
  bool left = false, right = false, bottom = false, top = false;
  int group = -1;
  SourceLocation where;
};

// Prescribed velocity of a motion group: zero before `start`, a linear ramp to `velocity` over
// `ramp` seconds, constant until `stop`, zero after.
struct Motion {
  std::string group;
  Vec2 velocity{0, 0};
  Real start = 0;
  Real stop = 1e300;
  Real ramp = 0;
  SourceLocation where;
};

// How solid particles take part in the SPH sums (docs/walls.md):
// - dynamic: solids enter every sum with their own summation density and EOS pressure;
// - extrapolated: solids fill the fluid's density sum with their mass and carry a pressure
//   extrapolated from the fluid next to them (Adami, Hu & Adams 2012);
// - repulsive: solids leave the density, pressure and viscous sums; only the Monaghan-Kajtar
//   force ([repulsive_wall]), the pair force and the interfacial force act between them and fluid.
// `viscous` couples the fluid's laminar viscosity to the solids (no_slip, with the Morris
// extrapolation of wall velocities) or not at all (free_slip).
enum class WallModel { dynamic, extrapolated, repulsive };
enum class WallViscous { no_slip, free_slip };

struct WallTreatment {
  WallModel model = WallModel::dynamic;
  WallViscous viscous = WallViscous::no_slip;
  // Whether solids take part in the density, pressure and viscous sums (all but the repulsive
  // model).
  bool solids_in_sums() const { return model != WallModel::repulsive; }
};

// A contact-angle probe (docs/method.md section 7, analysis/contact_angle.hpp): a straight wall on
// which the run measures the angle of the liquid's interface at every time-series row, written
// as the columns theta_<name>, contact_x_<name>, contact_y_<name>, fit_points_<name>.
struct ContactAngleProbe {
  std::string name;
  Vec2 wall_point{0, 0};        // a point on the wall surface (m)
  Vec2 wall_normal{0, 1};       // unit normal into the fluid region
  Vec2 liquid_direction{1, 0};  // unit vector along the wall, from the contact line into the liquid
  Real near = 0, far = 0;       // fit window, m from the wall (0, 0: 2h and 8h)
  SourceLocation where;
};

// A region of the domain whose liquid is measured at every time-series row
// (analysis/liquid_region.hpp): columns liquid_area_<name>, saturation_<name> and, with a front
// direction, front_<name>.
struct LiquidRegionProbe {
  std::string name;
  Vec2 min{0, 0}, max{0, 0};  // the box (m)
  int front_axis = -1;        // 0: x, 1: y; -1: no front column
  int front_sign = 1;         // +1: the liquid enters at min[axis] and advances towards +
  SourceLocation where;
};

// A velocity-profile probe (analysis/velocity_profile.hpp): across a straight channel between two
// parallel wall faces, the flow velocity along the channel is fitted with a parabola, written to
// the time series as u_wall_<name>, u_centre_<name> and profile_points_<name>; the slip length
// follows (docs/walls.md).
struct VelocityProfileProbe {
  std::string name;
  int across = 0;                 // 0: faces at x = const (velocity along y), 1: faces at y = const
  Real face_lo = 0, face_hi = 0;  // the two wall faces (m)
  Real band_lo = 0, band_hi = 0;  // the stretch of channel sampled, along it (m)
  SourceLocation where;
};

// The neighbour list's skin over the lattice spacing when a scene gives none (docs/solver.md).
inline constexpr Real default_skin_over_spacing = 0.25;

struct Scene {
  // Provenance
  std::string file;  // path of the scene file
  std::string text;  // its full text (recorded in every output)
  std::string name;
  std::vector<std::string> overrides;  // --set key=value, in order

  // Domain and discretisation
  Box domain;
  bool periodic_x = false, periodic_y = false;
  Real spacing = 0;            // lattice spacing L0 (m)
  Real h_over_spacing = 1.3;   // h / L0
  Real skin_over_spacing = 0;  // neighbour-list skin / L0 (0: rebuilt every step)
  SmoothingKernelKind kernel = SmoothingKernelKind::gaussian;
  Precision precision = Precision::double_;  // arithmetic of the pair sums and the state

  // Time
  Real end_time = 0;    // s
  Real dt = 0;          // fixed step (s); 0 = chosen every step from the limits
  Real dt_safety = 1;   // multiplies every time-step limit
  long max_steps = -1;  // stop after this many steps (-1: no limit)
  // Relaxation phase: for t < relax_time fluid velocities are damped, dv/dt = -relax_damping v,
  // to bring a scene to rest before anything moves (the tube of docs/method.md section 6).
  Real relax_time = 0;     // s
  Real relax_damping = 0;  // 1/s

  // Body force (gravity) per unit mass (m/s^2)
  Vec2 gravity{0, 0};

  // Physics switches
  Real artificial_alpha = 0;  // Monaghan artificial viscosity (0 and 0: off)
  Real artificial_beta = 0;
  bool laminar_viscosity = false;        // Morris (1997) term with the materials' mu
  bool density_from_fluid_only = false;  // summation over fluid neighbours only
  bool clamp_negative_pressure = true;   // free surfaces: a deficient summation density gives
                                         // no tension (P >= background), see docs/method.md

  // Output
  Real snapshot_interval = 0;    // s between particle snapshots (0: first and last only)
  Real series_interval = 0;      // s between time-series rows (0: every step)
  Real checkpoint_interval = 0;  // s of simulated time between checkpoints (0: at the end only)

  std::vector<Material> materials;
  std::vector<Block> blocks;
  std::vector<Wall> walls;
  std::vector<std::string> groups;  // motion group names; Block/Wall::group index this
  std::vector<Motion> motions;

  WallTreatment boundary;  // [boundary]: the wall model
  std::vector<ContactAngleProbe> contact_angle_probes;
  std::vector<LiquidRegionProbe> liquid_region_probes;
  std::vector<VelocityProfileProbe> velocity_profile_probes;
  // The self-owned terms the scene's tables ask for, in registry order (scene/term_registry.hpp).
  std::vector<std::shared_ptr<const PhysicsTerm>> terms;
  // The registered tables present with enabled = false: nothing of theirs runs.
  std::vector<std::string> switched_off_terms;
  // The term read from [table]; null when the table is absent or switched off.
  const PhysicsTerm* term(const std::string& table) const;
  // Whether the scene has the registered table [table], switched on or off.
  bool has_table(const std::string& table) const;

  Real smoothing_length() const { return h_over_spacing * spacing; }
};

}  // namespace capsph
