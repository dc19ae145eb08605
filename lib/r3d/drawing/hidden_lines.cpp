#include "r3d/drawing/hidden_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>

namespace r3d {
namespace {

double cross2(const vec2& a, const vec2& b) { return a.x * b.y - a.y * b.x; }

// A triangle turned towards the viewer, in view-plane coordinates, with its depth plane
// (depth = dot(p, to_eye): larger is nearer).
struct Occluder {
  vec2 p[3];
  vec2 inward[3];  // unit normals of the edges p[i] -> p[i+1], pointing inside
  vec2 lo, hi;
  double a, b, c;  // depth = a x + b y + c

  double depth_at(const vec2& q) const { return a * q.x + b * q.y + c; }
  // Inside by more than eps from every edge: a point on an edge is not covered by it.
  bool strictly_inside(const vec2& q, double eps) const {
    for (int i = 0; i < 3; ++i)
      if (glm::dot(inward[i], q - p[i]) <= eps) return false;
    return true;
  }
};

// Occluders binned in a uniform grid over their bounding box, for finding the ones near a segment.
class OccluderGrid {
 public:
  OccluderGrid(const std::vector<Occluder>& occluders, double eps) : occ_(occluders), eps_(eps) {
    for (const auto& o : occ_) {
      lo_ = glm::min(lo_, o.lo);
      hi_ = glm::max(hi_, o.hi);
    }
    const int n = std::clamp(int(std::sqrt(double(occ_.size()))), 1, 512);
    nx_ = ny_ = n;
    if (occ_.empty()) { lo_ = hi_ = vec2(0); }
    cell_ = glm::max((hi_ - lo_) / double(n), vec2(1e-300));
    cells_.resize(std::size_t(nx_) * ny_);
    for (std::uint32_t i = 0; i < occ_.size(); ++i) {
      const auto [x0, y0] = cell_of(occ_[i].lo - eps_);
      const auto [x1, y1] = cell_of(occ_[i].hi + eps_);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) cells_[std::size_t(y) * nx_ + x].push_back(i);
    }
    stamp_.assign(occ_.size(), 0);
  }

  // The occluders whose cells the segment a-b (widened by eps) passes through, in index order.
  const std::vector<std::uint32_t>& near_segment(const vec2& a, const vec2& b) {
    ++round_;
    found_.clear();
    const double ylo = std::min(a.y, b.y) - eps_, yhi = std::max(a.y, b.y) + eps_;
    const int r0 = cell_of(vec2(0, ylo)).second, r1 = cell_of(vec2(0, yhi)).second;
    for (int r = r0; r <= r1; ++r) {
      // The part of the segment within this row's band, as an x range.
      const double band_lo = std::max(ylo, lo_.y + r * cell_.y), band_hi = std::min(yhi, lo_.y + (r + 1) * cell_.y);
      double xlo, xhi;
      if (std::abs(b.y - a.y) <= eps_) {
        xlo = std::min(a.x, b.x);
        xhi = std::max(a.x, b.x);
      } else {
        const double t0 = std::clamp((band_lo - eps_ - a.y) / (b.y - a.y), 0.0, 1.0);
        const double t1 = std::clamp((band_hi + eps_ - a.y) / (b.y - a.y), 0.0, 1.0);
        const double xa = a.x + (b.x - a.x) * t0, xb = a.x + (b.x - a.x) * t1;
        xlo = std::min(xa, xb);
        xhi = std::max(xa, xb);
      }
      const int c0 = cell_of(vec2(xlo - eps_, 0)).first, c1 = cell_of(vec2(xhi + eps_, 0)).first;
      for (int c = c0; c <= c1; ++c)
        for (std::uint32_t i : cells_[std::size_t(r) * nx_ + c])
          if (stamp_[i] != round_) {
            stamp_[i] = round_;
            found_.push_back(i);
          }
    }
    std::sort(found_.begin(), found_.end());
    return found_;
  }

 private:
  std::pair<int, int> cell_of(const vec2& p) const {
    const vec2 c = (p - lo_) / cell_;
    return {std::clamp(int(std::floor(c.x)), 0, nx_ - 1), std::clamp(int(std::floor(c.y)), 0, ny_ - 1)};
  }

