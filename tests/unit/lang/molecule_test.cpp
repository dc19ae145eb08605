// molecule() from scene text: the coloured parts it makes, how it meets booleans, its errors.
#include "lang_test_util.h"
#include "test_meshes.h"
#include "test_util.h"

#include "r3d/csg/evaluate.h"
#include "r3d/image/color.h"

#include <catch2/catch.hpp>

#include <fstream>
#include <set>

using namespace r3d;
using r3d::test::error_of;
using r3d::test::eval_scad;
using r3d::test::parts_of;
using r3d::test::signed_volume;
using r3d::test::TempDir;

namespace {

const std::string kMol = std::string(R3D_TEST_DATA_DIR) + "/molecules/";

glm::vec4 linear(std::uint32_t rgb) {
  return {srgb_to_linear(((rgb >> 16) & 255) / 255.0f), srgb_to_linear(((rgb >> 8) & 255) / 255.0f),
          srgb_to_linear((rgb & 255) / 255.0f), 1.0f};
}

}  // namespace

TEST_CASE("molecule(): one scene object per element colour", "[lang][molecule]") {
  const auto parts = parts_of("molecule(file=\"" + kMol + "sdf/caffeine.sdf\");");
  REQUIRE(parts.size() == 4);  // C, N, O, H
  std::set<std::array<float, 3>> colours;
  for (const auto& p : parts) colours.insert({p.material.color.r, p.material.color.g, p.material.color.b});
  for (std::uint32_t rgb : {0x909090u, 0x3050f8u, 0xff0d0du, 0xe8e8e8u}) {
    const glm::vec4 c = linear(rgb);
    CHECK(colours.count({c.r, c.g, c.b}) == 1);
  }
}

TEST_CASE("molecule(): every file format gives the same caffeine", "[lang][molecule]") {
  auto bounds_of = [](const std::string& file, const std::string& style) {
    Bounds b;
    std::size_t triangles = 0;
    for (const auto& p : parts_of("molecule(file=\"" + file + "\", style=\"" + style + "\");")) {
      b.add(p.mesh.bounds().min);
      b.add(p.mesh.bounds().max);
      triangles += p.mesh.triangle_count();
    }
    return std::pair{b, triangles};
  };
  for (const char* style : {"ball_and_stick", "space_filling", "sticks"}) {
    INFO(style);
    const auto [sb, st] = bounds_of(kMol + "sdf/caffeine.sdf", style);
    const auto [xb, xt] = bounds_of(kMol + "xyz/caffeine.xyz", style);
    const auto [pb, pt] = bounds_of(kMol + "pdb/caffeine.pdb", style);
    CHECK(glm::distance(sb.min, xb.min) < 1e-3);
    CHECK(glm::distance(sb.max, pb.max) < 2e-3);
    // XYZ has no bond orders (every bond single): fewer sticks than the SDF in ball and stick.
    if (std::string(style) == "ball_and_stick") CHECK(xt < st);
    else CHECK(xt == st);
    CHECK(pt == st);  // PDB CONECT keeps the SDF's bond orders
  }
  // Space filling: the extent is the atoms' plus their van der Waals radii (H 1.2 at the ends
  // here; OpenSCAD-style spheres stay inside the true sphere).
  const auto [b, t] = bounds_of(kMol + "sdf/caffeine.sdf", "space_filling");
  CHECK(b.max.x <= 3.6747 + 1.2 + 1e-9);
  CHECK(b.max.x > 3.6747 + 1.2 * 0.97);
  CHECK(t > 0);
}

TEST_CASE("molecule(): hydrogens=false, $fn, center", "[lang][molecule]") {
  auto triangles = [](const std::string& src) {
    std::size_t n = 0;
    for (const auto& p : parts_of(src)) n += p.mesh.triangle_count();
    return n;
  };
  const std::string f = kMol + "sdf/methane.sdf";
  // Methane space filling: 5 spheres; without hydrogens 1. $fn = 12 halves the fragments.
  const std::size_t all = triangles("molecule(file=\"" + f + "\", style=\"space_filling\");");
  CHECK(triangles("molecule(file=\"" + f + "\", style=\"space_filling\", hydrogens=false);") * 5 == all);
  CHECK(triangles("molecule(file=\"" + f + "\", style=\"space_filling\", $fn=12);") < all / 3);
  Bounds b;
  for (const auto& p : parts_of("molecule(file=\"" + kMol + "sdf/caffeine.sdf\", center=true);")) {
    b.add(p.mesh.bounds().min);
    b.add(p.mesh.bounds().max);
  }
  CHECK(glm::length(b.min + b.max) < 1e-9);
}

