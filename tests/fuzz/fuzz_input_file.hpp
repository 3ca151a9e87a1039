#pragma once
// The fuzz input as a file: every parser under test reads a path (the tools' real entry point),
// not a memory buffer. One file per process, rewritten for each input.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace solidus::fuzz {

inline std::filesystem::path write_input_file(const std::uint8_t* data, std::size_t size, const std::string& suffix) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("solidus-fuzz-" + std::to_string(::getpid()) + suffix);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  return path;
}

}  // namespace solidus::fuzz
