// The CSG tree walk. Transforms fold into the leaves; only where solids can overlap does the
// exact (CGAL) layer run, and its results stay exact until the very end.
//
// A subtree evaluates to a list of components that are pairwise strictly apart (no shared
// point). Components come from leaves (a world-space mesh, not yet exact) or from booleans
// (an exact solid). Bounding boxes that do not even touch prove two solids apart, so a union
// of far-apart children is just the list of them: no CGAL at all. Subsets of apart solids are
// apart, so differences and pairwise intersections keep the property.
#include "r3d/csg/evaluate.h"

#include "r3d/core/cancel.h"
#include "r3d/core/progress.h"
#include "r3d/core/thread_pool.h"

#include "r3d/csg/evaluate_2d.h"
#include "r3d/csg/cgal/exact_mesh.h"
#include "r3d/csg/projection.h"
#include "r3d/csg/triangulate_2d.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <map>
#include <numeric>
#include <optional>
#include <unordered_map>
#include <unistd.h>

namespace r3d::csg {
namespace {

using cgal::BoolOp;
using cgal::ExactMesh;

bool same_material(const Material& a, const Material& b) {
  return a.color == b.color && a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
         a.shininess == b.shininess && a.lighting == b.lighting && a.draw == b.draw && a.texture == b.texture;
}

// Closed boxes: touching counts as overlapping (the solids may share a face).
bool overlap(const Bounds& a, const Bounds& b) {
  if (a.empty() || b.empty()) return false;
  for (int d = 0; d < 3; ++d)
    if (a.max[d] < b.min[d] || b.max[d] < a.min[d]) return false;
  return true;
}

struct Component {
  // From a leaf: its world-space mesh, one material (converted to `exact` on first need).
  std::shared_ptr<const Mesh> mesh;
  int material = 0;
  // From a boolean (or a converted leaf): the exact solid with per-face materials.
  std::optional<ExactMesh> exact;
  bool valid_by_construction = false;  // a leaf whose mesh cannot cross itself (Node::valid_solid)
  const Node* origin = nullptr;  // the leaf, or the boolean node that made it
  Bounds bounds;
  bool assembled = false;  // from an assembly group: implicit unions leave it as it is

  std::size_t size() const { return exact ? exact->face_count() : (mesh ? mesh->triangle_count() : 0); }
};
using Value = std::vector<Component>;

cgal::Origin origin_of(const Node* n) {
  if (!n) return {};
  return {n->name, n->loc};
}

// An upper bound on the number of booleans (for the progress bar).
std::size_t count_booleans(const Node& n) {
  std::size_t c = n.children.size() > 1 ? n.children.size() - 1 : 0;
  for (const auto& ch : n.children)
    if (ch) c += count_booleans(*ch);
  return c;
}

struct MaterialEntry {
  Material material;
  const Node* node = nullptr;  // the node that set it (nullptr for the default)
};

class Evaluator {
 public:
  Evaluator(Diagnostics& diag, const EvaluateOptions& opt, const Node& root)
      : diag_(diag), opt_(opt), progress_(opt.progress, count_booleans(root), "CSG", "booleans"), root_(root) {
    materials_.push_back({Material{}, nullptr});
  }

  Value eval(const Node& n, const mat4& parent, int material) {
    if (operating_dimension(n) == 2) {
      // OpenSCAD's rule: a 3D operation ignores 2D children.
      diag_.warn("Ignoring 2D child object for 3D operation", n.loc);
      return {};
    }
    const mat4 xf = parent * n.transform;
    if (n.material) material = material_id(framed(*n.material, outer_ * xf), n);
    // A transform above booleans applies to their exact results, exactly (as OpenSCAD moves
    // its Nef polyhedra). Folded into the leaves it would round every vertex, so faces that
    // were coplanar (a Menger sponge's cubes, a sphere's quads) would no longer be, and
    // corefinement would crawl through near-coplanar slivers (example024: over 10 minutes).
    if (n.op != Op::leaf && xf != mat4(1.0) && glm::determinant(mat3(xf)) != 0 && has_boolean(n)) {
      const mat4 saved = outer_;
      outer_ = outer_ * xf;  // where the children really are, for textures' frames
      Value v = eval_op(n, mat4(1.0), material);
      outer_ = saved;
      for (auto& c : v) move(c, xf);
      return v;
    }
    return eval_op(n, xf, material);
  }

