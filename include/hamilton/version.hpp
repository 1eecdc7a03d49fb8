// hamilton/version.hpp — the library's version.
#pragma once

#define HAMILTON_VERSION_MAJOR 0
#define HAMILTON_VERSION_MINOR 1
#define HAMILTON_VERSION_PATCH 0

namespace hamilton {
/// The version as "major.minor.patch".
inline constexpr const char* version_string = "0.1.0";
}  // namespace hamilton
