#include "r3d/io/animation_io.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_plugin.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

namespace r3d {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

struct Chunk {
  std::string type;
  std::string data;
};

std::uint32_t read_u32(const std::string& s, std::size_t at) {
  const auto b = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(s[at + i])); };
  return b(0) << 24 | b(1) << 16 | b(2) << 8 | b(3);
}

void put_u32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += char((v >> shift) & 0xff);
}

void put_u16(std::string& s, std::uint32_t v) {
  s += char((v >> 8) & 0xff);
  s += char(v & 0xff);
}

std::vector<Chunk> read_png_chunks(const std::string& path) {
  const std::string bytes = read_text_file(path);
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0)
    throw IoError("cannot make an animated PNG of '" + path + "': not a PNG file");
  std::vector<Chunk> chunks;
  std::size_t at = 8;
  while (at + 12 <= bytes.size()) {
    const std::uint32_t length = read_u32(bytes, at);
    if (length > bytes.size() - at - 12) break;
    chunks.push_back(Chunk{bytes.substr(at + 4, 4), bytes.substr(at + 8, length)});
    at += 12 + length;
    if (chunks.back().type == "IEND") return chunks;
  }
  throw IoError("cannot make an animated PNG of '" + path + "': the file is cut short");
}

void put_chunk(std::string& out, const std::string& type, const std::string& data) {
  put_u32(out, std::uint32_t(data.size()));
  const std::string body = type + data;
  out += body;
  put_u32(out, std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(body.data()), uInt(body.size()))));
}

// APNG (https://wiki.mozilla.org/APNG_Specification): the first frame's chunks, acTL after
// IHDR, an fcTL before each frame's data, and the later frames' IDAT data as fdAT chunks.
std::string apng(const std::vector<std::string>& frames, double fps) {
  std::string out(reinterpret_cast<const char*>(kSignature), 8);
  std::string header;
  std::uint32_t sequence = 0;
  const std::uint32_t delay_den = std::uint32_t(std::clamp(std::lround(fps * 100), 1L, 65535L));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::vector<Chunk> chunks = read_png_chunks(frames[i]);
    if (chunks.empty() || chunks[0].type != "IHDR" || chunks[0].data.size() != 13)
      throw IoError("cannot make an animated PNG of '" + frames[i] + "': no PNG header");
    if (i == 0) {
      header = chunks[0].data;
      put_chunk(out, "IHDR", header);
      std::string actl;
      put_u32(actl, std::uint32_t(frames.size()));
      put_u32(actl, 0);  // plays forever
      put_chunk(out, "acTL", actl);
    } else if (chunks[0].data != header) {
      throw IoError("cannot make an animated PNG: '" + frames[i] + "' differs from '" + frames[0] +
                    "' in size or pixel format");
    }
    std::string fctl;
    put_u32(fctl, sequence++);
    fctl += header.substr(0, 8);  // width, height
    put_u32(fctl, 0);             // x offset
    put_u32(fctl, 0);             // y offset
    put_u16(fctl, 100);           // delay: 100 / (fps * 100) s
    put_u16(fctl, delay_den);
    fctl += char(0);  // dispose: none
    fctl += char(0);  // blend: source (transparent pixels replace the last frame's)
    bool frame_control_written = false;
    for (std::size_t c = 1; c < chunks.size(); ++c) {
      const Chunk& chunk = chunks[c];
      if (chunk.type == "IDAT") {
        if (!frame_control_written) put_chunk(out, "fcTL", fctl);
        frame_control_written = true;
        if (i == 0) {
          put_chunk(out, "IDAT", chunk.data);
        } else {
          std::string fdat;
          put_u32(fdat, sequence++);
          put_chunk(out, "fdAT", fdat + chunk.data);
        }
      } else if (i == 0 && !frame_control_written && chunk.type != "IEND") {
        put_chunk(out, chunk.type, chunk.data);  // colour space, gamma: before the first frame
      }
    }
  }
  put_chunk(out, "IEND", "");
  return out;
}

}  // namespace

bool is_animation_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".gif" || ext == ".png";
}

void write_animation(const std::vector<std::string>& frames, const std::string& path, double fps) {
  if (frames.empty()) throw IoError("cannot write '" + path + "': no frames");
  if (lower_extension(path) == ".png") {
    write_text_atomically(path, apng(frames, fps));
    return;
  }
  const image_plugin::Api& api = image_plugin::load("cannot write '" + path + "'");
  write_atomically(path, [&](const std::string& temp) {
    std::string error;
    if (!api.write_animation || !api.write_animation(frames, path, temp, fps, error))
      throw IoError("cannot write '" + path + "': " + error);
  });
}

}  // namespace r3d