  Value eval_op(const Node& n, const mat4& xf, int material) {
    switch (n.op) {
      case Op::leaf: return eval_leaf(n, xf, material);
      case Op::group:
      case Op::union_op: {
        Value all;
        for (const auto& ch : n.children) {
          if (!ch) continue;
          Value v = eval(*ch, xf, material);
          std::move(v.begin(), v.end(), std::back_inserter(all));
        }
        if (n.op == Op::group && n.assembly) {
          for (auto& c : all) c.assembled = true;
          return all;
        }
        return merge_union(std::move(all), n, n.op == Op::group);
      }
      case Op::difference: {
        // a - b - c = a - (b and c): every later child's parts are cut away together.
        Value a, b;
        bool first = true;
        for (const auto& ch : n.children) {
          if (!ch) continue;
          if (first) {
            a = eval(*ch, xf, material);
            first = false;
            continue;
          }
          if (a.empty()) break;
          Value v = eval(*ch, xf, material);
          std::move(v.begin(), v.end(), std::back_inserter(b));
        }
        return a.empty() || b.empty() ? a : subtract(std::move(a), b, n);
      }
      case Op::intersection: {
        Value a;
        bool first = true;
        for (const auto& ch : n.children) {
          if (!ch) continue;
          Value b = eval(*ch, xf, material);
          if (first) {
            a = std::move(b);
            first = false;
            continue;
          }
          a = intersect(a, b, n);
          if (a.empty()) break;
        }
        return a;
      }
    }
    return {};
  }

  std::vector<Part> finish(Value value) {
    std::map<int, Part> parts;
    for (auto& c : value) {
      if (!c.exact) {
        part(parts, c.material).mesh.append(*c.mesh);
        continue;
      }
      cgal::Rounded r = cgal::to_meshes(*c.exact, true);
      if (r.self_intersections)
        diag_.warn(label(c.origin) + ": rounding the exact result to double precision left " +
                       std::to_string(r.self_intersections) + " intersecting or degenerate triangle" +
                       (r.self_intersections == 1 ? "" : "s"),
                   c.origin ? c.origin->loc : SourceLoc{});
      for (auto& mm : r.parts) part(parts, mm.material).mesh.append(mm.mesh);
    }
    std::vector<Part> out;
    for (auto& [id, p] : parts)
      if (!p.mesh.triangles.empty()) out.push_back(std::move(p));
    return out;
  }

 private:
  static std::string label(const Node* n) {
    return n && !n->name.empty() ? n->name : std::string("csg");
  }

  Part& part(std::map<int, Part>& parts, int id) {
    auto it = parts.find(id);
    if (it != parts.end()) return it->second;
    Part p;
    p.material = materials_[id].material;
    const Node* n = materials_[id].node ? materials_[id].node : &root_;
    p.name = n->name;
    p.loc = n->loc;
    return parts.emplace(id, std::move(p)).first->second;
  }

  int material_id(const Material& m, const Node& n) {
    for (std::size_t i = 0; i < materials_.size(); ++i)
      if (same_material(materials_[i].material, m)) {
        if (!materials_[i].node) materials_[i].node = &n;
        return static_cast<int>(i);
      }
    materials_.push_back({m, &n});
    return static_cast<int>(materials_.size() - 1);
  }

  // The material with its texture placed in the world: a node's texture lies in the node's
  // coordinates, which xf takes to the world. A texture met on several nodes (inherited by an
  // inner color()) is placed by the outermost, met first: csg::with_material puts it there.
  Material framed(Material m, const mat4& xf) {
    if (!m.texture) return m;
    auto [it, added] = framed_.try_emplace(m.texture.get());
    if (added) {
      auto t = std::make_shared<Texture>(*m.texture);
      t->frame = t->frame * glm::inverse(xf);
      it->second = std::move(t);
    }
    m.texture = it->second;
    return m;
  }

