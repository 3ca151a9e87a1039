#include "core/version.hpp"

namespace solidus {
std::string version() { return SOLIDUS_VERSION; }
std::string source_revision() { return SOLIDUS_SOURCE_REVISION; }
}  // namespace solidus
