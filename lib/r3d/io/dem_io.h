// Elevation grids (DEMs): ESRI ASCII grids (.asc), CSV matrices (.csv) and heightmap images
// (.png, 8 or 16 bit, and other formats OpenImageIO reads), NumPy arrays (.npz, .npy).
#pragma once

#include "r3d/geometry/height_grid.h"

#include <optional>
#include <string>
#include <utility>

namespace r3d {

// .asc: the header (ncols, nrows, cellsize, NODATA_value; xll*/yll* are read and ignored), then
//   nrows x ncols values, north row first; NODATA_value cells are NaN.
// .csv: one grid row per line, values separated by commas (or semicolons, tabs, spaces); an
//   empty cell, NA or nan is no data. Every line must have the same number of values.
// .npz/.npy: NumPy's 2-D array (io/npz_io.h), row 0 first.
// images: the pixel's integer code (0..255, or 0..65535 for 16-bit files) of a grey image, the
//   luminance (Rec. 709 weights) of a colour one; fully transparent pixels are no data. The
//   top row is row 0.
// Throws IoError: the file cannot be opened, or "file:line:col" for the first bad value.
HeightGrid read_height_grid(const std::string& path);

bool is_height_grid_path(const std::string& path);

// Rows and columns of an elevation image read from its header alone (nothing decoded): a
// caller can refuse a grid too large to build before reading it. Nothing for the text formats,
// whose size is bounded by the file's own. Throws IoError.
std::optional<std::pair<int, int>> height_image_size(const std::string& path);

}  // namespace r3d
