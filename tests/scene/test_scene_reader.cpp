// Scene reader: every key reads back, defaults, overrides, the shipped cases, the resolved
// description, and the malformed corpus (tests/scene/malformed: each file names the message
// fragment and the line it must be reported with). Host-only: plain TEST()s.
// Over 400 lines: one test per table of the scene format, sharing the minimal scene and the
// message helpers at the top; the malformed cases live as files in tests/scene/malformed.
#include "scene/particle_builder.hpp"
#include "scene/physics_term.hpp"
#include "scene/scene_description.hpp"
#include "scene/pair_force.hpp"
#include "scene/scene_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace capsph;
namespace fs = std::filesystem;

// The source tree, found from this file's path (tests/scene/test_scene_reader.cpp).
fs::path source_dir() { return fs::path(__FILE__).parent_path().parent_path().parent_path(); }

// Every key of the layout, none at its default.
const char* const full_scene = R"(
[scene]
name = "everything"

[domain]
min = [-0.1, -0.2]
max = [1.1, 2.0]
periodic_x = true
periodic_y = false

[discretisation]
spacing = 0.01
h_over_spacing = 1.5
kernel = "wendland_c2"
# (reorder_every, a removed key, was here; the line numbers below count this line)

[time]
end = 0.75
dt = 1e-4
safety = 0.5
max_steps = 1000
relax_time = 0.05
relax_damping = 20

[physics]
gravity = [0.5, -9.81]
artificial_viscosity = { alpha = 0.05, beta = 0.1 }
laminar_viscosity = true
density_summation = "fluid_only"

[output]
snapshot_interval = 0.01
series_interval = 0.001

[[material]]
name = "oil"
density = 900
viscosity = 0.1
sound_speed = 30.5
eos_exponent = 1
background_pressure = 100

[[material]]
name = "steel"
density = 7800.0
sound_speed = 30.5

[[block]]
name = "pool"
shape = "rectangle"
kind = "fluid"
material = "oil"
min = [0.0, 0.0]
max = [0.5, 0.3]
velocity = [0.25, -0.5]

[[block]]
name = "ball"
shape = "disc"
kind = "solid"
material = "steel"
center = [0.8, 0.6]
radius = 0.1
group = "piston"

[[wall]]
name = "floor"
material = "steel"
min = [-0.1, 0.0]
max = [1.1, 1.0]
thickness = 0.04
sides = ["bottom", "top"]
group = "plates"

[[motion]]
group = "piston"
velocity = [0.0, -0.002]
start = 0.1
stop = 0.6
ramp = 0.05

[[motion]]
group = "plates"
velocity = [0.01, 0.0]
)";

// The fewest keys a scene needs.
const char* const minimal_scene = R"(
[domain]
min = [0, 0]
max = [1, 1]
[discretisation]
spacing = 0.1
[time]
end = 1
[[material]]
name = "water"
density = 1000
sound_speed = 10
[[block]]
name = "water"
material = "water"
min = [0, 0]
max = [0.5, 0.5]
)";

std::string message_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "test.toml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a SceneError";
  return {};
}

