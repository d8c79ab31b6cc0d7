#pragma once
// The self-owned physics terms (scene/physics_term.hpp), listed once in term_registry.cpp: the
// scene reader accepts their tables and reads them through this list, and the scene description
// (so run.toml's effective parameters) writes them back under the same names.
#include "scene/scene_toml.hpp"
#include "scene/physics_term.hpp"

#include <memory>
#include <string>
#include <vector>

namespace capsph {

// Reads the term's table `table` of the scene's top level; null when the table is absent.
// Runs after the materials and the objects are read, so a term can check the scene against
// itself, and before [boundary], whose wall model asks whether [repulsive_wall] is on. The terms
// are read in registry order into scene.terms, so a term sees the ones before it (the pair force
// is first). Throws SceneError (Table::fail) on bad input.
using TermReader = std::shared_ptr<const PhysicsTerm> (*)(const detail::Table& top,
                                                          const std::string& table,
                                                          const Scene& scene);

struct RegisteredTerm {
  const char* table;
  TermReader read;
};

const std::vector<RegisteredTerm>& registered_terms();

// The registered tables' names, in registry order (the top level's accepted keys).
std::vector<std::string> term_table_names();

// Reads every registered table the scene has into scene.terms, in registry order.
void read_terms(const detail::Table& top, Scene& scene);

}  // namespace capsph