  // Whether evaluating n may run a boolean (a node with two children or more below it).
  bool has_boolean(const Node& n) {
    auto it = has_boolean_.find(&n);
    if (it != has_boolean_.end()) return it->second;
    std::size_t kids = 0;
    bool any = false;
    for (const auto& ch : n.children)
      if (ch) {
        ++kids;
        any = any || has_boolean(*ch);
      }
    const bool result = n.op != Op::leaf && (kids > 1 || any);
    has_boolean_.emplace(&n, result);
    return result;
  }

  static void move(Component& c, const mat4& xf) {
    if (c.exact) {
      c.exact = cgal::transformed(*c.exact, xf);
      c.bounds = c.exact->bounds();
    } else if (c.mesh) {
      auto m = std::make_shared<Mesh>(*c.mesh);
      m->transform(xf);
      c.bounds = m->bounds();
      c.mesh = std::move(m);
    }
  }

  Value eval_leaf(const Node& n, const mat4& xf, int material) {
    if (!n.mesh || n.mesh->triangles.empty()) return {};
    Component c;
    if (xf == mat4(1.0)) {
      c.mesh = n.mesh;
    } else {
      auto m = std::make_shared<Mesh>(*n.mesh);
      m->transform(xf);  // a mirroring transform also flips the winding back outward
      c.mesh = std::move(m);
    }
    c.material = material;
    c.valid_by_construction = n.valid_solid;
    c.origin = &n;
    c.bounds = c.mesh->bounds();
    Value v;
    v.push_back(std::move(c));
    return v;
  }

  // The exact solid of a component (a leaf is checked and converted once).
  const ExactMesh& exact(Component& c) {
    if (!c.exact) adopt(c, convert(c));
    return *c.exact;
  }

  // A leaf's exact solid. Booleans keep no texture coordinates: the surface is made whole at
  // its seams first.
  cgal::FromMeshResult convert(const Component& c) const {
    const Mesh& m = *c.mesh;
    if (m.has_uvs()) return cgal::from_mesh(welded(m), c.material, origin_of(c.origin), c.valid_by_construction);
    return cgal::from_mesh(m, c.material, origin_of(c.origin), c.valid_by_construction);
  }

  void adopt(Component& c, cgal::FromMeshResult&& r) {
    if (r.reoriented)
      diag_.warn(label(c.origin) + ": the mesh was inside out (or inconsistently wound); its faces were reversed",
                 c.origin ? c.origin->loc : SourceLoc{});
    c.exact = std::move(r.solid);
    c.mesh.reset();
  }