TEST(SceneReader, ReadsEveryKey) {
  const Scene s = parse_scene(full_scene, "cases/everything.toml");
  EXPECT_EQ(s.file, "cases/everything.toml");
  EXPECT_EQ(s.text, full_scene);
  EXPECT_TRUE(s.overrides.empty());
  EXPECT_EQ(s.name, "everything");
  EXPECT_DOUBLE_EQ(s.domain.xmin, -0.1);
  EXPECT_DOUBLE_EQ(s.domain.ymin, -0.2);
  EXPECT_DOUBLE_EQ(s.domain.xmax, 1.1);
  EXPECT_DOUBLE_EQ(s.domain.ymax, 2.0);
  EXPECT_TRUE(s.periodic_x);
  EXPECT_FALSE(s.periodic_y);
  EXPECT_DOUBLE_EQ(s.spacing, 0.01);
  EXPECT_DOUBLE_EQ(s.h_over_spacing, 1.5);
  EXPECT_DOUBLE_EQ(s.smoothing_length(), 0.015);
  EXPECT_EQ(s.kernel, SmoothingKernelKind::wendland_c2);
  EXPECT_DOUBLE_EQ(s.end_time, 0.75);
  EXPECT_DOUBLE_EQ(s.dt, 1e-4);
  EXPECT_DOUBLE_EQ(s.dt_safety, 0.5);
  EXPECT_EQ(s.max_steps, 1000);
  EXPECT_DOUBLE_EQ(s.relax_time, 0.05);
  EXPECT_DOUBLE_EQ(s.relax_damping, 20);
  EXPECT_DOUBLE_EQ(s.gravity[0], 0.5);
  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);
  EXPECT_DOUBLE_EQ(s.artificial_alpha, 0.05);
  EXPECT_DOUBLE_EQ(s.artificial_beta, 0.1);
  EXPECT_TRUE(s.laminar_viscosity);
  EXPECT_TRUE(s.density_from_fluid_only);
  EXPECT_DOUBLE_EQ(s.snapshot_interval, 0.01);
  EXPECT_DOUBLE_EQ(s.series_interval, 0.001);

  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "oil");
  EXPECT_DOUBLE_EQ(s.materials[0].density, 900);
  EXPECT_DOUBLE_EQ(s.materials[0].viscosity, 0.1);
  EXPECT_DOUBLE_EQ(s.materials[0].sound_speed, 30.5);
  EXPECT_DOUBLE_EQ(s.materials[0].eos_exponent, 1);
  EXPECT_DOUBLE_EQ(s.materials[0].background_pressure, 100);
  EXPECT_EQ(s.materials[1].name, "steel");
  EXPECT_DOUBLE_EQ(s.materials[1].density, 7800);

  ASSERT_EQ(s.groups, (std::vector<std::string>{"piston", "plates"}));
  ASSERT_EQ(s.blocks.size(), 2u);
  const Block& pool = s.blocks[0];
  EXPECT_EQ(pool.name, "pool");
  EXPECT_EQ(pool.shape, BlockShape::rectangle);
  EXPECT_EQ(pool.kind, ParticleKind::fluid);
  EXPECT_EQ(pool.material, 0);
  EXPECT_DOUBLE_EQ(pool.min[0], 0.0);
  EXPECT_DOUBLE_EQ(pool.max[1], 0.3);
  EXPECT_DOUBLE_EQ(pool.velocity[0], 0.25);
  EXPECT_DOUBLE_EQ(pool.velocity[1], -0.5);
  EXPECT_EQ(pool.group, -1);
  EXPECT_EQ(pool.where.file, "cases/everything.toml");
  EXPECT_EQ(pool.where.line, 48);
  EXPECT_EQ(pool.where.key, "block[0]");
  const Block& ball = s.blocks[1];
  EXPECT_EQ(ball.shape, BlockShape::disc);
  EXPECT_EQ(ball.kind, ParticleKind::solid);
  EXPECT_EQ(ball.material, 1);
  EXPECT_DOUBLE_EQ(ball.center[0], 0.8);
  EXPECT_DOUBLE_EQ(ball.center[1], 0.6);
  EXPECT_DOUBLE_EQ(ball.radius, 0.1);
  EXPECT_EQ(ball.group, 0);

  ASSERT_EQ(s.walls.size(), 1u);
  const Wall& w = s.walls[0];
  EXPECT_EQ(w.name, "floor");
  EXPECT_EQ(w.material, 1);
  EXPECT_EQ(w.layers, 4);  // round(0.04 / 0.01)
  EXPECT_FALSE(w.left);
  EXPECT_FALSE(w.right);
  EXPECT_TRUE(w.bottom);
  EXPECT_TRUE(w.top);
  EXPECT_EQ(w.group, 1);
  EXPECT_EQ(w.where.key, "wall[0]");

  ASSERT_EQ(s.motions.size(), 2u);
  EXPECT_EQ(s.motions[0].group, "piston");
  EXPECT_DOUBLE_EQ(s.motions[0].velocity[1], -0.002);
  EXPECT_DOUBLE_EQ(s.motions[0].start, 0.1);
  EXPECT_DOUBLE_EQ(s.motions[0].stop, 0.6);
  EXPECT_DOUBLE_EQ(s.motions[0].ramp, 0.05);
  EXPECT_EQ(s.motions[1].group, "plates");
  EXPECT_DOUBLE_EQ(s.motions[1].start, 0);
  EXPECT_GE(s.motions[1].stop, 1e300);
  EXPECT_DOUBLE_EQ(s.motions[1].ramp, 0);
}

