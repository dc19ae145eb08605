#include "r3d/modeling/molecule_model.h"

#include "r3d/modeling/primitives.h"
#include "r3d/math/saturate.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace r3d {
namespace {

// Atoms within bonding distance of one atom at most: the densest crystals have 14 (body-centred
// cubic), molecules far fewer.
constexpr std::uint32_t kMaxNeighbours = 16;

// A right-handed basis (u, v, w) around the unit vector w (any axis not parallel to it helps).
std::pair<vec3, vec3> across_axis(const vec3& w) {
  const vec3 helper = std::abs(w.z) < 0.9 ? vec3(0, 0, 1) : vec3(1, 0, 0);
  const vec3 u = glm::normalize(glm::cross(helper, w));
  return {u, glm::cross(w, u)};
}

// The stick from a to b (b - a along w of the basis u, v, w) through the rings a + u x + v y and
// b + u x + v y of the circle's points (x, y). Two half-bonds made with the same basis share
// the middle ring's positions bit for bit, so their union is exact: one disc where they meet,
// not two nearly coincident ones that the union would turn into slivers.
Mesh stick(const vec3& a, const vec3& b, const vec3& u, const vec3& v, const std::vector<vec2>& circle) {
  Mesh m;
  const auto n = std::uint32_t(circle.size());
  for (const vec3& c : {a, b})
    for (const vec2& p : circle) m.positions.push_back(c + u * p.x + v * p.y);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = (i + 1) % n;
    m.triangles.push_back({j, n + j, n + i});  // the side quad, outward
    m.triangles.push_back({j, n + i, i});
  }
  for (std::uint32_t k = 1; k + 1 < n; ++k) {
    m.triangles.push_back({0, k + 1, k});          // the end at a faces back along w
    m.triangles.push_back({n, n + k, n + k + 1});  // the end at b faces forward
  }
  return m;
}

Mesh ball(const vec3& c, double r, int fragments) {
  Mesh m = make_sphere(r, Resolution{double(fragments), 12, 2});
  m.transform(glm::translate(mat4(1.0), c));
  return m;
}

// A unit vector across the bond a-b in the plane of a neighbouring atom, so double bonds lie
// in the plane of the molecule (a ring, a carbonyl); any perpendicular when there is none.
vec3 across(const Molecule& m, const std::vector<std::vector<std::uint32_t>>& nb, std::uint32_t a, std::uint32_t b) {
  const vec3 w = glm::normalize(m.atoms[b].position - m.atoms[a].position);
  for (std::uint32_t end : {a, b})
    for (std::uint32_t n : nb[end]) {
      if (n == a || n == b) continue;
      const vec3 t = m.atoms[n].position - m.atoms[end].position;
      const vec3 perp = t - glm::dot(t, w) * w;
      if (glm::length(perp) > 1e-3) return glm::normalize(perp);
    }
  const vec3 helper = std::abs(w.z) < 0.9 ? vec3(0, 0, 1) : vec3(1, 0, 0);
  return glm::normalize(glm::cross(helper, w));
}

}  // namespace

std::vector<const Element*> atom_elements(const Molecule& m) {
  std::vector<const Element*> out;
  out.reserve(m.atoms.size());
  for (const Atom& a : m.atoms) {
    const Element* e = find_element(a.element);
    if (!e) throw GeometryError("unknown element '" + a.element + "'", a.loc);
    out.push_back(e);
  }
  return out;
}