  // exact() of many components at once, the checks in parallel. Warnings come in the order of
  // `cs`, and so does the error thrown: that of the first component that failed, as one after
  // the other would have. With `failed`, an error is recorded there instead (its slot set).
  void exact_all(const std::vector<Component*>& cs, std::vector<std::exception_ptr>* failed = nullptr) {
    std::vector<std::optional<cgal::FromMeshResult>> done(cs.size());
    std::vector<std::exception_ptr> errors(cs.size());
    parallel_for(cs.size(), opt_.threads, [&](std::size_t i) {
      Component& c = *cs[i];
      if (c.exact) return;
      try {
        done[i] = convert(c);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (errors[i] && !failed) std::rethrow_exception(errors[i]);
      if (done[i]) adopt(*cs[i], std::move(*done[i]));
    }
    if (failed) *failed = std::move(errors);
  }

  Component run(Component& a, Component& b, BoolOp op, const Node& n) {
    check_cancelled();  // between booleans; corefinement also checks inside (exact_mesh.cpp)
    cgal::BooleanInfo info;
    Component r;
    r.exact = cgal::boolean(exact(a), exact(b), op, opt_.force_nef, origin_of(&n), &info);
    r.origin = &n;
    r.bounds = r.exact->bounds();
    progress_.step();
    return r;
  }

  // Clusters of components whose boxes touch (transitively), by a sweep along x.
  static std::vector<std::vector<std::size_t>> clusters(const Value& v) {
    std::vector<std::size_t> parent(v.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::vector<std::size_t> order(v.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return v[a].bounds.min.x < v[b].bounds.min.x || (v[a].bounds.min.x == v[b].bounds.min.x && a < b);
    });
    std::vector<std::size_t> active;
    for (std::size_t i : order) {
      active.erase(std::remove_if(active.begin(), active.end(),
                                  [&](std::size_t j) { return v[j].bounds.max.x < v[i].bounds.min.x; }),
                   active.end());
      for (std::size_t j : active)
        if (overlap(v[i].bounds, v[j].bounds)) parent[find(i)] = find(j);
      active.push_back(i);
    }
    std::map<std::size_t, std::vector<std::size_t>> groups;
    for (std::size_t i = 0; i < v.size(); ++i) groups[find(i)].push_back(i);
    std::vector<std::vector<std::size_t>> out;
    for (auto& [root, members] : groups) out.push_back(std::move(members));
    std::sort(out.begin(), out.end());  // by first member: the input order
    return out;
  }

  // Union: far-apart components stay separate; each cluster of touching ones is merged,
  // smallest first (by triangle count), as OpenSCAD does. In a plain group a member that is
  // not a valid solid is kept as it is (with a warning) instead of failing the whole scene.
  Value merge_union(Value all, const Node& n, bool lenient) {
    if (all.size() < 2) return all;
    Value out;
    if (lenient) {
      // Assembly members pass a plain group untouched (drawn overlapping, as they were made).
      Value rest;
      for (auto& c : all) (c.assembled ? out : rest).push_back(std::move(c));
      if (out.empty()) {
        all = std::move(rest);
      } else {
        Value merged = merge_union(std::move(rest), n, lenient);
        std::move(merged.begin(), merged.end(), std::back_inserter(out));
        return out;
      }
    }
    for (const auto& cluster : clusters(all)) {
      if (cluster.size() == 1) {
        out.push_back(std::move(all[cluster[0]]));
        continue;
      }
      // Leaves are checked and converted first (in parallel); in a plain group one that is not
      // a valid solid is kept as it is instead of failing the whole scene.
      std::vector<Component*> members;
      for (std::size_t i : cluster) {
        Component& c = all[i];
        // Open surfaces (patches, terrain) are meant to be drawn, not merged: a note only.
        if (lenient && !c.exact && !closed_surface(*c.mesh, welded_ids(*c.mesh))) {
          diag_.add({Diagnostic::Severity::note,
                     label(c.origin) + ": an open surface overlapping other objects is drawn as it is, not merged",
                     c.origin ? c.origin->loc : SourceLoc{}, {}});
          out.push_back(std::move(c));
          continue;
        }
        members.push_back(&c);
      }
      std::vector<std::exception_ptr> failed;
      exact_all(members, lenient ? &failed : nullptr);
      Value pool;
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (lenient && failed[i]) {
          try {
            std::rethrow_exception(failed[i]);
          } catch (const GeometryError& e) {
            diag_.warn(e.message() + " (drawn as it is, not merged with the objects it overlaps)", e.loc());
            out.push_back(std::move(*members[i]));
            continue;
          }
        }
        pool.push_back(std::move(*members[i]));
      }
      for (auto& r : unite(std::move(pool), n, resolve_threads(opt_.threads)))
        if (r.size() > 0) out.push_back(std::move(r));
    }
    return out;
  }

  // A cluster in two for unite(): its members by box centre along an axis, and how many go
  // first. The cut falls between two distinct centres, nearest the middle, on the longest axis
  // that has one: a grid of touching cubes splits between layers, so each half is a box, not a
  // staircase whose cubes meet at edges only (a non-manifold union, which only the slow Nef
  // path takes). Without any such cut, the middle.
  static std::pair<std::vector<std::size_t>, std::size_t> halves(const Value& all, const std::vector<std::size_t>& cluster,
                                                                 const Bounds& box) {
    const vec3 extent = box.max - box.min;
    int axes[3] = {0, 1, 2};
    std::stable_sort(axes, axes + 3, [&](int a, int b) { return extent[a] > extent[b]; });
    auto centre = [&](std::size_t i, int axis) { return all[i].bounds.min[axis] + all[i].bounds.max[axis]; };
    std::vector<std::size_t> order;
    for (int axis : axes) {
      order = cluster;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return centre(a, axis) < centre(b, axis); });
      const std::size_t mid = order.size() / 2;
      for (std::size_t d = 0; d <= mid; ++d) {
        // Between k - 1 and k, for k = mid - d and mid + d, the lower first.
        for (std::size_t k : {mid - d, mid + d})
          if (k > 0 && k < order.size() && centre(order[k - 1], axis) < centre(order[k], axis)) return {order, k};
      }
    }
    return {order, order.size() / 2};
  }

