// Reading a scene: parse, override, interpret the global tables, then the objects
// (scene_objects.cpp), then check the particle layout (particle_builder.cpp).
#include "scene/scene_reader.hpp"
#include "scene/physics_table.hpp"
#include "scene/scene_precision.hpp"

#include "scene/scene_boundary.hpp"

#include "scene/particle_builder.hpp"
#include "scene/scene_objects.hpp"
#include "scene/scene_overrides.hpp"
#include "scene/scene_probes.hpp"
#include "scene/scene_shapes.hpp"
#include "scene/scene_toml.hpp"
#include "scene/utf8_check.hpp"
#include "scene/term_registry.hpp"
#include "smoothing/smoothing_kernel.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace capsph {

SceneError make_scene_error(const SourceLocation& where, const std::string& what,
                            const std::string& override_text) {
  std::string msg = where.file.empty() ? std::string("scene") : where.file;
  if (where.line > 0) msg += ":" + std::to_string(where.line);
  msg += ": ";
  if (!override_text.empty()) msg += "override '--set " + override_text + "': ";
  if (!where.key.empty()) msg += "key '" + where.key + "': ";
  msg += what;
  return SceneError(msg, where, override_text);
}

namespace {

using detail::format_real;
using detail::Range;
using detail::Table;

// toml11 reports "[error] toml::parse_array: what\n --> file\n  12 | context...": keep the
// what, drop the parser function's name, and append the context lines.
[[noreturn]] void fail_syntax(const detail::ReadContext& ctx, const toml::exception& e) {
  std::string text = e.what();
  const auto newline = text.find('\n');
  std::string first = text.substr(0, newline);
  const std::string rest = newline == std::string::npos ? std::string() : text.substr(newline);
  if (first.rfind("[error] ", 0) == 0) first = first.substr(8);
  if (first.rfind("toml::", 0) == 0) {
    const auto colon = first.find(": ");
    if (colon != std::string::npos) first = first.substr(colon + 2);
  }
  const SourceLocation where{ctx.file, static_cast<int>(e.location().line()), ""};
  throw make_scene_error(where, "TOML syntax error: " + first + rest);
}

void read_domain(const Table& top, Scene& scene) {
  const Table t = top.table("domain", "[domain]", {"min", "max", "periodic_x", "periodic_y"});
  const Vec2 lo = t.vec2("min", "m"), hi = t.vec2("max", "m");
  if (!(hi[0] > lo[0]) || !(hi[1] > lo[1]))
    t.fail("max", "expected max > min in both x and y, got min [" + format_real(lo[0]) + ", " +
                      format_real(lo[1]) + "] and max [" + format_real(hi[0]) + ", " +
                      format_real(hi[1]) + "]: the domain is empty");
  scene.domain = Box{lo[0], lo[1], hi[0], hi[1]};
  scene.periodic_x = t.boolean("periodic_x", false);
  scene.periodic_y = t.boolean("periodic_y", false);
}

void read_discretisation(const Table& top, Scene& scene) {
  const Table t = top.table(
      "discretisation", "[discretisation]",
      {"spacing", "h_over_spacing", "kernel", "precision", "reorder_every", "skin_over_spacing"});
  scene.spacing = t.real("spacing", Range::positive(), "m");
  scene.h_over_spacing = t.real("h_over_spacing", Range::closed(0.5, 4), "", 1.3);
  scene.skin_over_spacing =
      t.real("skin_over_spacing", Range::closed(0, 2), "", default_skin_over_spacing);
  scene.kernel = parse_smoothing_kernel(
      t.choice("kernel", {"gaussian", "cubic_spline", "wendland_c2"}, "gaussian"));
  scene.precision = parse_precision(t.choice("precision", {"double", "mixed", "float"}, "double"));
  if (t.has("reorder_every"))
    t.fail("reorder_every",
           "this key was removed: particles are put into cell order at every "
           "neighbour build, which the vectorised pair loops need; the builds "
           "are set by discretisation.skin_over_spacing (docs/solver.md); "
           "delete it");
}

// The domain must hold a valid neighbour grid for the kernel's support (three cells along a
// periodic direction) and, in a periodic direction, a whole number of lattice spacings, or the
// lattice would have a seam where the period closes.
void check_domain_against_spacing(const Table& top, const Scene& scene) {
  const Table t = top.table("domain", "[domain]", {"min", "max", "periodic_x", "periodic_y"});
  const Real cutoff = smoothing_support_factor(scene.kernel) * scene.smoothing_length() +
                      scene.skin_over_spacing * scene.spacing;
  try {
    make_cell_grid(scene.domain, cutoff, scene.periodic_x, scene.periodic_y);
  } catch (const std::invalid_argument& e) {
    t.fail("max", std::string(e.what()) + " (kernel support " + format_real(cutoff) +
                      " m = " + format_real(smoothing_support_factor(scene.kernel)) + " h)");
  }
  const Real lengths[2] = {scene.domain.xmax - scene.domain.xmin,
                           scene.domain.ymax - scene.domain.ymin};
  const bool periodic[2] = {scene.periodic_x, scene.periodic_y};
  for (int k = 0; k < 2; ++k) {
    if (!periodic[k]) continue;
    const Real cells = lengths[k] / scene.spacing;
    if (std::fabs(cells - std::round(cells)) > 1e-6 * std::max<Real>(1, cells))
      t.fail("max", std::string("the domain is periodic in ") + (k ? "y" : "x") +
                        " but its length " + format_real(lengths[k]) +
                        " m is not a whole number of spacings (" + format_real(scene.spacing) +
                        " m, ratio " + format_real(cells) +
                        "): the lattice would have a seam at the period");
  }
}

void read_time(const Table& top, Scene& scene) {
  const Table t = top.table("time", "[time]",
                            {"end", "dt", "safety", "max_steps", "relax_time", "relax_damping"});
  scene.end_time = t.real("end", Range::positive(), "s");
  scene.dt = t.real("dt", Range::non_negative(), "s; 0 = adaptive", 0);
  if (scene.dt > scene.end_time)
    t.fail("dt", "the fixed step " + format_real(scene.dt) +
                     " s is longer than time.end = " + format_real(scene.end_time) + " s");
  scene.dt_safety = t.real("safety", Range::half_open(0, 2), "", 1);
  scene.max_steps = t.integer("max_steps", -1, std::numeric_limits<long>::max(),
                              "a positive integer, or -1 for no limit", -1);
  if (scene.max_steps == 0)
    t.fail("max_steps", "expected a positive integer, or -1 for no limit, got 0");
  // The relaxation phase damps fluid velocities (dv/dt = -relax_damping v) for t < relax_time.
  scene.relax_time = t.real("relax_time", Range::non_negative(), "s", 0);
  scene.relax_damping = t.real("relax_damping", Range::non_negative(), "1/s", 0);
  if (scene.relax_time > 0 && scene.relax_damping == 0)
    t.fail(t.has("relax_damping") ? "relax_damping" : "relax_time",
           "a relaxation phase (relax_time = " + format_real(scene.relax_time) +
               " s) needs a positive relax_damping (1/s)");
  if (scene.relax_time == 0 && scene.relax_damping > 0)
    t.fail("relax_damping",
           "relax_damping is set but relax_time is 0, so the damping never acts; give "
           "relax_time (s)");
}

void read_physics(const Table& top, Scene& scene) {
  const Table t = physics_table(top);
  scene.gravity = t.vec2("gravity", "m/s^2", Vec2{0, 0});
  const Table av =
      t.table("artificial_viscosity", "[physics.artificial_viscosity]", {"alpha", "beta"});
  scene.artificial_alpha = av.real("alpha", Range::non_negative(), "", 0);
  scene.artificial_beta = av.real("beta", Range::non_negative(), "", 0);
  scene.laminar_viscosity = t.boolean("laminar_viscosity", false);
  scene.density_from_fluid_only =
      t.choice("density_summation", {"all", "fluid_only"}, "all") == "fluid_only";
}

// The EOS pressure is floored at zero unless a scene asks otherwise: the deficient summation
// density of a surface layer would otherwise put it under a spurious tension (with pair forces
// it collapses the outer rows into a dense skin, docs/capillary.md); the bulk pressure that
// balances cohesion is positive and unaffected.
void read_pressure_clamp(const Table& top, Scene& scene) {
  const Table t = physics_table(top);
  scene.clamp_negative_pressure = t.boolean("clamp_negative_pressure", true);
}

void read_output(const Table& top, Scene& scene) {
  const Table t = top.table("output", "[output]",
                            {"snapshot_interval", "series_interval", "checkpoint_interval"});
  scene.snapshot_interval = t.real("snapshot_interval", Range::non_negative(), "s", 0);
  scene.series_interval = t.real("series_interval", Range::non_negative(), "s", 0);
  scene.checkpoint_interval = t.real("checkpoint_interval", Range::non_negative(), "s", 0);
}

// Guards against a spacing in the wrong unit before any memory is spent on the lattice.
void check_particle_estimate(const Table& top, const Scene& scene) {
  const Real area = scene.spacing * scene.spacing;
  Real estimate = 0;
  for (const Block& b : scene.blocks) estimate += detail::shape_area(b) / area;
  for (const Wall& w : scene.walls)
    estimate += 2 * w.layers *
                ((w.max[0] - w.min[0]) + (w.max[1] - w.min[1]) + 4 * w.layers * scene.spacing) /
                scene.spacing;
  constexpr Real limit = 1e8;
  if (estimate > limit)
    top.fail("discretisation", "the scene would hold about " + format_real(std::round(estimate)) +
                                   " particles with spacing " + format_real(scene.spacing) +
                                   " m (limit 1e8): is the spacing in the wrong unit?");
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& file,
                  const std::vector<std::string>& overrides) {
  const detail::ReadContext ctx{file};
  if (const std::string bad = describe_invalid_utf8(text); !bad.empty())
    throw make_scene_error(SourceLocation{file, 0, ""}, "cannot read the scene file: " + bad);
  toml::value root;
  try {
    std::istringstream in(text);
    root = toml::parse(in, file);
  } catch (const toml::exception& e) {
    fail_syntax(ctx, e);
  } catch (const std::exception& e) {
    throw make_scene_error(SourceLocation{file, 0, ""},
                           std::string("TOML syntax error: ") + e.what());
  }
  detail::apply_overrides(root, overrides, ctx);

  Scene scene;
  scene.file = file;
  scene.text = text;
  scene.overrides = overrides;

  // The built-in tables, then the self-owned terms' (scene/term_registry.hpp).
  std::vector<std::string> tables{
      "scene",         "domain",          "discretisation", "time",   "physics",  "output",
      "material",      "block",           "wall",           "motion", "boundary", "contact_angle",
      "liquid_region", "velocity_profile"};
  for (std::string& name : term_table_names()) tables.push_back(std::move(name));
  const Table top(ctx, &root, "", "the top level", tables);
  const Table info = top.table("scene", "[scene]", {"name"});
  std::string stem = std::filesystem::path(file).stem().string();
  scene.name = info.string("name", stem.empty() ? std::string("scene") : stem);

  read_domain(top, scene);
  read_discretisation(top, scene);
  check_domain_against_spacing(top, scene);
  read_time(top, scene);
  read_physics(top, scene);
  read_output(top, scene);
  detail::read_objects(top, scene);
  read_terms(top, scene);
  detail::read_boundary(top, scene);
  detail::read_contact_angle_probes(top, scene);
  detail::read_liquid_region_probes(top, scene);
  detail::read_velocity_profile_probes(top, scene);
  read_pressure_clamp(top, scene);
  check_particle_estimate(top, scene);
  detail::check_precision_resolves_motions(scene);

  // Geometry on the particles themselves: empty blocks, sites outside the domain, overlaps.
  check_lattice(scene, lay_out_lattice(scene));
  return scene;
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw make_scene_error(SourceLocation{path, 0, ""},
                           "cannot read the scene file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    std::string what = "cannot open the scene file";
    if (err) what += std::string(": ") + std::strerror(err);
    throw make_scene_error(SourceLocation{path, 0, ""}, what);
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw make_scene_error(SourceLocation{path, 0, ""}, "cannot read the scene file");
  return parse_scene(text.str(), path, overrides);
}

}  // namespace capsph
