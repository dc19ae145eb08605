#include "r3d/load/editable_scene.h"

#include "r3d/csg/evaluate.h"
#include "r3d/render/renderer.h"

#include <cmath>

namespace r3d {

EditableScene load_editable_scene(const std::string& text, const std::string& filename, const LoadOptions& options,
                                  Diagnostics& diagnostics) {
  lang::EvalResult eval = lang::evaluate_source(text, filename, options.eval, diagnostics);
  EditableScene r;
  r.echo = std::move(eval.echo);
  r.scene.camera = eval.camera;
  r.scene.lights = std::move(eval.lights);
  for (const auto& top : eval.top_level) {
    EditableStatement st{top.loc, top.name, Bounds{}, top.node};
    bool any = false;
    for (auto& part : csg::evaluate(top.node, diagnostics, options.csg)) {
      if (part.mesh.triangles.empty()) continue;
      Object& obj = r.scene.add(std::move(part.mesh), part.material, part.name);
      obj.loc = part.loc;
      st.bounds.add(obj.mesh->bounds());
      any = true;
      r.statement_of.push_back(r.statements.size());
    }
    if (any) r.statements.push_back(std::move(st));
  }
  return r;
}

namespace {

// The 3D leaves under a node in world space, with where each was made.
void collect_leaves(const csg::Node& n, const mat4& parent, Scene& scene, std::vector<EditablePart>& parts) {
  const mat4 xf = parent * n.transform;
  if (n.op == csg::Op::leaf) {
    if (!n.mesh || n.mesh->triangles.empty()) return;
    Mesh m = *n.mesh;
    m.transform(xf);
    parts.push_back({n.loc, n.name, m.bounds()});
    scene.add(std::move(m));
    return;
  }
  for (const auto& c : n.children)
    if (c) collect_leaves(*c, xf, scene, parts);
}

}  // namespace

std::optional<EditablePart> part_at(const EditableScene& scene, std::size_t statement, const Camera& camera, int width,
                                    int height, int x, int y) {
  if (statement >= scene.statements.size() || !scene.statements[statement].node) return std::nullopt;
  if (x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  Scene leaves;
  std::vector<EditablePart> parts;
  collect_leaves(*scene.statements[statement].node, mat4(1.0), leaves, parts);
  if (parts.empty()) return std::nullopt;
  RenderOptions opt;
  opt.width = width;
  opt.height = height;
  opt.view.camera = camera;
  opt.want_id = true;
  opt.lighting = Lighting::flat;  // only ids are read: no smooth normals, no shadows
  opt.draw = DrawMode::surface;
  opt.shadows = false;
  const RenderResult r = render(leaves, opt);
  const int id = int(std::lround(r.id.at(x, y, 0)));
  if (id < 1 || std::size_t(id) > parts.size()) return std::nullopt;
  return parts[std::size_t(id) - 1];
}

}  // namespace r3d