  // The union of exact components, as components apart from each other. Each cluster of
  // overlapping boxes is halved along its longest side (by the boxes' centres), the halves
  // united on their own, in parallel while `threads` allows, and then joined: only the parts
  // of one half whose boxes meet parts of the other take part in that last boolean. A
  // balanced tree of booleans instead of a chain (1000 touching cubes: 10 levels, not 999
  // booleans of a growing solid); the tree depends on the boxes alone, so the result does not
  // depend on the thread count.
  Value unite(Value all, const Node& n, unsigned threads) {
    Value out;
    for (const auto& cluster : clusters(all)) {
      if (cluster.size() == 1) {
        out.push_back(std::move(all[cluster[0]]));
        continue;
      }
      Bounds box;
      for (std::size_t i : cluster) {
        box.add(all[i].bounds.min);
        box.add(all[i].bounds.max);
      }
      const auto [order, cut] = halves(all, cluster, box);
      Value half[2];
      for (std::size_t k = 0; k < order.size(); ++k) half[k < cut ? 0 : 1].push_back(std::move(all[order[k]]));
      Value united[2];
      const unsigned each = threads / 2;
      parallel_each(2, [&](std::size_t h) {
        united[h] = unite(std::move(half[h]), n, h == 0 ? std::max(1u, each) : std::max(1u, threads - each));
      }, threads >= 2 ? 2 : 1);
      Value joined = join(std::move(united[0]), std::move(united[1]), n);
      std::move(joined.begin(), joined.end(), std::back_inserter(out));
    }
    return out;
  }

  // a ∪ b, where the parts of a are apart from each other and so are those of b: each cluster
  // of boxes that mixes the two is one boolean of its a parts (side by side in one solid)
  // with its b parts.
  Value join(Value a, Value b, const Node& n) {
    const std::size_t na = a.size();
    Value all = std::move(a);
    std::move(b.begin(), b.end(), std::back_inserter(all));
    Value out;
    for (const auto& cluster : clusters(all)) {
      if (cluster.size() == 1) {
        out.push_back(std::move(all[cluster[0]]));
        continue;
      }
      std::vector<Component*> side[2];
      for (std::size_t i : cluster) side[i < na ? 0 : 1].push_back(&all[i]);
      Component first = side_by_side(side[0]), second = side_by_side(side[1]);
      out.push_back(run(first, second, BoolOp::union_op, n));
    }
    return out;
  }

  // Exact components apart from each other as one component (the first's origin).
  static Component side_by_side(const std::vector<Component*>& parts) {
    if (parts.size() == 1) return *parts[0];
    std::vector<ExactMesh> solids;
    for (const Component* c : parts) solids.push_back(*c->exact);
    Component r;
    r.exact = cgal::side_by_side(solids);
    r.origin = parts[0]->origin;
    r.bounds = r.exact->bounds();
    return r;
  }

  // a - b. Each part of a loses the parts of b whose boxes meet its own: those apart from the
  // rest in one boolean (side by side in one solid: a plate's 400 holes cost one boolean,
  // not 400 of a plate copied and re-sorted each time), the others (parts of different
  // children, or of an assembly, that overlap) one at a time. The parts of a are independent
  // of each other: in parallel.
  Value subtract(Value a, Value& b, const Node& n) {
    std::vector<Component*> used;
    for (auto& ca : a) used.push_back(&ca);
    for (auto& cb : b)
      if (std::any_of(a.begin(), a.end(), [&](const Component& ca) { return overlap(ca.bounds, cb.bounds); }))
        used.push_back(&cb);
    exact_all(used);
    std::vector<std::optional<Component>> kept(a.size());
    parallel_each(a.size(), [&](std::size_t i) {
      Component& ca = a[i];
      Value hits;
      for (const auto& cb : b)
        if (overlap(ca.bounds, cb.bounds)) hits.push_back(cb);
      std::vector<Component*> apart;
      Value cutters;
      for (const auto& cluster : clusters(hits)) {
        if (cluster.size() == 1) apart.push_back(&hits[cluster[0]]);
        else for (std::size_t j : cluster) cutters.push_back(hits[j]);
      }
      if (!apart.empty()) cutters.insert(cutters.begin(), side_by_side(apart));
      for (auto& cutter : cutters) {
        ca = run(ca, cutter, BoolOp::difference, n);
        if (ca.size() == 0) return;
      }
      kept[i] = std::move(ca);
    });
    Value out;
    for (auto& k : kept)
      if (k) out.push_back(std::move(*k));
    return out;
  }

