// Image files through OpenImageIO. 8-bit and 16-bit formats are sRGB encoded with straight
// alpha; EXR (and other float formats) stay linear with premultiplied alpha.
#pragma once

#include "r3d/image/image.h"

#include <cstdint>
#include <memory>
#include <string>

namespace r3d {

// Writes a linear, premultiplied image (1, 3 or 4 channels). A 1-channel image is written as
// is (linear) when the format is float, else sRGB. The file appears only when complete.
// threads (0 = all) share the colour encoding; the bytes are the same for any number.
// Throws IoError.
void write_image(const Image& image, const std::string& path, unsigned threads = 0);

// Whether write_image stores a 4-channel image in this format as 8-bit sRGB with straight
// alpha (PNG, TIFF): the bytes RenderOptions::srgb8 renders, which write_srgb8_image writes.
bool stores_srgb8_rgba(const std::string& path);

// Writes width x height RGBA bytes (sRGB, straight alpha: premultiplied_to_srgb8's) to a
// format for which stores_srgb8_rgba holds: the file write_image would write for the float
// image they encode (a PNG deflated on `threads` threads, 0 = all). Throws IoError.
void write_srgb8_image(const std::uint8_t* rgba, int width, int height, const std::string& path,
                       unsigned threads = 1);

// Writes raw values without colour encoding: ids and other data images (PNG: 16-bit).
void write_data_image(const Image& image, const std::string& path);

// Reads an image as linear float, premultiplied, keeping its channel count.
// 8/16-bit files are taken as sRGB, float files as linear. Throws IoError.
Image read_image(const std::string& path);

// Reads raw values: integer formats give their integer codes (ids), float formats as stored.
Image read_data_image(const std::string& path);

// An image file's width and height from its header, without decoding it (so that a small
// file announcing a huge image can be refused before the allocation). Throws IoError.
struct ImageSize { int width = 0, height = 0; };
ImageSize read_image_size(const std::string& path);

// Writes an image a block of rows at a time, top to bottom (scan-line rendering: the whole
// image is never in memory). The file appears only after finish(); destroying the writer
// before that removes what was written. Throws IoError.
class ImageRowWriter {
 public:
  // data: raw values as write_data_image, else colour as write_image. A PNG's rows are
  // encoded on `threads` threads (0 = all), the same bytes for any count.
  ImageRowWriter(const std::string& path, int width, int height, int channels, bool data = false,
                 unsigned threads = 1);
  ~ImageRowWriter();
  ImageRowWriter(const ImageRowWriter&) = delete;
  ImageRowWriter& operator=(const ImageRowWriter&) = delete;
  // The first `rows` rows of block (block.width() == width, same channels).
  void write_rows(const Image& block, int rows);
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Whether OpenImageIO can write this file name's format.
bool is_writable_image_path(const std::string& path);

}  // namespace r3d
