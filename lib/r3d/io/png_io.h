// PNG files through libpng, in the library itself: the common format needs no plugin. The
// same entry points as the image plugin (image_plugin.h), so image_io.cpp treats both alike.
#pragma once

#include "r3d/io/image_plugin.h"

namespace r3d {

// Writes 8- or 16-bit PNGs of 1 to 4 channels; reads any PNG, expanding palettes and grey of
// under 8 bits to 8 bits and transparency to alpha. libpng's own messages become the error
// text (never printed).
const image_plugin::Api& png_api();

// The Api's writer, with the image data filtered and deflated on up to `threads` threads (0 =
// all); the bytes are the same for any count. Null with the reason in `error` on failure.
std::unique_ptr<image_plugin::Writer> open_png_file(const std::string& file, const image_plugin::Layout& layout,
                                                    unsigned threads, std::string& error);

}  // namespace r3d
