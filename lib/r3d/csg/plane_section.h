// The section of a triangle mesh by the plane z = 0, chained into loops: one routine for the
// double meshes (projection.cpp) and CGAL's exact ones (cgal/exact_cut.cpp), templated on a
// geometry class that gives the point types, the arithmetic and the rounding.
#pragma once

#include "r3d/geometry/polygon2d.h"

#include <algorithm>
#include <array>
#include <map>
#include <utility>
#include <vector>

namespace r3d::csg {

// A section in pieces: closed loops (clockwise around material for an outward solid, points
// in the middle of straight pieces dropped) and the triangles lying in the plane.
struct CutPieces {
  std::vector<Outline2d> loops;
  std::vector<std::array<vec2, 3>> flat;
};

// Geom provides:
//   Point3, Point2                  the mesh's points and the section's;
//   Less                            a lexicographic (x, then y) order of Point2;
//   on_plane(Point3), above(Point3) z == 0, and z >= 0 (points on the plane count as above);
//   crossing(below, above)          where the edge between them meets the plane;
//   strictly_between(a, b, c)       b inside segment a-c, on its line (exactly or up to rounding);
//   rounded(Point3), rounded(Point2) the nearest vec2.
// Add every triangle of the solid, then take the pieces.
template <class Geom>
class PlaneSection {
 public:
  using Point3 = typename Geom::Point3;
  using Point2 = typename Geom::Point2;

  // Points with z >= 0 count as above the plane (a symbolic perturbation): every triangle
  // crossing it gives exactly one segment, directed by the triangle's winding, so that the
  // segments chain head to tail into loops (clockwise around the material of an outward
  // solid, as its faces wind counter-clockwise seen from outside).
  void add(const Point3& p0, const Point3& p1, const Point3& p2) {
    const Point3* v[3] = {&p0, &p1, &p2};
    if (Geom::on_plane(p0) && Geom::on_plane(p1) && Geom::on_plane(p2)) {
      flat_.push_back({Geom::rounded(p0), Geom::rounded(p1), Geom::rounded(p2)});
      return;
    }
    const int n_above = int(Geom::above(p0)) + int(Geom::above(p1)) + int(Geom::above(p2));
    if (n_above == 0 || n_above == 3) return;
    int k = 0;  // the lone corner on its side
    for (int i = 0; i < 3; ++i)
      if (Geom::above(*v[i]) == (n_above == 1)) k = i;
    const Point3& lone = *v[k];
    const Point3& a1 = *v[(k + 1) % 3];
    const Point3& a2 = *v[(k + 2) % 3];
    const Point2 a = n_above == 1 ? Geom::crossing(a2, lone) : Geom::crossing(lone, a1);
    const Point2 b = n_above == 1 ? Geom::crossing(a1, lone) : Geom::crossing(lone, a2);
    if (a != b) next_[a].push_back(b);
  }

  // The loops, followed from the smallest unused start (deterministic). Where loops touch at
  // a point, which continuation is taken does not change the covered area.
  CutPieces take() && {
    CutPieces pieces;
    pieces.flat = std::move(flat_);
    while (!next_.empty()) {
      auto it = next_.begin();
      const Point2 start = it->first;
      std::vector<Point2> loop{start};
      Point2 cur = pop(it);
      while (cur != start) {
        loop.push_back(cur);
        auto jt = next_.find(cur);
        if (jt == next_.end()) break;  // open (the solid was not closed): keep what there is
        cur = pop(jt);
      }
      if (loop.size() < 3) continue;
      loop = without_collinear(std::move(loop));
      if (loop.size() < 3) continue;
      Outline2d out;
      out.reserve(loop.size());
      for (const Point2& p : loop) out.push_back(Geom::rounded(p));
      pieces.loops.push_back(std::move(out));
    }
    return pieces;
  }

 private:
  using Next = std::map<Point2, std::vector<Point2>, typename Geom::Less>;

  // The last segment added from that start, removed.
  Point2 pop(typename Next::iterator it) {
    const Point2 p = it->second.back();
    it->second.pop_back();
    if (it->second.empty()) next_.erase(it);
    return p;
  }

  // Drops the points strictly between their neighbours on one line (where a triangulated face
  // put a point in the middle of a straight piece of the section; OpenSCAD's polygonal faces
  // give none). The walk starts at the lexicographically smallest point, a corner of any loop,
  // so that every test is against a point that stays (starting anywhere, a run of drops at
  // the start compared each point with a dropped one, and walked off along curves: example021
  // lost 3 % of a section).
  static std::vector<Point2> without_collinear(std::vector<Point2> loop) {
    std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end(), typename Geom::Less()), loop.end());
    std::vector<Point2> out;
    for (const Point2& p : loop) {
      out.push_back(p);
      while (out.size() >= 3 && Geom::strictly_between(out[out.size() - 3], out[out.size() - 2], out.back()))
        out.erase(out.end() - 2);
    }
    while (out.size() >= 3 && Geom::strictly_between(out[out.size() - 2], out.back(), out[0])) out.pop_back();
    return out;
  }

  Next next_;
  std::vector<std::array<vec2, 3>> flat_;
};

}  // namespace r3d::csg
