// count_box_pairs (csg/cgal/box_pairs.h): the slabs find every overlapping pair once, as one
// sweep over all boxes does, whatever the boxes' order.
#include "r3d/csg/cgal/box_pairs.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

namespace {

using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;

// n boxes in the unit cube, their sides up to `side`; every `long_every`-th one long in x.
std::vector<Box> random_boxes(std::size_t n, double side, std::size_t long_every, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> at(0, 1), size(0, side);
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = at(rng);
      hi[d] = lo[d] + size(rng);
    }
    if (long_every && i % long_every == 0) lo[0] = 0, hi[0] = 1;
    boxes.emplace_back(lo, hi, i);
  }
  return boxes;
}

std::size_t one_sweep(std::vector<Box> boxes) {
  std::size_t count = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box&, const Box&) { ++count; });
  return count;
}

}  // namespace

TEST_CASE("count_box_pairs: the slabs find the pairs one sweep finds", "[csg]") {
  // Small boxes (slabs), larger ones (more pairs across slab borders), and many long in x
  // (one sweep).
  struct Case {
    double side;
    std::size_t long_every;
  };
  for (const Case c : {Case{0.02, 0}, Case{0.06, 0}, Case{0.02, 3}}) {
    std::vector<Box> boxes = random_boxes(60000, c.side, c.long_every, 7);
    const std::size_t expected = one_sweep(boxes);
    REQUIRE(expected > 1000);
    // Pairs weighted by their infos: a pair found twice or missed changes the sum.
    auto weight = [](const Box& a, const Box& b) { return std::size_t(1) + (a.info() * 31 + b.info() * 31) % 7; };
    std::size_t expected_weight = 0;
    {
      std::vector<Box> copy = boxes;
      CGAL::box_self_intersection_d(copy.begin(), copy.end(), [&](const Box& a, const Box& b) { expected_weight += weight(a, b); });
    }
    CHECK(r3d::csg::cgal::count_box_pairs(boxes, [](const Box&, const Box&) { return std::size_t(1); }) == expected);
    CHECK(r3d::csg::cgal::count_box_pairs(boxes, weight) == expected_weight);
    std::reverse(boxes.begin(), boxes.end());
    CHECK(r3d::csg::cgal::count_box_pairs(boxes, weight) == expected_weight);
  }
}