  const std::vector<Occluder>& occ_;
  double eps_;
  vec2 lo_{INFINITY}, hi_{-INFINITY}, cell_{1};
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> stamp_, found_;
  std::uint32_t round_ = 0;
};

// A face counts as turned towards the viewer when its unit normal's component along to_eye
// exceeds this; faces seen edge-on (a cube's sides in a front view) are not.
constexpr double kFacing = 1e-9;

struct Segment3 { vec3 a, b; };

// The edges of one mesh a drawing shows from this view: features and silhouettes, once each.
void drawn_edges(const Mesh& mesh, const ViewFrame& frame, double cos_crease, std::vector<Segment3>& out) {
  // Vertices at the same position are one vertex (meshes split at creases repeat them).
  std::vector<std::uint32_t> canon(mesh.positions.size());
  {
    std::vector<std::uint32_t> idx(mesh.positions.size());
    for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      const auto &p = mesh.positions[a], &q = mesh.positions[b];
      return std::tie(p.x, p.y, p.z, a) < std::tie(q.x, q.y, q.z, b);
    };
    std::sort(idx.begin(), idx.end(), less);
    for (std::size_t i = 0; i < idx.size(); ++i)
      canon[idx[i]] = (i > 0 && mesh.positions[idx[i]] == mesh.positions[idx[i - 1]]) ? canon[idx[i - 1]] : idx[i];
  }
  struct HalfEdge { std::uint32_t lo, hi, tri; };
  std::vector<HalfEdge> half;
  std::vector<vec3> normal(mesh.triangles.size());
  half.reserve(mesh.triangles.size() * 3);
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    normal[t] = mesh.face_normal(t);
    if (normal[t] == vec3(0)) continue;  // a collapsed triangle has no edges worth drawing
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = canon[mesh.triangles[t][k]], b = canon[mesh.triangles[t][(k + 1) % 3]];
      if (a != b) half.push_back({std::min(a, b), std::max(a, b), t});
    }
  }
  std::sort(half.begin(), half.end(),
            [](const HalfEdge& x, const HalfEdge& y) { return std::tie(x.lo, x.hi, x.tri) < std::tie(y.lo, y.hi, y.tri); });
  for (std::size_t i = 0; i < half.size();) {
    std::size_t j = i;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    bool drawn = j - i != 2;
    if (!drawn) {
      const vec3 &n0 = normal[half[i].tri], &n1 = normal[half[i + 1].tri];
      const bool front0 = glm::dot(n0, frame.to_eye) > kFacing, front1 = glm::dot(n1, frame.to_eye) > kFacing;
      drawn = glm::dot(n0, n1) < cos_crease || front0 != front1;
    }
    if (drawn) out.push_back({mesh.positions[half[i].lo], mesh.positions[half[i].hi]});
    i = j;
  }
}

}  // namespace

ViewFrame ViewFrame::looking_from(const vec3& to_eye, const vec3& up) {
  ViewFrame f;
  f.to_eye = glm::normalize(to_eye);
  f.right = glm::normalize(glm::cross(up, f.to_eye));
  f.up = glm::cross(f.to_eye, f.right);
  return f;
}

