// DXF drawings through dxflib; see dxf_io.h for what is read and how.
#include "r3d/io/dxf_io.h"

#include "r3d/core/error.h"
#include "r3d/math/saturate.h"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

namespace r3d {
namespace {

constexpr double kPi = 3.14159265358979323846;
// OpenSCAD puts every DXF point on a grid of 2^-10 units (its coarse grid), joining a point
// whose cell is empty to an occupied neighbouring cell (measured: its vertices are multiples
// of 1/1024).
constexpr double kGrid = 1.0 / 1024;
// Segments a drawing makes at most, blocks' inserts expanded (16 bytes a point, and more to
// chain them).
constexpr double kMaxSegments = 10e6;
// Crossings between a drawing's segments at most (drawings of parts have few; 500 random
// triangles in a square already have more, and took 28 s to fill).
constexpr std::size_t kMaxCrossings = 100'000;

// An entity as points in its block's (or the drawing's) coordinates.
struct Stroke {
  std::string layer;
  std::vector<vec2> points;
  bool closed = false;
};

struct Insert {
  std::string layer, block;
  vec2 at{0.0}, scale{1.0};
  double angle = 0;  // degrees
};

struct Block {
  vec2 base{0.0};
  std::vector<Stroke> strokes;
  std::vector<Insert> inserts;
};

class Reader : public DL_CreationAdapter {
 public:
  explicit Reader(const DxfReadOptions& o) : opt_(o) { current_ = &blocks_[""]; }

  std::map<std::string, Block> blocks_;  // "" holds the ENTITIES section
  std::vector<DxfDimension> dims_;
  std::map<std::string, int> unsupported_;

  void addBlock(const DL_BlockData& d) override {
    finish();
    current_ = &blocks_["*" + d.name];
    current_->base = vec2(d.bpx, d.bpy);
  }
  void endBlock() override {
    finish();
    current_ = &blocks_[""];
  }
  void endSection() override { finish(); }
  void addLine(const DL_LineData& d) override {
    finish();
    stroke({vec2(d.x1, d.y1), vec2(d.x2, d.y2)}, false);
  }
  void addCircle(const DL_CircleData& d) override {
    finish();
    const int n = fragments(d.radius);
    std::vector<vec2> pts;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * i / n;
      pts.emplace_back(d.cx + d.radius * std::cos(a), d.cy + d.radius * std::sin(a));
    }
    stroke(std::move(pts), true);
  }
  void addArc(const DL_ArcData& d) override {
    finish();
    double a1 = d.angle1, a2 = d.angle2;
    while (a1 > a2) a2 += 360;
    const int n = std::max(1, saturate<int>(std::ceil(fragments(d.radius) * (a2 - a1) / 360)));
    std::vector<vec2> pts;
    for (int i = 0; i <= n; ++i) {
      const double a = (a1 + (a2 - a1) * i / n) * kPi / 180;
      pts.emplace_back(d.cx + d.radius * std::cos(a), d.cy + d.radius * std::sin(a));
    }
    stroke(std::move(pts), false);
  }
  void addEllipse(const DL_EllipseData& d) override {
    finish();
    // OpenSCAD subtracts import()'s origin from the major axis too, though it is a vector
    // relative to the centre, and scales the axis ratio like a length: done the same way
    // here, so that shapes agree.
    const vec2 c(d.cx, d.cy), major = vec2(d.mx, d.my) - opt_.origin;
    const vec2 minor = vec2(-major.y, major.x) * (d.ratio * opt_.scale);
    double t1 = d.angle1, t2 = d.angle2;
    while (t1 > t2) t2 += 2 * kPi;
    const bool full = std::abs(t2 - t1 - 2 * kPi) < 1e-9 || t1 == t2;
    if (t1 == t2) t2 = t1 + 2 * kPi;
    const int n = std::max(1, saturate<int>(std::ceil(fragments(glm::length(major)) * (t2 - t1) / (2 * kPi))));
    std::vector<vec2> pts;
    for (int i = 0; i < (full ? n : n + 1); ++i) {
      const double t = t1 + (t2 - t1) * i / n;
      pts.push_back(c + major * std::cos(t) + minor * std::sin(t));
    }
    stroke(std::move(pts), full);
  }
  // Every group code and value (dxflib calls this first): tells LWPOLYLINE from POLYLINE.
  void processCodeValuePair(unsigned int code, const std::string& value) override {
    if (code != 0) return;
    entity_ = value;
    if (value == "POLYLINE") ++unsupported_["POLYLINE"];  // dxflib may not report it at all
  }
  void addPolyline(const DL_PolylineData& d) override {
    finish();
    if (entity_ == "POLYLINE") return;  // OpenSCAD 2021.01 reads only LWPOLYLINE (counted above)
    poly_ = true;
    poly_closed_ = (d.flags & 1) != 0;
    poly_layer_ = getAttributes().getLayer();
    poly_points_.clear();
  }
  void addVertex(const DL_VertexData& d) override {
    if (poly_) poly_points_.emplace_back(d.x, d.y);
  }
  void endSequence() override { finish(); }
  void addInsert(const DL_InsertData& d) override {
    finish();
    Insert in;
    in.layer = getAttributes().getLayer();
    in.block = "*" + d.name;
    in.at = vec2(d.ipx, d.ipy);
    in.scale = vec2(d.sx, d.sy);
    in.angle = d.angle;
    current_->inserts.push_back(in);
  }
  void addSpline(const DL_SplineData&) override { skip("SPLINE"); }
  void addPoint(const DL_PointData&) override { skip("POINT"); }
  void addXLine(const DL_XLineData&) override { skip("XLINE"); }
  void addRay(const DL_RayData&) override { skip("RAY"); }
  void addHatch(const DL_HatchData&) override { skip("HATCH"); }
  void addSolid(const DL_SolidData&) override { skip("SOLID"); }
  void add3dFace(const DL_3dFaceData&) override { skip("3DFACE"); }
  void addTrace(const DL_TraceData&) override { skip("TRACE"); }

