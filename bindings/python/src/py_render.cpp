// render3d.render and render3d.render_file: r3d::render with RenderOptions from keywords.
#include "common.h"

#include "r3d/image/image.h"
#include "r3d/render/renderer.h"
#include "r3d/render/stereo.h"
#include "r3d/render/view.h"
#include "r3d/text/text_mesh.h"

#include <cmath>
#include <memory>
#include <optional>
#include <tuple>

namespace r3d::py_bind {
namespace {

// The keyword arguments render() and render_file() share, checked as the CLI checks them.
struct Request {
  RenderOptions options;
  std::optional<StereoOptions> stereo;
  std::vector<std::string> aovs;  // wanted AOV names
  bool aov_single = false;        // aov="depth": return the array alone
};

int to_int(py::handle v, const char* what, int lo, int hi) {
  long long i;
  try {
    if (py::isinstance<py::bool_>(v)) throw py::cast_error();
    i = py::cast<long long>(py::module_::import("operator").attr("index")(v));
  } catch (const std::exception&) {
    throw UsageError(std::string(what) + ": expected an integer, got " + std::string(py::repr(v)));
  }
  if (i < lo || i > hi)
    throw UsageError(std::string(what) + ": expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " +
                     std::to_string(i));
  return int(i);
}

// The keywords as given; make_request checks them.
struct RenderKeywords {
  py::handle imgsize, camera, shading, aa, background, threads, aov, view;
  bool viewall, autocenter;
  py::handle projection, fov;
  bool scanline;
  py::handle shadows, stereo, eye_separation;
  bool axes;
  py::handle renderer, max_depth, ao, ao_distance;
};

// The keywords' names and defaults, in RenderKeywords' order (with_keywords' parameters).
auto render_keywords() {
  const auto n = py::none();
  return std::make_tuple(
      py::arg("imgsize") = py::make_tuple(800, 600), py::arg("camera") = n, py::arg("shading") = n,
      py::arg("aa") = 1, py::arg("background") = n, py::arg("threads") = 0, py::arg("aov") = n, py::kw_only(),
      py::arg("view") = n, py::arg("viewall") = false, py::arg("autocenter") = false, py::arg("projection") = n,
      py::arg("fov") = n, py::arg("scanline") = false, py::arg("shadows") = n, py::arg("stereo") = n,
      py::arg("eye_separation") = n, py::arg("axes") = false, py::arg("renderer") = "raster",
      py::arg("max_depth") = 16, py::arg("ao") = 0, py::arg("ao_distance") = 0.0);
}

// f(first, keywords, rest...) as the function of (first, each keyword..., rest...) that
// m.def() binds with render_keywords().
template <class First, class... Rest, class F>
auto with_keywords(F f) {
  return [f](First first, py::handle imgsize, py::handle camera, py::handle shading, py::handle aa,
             py::handle background, py::handle threads, py::handle aov, py::handle view, bool viewall,
             bool autocenter, py::handle projection, py::handle fov, bool scanline, py::handle shadows,
             py::handle stereo, py::handle eye_separation, bool axes, py::handle renderer, py::handle max_depth,
             py::handle ao, py::handle ao_distance, Rest... rest) {
    return f(first,
             RenderKeywords{imgsize, camera, shading, aa, background, threads, aov, view, viewall, autocenter,
                            projection, fov, scanline, shadows, stereo, eye_separation, axes, renderer, max_depth,
                            ao, ao_distance},
             rest...);
  };
}

Request make_request(const RenderKeywords& k) {
  const auto& [imgsize, camera, shading, aa, background, threads, aov, view, viewall, autocenter, projection, fov,
               scanline, shadows, stereo, eye_separation, axes, renderer, max_depth, ao, ao_distance] = k;
  Request r;
  RenderOptions& o = r.options;
  if (py::isinstance<py::str>(imgsize) || !py::hasattr(imgsize, "__len__") || py::len(imgsize) != 2)
    throw UsageError("imgsize: expected (width, height) in pixels, got " + std::string(py::repr(imgsize)));
  o.width = to_int(imgsize[py::int_(0)], "imgsize width", 1, 65536);
  o.height = to_int(imgsize[py::int_(1)], "imgsize height", 1, 65536);
  o.aa = to_int(aa, "aa", 1, 16);
  o.threads = unsigned(to_int(threads, "threads", 0, 1 << 16));
  o.scanline = scanline;
  o.axes = axes;
  o.renderer = parse_renderer(py::cast<std::string>(renderer), "renderer");
  o.max_depth = to_int(max_depth, "max_depth", 0, 64);
  o.ao_samples = to_int(ao, "ao", 0, 1024);
  o.ao_distance = to_finite(ao_distance, "ao_distance");
  if (!(o.ao_distance >= 0)) throw UsageError("ao_distance: expected a distance >= 0");
  o.axis_label = text::label_mesh;
  if (!camera.is_none()) {
    if (py::isinstance<Camera>(camera)) {
      o.view.camera = py::cast<Camera>(camera);
    } else {
      std::vector<double> values;
      if (!py::isinstance<py::str>(camera) && py::hasattr(camera, "__len__"))
        for (py::handle v : camera) values.push_back(to_finite(v, "camera"));
      o.view.camera = camera_from_values(values);
      if (!o.view.camera)
        throw UsageError("camera: expected a Camera or ex,ey,ez,cx,cy,cz[,ux,uy,uz] or tx,ty,tz,rx,ry,rz,dist, got " +
                         std::string(py::repr(camera)));
    }
  }
  if (!view.is_none()) {
    o.view.named_view = parse_named_view(py::cast<std::string>(view), "view");
  }
  o.view.viewall = viewall;
  o.view.autocenter = autocenter;
  if (!projection.is_none()) {
    o.view.projection = parse_projection(py::cast<std::string>(projection), "projection");
  }
  if (!fov.is_none()) {
    const double f = to_finite(fov, "fov");
    if (!(f > 0 && f < 180)) throw UsageError("fov: expected degrees in (0, 180)");
    o.view.fov = f;
  }
  if (!shading.is_none()) set_shading(o, parse_shading(py::cast<std::string>(shading), "shading"));
  if (!background.is_none()) {
    if (py::isinstance<py::str>(background) && py::cast<std::string>(background) == "transparent") o.transparent = true;
    else o.background = to_color(background, "background");
  }
  // For every light, the default light included (RenderOptions::shadows).
  if (!shadows.is_none()) o.shadows = py::cast<bool>(shadows);
  if (!stereo.is_none()) {
    const std::string mode = py::cast<std::string>(stereo);
    const auto m = parse_stereo_mode(mode);
    if (!m) throw UsageError("stereo: expected 'anaglyph' or 'side-by-side', got '" + mode + "'");
    r.stereo = StereoOptions{};
    r.stereo->mode = *m;
    if (!eye_separation.is_none()) {
      const double e = to_finite(eye_separation, "eye_separation");
      if (!(e > 0)) throw UsageError("eye_separation: expected a positive distance");
      r.stereo->eye_separation = e;
    }
    if (!aov.is_none()) throw UsageError("aov cannot be combined with stereo");
  } else if (!eye_separation.is_none()) {
    throw UsageError("eye_separation needs stereo=");
  }
  if (!aov.is_none()) {
    if (py::isinstance<py::str>(aov)) {
      r.aovs.push_back(py::cast<std::string>(aov));
      r.aov_single = true;
    } else {
      for (py::handle a : aov) r.aovs.push_back(py::cast<std::string>(a));
    }
    for (const auto& a : r.aovs) {
      if (a == "depth") o.want_depth = true;
      else if (a == "id") o.want_id = true;
      else if (a == "normal") o.want_normal = true;
      else throw UsageError("aov: expected 'depth', 'id' or 'normal', got '" + a + "'");
    }
  }
  return r;
}

// A zero-copy numpy array over an AOV image: (H, W) for 1 channel, (H, W, C) otherwise.
py::array aov_array(Image&& image) {
  auto* owned = new Image(std::move(image));
  py::capsule owner(owned, [](void* p) { delete static_cast<Image*>(p); });
  const py::ssize_t h = owned->height(), w = owned->width(), nc = owned->channels(), f = sizeof(float);
  if (nc == 1) return py::array_t<float>({h, w}, {w * f, f}, owned->data(), owner);
  return py::array_t<float>({h, w, nc}, {w * nc * f, nc * f, f}, owned->data(), owner);
}

// Runs the render without the GIL on `scene` (the caller's copy, so no other Python thread
// can change it meanwhile).
py::object run(Scene scene, const Request& r, const std::string& path = {}) {
  RenderResult result = without_gil(path, [&] {
    return r.stereo ? render_stereo(scene, r.options, *r.stereo) : render(scene, r.options);
  });
  py::object color = py::cast(std::make_shared<Image>(std::move(result.color)));
  if (r.aovs.empty()) return color;
  py::dict out;
  out["color"] = color;
  if (r.options.want_depth) out["depth"] = aov_array(std::move(result.depth));
  if (r.options.want_id) out["id"] = aov_array(std::move(result.id));
  if (r.options.want_normal) out["normal"] = aov_array(std::move(result.normal));
  if (r.aov_single) return out[py::str(r.aovs.front())];
  return out;
}

constexpr const char* kOptionsDoc = R"doc(
imgsize: (width, height) in pixels (default 800 x 600).
camera: a Camera, or the CLI's --camera values: 6 (eye, center), 9 (eye, center, up) or
  OpenSCAD's 7 (tx, ty, tz, rx, ry, rz, dist; degrees). None: the scene's camera, else
  OpenSCAD's default view fitted to the scene.
shading: None (each material's) or 'flat' | 'gouraud' | 'phong' | 'wireframe' | 'hidden-line'.
aa: N for N x N supersampling (1..16).
background: None (OpenSCAD's #ffffe5), 'transparent', (r, g, b[, a]) linear 0..1 or a colour string.
threads: worker threads, 0 = all; the pixels never depend on it.
aov: None -> Image; 'depth' -> (H, W) float32 distance along the view direction, world units,
  +inf on the background; 'id' -> (H, W) float32 object index + 1 (0 = background);
  'normal' -> (H, W, 3) float32 world-space unit normals (0 on the background); a list of
  names -> dict with 'color' (the Image) and each array.
view: 'iso' | 'front' | 'back' | 'left' | 'right' | 'top' | 'bottom'; viewall: fit the distance
  to the scene; autocenter: look at the centre of the scene; projection: 'perspective' |
  'parallel'; fov: vertical degrees.
scanline: bounded-memory band rendering (same pixels).
stereo: None, 'anaglyph' (red = left eye, cyan = right) or 'side-by-side' (twice the width,
  left eye on the left); eye_separation: world units (default: the camera's distance / 30).
  Parallel eyes with off-axis frustums converging at the camera's centre (docs/pipeline.md).
axes: draw the coordinate axes (red x, green y, blue z), fitted to the scene, as --axes; a
  scene's axes(length) draws them anyway.
renderer: 'raster' (default) or 'raytrace' (Embree: exact shadows, Material reflect and ior,
  area lights); max_depth: secondary rays per path when ray traced (0..64, default 16);
  ao: ambient occlusion rays per hit (ray traced; 0 = off), ao_distance: their reach in world
  units (0 = a fifth of the scene's radius).
shadows: None (as the lights say: a scene's light() casts shadows unless shadows=false, the
  default light none) or True/False for every light, the default light included.
The colour Image is (H, W, 4) float32 linear RGBA, alpha premultiplied. The GIL is released
while loading and rendering.)doc";

}  // namespace

py::bytes scene_png(const Scene& scene) {
  RenderOptions o;
  o.width = 480;
  o.height = 360;
  o.axis_label = text::label_mesh;  // a scene's axes(length)
  const RenderResult r = without_gil([&] { return render(scene, o); });
  return png_bytes(r.color);
}

void declare_render(py::module_& m) {
  // pybind11 keeps the pointer: the texts live as long as the module.
  static const std::string render_doc = std::string("Renders a Scene (r3d::render).\n") + kOptionsDoc;
  static const std::string render_file_doc =
      std::string("Loads a scene or mesh file (load_scene: defines, library_paths, t, echo, files) and renders it,\n"
                  "as `render3d FILE -o OUT` does.\n") + kOptionsDoc;
  std::apply([&](auto... keywords) {
    m.def("render",
          with_keywords<const Scene&>([](const Scene& scene, const RenderKeywords& k) {
            return run(scene, make_request(k));
          }),
          py::arg("scene"), keywords..., render_doc.c_str());
    m.def("render_file",
          with_keywords<py::handle, py::handle, py::handle, double, py::handle, py::handle>(
              [](py::handle path, const RenderKeywords& k, py::handle defines, py::handle library_paths, double t,
                 py::handle echo, py::handle files) {
                const std::string p = to_path(path);
                const Request r = make_request(k);
                Scene scene = load_scene_checked(p, load_options(defines, library_paths, t), echo, files);
                return run(std::move(scene), r, p);
              }),
          py::arg("path"), keywords..., py::arg("defines") = py::none(), py::arg("library_paths") = py::none(),
          py::arg("t") = 0.0, py::arg("echo") = py::none(), py::arg("files") = py::none(), render_file_doc.c_str());
  }, render_keywords());
}

}  // namespace r3d::py_bind
