// The editor's state behind the HTTP API: the scene file, the last evaluated scene and the last
// render (colour, ids, depth). Requests and answers are JSON; the library does the work.
//
// Every request that computes runs under its own deadline (Limits::max_time, a
// r3d::CancelToken), and one render runs at a time: a newer render cancels the one in progress
// (the page has moved on) and takes its place. The state the answers read (the last picture
// and the scene it shows) is swapped in whole under a short lock, so that picks, images and
// the page's files never wait for a render.
#pragma once

#include "r3d/core/cancel.h"
#include "r3d/load/editable_scene.h"
#include "r3d/render/renderer.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace editor {

struct Limits {
  std::uint64_t max_steps = 50'000'000;  // each evaluation (lang::EvalOptions::max_steps; 0 = none)
  double max_time = 5;                   // seconds of wall clock per request (0 = none)
  std::uint64_t max_samples = 64u << 20; // pixels x aa x aa of one render
};

class EditorSession {
 public:
  // path: the scene file (.scad/.r3d); it need not exist yet (saving creates it).
  // scratch_dir: a private folder for encoding images. The scene reads files only inside its
  // own folder (lang::EvalOptions::confine_to).
  EditorSession(std::string path, std::string scratch_dir, Limits limits);

  // {"file", "source"}: the file as it is on disk now ("" when missing; "exists": false).
  nlohmann::json source() const;
  // Request: {"source", "imgsize": "W,H", "camera": "ex,ey,ez,cx,cy,cz,ux,uy,uz", "view",
  // "projection", "shading", "aa", "highlight": {"line", "column"} of a statement to tint, "axes": true} (all but source
  // optional). Answer: {"ok", "version",
  // "image", "width", "height", "camera", "scene_camera", "statements", "objects", "diagnostics", "echo",
  // "evaluated", "eval_ms", "render_ms"}; a scene error gives ok false and the error first in diagnostics, the last good
  // image staying. Past the deadline: ok false, the error "timed out after S s"; cancelled by a
  // newer render (or cancel()): ok false and "cancelled": true. A bad request (malformed option,
  // too many samples) throws r3d::UsageError.
  nlohmann::json render(const nlohmann::json& request);
  // Cancels the render in progress, if any (the page's newer text is on its way).
  nlohmann::json cancel();
  // Ctrl+C: cancels the render in progress and refuses new ones.
  void shut_down();
  // What is under pixel (x, y) of the last image: {"id" (0 = background), "statement" (-1 =
  // none), "depth" (world units along the view direction; null on background)}.
  // deep: also "part": {"file", "line", "column", "name", "bounds"}, the primitive under the
  // pixel inside that statement (r3d::part_at), or null.
  nlohmann::json pick(int x, int y, bool deep = false) const;
  // {"statements", "objects", "version"} of the last good render, as render() gives them.
  nlohmann::json objects() const;
  // Writes request["source"] to the file atomically. {"ok", "bytes"}; IoError when it fails.
  nlohmann::json save(const nlohmann::json& request);
  // The last render as PNG bytes (colour; ids as a 16-bit data PNG); "" before the first.
  std::string image_png() const;
  std::string ids_png() const;
  const std::string& path() const { return path_; }

 private:
  // One evaluation of a source text: what the picture of it shows and what it warned.
  struct Evaluated {
    std::string source;
    r3d::EditableScene scene;
    std::vector<r3d::Diagnostic> warnings;
  };
  // One render, with the evaluation it shows (ids map to that scene's statements).
  struct Picture {
    std::shared_ptr<const Evaluated> evaluated;
    r3d::RenderResult result;
    std::string png;
    int version = 0;
  };

  std::string encode(const r3d::Image& image, bool data) const;  // encode_mutex_ held
  r3d::Scene highlighted(const r3d::EditableScene& scene, const nlohmann::json& request) const;
  nlohmann::json objects_json(const r3d::EditableScene& scene) const;
  std::shared_ptr<const Picture> picture() const;
  std::shared_ptr<r3d::CancelToken> new_token() const;

  std::string path_, scratch_, folder_;
  Limits limits_;
  mutable std::mutex mutex_;   // guards the members below it; never held while computing
  std::shared_ptr<r3d::CancelToken> running_;  // of the render in progress
  bool shut_down_ = false;
  std::shared_ptr<const Evaluated> evaluated_;  // the last source that evaluated
  std::shared_ptr<const Picture> picture_;      // the last good render
  int version_ = 0;
  std::mutex render_mutex_;             // one render at a time (they share the cores)
  std::mutex save_mutex_;
  mutable std::mutex encode_mutex_;     // the scratch files and the ids cache
  mutable std::string ids_png_;
  mutable int ids_version_ = -1;
};

}  // namespace editor
