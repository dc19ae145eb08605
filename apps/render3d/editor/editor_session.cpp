#include "editor_session.h"

#include "../cli_options.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_io.h"

#include <fmt/format.h>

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

EditorSession::EditorSession(std::string path, std::string scratch_dir, Limits limits)
    : path_(std::move(path)), scratch_(std::move(scratch_dir)), limits_(limits) {
  folder_ = std::filesystem::absolute(path_).parent_path().string();
}

json EditorSession::source() const {
  const bool exists = std::filesystem::exists(path_);
  return {{"file", path_}, {"exists", exists}, {"source", exists ? r3d::read_text_file(path_) : std::string()}};
}

std::shared_ptr<r3d::CancelToken> EditorSession::new_token() const {
  return std::make_shared<r3d::CancelToken>(
      limits_.max_time, fmt::format("timed out after {} s (render3d edit --max-time)", limits_.max_time));
}

std::shared_ptr<const EditorSession::Picture> EditorSession::picture() const {
  std::lock_guard lock(mutex_);
  return picture_;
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
  // The render's cost, before any of it is spent: every sample is drawn and shaded.
  const std::uint64_t samples = std::uint64_t(opt.width) * std::uint64_t(opt.height) * std::uint64_t(opt.aa * opt.aa);
  if (limits_.max_samples && samples > limits_.max_samples)
    throw r3d::UsageError(fmt::format("imgsize {} x {} with aa {} is {} samples, over the {} the editor renders "
                                      "(a smaller imgsize or aa)",
                                      opt.width, opt.height, opt.aa, samples, limits_.max_samples));
  opt.want_id = opt.want_depth = true;

  // This render supersedes the one in progress, which stops at its next cancellation point.
  const std::shared_ptr<r3d::CancelToken> token = new_token();
  {
    std::lock_guard lock(mutex_);
    if (shut_down_) throw r3d::Error("the editor is stopping");
    if (running_) running_->cancel("cancelled: a newer render replaced this one");
    running_ = token;
  }
  std::unique_lock computing(render_mutex_);
  const r3d::CancelScope scope(token.get());

  json answer;
  json diagnostics = json::array();
  auto add = [&](const r3d::Diagnostic& d) {
    json j = json::parse(d.json());
    j["in_main"] = d.loc.file == path_;
    diagnostics.push_back(std::move(j));
  };
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  std::shared_ptr<const Evaluated> shown;
  {
    std::lock_guard lock(mutex_);
    shown = evaluated_;
  }
  const bool evaluate = !shown || shown->source != text;
  answer["evaluated"] = evaluate;
  answer["render_ms"] = 0;
  try {
    token->check();  // replaced while it waited for the one before
    if (evaluate) {
      r3d::LoadOptions lo;
      // A typing mistake (a huge loop) must not hang the editor: bounded work, as for servers.
      lo.eval.max_steps = limits_.max_steps;
      lo.eval.max_fragments = 100'000;
      lo.eval.confine_to = folder_;  // a stranger's scene reads none of the user's other files
      r3d::Diagnostics diag;
      try {
        auto e = std::make_shared<Evaluated>();
        e->source = text;
        e->scene = r3d::load_editable_scene(text, path_, lo, diag);
        e->warnings = diag.all();
        shown = e;
        std::lock_guard lock(mutex_);
        evaluated_ = e;
      } catch (const r3d::CancelledError&) {
        for (const auto& d : diag.all()) add(d);
        throw;
      } catch (const r3d::Error& e) {
        ok = false;
        add(r3d::Diagnostic::from(e));
        for (const auto& d : diag.all()) add(d);
      }
    }
    answer["eval_ms"] = ms_since(t0);
    if (ok) {
      for (const auto& d : shown->warnings) add(d);
      const auto t1 = std::chrono::steady_clock::now();
      auto p = std::make_shared<Picture>();
      p->evaluated = shown;
      const r3d::Scene scene = highlighted(shown->scene, request);
      p->result = r3d::render(scene, opt);
      if (opt.draw == r3d::DrawMode::wireframe) {
        // Wireframe draws no ids: take them (and depth) from a flat pass with the same camera,
        // so that clicking inside an object's outline still finds it.
        r3d::RenderOptions fill = opt;
        fill.lighting = r3d::Lighting::flat;
        fill.draw = r3d::DrawMode::surface;
        fill.shadows = false;
        fill.view.camera = p->result.camera;
        r3d::RenderResult ids = r3d::render(scene, fill);
        p->result.id = std::move(ids.id);
        p->result.depth = std::move(ids.depth);
      }
      token->check();  // a picture nobody waits for any more is not shown
      {
        std::lock_guard encoding(encode_mutex_);
        p->png = encode(p->result.color, false);
      }
      std::lock_guard lock(mutex_);
      p->version = ++version_;
      picture_ = p;
      answer["render_ms"] = ms_since(t1);
    }
  } catch (const r3d::CancelledError& e) {
    ok = false;
    if (token->cancelled()) answer["cancelled"] = true;
    add(r3d::Diagnostic::from(e));
  }
  if (!answer.contains("eval_ms")) answer["eval_ms"] = ms_since(t0);
  {
    std::lock_guard lock(mutex_);
    if (running_ == token) running_.reset();
  }
  const std::shared_ptr<const Picture> p = picture();
  static const r3d::EditableScene nothing;
  const r3d::EditableScene& on_screen = p ? p->evaluated->scene : nothing;
  answer["ok"] = ok;
  answer["diagnostics"] = std::move(diagnostics);
  answer["version"] = p ? p->version : 0;
  answer["image"] = "/api/image.png?v=" + std::to_string(p ? p->version : 0);
  answer["width"] = p ? p->result.color.width() : 0;
  answer["height"] = p ? p->result.color.height() : 0;
  auto camera_json = [](const r3d::Camera& c) {
    return json{{"eye", vec(c.eye)},
                {"center", vec(c.center)},
                {"up", vec(c.up)},
                {"fov", c.fov},
                {"projection", r3d::projection_name(c.projection)},
                {"height", c.height_at_center()}};
  };
  answer["camera"] = camera_json(p ? p->result.camera : r3d::Camera{});
  // The scene's own camera() (null without one): the page follows it when the text changes it.
  answer["scene_camera"] = on_screen.scene.camera ? camera_json(*on_screen.scene.camera) : json();
  // Statements and objects describe the image shown (the last good evaluation).
  answer.update(objects_json(on_screen));
  answer["echo"] = (shown ? shown->scene : on_screen).echo;
  return answer;
}

