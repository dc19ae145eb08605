#include "sha256.h"

#include <nettle/sha2.h>

#include <fstream>
#include <vector>

namespace cli::batch {
namespace {

std::string hex(const std::uint8_t* digest) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (int i = 0; i < SHA256_DIGEST_SIZE; ++i) {
    out += digits[digest[i] >> 4];
    out += digits[digest[i] & 15];
  }
  return out;
}

}  // namespace

std::string sha256_hex(const std::string& bytes) {
  sha256_ctx ctx;
  sha256_init(&ctx);
  sha256_update(&ctx, bytes.size(), reinterpret_cast<const std::uint8_t*>(bytes.data()));
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  return hex(digest);
}

std::optional<std::string> file_sha256_hex(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  sha256_ctx ctx;
  sha256_init(&ctx);
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), std::streamsize(buffer.size()));
    sha256_update(&ctx, std::size_t(in.gcount()), reinterpret_cast<const std::uint8_t*>(buffer.data()));
  }
  if (in.bad()) return std::nullopt;
  std::uint8_t digest[SHA256_DIGEST_SIZE];
  sha256_digest(&ctx, SHA256_DIGEST_SIZE, digest);
  return hex(digest);
}

}  // namespace cli::batch