TEST_CASE("molecule(): overlapping parts are drawn as they are, union() merges them", "[lang][molecule]") {
  const std::string w = "molecule(file=\"" + kMol + "sdf/water.sdf\");";
  double loose = 0, merged = 0;
  std::size_t loose_parts = 0;
  for (const auto& p : parts_of(w + " translate([0.2, 0, 0]) cube(0.5);")) {
    loose += signed_volume(p.mesh);
    ++loose_parts;
  }
  // The cube overlaps the oxygen ball: neither is merged (no boolean ran); H and O colours
  // and the cube's default colour make 3 objects.
  CHECK(loose_parts == 3);
  Diagnostics d;
  for (const auto& p : parts_of("union() { " + w + " }", &d)) merged += signed_volume(p.mesh);
  // The halves of a bond share their middle ring bit for bit, so the union is exact there;
  // nearly coincident discs left 799 intersecting triangles after rounding.
  CHECK(d.all().empty());
  double sum = 0;
  for (const auto& p : parts_of(w)) sum += signed_volume(p.mesh);
  CHECK(loose == Approx(sum + 0.125));
  CHECK(merged > 0);
  CHECK(merged < sum * 0.95);  // the halves of the bonds are inside the balls in part
}

TEST_CASE("molecule(): errors at file:line:col, in the data file or the scene", "[lang][molecule]") {
  TempDir dir;
  std::ofstream(dir.file("bad.xyz")) << "2\nwater?\nO 0 0 0\nH  0.0  y  0.0\n";
  std::ofstream(dir.file("alien.xyz")) << "1\n\n  Qq 0 0 0\n";
  const std::string scene = dir.file("scene.scad");
  auto error_in = [&](const std::string& src) {
    std::ofstream(scene) << src;
    Diagnostics d;
    try {
      lang::evaluate_file(scene, {}, d);
    } catch (const Error& e) {
      return e.formatted();
    }
    return std::string();
  };
  const std::string bad = error_in("molecule(file=\"bad.xyz\");\n");
  CHECK(bad.find(dir.file("bad.xyz") + ":4:9: error: 'y' is not a number") == 0);
  CHECK(bad.find("note: read by molecule() at " + scene + ":1:1") != std::string::npos);
  CHECK(error_in("\n  molecule(file=\"alien.xyz\");").find(dir.file("alien.xyz") + ":3:3: error: unknown element 'Qq'") == 0);
  CHECK(error_in("molecule(file=\"none.sdf\");").find(scene + ":1:1: error:") == 0);
  CHECK(error_of("molecule();").find("test.scad:1:1: error: molecule() needs file") == 0);
  CHECK(error_of("molecule(file=\"" + kMol + "sdf/water.sdf\", style=\"cartoon\");")
            .find("error: molecule(): style must be \"ball_and_stick\", \"space_filling\" or \"sticks\", not \"cartoon\"") !=
        std::string::npos);
  CHECK(error_of("molecule(file=\"" + kMol + "sdf/water.sdf\", bond_tolerance=-1);").find("bond_tolerance must be") !=
        std::string::npos);
  CHECK(error_of("molecule(file=\"" + kMol + "sdf/water.sdf\", hydrogens=1);").find("hydrogens must be true or false") !=
        std::string::npos);
}

TEST_CASE("molecule(): atom_scale and bond_radius", "[lang][molecule]") {
  const std::string f = "molecule(file=\"" + kMol + "sdf/water.sdf\"";
  auto box = [](const std::string& src) {
    Bounds b;
    for (const auto& p : parts_of(src)) b.add(p.mesh.bounds().min), b.add(p.mesh.bounds().max);
    return b;
  };
  // Space filling, atoms scaled by 0.5: the box shrinks around the same centres.
  const Bounds whole = box(f + ", style=\"space_filling\");"), half = box(f + ", style=\"space_filling\", atom_scale=0.5);");
  CHECK(whole.size().x > half.size().x);
  CHECK(glm::distance(whole.min + whole.max, half.min + half.max) < 0.2);
  // Thicker bonds, more volume; 0.12 A is the default.
  auto sizes = [&](const std::string& src) {
    std::vector<double> out;
    for (const auto& p : parts_of(src)) out.push_back(signed_volume(p.mesh));
    return out;
  };
  const auto v1 = sizes(f + ", bond_radius=0.12);"), v2 = sizes(f + ", bond_radius=0.24);");
  REQUIRE(v1.size() == v2.size());
  double t1 = 0, t2 = 0;
  for (double v : v1) t1 += v;
  for (double v : v2) t2 += v;
  CHECK(t2 > t1);
  CHECK(sizes(f + ");") == v1);
  CHECK(error_of(f + ", atom_scale=0);").find("atom_scale must be a number above 0") != std::string::npos);
  CHECK(error_of(f + ", bond_radius=\"thick\");").find("bond_radius must be a number") != std::string::npos);
}

TEST_CASE("union() of sticks: corefinement's invalid result goes to the Nef path, no crash", "[lang][molecule][csg]") {
  // Spheres as wide as the sticks meeting in them: CGAL 5.5's corefinement returned a mesh that
  // was not a valid polygon mesh, and collect_garbage() or the coplanar merge then crashed.
  const std::string sticks = "molecule(file=\"" + kMol + "pdb/water.pdb\", style=\"sticks\");";
  double sum = 0;
  for (const auto& p : parts_of(sticks)) sum += signed_volume(p.mesh);
  Diagnostics d;
  double merged = 0;
  for (const auto& p : parts_of("union() " + sticks, &d)) merged += signed_volume(p.mesh);
  CHECK(merged > 0);
  CHECK(merged < sum);
}
