// SHA-256 in lower-case hex (nettle), for results.jsonl and the up-to-date check of batches.
#pragma once

#include <optional>
#include <string>

namespace cli::batch {

std::string sha256_hex(const std::string& bytes);
// Of a file's contents; nothing when it cannot be read.
std::optional<std::string> file_sha256_hex(const std::string& path);

}  // namespace cli::batch
