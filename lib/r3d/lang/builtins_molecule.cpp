// molecule(file, style, bond_tolerance, hydrogens, center, atom_scale, bond_radius): a molecule
// file as coloured atoms and bonds. Each atom sphere and each half bond is its own leaf with
// its element's colour, so colours survive into the scene (and through booleans) as color()
// children do.
#include "r3d/core/cancel.h"
#include "r3d/image/color.h"
#include "r3d/io/molecule_io.h"
#include "r3d/lang/solid_modules.h"
#include "r3d/modeling/molecule_model.h"

#include <glm/gtc/matrix_transform.hpp>

namespace r3d::lang {
namespace {

// An error in a data file: reported at its place there, with a note for the call.
[[noreturn]] void fail_in_file(ModuleCall& c, const Error& e) {
  if (e.loc().line == 0) c.fail(e.message());  // no place in the file (it cannot be opened)
  c.ev.fail(e.message(), e.loc(), {Note("read by " + c.name() + "()", c.loc())});
}

csg::NodePtr m_molecule(ModuleCall& c) {
  auto a = c.bind({"file", "style", "bond_tolerance", "hydrogens"}, {"center", "atom_scale", "bond_radius"});
  c.warn_if_children();
  if (!a[0].is_string()) c.fail("molecule() needs file = \"name.sdf\" (or .mol, .xyz, .pdb)");
  MoleculeOptions o;
  if (!a[1].is_undef()) {
    const std::string s = a[1].is_string() ? a[1].as_string() : std::string();
    if (s == "ball_and_stick") o.style = MoleculeStyle::ball_and_stick;
    else if (s == "space_filling") o.style = MoleculeStyle::space_filling;
    else if (s == "sticks") o.style = MoleculeStyle::sticks;
    else c.fail("molecule(): style must be \"ball_and_stick\", \"space_filling\" or \"sticks\", not " + a[1].to_echo());
  }
  if (!a[2].is_undef()) {
    if (!a[2].is_number() || !(a[2].as_number() > 0) || a[2].as_number() > 10)
      c.fail("molecule(): bond_tolerance must be a number between 0 and 10, not " + a[2].to_echo());
    o.bond_tolerance = a[2].as_number();
  }
  if (!a[3].is_undef()) {
    if (!a[3].is_bool()) c.fail("molecule(): hydrogens must be true or false, not " + a[3].to_echo());
    o.hydrogens = a[3].as_bool();
  }
  const bool center = a[4].is_bool() && a[4].as_bool();
  if (!a[5].is_undef()) {
    if (!a[5].is_number() || !(a[5].as_number() > 0) || a[5].as_number() > 100)
      c.fail("molecule(): atom_scale must be a number above 0 (at most 100), not " + a[5].to_echo());
    o.atom_scale = a[5].as_number();
  }
  if (!a[6].is_undef()) {
    if (!a[6].is_number() || !(a[6].as_number() > 0) || a[6].as_number() > 10)
      c.fail("molecule(): bond_radius must be a number of angstroms above 0 (at most 10), not " + a[6].to_echo());
    o.bond_radius = a[6].as_number();
  }
  // $fn, when set, is the number of fragments of spheres and cylinders (at least 6).
  const Resolution res = c.resolution();
  if (res.fn > 0) o.sphere_fragments = o.cylinder_fragments = std::max(6, int(std::min(res.fn, 200.0)));

  const std::string path = c.ev.data_file(a[0].as_string(), c.loc());
  Molecule mol;
  std::vector<MoleculePart> parts;
  try {
    mol = read_molecule(path);
    c.ev.step(c.loc(), mol.atoms.size());
    parts = molecule_parts(mol, o);
  } catch (const EvalError&) {
    throw;
  } catch (const CancelledError&) {
    throw;
  } catch (const Error& e) {
    fail_in_file(c, e);
  }
  c.ev.step(c.loc(), parts.size());
  mat4 shift(1.0);
  if (center) {
    Bounds b;
    for (const auto& p : parts) b.add(p.mesh.bounds().min), b.add(p.mesh.bounds().max);
    if (!b.empty()) shift = glm::translate(mat4(1.0), -(b.min + b.max) * 0.5);
  }
  std::vector<csg::NodePtr> nodes;
  nodes.reserve(parts.size());
  for (auto& p : parts) {
    Material m = c.ev.material();
    const float alpha = m.color.a;
    m.color = glm::vec4(srgb_to_linear(((p.rgb >> 16) & 255) / 255.0f), srgb_to_linear(((p.rgb >> 8) & 255) / 255.0f),
                        srgb_to_linear((p.rgb & 255) / 255.0f), alpha);
    if (center) p.mesh.transform(shift);
    nodes.push_back(csg::with_material(csg::leaf(std::move(p.mesh), c.loc(), "molecule"), m));
  }
  if (nodes.empty()) return nullptr;
  // Drawn as the overlapping spheres and cylinders they are; union() { molecule(...); }
  // merges them into one solid (exact: caffeine in about 8 s).
  auto g = std::make_shared<csg::Node>(*csg::make(csg::Op::group, std::move(nodes), c.loc(), "molecule"));
  g->assembly = true;
  return g;
}

}  // namespace

void add_molecule_modules(Builtins& b) { b.modules["molecule"] = m_molecule; }

}  // namespace r3d::lang