TEST(SceneReader, AppliesDefaults) {
  const Scene s = parse_scene(minimal_scene, "dir/minimal.toml");
  EXPECT_EQ(s.name, "minimal");  // the file's stem
  EXPECT_FALSE(s.periodic_x);
  EXPECT_FALSE(s.periodic_y);
  EXPECT_DOUBLE_EQ(s.h_over_spacing, 1.3);
  EXPECT_EQ(s.kernel, SmoothingKernelKind::gaussian);
  EXPECT_DOUBLE_EQ(s.dt, 0);
  EXPECT_DOUBLE_EQ(s.dt_safety, 1);
  EXPECT_EQ(s.max_steps, -1);
  EXPECT_DOUBLE_EQ(s.relax_time, 0);
  EXPECT_DOUBLE_EQ(s.relax_damping, 0);
  EXPECT_DOUBLE_EQ(s.gravity[0], 0);
  EXPECT_DOUBLE_EQ(s.gravity[1], 0);
  EXPECT_DOUBLE_EQ(s.artificial_alpha, 0);
  EXPECT_DOUBLE_EQ(s.artificial_beta, 0);
  EXPECT_FALSE(s.laminar_viscosity);
  EXPECT_FALSE(s.density_from_fluid_only);
  EXPECT_DOUBLE_EQ(s.snapshot_interval, 0);
  EXPECT_DOUBLE_EQ(s.series_interval, 0);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_DOUBLE_EQ(s.materials[0].viscosity, 0);
  EXPECT_DOUBLE_EQ(s.materials[0].eos_exponent, 7);
  EXPECT_DOUBLE_EQ(s.materials[0].background_pressure, 0);
  ASSERT_EQ(s.blocks.size(), 1u);
  EXPECT_EQ(s.blocks[0].shape, BlockShape::rectangle);
  EXPECT_EQ(s.blocks[0].kind, ParticleKind::fluid);
  EXPECT_DOUBLE_EQ(s.blocks[0].velocity[0], 0);
  EXPECT_EQ(s.blocks[0].group, -1);
  EXPECT_TRUE(s.walls.empty());
  EXPECT_TRUE(s.groups.empty());
  EXPECT_TRUE(s.motions.empty());
}

TEST(SceneReader, WallLayersDefaultToThree) {
  const std::string text = std::string(minimal_scene) + R"(
[[wall]]
name = "box"
material = "water"
min = [0.3, 0.3]
max = [0.7, 0.7]
sides = ["top"]
)";
  EXPECT_EQ(parse_scene(text, "t.toml").walls.at(0).layers, 3);
}

TEST(SceneReader, OverridesChangeValues) {
  const std::vector<std::string> overrides = {
      "time.end=0.5",
      "discretisation.spacing = 0.005",
      "material[0].viscosity=1e-3",
      "material.steel.density=8000",
      "block.pool.max=[0.4, 0.2]",
      "block[0].velocity[1]=0",
      "domain.max[1]=3",
      "discretisation.kernel=cubic_spline",  // a bare word is a string
      "scene.name=\"renamed\"",
      "physics.artificial_viscosity.alpha=0.25",  // into an inline table
      "physics.laminar_viscosity=false",
      "motion[0].stop=inf",
  };
  const Scene s = parse_scene(full_scene, "everything.toml", overrides);
  EXPECT_EQ(s.overrides, overrides);
  EXPECT_DOUBLE_EQ(s.end_time, 0.5);
  EXPECT_DOUBLE_EQ(s.spacing, 0.005);
  EXPECT_DOUBLE_EQ(s.materials[0].viscosity, 1e-3);
  EXPECT_DOUBLE_EQ(s.materials[1].density, 8000);
  EXPECT_DOUBLE_EQ(s.blocks[0].max[0], 0.4);
  EXPECT_DOUBLE_EQ(s.blocks[0].max[1], 0.2);
  EXPECT_DOUBLE_EQ(s.blocks[0].velocity[0], 0.25);
  EXPECT_DOUBLE_EQ(s.blocks[0].velocity[1], 0);
  EXPECT_DOUBLE_EQ(s.domain.ymax, 3);
  EXPECT_EQ(s.kernel, SmoothingKernelKind::cubic_spline);
  EXPECT_EQ(s.name, "renamed");
  EXPECT_DOUBLE_EQ(s.artificial_alpha, 0.25);
  EXPECT_DOUBLE_EQ(s.artificial_beta, 0.1);
  EXPECT_FALSE(s.laminar_viscosity);
  EXPECT_TRUE(std::isinf(s.motions[0].stop));
  // The wall thickness is re-converted with the overridden spacing: 0.04 / 0.005.
  EXPECT_EQ(s.walls[0].layers, 8);
  // Overrides apply in order: the last one wins.
  EXPECT_DOUBLE_EQ(parse_scene(minimal_scene, "m.toml", {"time.end=2", "time.end=3"}).end_time, 3);
}

