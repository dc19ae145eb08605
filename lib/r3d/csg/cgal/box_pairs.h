// Pairs of overlapping boxes found in parallel, for the self-intersection counts of double
// meshes (exact_mesh.cpp). A CGAL file: included only by csg/cgal/*.cpp.
#pragma once

#include "r3d/core/thread_pool.h"

#include <CGAL/box_intersection_d.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace r3d::csg::cgal {

// The sum of hit(a, b) over the unordered pairs of boxes that overlap (closed boxes), each pair
// once. The boxes, sorted by their lower x, are cut into slabs of equal counts (a number that
// depends on the count only, so the sum never depends on the threads): each slab's own pairs,
// and those of its boxes with the later boxes that begin before its boxes end, are one piece
// of work. Where boxes are long in x (the later boxes would repeat most of the work), one
// sweep over all.
template <class Box, class Hit>
std::size_t count_box_pairs(std::vector<Box> boxes, const Hit& hit) {
  constexpr std::size_t kSlabBoxes = 8192, kMaxSlabs = 32;
  const std::size_t n = boxes.size();
  const std::size_t slabs = std::min(kMaxSlabs, n / kSlabBoxes);
  auto one_sweep = [&] {
    std::size_t count = 0;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& a, const Box& b) { count += hit(a, b); });
    return count;
  };
  if (slabs < 2) return one_sweep();
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) {
    return a.min_coord(0) < b.min_coord(0) || (a.min_coord(0) == b.min_coord(0) && a.id() < b.id());
  });
  std::vector<std::size_t> begin(slabs + 1), reach(slabs);
  for (std::size_t i = 0; i <= slabs; ++i) begin[i] = i * n / slabs;
  std::size_t repeated = 0;
  for (std::size_t i = 0; i < slabs; ++i) {
    double end = boxes[begin[i]].max_coord(0);
    for (std::size_t k = begin[i]; k < begin[i + 1]; ++k) end = std::max(end, boxes[k].max_coord(0));
    // The later boxes that begin at or before `end` (sorted by their beginnings).
    const auto last = std::upper_bound(boxes.begin() + long(begin[i + 1]), boxes.end(), end,
                                       [](double x, const Box& b) { return x < b.min_coord(0); });
    reach[i] = std::size_t(last - boxes.begin());
    repeated += reach[i] - begin[i + 1];
  }
  if (repeated > n) return one_sweep();
  std::vector<std::size_t> counts(slabs, 0);
  parallel_for(slabs, 0, [&](std::size_t i) {
    std::size_t count = 0;
    auto add = [&](const Box& a, const Box& b) { count += hit(a, b); };
    std::vector<Box> own(boxes.begin() + long(begin[i]), boxes.begin() + long(begin[i + 1]));
    CGAL::box_self_intersection_d(own.begin(), own.end(), add);
    if (reach[i] > begin[i + 1]) {
      std::vector<Box> later(boxes.begin() + long(begin[i + 1]), boxes.begin() + long(reach[i]));
      CGAL::box_intersection_d(own.begin(), own.end(), later.begin(), later.end(), add);
    }
    counts[i] = count;
  });
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  return total;
}

}  // namespace r3d::csg::cgal