  void addDimLinear(const DL_DimensionData& d, const DL_DimLinearData& l) override {
    DxfDimension& m = dim(d);
    m.point[3] = vec2(l.dpx1, l.dpy1);
    m.point[4] = vec2(l.dpx2, l.dpy2);
    m.angle = l.angle;
  }
  void addDimAlign(const DL_DimensionData& d, const DL_DimAlignedData& l) override {
    DxfDimension& m = dim(d);
    m.point[3] = vec2(l.epx1, l.epy1);
    m.point[4] = vec2(l.epx2, l.epy2);
  }
  void addDimRadial(const DL_DimensionData& d, const DL_DimRadialData& l) override {
    dim(d).point[5] = vec2(l.dpx, l.dpy);
  }
  void addDimDiametric(const DL_DimensionData& d, const DL_DimDiametricData& l) override {
    dim(d).point[5] = vec2(l.dpx, l.dpy);
  }
  void addDimAngular(const DL_DimensionData& d, const DL_DimAngular2LData& l) override {
    DxfDimension& m = dim(d);
    m.point[3] = vec2(l.dpx1, l.dpy1);
    m.point[4] = vec2(l.dpx2, l.dpy2);
    m.point[5] = vec2(l.dpx3, l.dpy3);
    m.point[6] = vec2(l.dpx4, l.dpy4);
  }
  void addDimAngular3P(const DL_DimensionData& d, const DL_DimAngular3PData& l) override {
    DxfDimension& m = dim(d);
    m.point[3] = vec2(l.dpx1, l.dpy1);
    m.point[4] = vec2(l.dpx2, l.dpy2);
    m.point[5] = vec2(l.dpx3, l.dpy3);
  }
  void addDimOrdinate(const DL_DimensionData& d, const DL_DimOrdinateData& l) override {
    DxfDimension& m = dim(d);
    m.point[3] = vec2(l.dpx1, l.dpy1);
    m.point[4] = vec2(l.dpx2, l.dpy2);
  }

  // Ends a pending polyline (dxflib reports its vertices one by one).
  void finish() {
    if (!poly_) return;
    poly_ = false;
    Stroke s;
    s.layer = poly_layer_;
    s.points = std::move(poly_points_);
    s.closed = poly_closed_;
    if (s.points.size() >= 2) current_->strokes.push_back(std::move(s));
    poly_points_.clear();
  }

 private:
  // Of the radius as drawn (after import()'s scale), as OpenSCAD counts them.
  int fragments(double r) const {
    r *= std::abs(opt_.scale);
    return opt_.fragments ? std::max(3, opt_.fragments(r)) : 30;
  }
  void stroke(std::vector<vec2> pts, bool closed) {
    current_->strokes.push_back({getAttributes().getLayer(), std::move(pts), closed});
  }
  void skip(const char* what) {
    finish();
    ++unsupported_[what];
  }
  DxfDimension& dim(const DL_DimensionData& d) {
    finish();
    DxfDimension m;
    m.layer = getAttributes().getLayer();
    m.name = d.text;
    m.type = d.type;
    m.point[0] = vec2(d.dpx, d.dpy);
    m.point[1] = vec2(d.mpx, d.mpy);
    m.angle = d.angle;
    dims_.push_back(m);
    return dims_.back();
  }

