#pragma once
// Contact angle at a triple line from the interface particles near a wall (docs/method.md §7).
//
// The interface is the 0.5 level of the smoothed liquid indicator (liquid_field.hpp), traced by
// marching squares on a grid of half a spacing around the contact line. A quadratic is fitted
// (least squares) through the traced points in a window near the contact line: wall distance
// between `near` (where the wall's missing neighbours no longer bend the level set) and `far`,
// and within 2 far of the contact-line estimate. The quadratic lives
// in the frame of the points' principal axis, so any orientation is well posed (a circle fit
// to a short, shallow arc is not: its radius is ill-determined and with it the angle). The curve
// is intersected with the wall line and the angle is taken through the liquid, between the wall
// (towards the liquid) and the interface tangent.
#include "analysis/liquid_field.hpp"

#include <array>
#include <vector>

namespace capsph {

// A straight wall: a point on its surface and the unit normal pointing into the fluid region.
struct WallLine {
  Real px = 0, py = 0;
  Real nx = 0, ny = 1;
};

struct ContactLineWindow {
  Real near = 0;  // m from the wall
  Real far = 0;   // m from the wall
};

struct ContactAngle {
  bool valid = false;
  Real degrees = 0;
  Real contact_x = 0, contact_y = 0;  // where the fitted interface meets the wall
  int points = 0;                     // traced interface points in the fit
  Real rms_residual = 0;              // of the quadratic fit (m)
};

// liquid_direction: unit vector along the wall pointing from the contact line into the liquid
// (e.g. down the tube wall under a meniscus).
ContactAngle measure_contact_angle(const LiquidField& liquid, const WallLine& wall,
                                   std::array<Real, 2> liquid_direction,
                                   const ContactLineWindow& window);

}  // namespace capsph