std::vector<ViewLine> hidden_lines(const Scene& scene, const ViewFrame& frame, const HiddenLineOptions& options) {
  const Bounds bounds = scene.bounds();
  if (bounds.empty()) return {};
  const vec3 size = bounds.size();
  const double scale = std::max({size.x, size.y, size.z, std::abs(bounds.min.x), std::abs(bounds.min.y),
                                 std::abs(bounds.min.z), std::abs(bounds.max.x), std::abs(bounds.max.y),
                                 std::abs(bounds.max.z), 1e-300});
  // Rounding in the input (CSG results, transforms) is ~1e-16 of the coordinates: eps sits well
  // above it and well below any feature a drawing can show.
  const double eps = 1e-9 * scale, offset = 1e-7 * scale, min_piece = 1e-6 * scale;
  const double cos_crease = std::cos(radians(options.crease_degrees));

  // Edges are found on all objects together, welded by position: a scene made by CSG comes
  // as one open piece per material, and where two pieces meet in a flat face there is no line.
  std::vector<Segment3> edges;
  {
    Mesh all;
    for (const Object& object : scene.objects) all.append(*object.mesh);
    drawn_edges(all, frame, cos_crease, edges);
  }
  std::vector<Occluder> occluders;
  for (const Object& object : scene.objects) {
    const Mesh& mesh = *object.mesh;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      // In a closed solid, whatever a face turned away hides is hidden by a face turned towards
      // the viewer too, so those are the occluders; open surfaces hide from both sides.
      const vec3 n = mesh.face_normal(t);
      if (!object.two_sided && !(glm::dot(n, frame.to_eye) > kFacing)) continue;
      if (n == vec3(0)) continue;
      Occluder o;
      double d[3];
      for (int k = 0; k < 3; ++k) {
        const vec3& p = mesh.positions[mesh.triangles[t][k]];
        o.p[k] = frame.project(p);
        d[k] = glm::dot(p, frame.to_eye);
      }
      double area2 = cross2(o.p[1] - o.p[0], o.p[2] - o.p[0]);
      if (area2 < 0) {
        std::swap(o.p[1], o.p[2]);
        std::swap(d[1], d[2]);
        area2 = -area2;
      }
      double longest = 0;
      for (int k = 0; k < 3; ++k) longest = std::max(longest, glm::length(o.p[(k + 1) % 3] - o.p[k]));
      if (!(area2 > 2 * eps * longest)) continue;  // seen edge-on: covers nothing
      const vec2 e1 = o.p[1] - o.p[0], e2 = o.p[2] - o.p[0];
      o.a = ((d[1] - d[0]) * e2.y - (d[2] - d[0]) * e1.y) / area2;
      o.b = ((d[2] - d[0]) * e1.x - (d[1] - d[0]) * e2.x) / area2;
      o.c = d[0] - o.a * o.p[0].x - o.b * o.p[0].y;
      for (int k = 0; k < 3; ++k) {
        const vec2 e = o.p[(k + 1) % 3] - o.p[k];
        o.inward[k] = vec2(-e.y, e.x) / glm::length(e);
      }
      o.lo = glm::min(o.p[0], glm::min(o.p[1], o.p[2]));
      o.hi = glm::max(o.p[0], glm::max(o.p[1], o.p[2]));
      occluders.push_back(o);
    }
  }

  OccluderGrid grid(occluders, eps);
  std::vector<ViewLine> pieces;
  std::vector<double> cuts;
  for (const Segment3& e : edges) {
    const vec2 a = frame.project(e.a), b = frame.project(e.b);
    const double da = glm::dot(e.a, frame.to_eye), db = glm::dot(e.b, frame.to_eye);
    const vec2 ab = b - a;
    const double len = glm::length(ab);
    if (len <= eps) continue;  // seen end-on: a point
    const std::vector<std::uint32_t>& near = grid.near_segment(a, b);
    // Visibility can only change where the edge crosses an occluder's outline, passes one of
    // its corners, or pierces its plane; between those cuts it is constant.
    cuts.assign({0.0, 1.0});
    for (std::uint32_t i : near) {
      const Occluder& o = occluders[i];
      for (int k = 0; k < 3; ++k) {
        const vec2 p = o.p[k], pq = o.p[(k + 1) % 3] - p;
        const double denom = cross2(ab, pq);
        if (std::abs(denom) > 1e-300) {
          const double t = cross2(p - a, pq) / denom, u = cross2(p - a, ab) / denom;
          if (t > 0 && t < 1 && u >= -1e-9 && u <= 1 + 1e-9) cuts.push_back(t);
        }
        const double t = glm::dot(p - a, ab) / (len * len);
        if (t > 0 && t < 1 && glm::length(a + t * ab - p) <= eps) cuts.push_back(t);
      }
      const double f0 = da - o.depth_at(a), f1 = db - o.depth_at(b);
      if ((f0 < 0) != (f1 < 0)) {
        const double t = f0 / (f0 - f1);
        if (t > 0 && t < 1) cuts.push_back(t);
      }
    }
    // Cuts closer than min_piece are one cut: the same crossing computed from two triangles
    // differs in the last bits, and a sliver between them would have its midpoint on an
    // occluder's edge, where neither side's triangle covers it.
    std::sort(cuts.begin(), cuts.end());
    const double min_t = min_piece / len;
    std::size_t kept = 1;
    for (std::size_t k = 1; k < cuts.size(); ++k)
      if (cuts[k] - cuts[kept - 1] > min_t) cuts[kept++] = cuts[k];
    cuts.resize(kept);
    if (cuts.back() < 1) {
      if (cuts.size() > 1 && 1 - cuts.back() <= min_t) cuts.back() = 1;
      else cuts.push_back(1);
    }
    // A piece is hidden when the points just beside its midpoint, on both sides, lie inside
    // a nearer occluder. (On one side only: the edge runs along an outline and shows.) Depths
    // are compared at the midpoint itself, so the edge's own faces never hide it.
    const vec2 side = vec2(-ab.y, ab.x) / len * offset;
    auto covered = [&](const vec2& p, const vec2& q, double dq) {
      for (std::uint32_t i : near) {
        const Occluder& o = occluders[i];
        if (p.x < o.lo.x || p.x > o.hi.x || p.y < o.lo.y || p.y > o.hi.y) continue;
        if (o.depth_at(q) > dq + eps && o.strictly_inside(p, eps)) return true;
      }
      return false;
    };
    bool open = false, open_hidden = false;
    double open_t = 0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
      const double tm = 0.5 * (cuts[k] + cuts[k + 1]);
      const vec2 q = a + tm * ab;
      const double dq = da + tm * (db - da);
      const bool hidden = covered(q + side, q, dq) && covered(q - side, q, dq);
      if (open && hidden == open_hidden) continue;
      if (open) pieces.push_back({a + open_t * ab, a + cuts[k] * ab, open_hidden});
      open = true;
      open_hidden = hidden;
      open_t = cuts[k];
    }
    if (open) pieces.push_back({open_t == 0 ? a : a + open_t * ab, b, open_hidden});
  }
  if (!options.hidden)
    std::erase_if(pieces, [](const ViewLine& l) { return l.hidden; });
  return merge_collinear(pieces, 1e-8 * scale);
}

