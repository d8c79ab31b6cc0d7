// The registry of self-owned terms: a term adds one name to CAPSPH_SELF_OWNED_TERMS and defines
// read_<name>_term in its own file (scene/csf_term.cpp is the example).
#include "scene/term_registry.hpp"

namespace capsph {

// Each entry X(name): the scene table [name], read by read_<name>_term.
#define CAPSPH_SELF_OWNED_TERMS(X) X(pair_force) X(repulsive_wall) X(interfacial_viscosity) X(csf)

#define CAPSPH_DECLARE_TERM_READER(name)                                                          \
  std::shared_ptr<const PhysicsTerm> read_##name##_term(const detail::Table&, const std::string&, \
                                                        const Scene&);
CAPSPH_SELF_OWNED_TERMS(CAPSPH_DECLARE_TERM_READER)
#undef CAPSPH_DECLARE_TERM_READER

const std::vector<RegisteredTerm>& registered_terms() {
#define CAPSPH_TERM_ENTRY(name) RegisteredTerm{#name, &read_##name##_term},
  static const std::vector<RegisteredTerm> terms{CAPSPH_SELF_OWNED_TERMS(CAPSPH_TERM_ENTRY)};
#undef CAPSPH_TERM_ENTRY
  return terms;
}

std::vector<std::string> term_table_names() {
  std::vector<std::string> names;
  for (const RegisteredTerm& t : registered_terms()) names.emplace_back(t.table);
  return names;
}

void read_terms(const detail::Table& top, Scene& scene) {
  for (const RegisteredTerm& t : registered_terms())
    if (auto term = t.read(top, t.table, scene)) {
      if (term->enabled())
        scene.terms.push_back(std::move(term));
      else
        scene.switched_off_terms.emplace_back(t.table);
    }
}

const PhysicsTerm* Scene::term(const std::string& table) const {
  for (const auto& t : terms)
    if (t->table() == table) return t.get();
  return nullptr;
}

bool Scene::has_table(const std::string& table) const {
  if (term(table)) return true;
  for (const std::string& off : switched_off_terms)
    if (off == table) return true;
  return false;
}

}  // namespace capsph
