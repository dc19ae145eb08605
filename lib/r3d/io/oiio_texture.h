// Inside the OpenImageIO plugin: its texture functions (image_plugin.h's Api says what they do).
#pragma once

#include "r3d/io/image_plugin.h"

namespace r3d::image_plugin {

void* open_texture(const std::string& path, TextureInfo& info, std::string& error);
void* open_texture_pixels(int width, int height, int channels, const float* pixels, TextureInfo& info,
                          std::string& error);
bool sample_texture(void* texture, Wrap wrap, Filter filter, const TextureQuery& query, std::string& error);

}  // namespace r3d::image_plugin
