#include "editor_session.h"

#include "../cli_options.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_io.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

namespace editor {
namespace {

using nlohmann::json;

json vec(const r3d::vec3& v) { return json::array({v.x, v.y, v.z}); }

std::string text_field(const json& request, const char* name) {
  if (!request.contains(name) || request[name].is_null()) return {};
  if (!request[name].is_string()) throw r3d::UsageError(std::string("'") + name + "' must be a string");
  return request[name].get<std::string>();
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

EditorSession::EditorSession(std::string path, std::string scratch_dir, std::uint64_t max_steps)
    : path_(std::move(path)), scratch_(std::move(scratch_dir)), max_steps_(max_steps) {}

json EditorSession::source() const {
  const bool exists = std::filesystem::exists(path_);
  return {{"file", path_}, {"exists", exists}, {"source", exists ? r3d::read_text_file(path_) : std::string()}};
}

json EditorSession::render(const json& request) {
  if (!request.is_object() || !request.contains("source") || !request["source"].is_string())
    throw r3d::UsageError("the request needs \"source\" (a string)");
  const std::string text = request["source"].get<std::string>();
  // The request's fields straight into RenderOptions, each read as its CLI option reads it.
  r3d::RenderOptions opt;
  const std::string imgsize = text_field(request, "imgsize");
  std::tie(opt.width, opt.height) = cli::parse_imgsize(imgsize.empty() ? "800,600" : imgsize, "imgsize");
  if (const std::string camera = text_field(request, "camera"); !camera.empty())
    opt.view.camera = cli::parse_camera(camera, "camera");
  if (const std::string view = text_field(request, "view"); !view.empty())
    opt.view.named_view = r3d::parse_named_view(view, "view");
  if (const std::string projection = text_field(request, "projection"); !projection.empty())
    opt.view.projection = r3d::parse_projection(projection, "projection");
  if (const std::string shading = text_field(request, "shading"); !shading.empty())
    r3d::set_shading(opt, r3d::parse_shading(shading, "shading"));
  if (request.contains("aa") && request["aa"].is_number_integer()) opt.aa = cli::checked_aa(request["aa"].get<int>(), "aa");
  opt.axes = request.value("axes", false) == true;
  if (opt.width * std::int64_t(opt.height) > 4096 * 4096) throw r3d::UsageError("imgsize: at most 4096 x 4096 pixels");
  opt.want_id = opt.want_depth = true;

  std::lock_guard lock(mutex_);
  json answer;
  json diagnostics = json::array();
  auto add = [&](const r3d::Diagnostic& d) {
    json j = json::parse(d.json());
    j["in_main"] = d.loc.file == path_;
    diagnostics.push_back(std::move(j));
  };
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  const bool evaluate = scene_source_ != text;
  answer["evaluated"] = evaluate;
  if (evaluate) {
    r3d::LoadOptions lo;
    // A typing mistake (a huge loop) must not hang the editor: bounded work, as for servers.
    lo.eval.max_steps = max_steps_;
    lo.eval.max_fragments = 100'000;
    r3d::Diagnostics diag;
    try {
      r3d::EditableScene s = r3d::load_editable_scene(text, path_, lo, diag);
      scene_ = std::move(s);
      scene_source_ = text;
      scene_warnings_ = diag.all();
    } catch (const r3d::Error& e) {
      ok = false;
      add(r3d::Diagnostic::from(e));
      for (const auto& d : diag.all()) add(d);
    }
  }
  answer["eval_ms"] = ms_since(t0);
  if (ok) {
    for (const auto& d : scene_warnings_) add(d);
    const auto t1 = std::chrono::steady_clock::now();
    const r3d::Scene shown = highlighted(request);
    last_ = r3d::render(shown, opt);
    if (opt.draw == r3d::DrawMode::wireframe) {
      // Wireframe draws no ids: take them (and depth) from a flat pass with the same camera,
      // so that clicking inside an object's outline still finds it.
      r3d::RenderOptions fill = opt;
      fill.lighting = r3d::Lighting::flat;
      fill.draw = r3d::DrawMode::surface;
      fill.shadows = false;
      fill.view.camera = last_.camera;
      r3d::RenderResult ids = r3d::render(shown, fill);
      last_.id = std::move(ids.id);
      last_.depth = std::move(ids.depth);
    }
    last_png_ = encode(last_.color, false);
    ++version_;
    answer["render_ms"] = ms_since(t1);
  }
  answer["ok"] = ok;
  answer["diagnostics"] = std::move(diagnostics);
  answer["version"] = version_;
  answer["image"] = "/api/image.png?v=" + std::to_string(version_);
  answer["width"] = last_.color.width();
  answer["height"] = last_.color.height();
  auto camera_json = [](const r3d::Camera& c) {
    return json{{"eye", vec(c.eye)},
                {"center", vec(c.center)},
                {"up", vec(c.up)},
                {"fov", c.fov},
                {"projection", r3d::projection_name(c.projection)},
                {"height", c.height_at_center()}};
  };
  answer["camera"] = camera_json(last_.camera);
  // The scene's own camera() (null without one): the page follows it when the text changes it.
  answer["scene_camera"] = scene_.scene.camera ? camera_json(*scene_.scene.camera) : json();
  // Statements and objects describe the image shown (the last good evaluation).
  answer.update(objects_json());
  answer["echo"] = scene_.echo;
  return answer;
}

json EditorSession::objects() const {
  std::lock_guard lock(mutex_);
  json j = objects_json();
  j["version"] = version_;
  return j;
}

json EditorSession::objects_json() const {
  json statements = json::array();
  for (std::size_t i = 0; i < scene_.statements.size(); ++i) {
    const auto& s = scene_.statements[i];
    statements.push_back({{"index", i},
                          {"file", s.loc.file},
                          {"line", s.loc.line},
                          {"column", s.loc.column},
                          {"in_main", s.loc.file == path_},
                          {"name", s.name},
                          {"bounds", {{"min", vec(s.bounds.min)}, {"max", vec(s.bounds.max)}}}});
  }
  json objects = json::array();
  for (std::size_t i = 0; i < scene_.statement_of.size(); ++i)
    objects.push_back({{"id", i + 1}, {"statement", scene_.statement_of[i]}, {"name", scene_.scene.objects[i].name}});
  return {{"statements", std::move(statements)}, {"objects", std::move(objects)}};
}

// The scene with the objects of the statement at request["highlight"] = {"line", "column"}
// (in the scene file) tinted blue, the selection (the default colour is yellow); or as it is.
r3d::Scene EditorSession::highlighted(const json& request) const {
  const json* h = request.contains("highlight") ? &request["highlight"] : nullptr;
  if (!h || !h->is_object() || !h->value("line", json()).is_number_integer() || !h->value("column", json()).is_number_integer())
    return scene_.scene;
  const int line = (*h)["line"].get<int>(), column = (*h)["column"].get<int>();
  r3d::Scene s = scene_.scene;  // meshes are shared; only materials change
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const r3d::SourceLoc& loc = scene_.statements[scene_.statement_of[i]].loc;
    if (loc.file != path_ || loc.line != line || loc.column != column) continue;
    glm::vec4& c = s.objects[i].material.color;
    c = glm::vec4(glm::mix(glm::vec3(c), glm::vec3(0.1f, 0.4f, 1.0f), 0.85f), c.a);
  }
  return s;
}

json EditorSession::pick(int x, int y, bool deep) const {
  std::lock_guard lock(mutex_);
  const r3d::Image& ids = last_.id;
  json answer = {{"id", 0}, {"statement", -1}, {"depth", nullptr}, {"version", version_}};
  if (x < 0 || y < 0 || x >= ids.width() || y >= ids.height()) return answer;
  const int id = int(std::lround(ids.at(x, y, 0)));
  answer["id"] = id;
  if (id > 0 && std::size_t(id) <= scene_.statement_of.size()) {
    answer["statement"] = scene_.statement_of[std::size_t(id) - 1];
    answer["depth"] = last_.depth.at(x, y, 0);
    if (deep) {
      answer["part"] = nullptr;
      const auto part = r3d::part_at(scene_, scene_.statement_of[std::size_t(id) - 1], last_.camera, ids.width(),
                                     ids.height(), x, y);
      if (part)
        answer["part"] = {{"file", part->loc.file},
                          {"line", part->loc.line},
                          {"column", part->loc.column},
                          {"in_main", part->loc.file == path_},
                          {"name", part->name},
                          {"bounds", {{"min", vec(part->bounds.min)}, {"max", vec(part->bounds.max)}}}};
    }
  }
  return answer;
}

json EditorSession::save(const json& request) {
  if (!request.is_object() || !request.contains("source") || !request["source"].is_string())
    throw r3d::UsageError("the request needs \"source\" (a string)");
  const std::string text = request["source"].get<std::string>();
  std::lock_guard lock(mutex_);
  // A scene reached through a symbolic link is saved where the link points; the link stays.
  r3d::write_atomically(
      path_,
      [&](const std::string& temp) {
        std::ofstream out(temp, std::ios::binary);
        out << text;
        out.close();
        if (!out) throw r3d::IoError("cannot write '" + path_ + "'", r3d::SourceLoc{path_});
      },
      r3d::SymlinkAtPath::follow);
  return {{"ok", true}, {"file", path_}, {"bytes", text.size()}};
}

std::string EditorSession::image_png() const {
  std::lock_guard lock(mutex_);
  return last_png_;
}

std::string EditorSession::ids_png() const {
  std::lock_guard lock(mutex_);
  return last_.id.width() ? encode(last_.id, true) : std::string();
}

std::string EditorSession::encode(const r3d::Image& image, bool data) const {
  const std::string file = scratch_ + (data ? "/ids.png" : "/render.png");
  data ? r3d::write_data_image(image, file) : r3d::write_image(image, file);
  return r3d::read_text_file(file);
}

}  // namespace editor
