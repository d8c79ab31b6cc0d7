#pragma once
// Plane geometry of the solid shapes a scene can describe (docs/scene_reference.md, [[block]]):
// circles and simple polygons, with the distance and outward normal of the nearest surface point
// that the wall treatments need (a wall particle's depth below the surface and the surface's
// direction, particle_builder.hpp).
#include "scene/scene.hpp"

#include <utility>
#include <vector>

namespace capsph {

// Twice the signed area is the shoelace sum; > 0 when the vertices run counter-clockwise.
Real signed_area(const std::vector<Vec2>& vertices);

// The first pair of edges (i, j), i < j, that cross or touch without being neighbours, or
// (-1, -1) when the closed polygon is simple. Edge i runs from vertex i to vertex i + 1.
std::pair<int, int> first_crossing(const std::vector<Vec2>& vertices);

// Whether (x, y) lies inside the polygon (even-odd rule) or within `tolerance` of its boundary.
bool inside_polygon(const std::vector<Vec2>& vertices, Real x, Real y, Real tolerance);

// The nearest point of a shape's surface seen from a point inside it: its distance (the depth
// of the point below the surface) and the unit normal of the surface there, pointing out of the
// shape (from the solid into the fluid).
struct SurfaceDistance {
  Real depth = 0;
  Real nx = 0, ny = 0;
};

// Over every edge of the polygon; a point on an edge takes that edge's outward normal. The
// vertices must run counter-clockwise.
SurfaceDistance polygon_surface(const std::vector<Vec2>& ccw_vertices, Real x, Real y);

// Of one circle, for a point inside it (depth R - |p - c|, the normal radial). The centre has no
// direction: depth R and normal (0, 0).
SurfaceDistance circle_surface(const CircleShape& c, Real x, Real y);

}  // namespace capsph
