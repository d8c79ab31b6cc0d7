#pragma once
// The resolved parameters of a scene as TOML text, for the header of every output.
//
// Every field of Scene is written, defaults included, in the layout of the scene file, so the
// text reads back (parse_scene) into the same scene: provenance (file, overrides, groups) is
// written as comments, the original text is Scene::text. Wall thickness is written as layers.
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace capsph {

std::string describe_scene(const Scene& scene);

// The lines of a describe_scene() text, trailing comments and blank lines dropped, each
// prefixed by its table header, so two texts compare line by line and a difference can be named
// as "[time] end = 2.0". Whole-line comments (provenance) are kept.
std::vector<std::string> parameter_lines(const std::string& text);

}  // namespace capsph