TEST(SceneReader, OverridesCreateMissingTablesAndKeys) {
  const Scene s = parse_scene(minimal_scene, "m.toml",
                              {"output.snapshot_interval=0.1", "physics.gravity=[0, -1]"});
  EXPECT_DOUBLE_EQ(s.snapshot_interval, 0.1);
  EXPECT_DOUBLE_EQ(s.gravity[1], -1);
}

TEST(SceneReader, BadOverridesNameTheOverride) {
  struct Case {
    std::string override_text, fragment;
  };
  const std::vector<Case> cases = {
      {"time.ned=0.5", "key 'time.ned': unknown key in [time]"},
      {"time.ned=0.5", "did you mean 'end'?"},
      {"tme.end=0.5", "key 'tme': unknown key in the top level"},
      {"material[5].density=1", "index 5 is out of range"},
      {"material.sea.density=1", "no element of 'material' is named 'sea'"},
      {"material[0].dens=1", "key 'material[0].dens': unknown key in [[material]]"},
      {"time.end=-1", "key 'time.end': expected a positive number (s), got -1"},
      {"time.end=abc", "expected a positive number (s), got the string \"abc\""},
      {"time.end=1e-3.5", "is not a TOML value"},
      {"time.end", "expected key=value"},
      {"=3", "the key before '=' is empty"},
      {"time..end=1", "expected a dotted key"},
      {"domain.min.x=1", "'domain.min' is an array of 2 elements, not a table"},
      {"time.end[0]=1", "'time.end' is not an array"},
      {"discretisation.kernel=quintic", "expected one of \"gaussian\", \"cubic_spline\" or"},
  };
  for (const auto& c : cases) {
    const std::string msg = message_of(minimal_scene, {c.override_text});
    EXPECT_NE(msg.find("override '--set " + c.override_text + "'"), std::string::npos)
        << c.override_text << " -> " << msg;
    EXPECT_NE(msg.find(c.fragment), std::string::npos) << c.override_text << " -> " << msg;
    EXPECT_EQ(msg.rfind("test.toml: ", 0), 0u) << msg;  // no line: the value is not in the file
  }
}

TEST(SceneReader, ErrorsCarryTheirLocation) {
  try {
    parse_scene(std::string(minimal_scene) + "[extra]\n", "x.toml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.where().file, "x.toml");
    EXPECT_EQ(e.where().line, 18);
    EXPECT_EQ(e.where().key, "extra");
    EXPECT_TRUE(e.override_text().empty());
  }
}

TEST(SceneReader, MissingFileIsAClearError) {
  const std::string path = (fs::temp_directory_path() / "capsph_no_such_scene.toml").string();
  try {
    read_scene(path);
    FAIL();
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ": cannot open the scene file"), std::string::npos) << msg;
    EXPECT_NE(msg.find("No such file"), std::string::npos) << msg;
  }
  try {
    read_scene(fs::temp_directory_path().string());
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos);
  }
}

TEST(SceneReader, ReadsFromFileAndKeepsText) {
  const fs::path path = fs::temp_directory_path() / "capsph_scene_reader_test.toml";
  {
    std::ofstream out(path);
    out << minimal_scene;
  }
  const Scene s = read_scene(path.string(), {"time.end=2"});
  EXPECT_EQ(s.file, path.string());
  EXPECT_EQ(s.text, minimal_scene);
  EXPECT_EQ(s.name, "capsph_scene_reader_test");
  EXPECT_DOUBLE_EQ(s.end_time, 2);
  fs::remove(path);
}

