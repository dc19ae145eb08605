// render3d.compare: r3d::compare_images, the metrics `render3d diff` prints.
#include "common.h"

#include "r3d/image/compare.h"

#include <memory>
#include <optional>

namespace r3d::py_bind {

void declare_compare(py::module_& m) {
  py::class_<CompareResult, std::shared_ptr<CompareResult>>(m, "CompareResult", R"doc(
The result of compare(): pixel counts, OpenImageIO's error metrics over the compared pixels (in
sRGB units of 0..1, as an 8-bit file holds them) and a difference image. True when it passed.)doc")
      .def_readonly("pixels", &CompareResult::pixels, "width * height")
      .def_readonly("compared", &CompareResult::compared, "pixels covered in both images, outside the edge band")
      .def_readonly("failed", &CompareResult::failed, "compared pixels with a channel over the threshold")
      .def_readonly("coverage_mismatch", &CompareResult::coverage_mismatch,
                    "pixels covered in one image only, outside the edge band")
      .def_readonly("masked", &CompareResult::masked, "pixels in the edge band (not compared)")
      .def_readonly("mean_error", &CompareResult::mean_error, "mean absolute error, sRGB 0..1")
      .def_readonly("rms_error", &CompareResult::rms_error, "root mean square error, sRGB 0..1")
      .def_readonly("max_error", &CompareResult::max_error, "largest channel error, sRGB 0..1")
      .def_readonly("psnr", &CompareResult::psnr, "peak signal-to-noise ratio, dB")
      .def_readonly("max_x", &CompareResult::max_x, "column of the largest error (-1: none)")
      .def_readonly("max_y", &CompareResult::max_y, "row of the largest error (-1: none)")
      .def_readonly("passed", &CompareResult::pass, "within the tolerances")
      .def_property_readonly("diff", [](const CompareResult& r) { return std::make_shared<Image>(r.diff); },
                             "RGB visualisation: error x 10, masked pixels blue, coverage mismatch magenta")
      .def("summary", &CompareResult::summary, "The text `render3d diff` prints.")
      .def("json", &CompareResult::json, "The JSON `render3d diff --json` prints.")
      .def("to_dict", [](const CompareResult& r) {
        py::dict d;
        d["pixels"] = r.pixels;
        d["compared"] = r.compared;
        d["failed"] = r.failed;
        d["coverage_mismatch"] = r.coverage_mismatch;
        d["masked"] = r.masked;
        d["mean_error"] = r.mean_error;
        d["rms_error"] = r.rms_error;
        d["max_error"] = r.max_error;
        d["psnr"] = r.psnr;
        d["max_x"] = r.max_x;
        d["max_y"] = r.max_y;
        d["passed"] = r.pass;
        return d;
      }, "The metrics as a dict (without the diff image).")
      .def("__bool__", [](const CompareResult& r) { return r.pass; })
      .def("__repr__", [](const CompareResult& r) { return "<render3d.CompareResult " + r.summary() + ">"; });

  m.def("compare",
        [](std::shared_ptr<Image> a, std::shared_ptr<Image> b, float threshold, double allowed_fraction,
           double allowed_coverage, std::optional<int> edge_band, py::object ids_arg) {
          if (!a || !b) throw UsageError("compare: expected two images");
          // ids: an Image, or an (H, W) array such as render(..., aov="id") returns.
          std::shared_ptr<Image> ids;
          if (!ids_arg.is_none())
            ids = py::isinstance<Image>(ids_arg) ? py::cast<std::shared_ptr<Image>>(ids_arg)
                                                 : py::cast<std::shared_ptr<Image>>(py::module_::import("render3d._render3d").attr("Image")(ids_arg));
          CompareOptions opt;
          opt.threshold = threshold;
          opt.allowed_fraction = allowed_fraction;
          opt.allowed_coverage = allowed_coverage;
          opt.ids = ids.get();
          // As `render3d diff --mask-edges`: a 2-pixel band around id changes unless told.
          opt.edge_band = edge_band ? *edge_band : (ids ? 2 : 0);
          if (opt.edge_band < 0) throw UsageError("compare: edge_band must not be negative");
          return std::make_shared<CompareResult>(without_gil([&] { return compare_images(*a, *b, opt); }));
        },
        py::arg("a"), py::arg("b"), py::arg("threshold") = 2.0f / 255.0f, py::arg("allowed_fraction") = 0.0,
        py::arg("allowed_coverage") = 0.0, py::arg("edge_band") = py::none(), py::arg("ids") = py::none(), R"doc(
Compares two linear premultiplied images of the same size as `render3d diff` does.

threshold: per-channel tolerance in sRGB units of 0..1 (default 2/255).
allowed_fraction: fraction of compared pixels that may fail; allowed_coverage: fraction of all
pixels whose coverage may differ. ids: an object-id image (an Image or an (H, W) array: render(..., aov="id"),
or read_data_image of an id PNG); pixels within edge_band pixels of an id
change are not compared (edge_band defaults to 2 with ids, else 0). Returns a CompareResult.)doc");
}

}  // namespace r3d::py_bind