json EditorSession::cancel() {
  std::lock_guard lock(mutex_);
  const bool any = running_ != nullptr;
  if (running_) running_->cancel("cancelled: a newer render replaced this one");
  return {{"ok", true}, {"cancelled", any}};
}

void EditorSession::shut_down() {
  std::lock_guard lock(mutex_);
  shut_down_ = true;
  if (running_) running_->cancel("cancelled: the editor is stopping");
}

json EditorSession::objects() const {
  const std::shared_ptr<const Picture> p = picture();
  static const r3d::EditableScene nothing;
  json j = objects_json(p ? p->evaluated->scene : nothing);
  j["version"] = p ? p->version : 0;
  return j;
}

json EditorSession::objects_json(const r3d::EditableScene& scene) const {
  json statements = json::array();
  for (std::size_t i = 0; i < scene.statements.size(); ++i) {
    const auto& s = scene.statements[i];
    statements.push_back({{"index", i},
                          {"file", s.loc.file},
                          {"line", s.loc.line},
                          {"column", s.loc.column},
                          {"in_main", s.loc.file == path_},
                          {"name", s.name},
                          {"bounds", {{"min", vec(s.bounds.min)}, {"max", vec(s.bounds.max)}}}});
  }
  json objects = json::array();
  for (std::size_t i = 0; i < scene.statement_of.size(); ++i)
    objects.push_back({{"id", i + 1}, {"statement", scene.statement_of[i]}, {"name", scene.scene.objects[i].name}});
  return {{"statements", std::move(statements)}, {"objects", std::move(objects)}};
}

// The scene with the objects of the statement at request["highlight"] = {"line", "column"}
// (in the scene file) tinted blue, the selection (the default colour is yellow); or as it is.
r3d::Scene EditorSession::highlighted(const r3d::EditableScene& scene, const json& request) const {
  const json* h = request.contains("highlight") ? &request["highlight"] : nullptr;
  if (!h || !h->is_object() || !h->value("line", json()).is_number_integer() || !h->value("column", json()).is_number_integer())
    return scene.scene;
  const int line = (*h)["line"].get<int>(), column = (*h)["column"].get<int>();
  r3d::Scene s = scene.scene;  // meshes are shared; only materials change
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const r3d::SourceLoc& loc = scene.statements[scene.statement_of[i]].loc;
    if (loc.file != path_ || loc.line != line || loc.column != column) continue;
    glm::vec4& c = s.objects[i].material.color;
    c = glm::vec4(glm::mix(glm::vec3(c), glm::vec3(0.1f, 0.4f, 1.0f), 0.85f), c.a);
  }
  return s;
}

json EditorSession::pick(int x, int y, bool deep) const {
  const std::shared_ptr<const Picture> p = picture();
  json answer = {{"id", 0}, {"statement", -1}, {"depth", nullptr}, {"version", p ? p->version : 0}};
  if (!p) return answer;
  const r3d::Image& ids = p->result.id;
  const r3d::EditableScene& scene = p->evaluated->scene;
  if (x < 0 || y < 0 || x >= ids.width() || y >= ids.height()) return answer;
  const int id = int(std::lround(ids.at(x, y, 0)));
  answer["id"] = id;
  if (id > 0 && std::size_t(id) <= scene.statement_of.size()) {
    answer["statement"] = scene.statement_of[std::size_t(id) - 1];
    answer["depth"] = p->result.depth.at(x, y, 0);
    if (deep) {
      answer["part"] = nullptr;
      // A render of the statement's leaves: under its own deadline, beside any render.
      const std::shared_ptr<r3d::CancelToken> token = new_token();
      const r3d::CancelScope scope(token.get());
      const auto part = r3d::part_at(scene, scene.statement_of[std::size_t(id) - 1], p->result.camera, ids.width(),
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
  std::lock_guard lock(save_mutex_);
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
  const std::shared_ptr<const Picture> p = picture();
  return p ? p->png : std::string();
}

std::string EditorSession::ids_png() const {
  const std::shared_ptr<const Picture> p = picture();
  if (!p || !p->result.id.width()) return {};
  std::lock_guard lock(encode_mutex_);
  if (ids_version_ != p->version) {
    ids_png_ = encode(p->result.id, true);
    ids_version_ = p->version;
  }
  return ids_png_;
}

std::string EditorSession::encode(const r3d::Image& image, bool data) const {
  const std::string file = scratch_ + (data ? "/ids.png" : "/render.png");
  data ? r3d::write_data_image(image, file) : r3d::write_image(image, file);
  return r3d::read_text_file(file);
}

}  // namespace editor