// The resolved description reads back into the same scene.
void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.domain.xmin, b.domain.xmin);
  EXPECT_EQ(a.domain.ymin, b.domain.ymin);
  EXPECT_EQ(a.domain.xmax, b.domain.xmax);
  EXPECT_EQ(a.domain.ymax, b.domain.ymax);
  EXPECT_EQ(a.periodic_x, b.periodic_x);
  EXPECT_EQ(a.periodic_y, b.periodic_y);
  EXPECT_EQ(a.spacing, b.spacing);
  EXPECT_EQ(a.h_over_spacing, b.h_over_spacing);
  EXPECT_EQ(a.kernel, b.kernel);
  EXPECT_EQ(a.end_time, b.end_time);
  EXPECT_EQ(a.dt, b.dt);
  EXPECT_EQ(a.dt_safety, b.dt_safety);
  EXPECT_EQ(a.max_steps, b.max_steps);
  EXPECT_EQ(a.relax_time, b.relax_time);
  EXPECT_EQ(a.relax_damping, b.relax_damping);
  EXPECT_EQ(a.gravity, b.gravity);
  EXPECT_EQ(a.artificial_alpha, b.artificial_alpha);
  EXPECT_EQ(a.artificial_beta, b.artificial_beta);
  EXPECT_EQ(a.laminar_viscosity, b.laminar_viscosity);
  EXPECT_EQ(a.density_from_fluid_only, b.density_from_fluid_only);
  EXPECT_EQ(a.boundary.model, b.boundary.model);
  EXPECT_EQ(a.boundary.viscous, b.boundary.viscous);
  ASSERT_EQ(a.terms.size(), b.terms.size());
  for (std::size_t i = 0; i < a.terms.size(); ++i) {
    EXPECT_EQ(a.terms[i]->table(), b.terms[i]->table());
    EXPECT_EQ(a.terms[i]->describe(), b.terms[i]->describe());
  }
  EXPECT_EQ(a.snapshot_interval, b.snapshot_interval);
  EXPECT_EQ(a.series_interval, b.series_interval);
  ASSERT_EQ(a.materials.size(), b.materials.size());
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(a.materials[i].name, b.materials[i].name);
    EXPECT_EQ(a.materials[i].density, b.materials[i].density);
    EXPECT_EQ(a.materials[i].viscosity, b.materials[i].viscosity);
    EXPECT_EQ(a.materials[i].sound_speed, b.materials[i].sound_speed);
    EXPECT_EQ(a.materials[i].eos_exponent, b.materials[i].eos_exponent);
    EXPECT_EQ(a.materials[i].background_pressure, b.materials[i].background_pressure);
  }
  ASSERT_EQ(a.blocks.size(), b.blocks.size());
  for (std::size_t i = 0; i < a.blocks.size(); ++i) {
    const Block &x = a.blocks[i], &y = b.blocks[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape, y.shape);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.material, y.material);
    if (x.shape == BlockShape::rectangle) {
      EXPECT_EQ(x.min, y.min);
      EXPECT_EQ(x.max, y.max);
    } else {
      EXPECT_EQ(x.center, y.center);
      EXPECT_EQ(x.radius, y.radius);
    }
    EXPECT_EQ(x.velocity, y.velocity);
    EXPECT_EQ(x.group, y.group);
  }
  ASSERT_EQ(a.walls.size(), b.walls.size());
  for (std::size_t i = 0; i < a.walls.size(); ++i) {
    const Wall &x = a.walls[i], &y = b.walls[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.material, y.material);
    EXPECT_EQ(x.min, y.min);
    EXPECT_EQ(x.max, y.max);
    EXPECT_EQ(x.layers, y.layers);
    EXPECT_EQ(x.left, y.left);
    EXPECT_EQ(x.right, y.right);
    EXPECT_EQ(x.bottom, y.bottom);
    EXPECT_EQ(x.top, y.top);
    EXPECT_EQ(x.group, y.group);
  }
  EXPECT_EQ(a.groups, b.groups);
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    EXPECT_EQ(a.motions[i].group, b.motions[i].group);
    EXPECT_EQ(a.motions[i].velocity, b.motions[i].velocity);
    EXPECT_EQ(a.motions[i].start, b.motions[i].start);
    EXPECT_EQ(a.motions[i].stop, b.motions[i].stop);
    EXPECT_EQ(a.motions[i].ramp, b.motions[i].ramp);
  }
}

TEST(SceneReader, DescriptionReadsBackToTheSameScene) {
  const Scene full = parse_scene(full_scene, "everything.toml", {"time.end=0.7"});
  const std::string text = describe_scene(full);
  EXPECT_NE(text.find("# override: --set time.end=0.7"), std::string::npos) << text;
  EXPECT_NE(text.find("layers = 4"), std::string::npos) << text;
  expect_same_scene(full, parse_scene(text, "everything.toml"));

  const Scene minimal = parse_scene(minimal_scene, "minimal.toml");
  const std::string described = describe_scene(minimal);
  // Defaults are spelled out.
  for (const char* line :
       {"h_over_spacing = 1.3", "kernel = \"gaussian\"", "safety = 1.0", "max_steps = -1",
        "eos_exponent = 7.0", "density_summation = \"all\"", "velocity = [0.0, 0.0]"})
    EXPECT_NE(described.find(line), std::string::npos) << line << "\n" << described;
  expect_same_scene(minimal, parse_scene(described, "minimal.toml"));
}