std::vector<ViewLine> merge_collinear(const std::vector<ViewLine>& lines, double tolerance) {
  // Each line's direction angle in [0, pi) and signed distance from the origin; lines at the
  // same angle and distance (within tolerance) lie on one carrier line.
  struct Key { double theta, rho; std::size_t i; };
  const double angle_tolerance = 1e-8;
  std::vector<Key> keys;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const vec2 d = lines[i].b - lines[i].a;
    if (d == vec2(0)) continue;
    double theta = std::atan2(d.y, d.x);
    if (theta < 0) theta += kPi;
    if (theta >= kPi - angle_tolerance) theta -= kPi;  // nearly horizontal lines all near 0
    keys.push_back({theta, -std::sin(theta) * lines[i].a.x + std::cos(theta) * lines[i].a.y, i});
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& x, const Key& y) { return std::tie(x.theta, x.rho, x.i) < std::tie(y.theta, y.rho, y.i); });
  std::vector<ViewLine> out;
  struct End { double t; vec2 p; };
  struct Interval { End lo, hi; };
  auto unite = [&](std::vector<Interval>& v) {
    std::sort(v.begin(), v.end(), [](const Interval& x, const Interval& y) {
      return std::tie(x.lo.t, x.hi.t) < std::tie(y.lo.t, y.hi.t);
    });
    std::vector<Interval> u;
    for (const Interval& s : v) {
      if (!u.empty() && s.lo.t <= u.back().hi.t + tolerance) {
        if (s.hi.t > u.back().hi.t) u.back().hi = s.hi;
      } else {
        u.push_back(s);
      }
    }
    v = std::move(u);
  };
  for (std::size_t g = 0; g < keys.size();) {
    // One angle group, then one distance group inside it.
    std::size_t ge = g + 1;
    while (ge < keys.size() && keys[ge].theta - keys[ge - 1].theta <= angle_tolerance) ++ge;
    std::vector<Key> group(keys.begin() + g, keys.begin() + ge);
    std::sort(group.begin(), group.end(),
              [](const Key& x, const Key& y) { return std::tie(x.rho, x.i) < std::tie(y.rho, y.i); });
    for (std::size_t h = 0; h < group.size();) {
      std::size_t he = h + 1;
      while (he < group.size() && group[he].rho - group[he - 1].rho <= tolerance) ++he;
      const vec2 axis(std::cos(group[h].theta), std::sin(group[h].theta));
      std::vector<Interval> visible, hidden;
      for (std::size_t k = h; k < he; ++k) {
        const ViewLine& l = lines[group[k].i];
        End e0{glm::dot(l.a, axis), l.a}, e1{glm::dot(l.b, axis), l.b};
        if (e1.t < e0.t) std::swap(e0, e1);
        (l.hidden ? hidden : visible).push_back({e0, e1});
      }
      unite(visible);
      unite(hidden);
      for (const Interval& s : visible) out.push_back({s.lo.p, s.hi.p, false});
      // Hidden parts not under a visible line.
      for (Interval s : hidden) {
        for (const Interval& v : visible) {
          if (v.hi.t <= s.lo.t + tolerance) continue;
          if (v.lo.t >= s.hi.t - tolerance) break;
          if (v.lo.t > s.lo.t + tolerance) out.push_back({s.lo.p, v.lo.p, true});
          s.lo = v.hi;
          if (s.lo.t >= s.hi.t - tolerance) break;
        }
        if (s.hi.t - s.lo.t > tolerance) out.push_back({s.lo.p, s.hi.p, true});
      }
      h = he;
    }
    g = ge;
  }
  return out;
}

}  // namespace r3d
