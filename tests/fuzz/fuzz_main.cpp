// The libFuzzer entry point of every harness (tests/fuzz/fuzz_<name>.cpp defines
// hamilton_fuzz::harness): libFuzzer's own main calls it under Clang, replay_main.cpp's
// main elsewhere (every ctest run replays the committed corpus).
#include <cstddef>
#include <cstdint>

namespace hamilton_fuzz {
void harness(const std::uint8_t* data, std::size_t size);
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hamilton_fuzz::harness(data, size);
  return 0;
}
