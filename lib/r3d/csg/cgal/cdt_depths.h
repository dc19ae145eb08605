// Nesting depth of every face of a constrained triangulation: the number of constraints
// crossed on the way from the infinite face. With outlines that never cross, odd depth is
// inside (a hole's outline inside a polygon's makes depth 2, outside again). The face info
// must have an `int depth` that starts at -1. A CGAL header (csg/cgal only).
#pragma once

#include <deque>
#include <utility>

namespace r3d::csg::cgal {

// Breadth-first, so regions are reached in order of depth: each region is flooded across its
// unconstrained edges, and its constrained borders seed the next depth.
template <class CDT>
void mark_nesting_depths(CDT& cdt) {
  // Fewer than three points off one line: no faces, and no infinite face to start from (a
  // zero-area outline left by a 2D boolean; found by fuzz_eval).
  if (cdt.dimension() < 2) return;
  std::deque<std::pair<typename CDT::Face_handle, int>> queue{{cdt.infinite_face(), 0}};
  while (!queue.empty()) {
    auto [seed, depth] = queue.front();
    queue.pop_front();
    if (seed->info().depth != -1) continue;
    seed->info().depth = depth;
    std::deque<typename CDT::Face_handle> region{seed};
    while (!region.empty()) {
      typename CDT::Face_handle g = region.front();
      region.pop_front();
      for (int i = 0; i < 3; ++i) {
        typename CDT::Face_handle n = g->neighbor(i);
        if (n->info().depth != -1) continue;
        if (cdt.is_constrained(typename CDT::Edge(g, i))) {
          queue.emplace_back(n, depth + 1);
        } else {
          n->info().depth = depth;
          region.push_back(n);
        }
      }
    }
  }
}

}  // namespace r3d::csg::cgal