// A self-owned term's table with enabled = false runs nothing: it is not among the scene's
// terms, the description (what ran) leaves it out, and the scene still knows the table is there
// (the study switches it on and off per run).
TEST(SceneReader, ASwitchedOffTermRunsNothing) {
  const std::string table = "[interfacial_viscosity]\neta = 0.002\ncutoff = 0.2\n";
  const Scene on = parse_scene(std::string(minimal_scene) + table, "on.toml");
  ASSERT_NE(on.term("interfacial_viscosity"), nullptr);
  EXPECT_NE(describe_scene(on).find("[interfacial_viscosity]"), std::string::npos);
  const Scene off = parse_scene(std::string(minimal_scene) + table, "off.toml",
                                {"interfacial_viscosity.enabled=false"});
  EXPECT_EQ(off.term("interfacial_viscosity"), nullptr);
  EXPECT_TRUE(off.terms.empty());
  EXPECT_TRUE(off.has_table("interfacial_viscosity"));
  EXPECT_EQ(describe_scene(off).find("[interfacial_viscosity]"), std::string::npos);
  EXPECT_FALSE(parse_scene(minimal_scene, "none.toml").has_table("interfacial_viscosity"));
}

// The pair force is a term like the others: first in the registry (its stage runs right after
// the built-in ones), its cut-off its range, switched off by shape = "none"; set_pair_force (the
// calibration step's) replaces it in that place, and its description reads back into the same
// strengths.
TEST(SceneReader, PairForceIsATerm) {
  const std::string tables =
      "[interfacial_viscosity]\neta = 0.002\ncutoff = 0.2\n"
      "[pair_force]\nshape = \"spline\"\nrange = 0.3\n"
      "[[pair_force.strength]]\na = \"water\"\nb = \"water\"\ns = 0.01\n";
  Scene on = parse_scene(std::string(minimal_scene) + tables, "on.toml");
  ASSERT_NE(pair_force_of(on), nullptr);
  EXPECT_EQ(pair_force_of(on)->shape, PairForceShape::spline);
  ASSERT_EQ(on.terms.size(), 2u);
  EXPECT_EQ(on.terms.front()->table(), "pair_force");
  EXPECT_EQ(on.terms.front()->cutoff(on), 0.3);

  const Scene off =
      parse_scene(std::string(minimal_scene) + tables, "off.toml", {"pair_force.shape=\"none\""});
  EXPECT_EQ(pair_force_of(off), nullptr);
  EXPECT_TRUE(off.has_table("pair_force"));
  EXPECT_EQ(describe_scene(off).find("[pair_force]"), std::string::npos);

  PairForce stronger = *pair_force_of(on);
  stronger.strength[0] = 0.02;
  set_pair_force(on, stronger);
  ASSERT_EQ(on.terms.size(), 2u);
  EXPECT_EQ(on.terms.front()->table(), "pair_force");
  EXPECT_EQ(pair_force_of(on)->strength, std::vector<Real>{0.02});
  const Scene back = parse_scene(describe_scene(on), "back.toml");
  ASSERT_NE(pair_force_of(back), nullptr);
  EXPECT_EQ(pair_force_of(back)->strength, pair_force_of(on)->strength);
  EXPECT_EQ(pair_force_of(back)->range, 0.3);
}

