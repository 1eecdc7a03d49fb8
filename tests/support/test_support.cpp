// The test-support library's one translation unit: it builds the precompiled header that the
// test programs of its flag set reuse (tests/CMakeLists.txt). Catch2's main comes from
// Catch2::Catch2WithMain.
#include "support/precompiled.hpp"