  const DxfReadOptions& opt_;
  Block* current_ = nullptr;
  bool poly_ = false, poly_closed_ = false;
  std::string poly_layer_, entity_;
  std::vector<vec2> poly_points_;
};

// Snaps points to the grid, joining them to an occupied neighbouring cell (the nearest by
// cell steps, the first found on ties).
class PointIndex {
 public:
  std::vector<vec2> points;
  int add(const vec2& p) {
    long long cx = std::llround(p.x / kGrid), cy = std::llround(p.y / kGrid);
    auto it = cells_.find({cx, cy});
    if (it == cells_.end()) {
      int best = 10;
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy) {
          auto n = cells_.find({cx + dx, cy + dy});
          const int d = int(std::llabs(dx) + std::llabs(dy));
          if (n != cells_.end() && d < best) {
            best = d;
            it = n;
          }
        }
    }
    if (it != cells_.end()) return it->second;
    points.emplace_back(double(cx) * kGrid, double(cy) * kGrid);
    cells_[{cx, cy}] = int(points.size() - 1);
    return int(points.size() - 1);
  }

 private:
  struct Hash {
    std::size_t operator()(const std::pair<long long, long long>& k) const {
      return std::hash<long long>()(k.first * 0x9E3779B97F4A7C15ll ^ k.second);
    }
  };
  std::unordered_map<std::pair<long long, long long>, int, Hash> cells_;
};

struct Builder {
  const std::map<std::string, Block>& blocks;
  const DxfReadOptions& opt;
  PointIndex index;
  std::vector<std::pair<int, int>> segments;
  std::set<std::string> missing;

  vec2 place(const vec2& p) const { return (p - opt.origin) * opt.scale; }

  // Emits a block's strokes through `xf` (block -> drawing coordinates).
  void emit(const Block& b, const std::function<vec2(vec2)>& xf, const std::string& inherited, int depth) {
    for (const auto& s : b.strokes) {
      const std::string layer = (s.layer == "0" && !inherited.empty()) ? inherited : s.layer;
      if (!opt.layer.empty() && layer != opt.layer) continue;
      const std::size_t n = s.points.size();
      for (std::size_t k = 0; k + 1 < n + (s.closed ? 1 : 0); ++k) {
        const int a = index.add(place(xf(s.points[k]))), c = index.add(place(xf(s.points[(k + 1) % n])));
        if (a != c) segments.push_back({a, c});
      }
    }
    if (depth > 32) return;
    for (const auto& in : b.inserts) {
      auto it = blocks.find(in.block);
      if (it == blocks.end()) {
        missing.insert(in.block.substr(1));
        continue;
      }
      const double ca = std::cos(in.angle * kPi / 180), sa = std::sin(in.angle * kPi / 180);
      const vec2 base = it->second.base;
      auto inner = [&, ca, sa, base](vec2 p) {
        const vec2 q = (p - base) * in.scale;
        return xf(in.at + vec2(ca * q.x - sa * q.y, sa * q.x + ca * q.y));
      };
      const std::string layer = (in.layer == "0" && !inherited.empty()) ? inherited : in.layer;
      emit(it->second, inner, layer, depth + 1);
    }
  }

  // The segments emit() would make, counted first (inserts multiply: blocks that each insert
  // the one before twice, 32 deep, make 2^32 copies). As emit() counts them, layers aside.
  double expanded_segments(const Block& b, int depth, std::map<std::pair<const Block*, int>, double>& memo) const {
    if (auto it = memo.find({&b, depth}); it != memo.end()) return it->second;
    double n = 0;
    for (const auto& s : b.strokes) n += double(s.points.size()) + (s.closed ? 0 : -1);
    if (depth <= 32)
      for (const auto& in : b.inserts)
        if (auto it = blocks.find(in.block); it != blocks.end()) n += expanded_segments(it->second, depth + 1, memo);
    return memo[{&b, depth}] = n;
  }

  // Under the even-odd rule by which the outlines are filled, a segment drawn twice bounds
  // nothing: pairs of the same segment cancel (a block inserted 2^10 times at one place gave
  // 1024 identical outlines, which took the polygon clipping 29 s and 4.6 GB).
  void cancel_pairs() {
    for (auto& s : segments)
      if (s.first > s.second) std::swap(s.first, s.second);
    std::sort(segments.begin(), segments.end());
    std::vector<std::pair<int, int>> kept;
    for (std::size_t i = 0; i < segments.size();) {
      std::size_t j = i;
      while (j < segments.size() && segments[j] == segments[i]) ++j;
      if ((j - i) % 2 == 1) kept.push_back(segments[i]);
      i = j;
    }
    segments = std::move(kept);
  }