std::vector<Bond> perceive_bonds(const Molecule& m, const std::vector<const Element*>& el, double tolerance) {
  // A grid of cells as wide as the longest possible bond: each atom meets only the atoms of
  // its own and the 26 neighbouring cells.
  double rmax = 0;
  for (const Element* e : el) rmax = std::max(rmax, e->covalent);
  const double cell = std::max(2 * rmax * tolerance, 1e-3);
  std::map<std::array<std::int64_t, 3>, std::vector<std::uint32_t>> grid;
  auto key = [&](const vec3& p) {
    return std::array<std::int64_t, 3>{grid_cell(p.x / cell), grid_cell(p.y / cell), grid_cell(p.z / cell)};
  };
  for (std::uint32_t i = 0; i < m.atoms.size(); ++i) grid[key(m.atoms[i].position)].push_back(i);
  // Atoms packed closer than any chemistry (coordinates in the wrong unit, or an attack) would
  // make a bond between nearly every pair: n^2 sticks. Refused at the first crowded atom, so
  // the search also stays linear.
  std::vector<std::uint32_t> near(m.atoms.size(), 0);
  auto crowded = [&](std::uint32_t i) {
    if (++near[i] > kMaxNeighbours)
      throw GeometryError("this atom has more than " + std::to_string(kMaxNeighbours) +
                              " atoms within bonding distance: atoms this close are no molecule (coordinates in another unit than angstroms?)",
                          m.atoms[i].loc);
  };
  std::vector<Bond> out;
  for (std::uint32_t i = 0; i < m.atoms.size(); ++i) {
    const auto k = key(m.atoms[i].position);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second) {
            if (j <= i) continue;
            const double d = glm::distance(m.atoms[i].position, m.atoms[j].position);
            if (d > tolerance * (el[i]->covalent + el[j]->covalent)) continue;
            crowded(i);
            crowded(j);
            if (d > 0.1) out.push_back({i, j, 1});
          }
        }
  }
  std::sort(out.begin(), out.end(), [](const Bond& x, const Bond& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return out;
}

std::vector<Bond> model_bonds(const Molecule& m, const std::vector<const Element*>& el, double tolerance) {
  if (m.bonds_complete) return m.bonds;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> all;
  for (const Bond& b : perceive_bonds(m, el, tolerance)) all[{b.a, b.b}] = 1;
  for (const Bond& b : m.bonds) all[{b.a, b.b}] = b.order;
  std::vector<Bond> out;
  for (auto [k, order] : all) out.push_back({k.first, k.second, order});
  return out;
}

std::vector<MoleculePart> molecule_parts(const Molecule& m, const MoleculeOptions& o) {
  const auto el = atom_elements(m);
  auto shown = [&](std::uint32_t i) { return o.hydrogens || el[i]->number != 1; };
  std::vector<MoleculePart> parts;
  const bool space = o.style == MoleculeStyle::space_filling, sticks = o.style == MoleculeStyle::sticks;
  const double bond_r = o.bond_radius > 0 ? o.bond_radius : sticks ? kStickRadius : kBondRadius;
  for (std::uint32_t i = 0; i < m.atoms.size(); ++i) {
    if (!shown(i)) continue;
    const double r = o.atom_scale * (space ? el[i]->van_der_waals : sticks ? bond_r : kBallScale * el[i]->van_der_waals);
    parts.push_back({ball(m.atoms[i].position, r, o.sphere_fragments), el[i]->rgb, i, false});
  }
  if (space) return parts;
  const std::vector<Bond> bonds = model_bonds(m, el, o.bond_tolerance);
  std::vector<std::vector<std::uint32_t>> nb(m.atoms.size());
  for (const Bond& b : bonds) {
    nb[b.a].push_back(b.b);
    nb[b.b].push_back(b.a);
  }
  for (const Bond& b : bonds) {
    if (!shown(b.a) || !shown(b.b)) continue;
    const vec3 p = m.atoms[b.a].position, q = m.atoms[b.b].position, mid = (p + q) * 0.5;
    // Double and triple bonds as parallel thinner sticks (ball-and-stick only; sticks and
    // aromatic bonds are drawn single).
    std::vector<vec3> offsets{vec3(0.0)};
    double r = bond_r;
    if (!sticks && (b.order == 2 || b.order == 3)) {
      // Thinner sticks side by side, in proportion to the single bond's radius.
      const vec3 x = across(m, nb, b.a, b.b) * (kMultipleBondOffset * bond_r / kBondRadius);
      offsets = b.order == 2 ? std::vector<vec3>{x, -x} : std::vector<vec3>{x * 1.6, vec3(0.0), -x * 1.6};
      r = kMultipleBondRadius * bond_r / kBondRadius;
    }
    if (!(glm::distance(p, q) > 0)) continue;  // two atoms at one place: no direction to draw
    const auto [u, v] = across_axis(glm::normalize(q - p));
    const std::vector<vec2> circle = circle_outline(r, std::max(3, o.cylinder_fragments));
    for (const vec3& off : offsets) {
      if (el[b.a]->rgb == el[b.b]->rgb) {
        parts.push_back({stick(p + off, q + off, u, v, circle), el[b.a]->rgb, b.a, true});
      } else {
        const vec3 joint = mid + off;
        parts.push_back({stick(p + off, joint, u, v, circle), el[b.a]->rgb, b.a, true});
        parts.push_back({stick(joint, q + off, u, v, circle), el[b.b]->rgb, b.b, true});
      }
    }
  }
  return parts;
}

}  // namespace r3d
