// The registry of self-owned terms: a term adds one name to CAPSPH_SELF_OWNED_TERMS and defines
// read_<name>_term in its own file (scene/csf_term.cpp is the example).
#include "scene/term_registry.hpp"

namespace capsph {

// Each entry X(name): the scene table [name], read by read_<name>_term.
#define CAPSPH_SELF_OWNED_TERMS(X) X(csf)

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
    if (auto term = t.read(top, t.table, scene)) scene.terms.push_back(std::move(term));
}

}  // namespace capsph
