#include "scene/around_solids.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace capsph {

void leave_out_sites_at_solids(const Scene& scene, std::vector<LatticeSite>& sites) {
  const auto nb = static_cast<int>(scene.blocks.size());
  auto around = [&](const LatticeSite& s) {
    return s.source < nb && scene.blocks[static_cast<std::size_t>(s.source)].around_solids;
  };
  if (std::none_of(sites.begin(), sites.end(), around)) return;
  auto solid = [&](const LatticeSite& s) {
    return s.source >= nb ||
           scene.blocks[static_cast<std::size_t>(s.source)].kind == ParticleKind::solid;
  };
  const Real L0 = scene.spacing;
  const Box& d = scene.domain;
  const Real lx = d.xmax - d.xmin, ly = d.ymax - d.ymin;
  // Cells of L0; a periodic length is a whole number of spacings (scene_reader.cpp).
  const long long nx = std::max(1LL, std::llround(lx / L0)),
                  ny = std::max(1LL, std::llround(ly / L0));
  auto wrap = [](long long c, long long n, bool periodic) {
    return periodic ? ((c % n) + n) % n : c;
  };
  auto cell = [&](const LatticeSite& s) {
    return std::make_pair(
        wrap(static_cast<long long>(std::floor((s.x - d.xmin) / L0)), nx, scene.periodic_x),
        wrap(static_cast<long long>(std::floor((s.y - d.ymin) / L0)), ny, scene.periodic_y));
  };
  std::map<std::pair<long long, long long>, std::vector<std::size_t>> solids;
  for (std::size_t i = 0; i < sites.size(); ++i)
    if (solid(sites[i])) solids[cell(sites[i])].push_back(i);
  auto near_solid = [&](const LatticeSite& s) {
    const auto [cx, cy] = cell(s);
    for (long long dy = -1; dy <= 1; ++dy)
      for (long long dx = -1; dx <= 1; ++dx) {
        const auto it =
            solids.find({wrap(cx + dx, nx, scene.periodic_x), wrap(cy + dy, ny, scene.periodic_y)});
        if (it == solids.end()) continue;
        for (const std::size_t j : it->second) {
          Real ddx = s.x - sites[j].x, ddy = s.y - sites[j].y;
          if (scene.periodic_x) ddx -= lx * std::round(ddx / lx);
          if (scene.periodic_y) ddy -= ly * std::round(ddy / ly);
          if (std::hypot(ddx, ddy) < L0 * (1 - 1e-6)) return true;
        }
      }
    return false;
  };
  sites.erase(std::remove_if(sites.begin(), sites.end(),
                             [&](const LatticeSite& s) { return around(s) && near_solid(s); }),
              sites.end());
}

}  // namespace capsph
