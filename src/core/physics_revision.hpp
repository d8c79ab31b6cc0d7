#pragma once
// The physics revision: a number raised by every change that moves the answers of the physics
// beyond the last bits (a new wall treatment, a changed force or kernel, a changed default of a
// physics key). Refactorings that keep results bitwise and pure speed-ups leave it alone.
// Every output records it (run metadata, docs/output_format.md), and the measured
// speed-accuracy table (data/tradeoff_table.toml) records the revision it was measured with, so
// `capsph choose` can say when the table is older than the physics it describes
// (docs/tradeoff.md, "Staleness").
//
// History: 1 = the physics of the speed-accuracy sweep in docs/tradeoff.md (Monaghan-Kajtar
// repulsive walls, dynamic-boundary solid particles, the spline pair force).
// 2 = walls the liquid touches (the [boundary] table, docs/walls.md: extrapolated wall pressure,
// the Monaghan-Kajtar force as a guard), the smooth interfacial force, the tube and sessile
// cases recalibrated on them.
namespace capsph {
inline constexpr int physics_revision = 2;
}  // namespace capsph
