#include "r3d/io/stl_io.h"

#include "r3d/core/huge_pages.h"
#include "r3d/core/thread_pool.h"
#include "r3d/core/uninit_vector.h"
#include "r3d/io/mapped_file.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace r3d {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// A corner's coordinates as float bits, -0 as 0 (OpenMesh's map compares them with <).
struct Key {
  std::uint32_t x, y, z;
  bool operator==(const Key&) const = default;
};

std::uint32_t bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, 4);
  return b == 0x80000000u ? 0 : b;
}

std::uint64_t hash(const Key& k) {
  std::uint64_t h = k.x * 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 29) ^ k.y) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 31) ^ k.z) * 0x94d049bb133111ebull;
  return h ^ (h >> 32);
}

}  // namespace

std::optional<Mesh> read_binary_stl(const std::string& path, std::size_t& degenerate) {
  const MappedFile file(path, "STL");
  const std::string_view text = file.text();
  if (text.size() < 84) return std::nullopt;
  const std::size_t head = text.substr(0, 80).find_first_not_of(" \t\r\n");
  if (head != std::string_view::npos && text.compare(head, 5, "solid") == 0) return std::nullopt;
  std::uint32_t count;
  std::memcpy(&count, text.data() + 80, 4);
  if (text.size() != 84 + 50 * std::size_t(count) || count == 0 || std::size_t(count) * 3 >= kNone) return std::nullopt;
  const std::size_t corners = std::size_t(count) * 3;
  // Every corner's coordinates, and whether all are finite and none is tiny: OpenMesh takes
  // floats within FLT_MIN of each other as one, which is equality only away from 0.
  UninitVector<float> xyz;
  reserve_huge(xyz, corners * 3);
  xyz.resize(corners * 3);
  UninitVector<Key> keys;
  reserve_huge(keys, corners);
  keys.resize(corners);
  std::atomic<bool> finite{true};
  parallel_ranges(count, [&](std::size_t b, std::size_t e) {
    for (std::size_t t = b; t < e; ++t) {
      float* out = xyz.data() + 9 * t;
      std::memcpy(out, text.data() + 84 + 50 * t + 12, 36);  // after the facet normal
      for (int c = 0; c < 3; ++c) keys[3 * t + c] = Key{bits(out[3 * c]), bits(out[3 * c + 1]), bits(out[3 * c + 2])};
      for (int k = 0; k < 9; ++k)
        if (!std::isfinite(out[k]) || (out[k] != 0 && std::fabs(out[k]) < 0x1p-100f)) finite = false;
    }
  });
  if (!finite) return std::nullopt;
  // Each corner's first corner with the same key: every piece keeps a hash table of the keys
  // whose hash falls to it, scanning the corners in order, so the first is the least whatever
  // the number of pieces.
  const std::size_t pieces = corners < 300000 ? 1 : std::min<std::size_t>(resolve_threads(0), 8);
  UninitVector<std::uint32_t> first;
  reserve_huge(first, corners);
  first.resize(corners);
  parallel_for(pieces, 0, [&](std::size_t p) {
    std::size_t mine = 0;
    for (std::size_t c = 0; c < corners; ++c) mine += hash(keys[c]) % pieces == p;
    std::size_t size = 16;
    while (size < 2 * mine) size *= 2;
    std::vector<std::uint32_t> table(size, kNone);
    for (std::size_t c = 0; c < corners; ++c) {
      const std::uint64_t h = hash(keys[c]);
      if (h % pieces != p) continue;
      for (std::size_t slot = (h / pieces) & (size - 1);; slot = (slot + 1) & (size - 1)) {
        if (table[slot] == kNone) {
          table[slot] = std::uint32_t(c);
          first[c] = std::uint32_t(c);
          break;
        }
        if (keys[table[slot]] == keys[c]) {
          first[c] = table[slot];
          break;
        }
      }
    }
  });
  // Vertices numbered in the order of their first corners: counted in blocks, then numbered.
  constexpr std::size_t kBlock = 1 << 16;
  const std::size_t blocks = (corners + kBlock - 1) / kBlock;
  std::vector<std::uint32_t> block_start(blocks + 1, 0);
  parallel_for(blocks, 0, [&](std::size_t k) {
    std::uint32_t n = 0;
    for (std::size_t c = k * kBlock; c < std::min(corners, (k + 1) * kBlock); ++c) n += first[c] == c;
    block_start[k + 1] = n;
  });
  for (std::size_t k = 0; k < blocks; ++k) block_start[k + 1] += block_start[k];
  Mesh m;
  reserve_huge(m.positions, block_start[blocks]);
  m.positions.resize(block_start[blocks]);
  UninitVector<std::uint32_t> vertex;
  reserve_huge(vertex, corners);
  vertex.resize(corners);
  parallel_for(blocks, 0, [&](std::size_t k) {
    std::uint32_t n = block_start[k];
    for (std::size_t c = k * kBlock; c < std::min(corners, (k + 1) * kBlock); ++c)
      if (first[c] == c) {
        const float* p = xyz.data() + 3 * c;
        m.positions[n] = vec3(p[0], p[1], p[2]);
        vertex[c] = n++;
      }
  });
  // Triangles whose corners weld together enclose nothing: left out (OpenMesh refuses them).
  auto corner_vertex = [&](std::size_t c) { return vertex[first[c]]; };
  auto proper = [&](std::size_t t) {
    const std::uint32_t a = corner_vertex(3 * t), b = corner_vertex(3 * t + 1), c = corner_vertex(3 * t + 2);
    return a != b && b != c && a != c;
  };
  const std::size_t tri_blocks = (count + kBlock - 1) / kBlock;
  std::vector<std::uint32_t> block_kept(tri_blocks + 1, 0);
  parallel_for(tri_blocks, 0, [&](std::size_t k) {
    std::uint32_t n = 0;
    for (std::size_t t = k * kBlock; t < std::min<std::size_t>(count, (k + 1) * kBlock); ++t) n += proper(t);
    block_kept[k + 1] = n;
  });
  for (std::size_t k = 0; k < tri_blocks; ++k) block_kept[k + 1] += block_kept[k];
  reserve_huge(m.triangles, block_kept[tri_blocks]);
  m.triangles.resize(block_kept[tri_blocks]);
  parallel_for(tri_blocks, 0, [&](std::size_t k) {
    uvec3* out = m.triangles.data() + block_kept[k];
    for (std::size_t t = k * kBlock; t < std::min<std::size_t>(count, (k + 1) * kBlock); ++t)
      if (proper(t)) *out++ = uvec3(corner_vertex(3 * t), corner_vertex(3 * t + 1), corner_vertex(3 * t + 2));
  });
  degenerate = count - m.triangles.size();
  if (!manifold_oriented(m)) return std::nullopt;
  return m;
}

}  // namespace r3d
