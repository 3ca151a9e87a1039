#pragma once
#include <filesystem>
#include <string>

namespace solidus {
// Lower-case hex SHA-256 of a file's bytes (provenance of input checkpoints).
std::string sha256_of_file(const std::filesystem::path& path);
}  // namespace solidus
