#pragma once
#include <string>

namespace solidus {
std::string version();          // e.g. "0.1.0"
std::string source_revision();  // git describe of the source tree at configure time
}  // namespace solidus
