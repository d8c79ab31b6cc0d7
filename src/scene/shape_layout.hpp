#pragma once
// The sites of disc, polygon and circles blocks (docs/scene_reference.md, "Particle layout").
//
// Two fills:
// - lattice: the scene's square lattice on the shape's bounding box (lattice_positions), the
//   sites inside the shape. The fluid always takes it; it is what rectangles, walls and today's
//   scenes use, so a lattice solid meets a lattice fluid without gaps or overlaps.
// - conforming (the default for solid discs, polygons and circles, asked for by a rectangle
//   with fill = "conforming"): layers that follow the
//   surface, layer k at depth (k + 1/2) L0 with sites about L0 apart along it, so every solid
//   shape presents the fluid the same wall as a flat [[wall]]: a first row L0/2 under a smooth
//   surface, rows L0 apart. A lattice disc is a staircase instead: its outer sites lie 0 to
//   0.7 L0 under the circle, its surface is rough at the spacing (it pins a contact line), and
//   the sessile calibrations (docs/sessile.md), made on flat lattice walls, do not transfer.
//   A circle is filled by rings (n_k = round(2 pi r_k / L0) sites on ring k, a centre site for
//   the core left inside the last ring); a polygon by its inward offsets (straight pieces
//   between the mitres of convex corners, arcs around reflex corners), sampled evenly.
// Each solid site carries its depth below the surface and the surface's outward normal
// (shape_geometry.hpp; for the conforming fill the layer's depth and the normal of the piece it
// lies on), and its rest area (conforming: ring or piece length per site x L0, so the particle
// masses add up to the shape's area).
//
// Circles of one block form their union: a circle inside another is dropped, and a site of a
// later circle inside an earlier one is left out, so the sites of touching or overlapping grains
// stay at least L0/2 apart.
#include "scene/particle_builder.hpp"

#include <vector>

namespace capsph {

// Appends the sites of a disc, polygon or circles block, or of a rectangle with conforming fill
// (as the polygon of its corners).
void lay_out_shape(const Block& block, int source, Real spacing, std::vector<LatticeSite>& sites);

}  // namespace capsph