  // The points where segments cross (not at shared ends), counted up to `limit`: each one is
  // a vertex of the filled shape, and the clipping that fills it slows down with their number
  // (2000 random triangles: 31 s and 4.6 GB). A sweep along x: only segments whose x ranges
  // meet are compared.
  std::size_t crossings(std::size_t limit) const {
    std::vector<std::size_t> order(segments.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto lo = [&](std::size_t s) { return std::min(index.points[segments[s].first].x, index.points[segments[s].second].x); };
    auto hi = [&](std::size_t s) { return std::max(index.points[segments[s].first].x, index.points[segments[s].second].x); };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return lo(a) < lo(b); });
    auto side = [](const vec2& a, const vec2& b, const vec2& p) {
      const double c = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      return (c > 0) - (c < 0);
    };
    std::size_t count = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      const auto [a, b] = segments[order[i]];
      for (std::size_t j = i + 1; j < order.size() && lo(order[j]) <= hi(order[i]); ++j) {
        const auto [c, d] = segments[order[j]];
        if (a == c || a == d || b == c || b == d) continue;
        const vec2 &pa = index.points[a], &pb = index.points[b], &pc = index.points[c], &pd = index.points[d];
        if (side(pa, pb, pc) * side(pa, pb, pd) < 0 && side(pc, pd, pa) * side(pc, pd, pb) < 0 && ++count > limit)
          return count;
      }
    }
    return count;
  }

  // Chains the segments: open chains first (from points with an odd number of segments),
  // then closed loops.
  std::vector<DxfPath> paths() {
    std::vector<std::vector<int>> at(index.points.size());
    for (std::size_t s = 0; s < segments.size(); ++s) {
      at[segments[s].first].push_back(int(s));
      at[segments[s].second].push_back(int(s));
    }
    std::vector<char> used(segments.size(), 0);
    std::vector<DxfPath> out;
    auto walk = [&](int start) {
      std::vector<int> chain{start};
      int cur = start;
      for (;;) {
        int next = -1;
        for (int s : at[cur])
          if (!used[s]) {
            next = s;
            break;
          }
        if (next < 0) break;
        used[next] = 1;
        cur = segments[next].first == cur ? segments[next].second : segments[next].first;
        chain.push_back(cur);
        if (cur == start) break;
      }
      DxfPath p;
      p.closed = chain.size() > 3 && chain.back() == chain.front();
      if (p.closed) chain.pop_back();
      for (int i : chain) p.points.push_back(index.points[i]);
      if (p.points.size() >= 2) out.push_back(std::move(p));
    };
    for (std::size_t i = 0; i < at.size(); ++i)
      if (at[i].size() % 2 == 1)
        while (std::any_of(at[i].begin(), at[i].end(), [&](int s) { return !used[s]; })) walk(int(i));
    for (std::size_t s = 0; s < segments.size(); ++s)
      if (!used[s]) walk(segments[s].first);
    return out;
  }
};

}  // namespace

DxfDrawing read_dxf(const std::string& path, const DxfReadOptions& options, Diagnostics& diagnostics) {
  Reader reader(options);
  DL_Dxf dxf;
  if (!dxf.in(path, &reader)) throw IoError("cannot open the DXF file '" + path + "'");
  reader.finish();
  DxfDrawing out;
  Builder b{reader.blocks_, options, {}, {}, {}};
  std::map<std::pair<const Block*, int>, double> memo;
  if (const double n = b.expanded_segments(reader.blocks_[""], 0, memo); n > kMaxSegments)
    throw IoError(fmt::format("the drawing's blocks make {:.3g} line segments (over {:.3g})", n, kMaxSegments),
                  SourceLoc{path});
  b.emit(reader.blocks_[""], [](vec2 p) { return p; }, "", 0);
  b.cancel_pairs();
  if (b.crossings(kMaxCrossings) > kMaxCrossings)
    throw IoError("the drawing's lines cross each other more than " + std::to_string(kMaxCrossings) +
                      " times: too many for its outlines to be filled",
                  SourceLoc{path});
  out.paths = b.paths();
  for (auto& d : reader.dims_) {
    if (!options.layer.empty() && d.layer != options.layer) continue;
    for (auto& p : d.point) p = b.place(p);
    out.dimensions.push_back(d);
  }
  for (const auto& [what, n] : reader.unsupported_)
    diagnostics.warn("Unsupported DXF Entity '" + what + "' (" + std::to_string(n) + ") in '" + path + "'");
  for (const auto& name : b.missing) diagnostics.warn("DXF block '" + name + "' is not defined in '" + path + "'");
  return out;
}

Polygon2d dxf_shape(const DxfDrawing& drawing) {
  // OpenSCAD closes open paths too (from its last point back to its first).
  Polygon2d shape;
  for (const auto& p : drawing.paths)
    if (p.points.size() >= 3) shape.outlines.push_back(p.points);
  return shape;
}

}  // namespace r3d
