#pragma once
// Interpretation of a [[block]]'s shape keys (docs/scene_reference.md, [[block]]): rectangle
// (min, max), disc (center, radius), polygon (vertices), circles (circles inline or file, a CSV
// file of "x, y, r" lines), and the fill of solid shapes (fill, layers).
#include "scene/scene_toml.hpp"

namespace capsph::detail {

// The keys a [[block]] accepts for its geometry and fill (besides name, shape, kind, material,
// velocity and group).
const std::vector<std::string>& block_shape_keys();

// Fills b.shape and its geometry, b.fill and b.layers from t; b.kind must be set. Checks the
// geometry against the domain (a circle of a file is reported at its line of the file).
void read_block_shape(const Table& t, const Scene& scene, Block& b);

// For messages: "[x, y]", "[x0, x1] x [y0, y1]" and the domain's box.
std::string vec_text(const Vec2& v);
std::string box_text(Real x0, Real y0, Real x1, Real y1);
std::string domain_text(const Scene& s);
// Whether [x0, x1] x [y0, y1] lies in the domain (to a millionth of the spacing).
bool inside_domain(const Scene& s, Real x0, Real y0, Real x1, Real y1);

// The area of a block's shape (m^2; a union of circles counts each circle whole).
Real shape_area(const Block& b);

}  // namespace capsph::detail