// What runs is what the record says (run.toml's `parameters` is describe_scene): a model implied by
// other tables is spelled out, and so is the density summation it forces.
TEST(SceneReader, DescriptionRecordsTheEffectiveWallPhysics) {
  const std::string repulsive = std::string(minimal_scene) + "[repulsive_wall]\nstrength = 3.0\n";
  const Scene r = parse_scene(repulsive, "repulsive.toml");
  EXPECT_EQ(r.boundary.model, WallModel::repulsive);
  EXPECT_EQ(r.boundary.viscous, WallViscous::free_slip);
  EXPECT_TRUE(r.density_from_fluid_only);
  const std::string text = describe_scene(r);
  for (const char* line : {"[boundary]\nmodel = \"repulsive\"\nviscous = \"free_slip\"",
                           "density_summation = \"fluid_only\""})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  expect_same_scene(r, parse_scene(text, "repulsive.toml"));

  const Scene d = parse_scene(minimal_scene, "minimal.toml");
  EXPECT_EQ(d.boundary.model, WallModel::dynamic);
  EXPECT_EQ(d.boundary.viscous, WallViscous::no_slip);

  const Scene e = parse_scene(std::string(minimal_scene) +
                                  "[boundary]\nmodel = \"extrapolated\"\nviscous = \"free_slip\"\n"
                                  "[repulsive_wall]\nstrength = 3.0\nrange = 0.045\n"
                                  "[interfacial_viscosity]\neta = 0.002\ncutoff = 0.2\n"
                                  "form = \"smooth\"\n",
                              "extrapolated.toml");
  EXPECT_EQ(e.boundary.model, WallModel::extrapolated);
  EXPECT_EQ(e.boundary.viscous, WallViscous::free_slip);
  EXPECT_FALSE(e.density_from_fluid_only);
  EXPECT_NE(e.term("repulsive_wall"), nullptr);  // the guard
  ASSERT_NE(e.term("interfacial_viscosity"), nullptr);
  const std::string described = describe_scene(e);
  for (const char* line :
       {"model = \"extrapolated\"", "density_summation = \"all\"", "form = \"smooth\""})
    EXPECT_NE(described.find(line), std::string::npos) << line << "\n" << described;
  expect_same_scene(e, parse_scene(described, "extrapolated.toml"));
}

// Every shipped case reads, builds and describes itself.
// Every scene of cases/ (study_*.toml are study files, docs/study.md, read by test_study_file).
TEST(SceneReader, EveryCaseLoads) {
  const fs::path cases = source_dir() / "cases";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(cases))
    if (entry.path().extension() == ".toml" && entry.path().stem().string().rfind("study_", 0) != 0)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 5u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    try {
      const Scene s = read_scene(file.string());
      const auto particles = build_particles(s);
      EXPECT_GT(particles.size(), 0u);
      EXPECT_EQ(s.name, file.stem().string());
      expect_same_scene(s, parse_scene(describe_scene(s), file.string()));
      std::printf("%-24s %8zu particles\n", file.filename().string().c_str(), particles.size());
    } catch (const SceneError& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

// The expected fragments ("# expect: ...", one or more) and line ("# line: N" or "none") of a
// corpus file, from its leading comment lines.
struct Expectation {
  std::vector<std::string> fragments;
  int line = -1;  // 0: the message has no line
};

Expectation expectation_of(const fs::path& file) {
  Expectation e;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    auto value = [&line](const char* tag) {
      const std::string t = tag;
      if (line.rfind(t, 0) != 0) return std::string();
      std::string v = line.substr(t.size());
      v.erase(0, v.find_first_not_of(' '));
      v.erase(v.find_last_not_of(" \r") + 1);
      return v;
    };
    if (const auto f = value("# expect:"); !f.empty()) e.fragments.push_back(f);
    if (const auto l = value("# line:"); !l.empty()) e.line = l == "none" ? 0 : std::stoi(l);
  }
  return e;
}

TEST(SceneReader, MalformedCorpus) {
  const fs::path folder = fs::path(__FILE__).parent_path() / "malformed";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  EXPECT_GE(files.size(), 20u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const Expectation expected = expectation_of(file);
    ASSERT_FALSE(expected.fragments.empty()) << "no '# expect:' line";
    ASSERT_GE(expected.line, 0) << "no '# line:' line";
    try {
      const Scene s = read_scene(file.string());
      build_particles(s);
      ADD_FAILURE() << "no SceneError";
    } catch (const SceneError& e) {
      const std::string msg = e.what();
      const std::string where =
          file.string() + (expected.line > 0 ? ":" + std::to_string(expected.line) : "") + ": ";
      EXPECT_EQ(msg.rfind(where, 0), 0u)
          << "expected the message to start with '" << where << "':\n"
          << msg;
      EXPECT_EQ(e.where().line, expected.line) << msg;
      for (const auto& fragment : expected.fragments)
        EXPECT_NE(msg.find(fragment), std::string::npos)
            << "fragment '" << fragment << "' not in:\n"
            << msg;
    }
  }
}

}  // namespace