  // fn(i) for i in [0, count) on the evaluation's threads; of the errors, the one of the lowest
  // i is thrown, as a loop one after the other would have.
  void parallel_each(std::size_t count, const std::function<void(std::size_t)>& fn, unsigned threads = 0) {
    std::vector<std::exception_ptr> errors(count);
    parallel_for(count, threads ? threads : resolve_threads(opt_.threads), [&](std::size_t i) {
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
    for (auto& e : errors)
      if (e) std::rethrow_exception(e);
  }

  Value intersect(Value& a, Value& b, const Node& n) {
    Value out;
    for (auto& ca : a)
      for (auto& cb : b) {
        if (!overlap(ca.bounds, cb.bounds)) continue;
        Component r = run(ca, cb, BoolOp::intersection, n);
        if (r.size() > 0) out.push_back(std::move(r));
      }
    return out;
  }

  Diagnostics& diag_;
  const EvaluateOptions& opt_;
  Progress progress_;
  const Node& root_;
  std::vector<MaterialEntry> materials_;
  std::unordered_map<const Texture*, std::shared_ptr<const Texture>> framed_;  // as made -> placed
  mat4 outer_{1.0};  // the transform applied to what is being evaluated once it is done
  std::unordered_map<const Node*, bool> has_boolean_;
};

// A 2D top level is drawn flat at z = 0, both sides (OpenSCAD shows it so after rendering).
std::vector<Part> flat_part(const NodePtr& root, Diagnostics& diagnostics) {
  const Triangulation2d t = triangulate(evaluate_2d(root, diagnostics));
  Part p;
  // Each side has its own vertices, so that smoothing never averages the two normals away.
  const auto n = std::uint32_t(t.points.size());
  for (int side = 0; side < 2; ++side)
    for (const vec2& q : t.points) p.mesh.positions.emplace_back(q.x, q.y, 0.0);
  for (const auto& tri : t.triangles) {
    p.mesh.triangles.emplace_back(tri[0], tri[1], tri[2]);
    p.mesh.triangles.emplace_back(n + tri[0], n + tri[2], n + tri[1]);
  }
  if (p.mesh.triangles.empty()) return {};
  if (root->material) p.material = *root->material;
  p.name = root->name;
  p.loc = root->loc;
  std::vector<Part> out;
  out.push_back(std::move(p));
  return out;
}

}  // namespace

std::vector<Part> evaluate(const NodePtr& root, Diagnostics& diagnostics, const EvaluateOptions& options) {
  if (!root) return {};
  if (operating_dimension(*root) == 2) return flat_part(root, diagnostics);
  Evaluator ev(diagnostics, options, *root);
  Value v = ev.eval(*root, mat4(1.0), 0);
  return ev.finish(std::move(v));
}

Polygon2d evaluate_cut(const NodePtr& root, Diagnostics& diagnostics, const SourceLoc& loc) {
  if (!root || operating_dimension(*root) == 2) return Polygon2d{{}, true};
  const EvaluateOptions options;
  Evaluator ev(diagnostics, options, *root);
  // Components are apart from each other, so their sections are too: the pieces just add up.
  CutPieces pieces;
  for (const auto& c : ev.eval(*root, mat4(1.0), 0)) {
    if (!c.exact && !c.mesh) continue;
    CutPieces p = c.exact ? cgal::cut_z0(*c.exact) : cut_pieces(*c.mesh);
    std::move(p.loops.begin(), p.loops.end(), std::back_inserter(pieces.loops));
    pieces.flat.insert(pieces.flat.end(), p.flat.begin(), p.flat.end());
  }
  return assemble_cut(pieces, loc);
}

}  // namespace r3d::csg
