// render3d.Image: linear float RGBA pixels exposed through the buffer protocol (zero-copy),
// and the image file functions.
#include "common.h"

#include "r3d/image/color.h"
#include "r3d/image/image.h"
#include "r3d/io/image_io.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <unistd.h>

namespace r3d::py_bind {

std::string to_path(py::handle value) {
  py::object p;
  try {
    p = py::module_::import("os").attr("fspath")(value);
  } catch (const py::error_already_set&) {
    throw UsageError("expected a path (str or os.PathLike), got " + std::string(py::repr(value)));
  }
  if (!py::isinstance<py::str>(p)) throw UsageError("expected a str path, got " + std::string(py::repr(value)));
  return py::cast<std::string>(p);
}

py::bytes png_bytes(const Image& image) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
      ("render3d-repr-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".png");
  std::string bytes = without_gil([&] {
    write_image(image, path.string());
    std::ifstream in(path, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::error_code ec;
    std::filesystem::remove(path, ec);
    return data;
  });
  return py::bytes(bytes);
}

namespace {

using ImagePtr = std::shared_ptr<Image>;

// The 8-bit sRGB codes a PNG of the image holds: straight alpha, as r3d::write_image writes.
py::array_t<std::uint8_t> to_uint8(const Image& im) {
  const int w = im.width(), h = im.height(), nc = im.channels();
  py::array_t<std::uint8_t> out({h, w, nc});
  std::uint8_t* dst = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0, n = std::size_t(w) * h; i < n; ++i) {
      const float* p = im.data() + i * nc;
      const float a = nc == 4 ? p[3] : 1.0f;
      for (int c = 0; c < std::min(nc, 3); ++c) dst[i * nc + c] = linear_to_srgb8(nc == 4 && a > 0.0f ? p[c] / a : p[c]);
      if (nc == 4) dst[i * nc + 3] = std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f));
    }
  }
  return out;
}

}  // namespace

std::shared_ptr<Image> image_from_array(const py::array& input) {
  const char kind = input.dtype().kind();
  if (kind != 'f')
    throw UsageError("Image(array): expected a float array (linear values, 0..1), got dtype " +
                     std::string(py::str(input.dtype())) + (kind == 'u' || kind == 'i' ? " (divide 8-bit data by 255 and use srgb_to_linear)" : ""));
  if (input.ndim() != 2 && input.ndim() != 3)
    throw UsageError("Image(array): expected shape (H, W) or (H, W, C), got " + std::to_string(input.ndim()) + " dimensions");
  const auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(input);
  const int h = int(a.shape(0)), w = int(a.shape(1)), nc = a.ndim() == 3 ? int(a.shape(2)) : 1;
  if (nc < 1 || nc > 4) throw UsageError("Image(array): expected 1 to 4 channels, got " + std::to_string(nc));
  if (h < 1 || w < 1) throw UsageError("Image(array): the image is empty");
  auto im = std::make_shared<Image>(Image::uninitialized(w, h, nc));
  std::memcpy(im->data(), a.data(), sizeof(float) * std::size_t(w) * h * nc);
  return im;
}


void declare_image(py::module_& m) {
  py::class_<Image, ImagePtr>(m, "Image", py::buffer_protocol(), R"doc(
An image of linear float pixels, row 0 at the top; colour images are RGBA with premultiplied
alpha. ``numpy.asarray(img)`` is a zero-copy (H, W, C) float32 view (C = 4 for renders; depth
and id AOVs have C = 1, normals C = 3). Writes through the view change the image.)doc")
      .def(py::init([](int width, int height, int channels, float fill) {
             if (width < 1 || height < 1) throw UsageError("Image: width and height must be positive");
             if (channels < 1 || channels > 4) throw UsageError("Image: channels must be 1 to 4");
             return std::make_shared<Image>(width, height, channels, fill);
           }),
           py::arg("width"), py::arg("height"), py::arg("channels") = 4, py::arg("fill") = 0.0f,
           "A width x height image (pixels) of `channels` channels, every value `fill`.")
      .def(py::init(&image_from_array), py::arg("array"),
           "A copy of a float array of shape (H, W) or (H, W, C), C = 1..4: linear values, RGBA premultiplied.")
      .def_property_readonly("width", &Image::width, "Width in pixels.")
      .def_property_readonly("height", &Image::height, "Height in pixels.")
      .def_property_readonly("channels", &Image::channels, "Channels per pixel (4 = RGBA).")
      .def_property_readonly("shape", [](const Image& im) { return py::make_tuple(im.height(), im.width(), im.channels()); },
                             "(height, width, channels), the shape of numpy.asarray(img).")
      .def_buffer([](Image& im) -> py::buffer_info {
        const py::ssize_t f = sizeof(float);
        return py::buffer_info(im.data(), f, py::format_descriptor<float>::format(), 3,
                               {py::ssize_t(im.height()), py::ssize_t(im.width()), py::ssize_t(im.channels())},
                               {f * im.width() * im.channels(), f * im.channels(), f});
      })
      .def("to_uint8", &to_uint8,
           "The 8-bit sRGB codes a PNG of this image holds, shape (H, W, C) uint8, straight (unpremultiplied) alpha.")
      .def("copy", [](const Image& im) { return std::make_shared<Image>(im); }, "A deep copy.")
      .def("__eq__", [](const Image& a, const Image& b) { return a == b; }, py::is_operator(),
           "Same size, channels and every value bit for bit.")
      .def("__ne__", [](const Image& a, const Image& b) { return !(a == b); }, py::is_operator())
      .def("__repr__", [](const Image& im) {
        return "<render3d.Image " + std::to_string(im.width()) + "x" + std::to_string(im.height()) + "x" +
               std::to_string(im.channels()) + ">";
      })
      .def("_repr_png_", [](const Image& im) { return png_bytes(im); },
           "PNG bytes of the image (8-bit sRGB), for Jupyter.");

  m.def("write_image", [](const Image& im, py::handle path) {
          const std::string p = to_path(path);
          without_gil(p, [&] { write_image(im, p); });
        },
        py::arg("image"), py::arg("path"), R"doc(
Writes a linear, premultiplied image (1, 3 or 4 channels): .png .jpg .tif are 8-bit sRGB with
straight alpha, .exr stays linear float. The file appears only when complete. Raises IoError.)doc");
  m.def("write_data_image", [](const Image& im, py::handle path) {
          const std::string p = to_path(path);
          without_gil(p, [&] { write_data_image(im, p); });
        },
        py::arg("image"), py::arg("path"),
        "Writes raw values without colour encoding (ids: .png is 16-bit integers, .exr float). Raises IoError.");
  m.def("read_image", [](py::handle path) {
          const std::string p = to_path(path);
          return std::make_shared<Image>(without_gil(p, [&] { return read_image(p); }));
        },
        py::arg("path"),
        "Reads an image as linear float, premultiplied, keeping its channel count (8/16-bit files are "
        "taken as sRGB, float files as linear). Raises IoError.");
  m.def("read_data_image", [](py::handle path) {
          const std::string p = to_path(path);
          return std::make_shared<Image>(without_gil(p, [&] { return read_data_image(p); }));
        },
        py::arg("path"), "Reads raw values: integer formats give their integer codes (ids), float formats as stored.");
  m.def("linear_to_srgb", &linear_to_srgb, py::arg("value"), "Linear 0..1 to sRGB-encoded 0..1.");
  m.def("srgb_to_linear", &srgb_to_linear, py::arg("value"), "sRGB-encoded 0..1 to linear 0..1.");
}

}  // namespace r3d::py_bind
