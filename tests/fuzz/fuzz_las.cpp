// Fuzz harness: las.hpp's reader on arbitrary bytes, and on PDAL's LAS 1.4 header with fuzzed
// fields. Invariants: every input either decodes (as many points as the header counts, each
// with its fields in range) or throws std::runtime_error; nothing else escapes, and the
// sanitizers see no out-of-bounds access or undefined conversion.
#include <hamilton/las.hpp>

#include "fuzz_support.hpp"

#include <sstream>
#include <stdexcept>
#include <string>

namespace hamilton_fuzz {

#define FUZZ_CHECK(c) ((c) ? (void)0 : hamilton_fuzz::fail(#c, __FILE__, __LINE__))

void harness(const std::uint8_t* data, std::size_t size) {
  // The first byte: 0 takes the bytes as a whole file; otherwise they overwrite a valid
  // LAS 1.4 header (format 6, one point) from offset 0, so that the fuzzer reaches the checks
  // behind the signature and the sizes.
  std::string bytes;
  if (size > 0 && data[0] % 2 == 1) {
    std::string valid(375 + 30, '\0');
    std::memcpy(&valid[0], "LASF", 4);
    valid[24] = 1;
    valid[25] = 4;
    hamilton::detail::las_put(&valid[94], std::uint16_t(375));
    hamilton::detail::las_put(&valid[96], std::uint32_t(375));
    valid[104] = 6;
    hamilton::detail::las_put(&valid[105], std::uint16_t(30));
    hamilton::detail::las_put(&valid[247], std::uint64_t(1));
    for (int k = 0; k < 3; ++k) hamilton::detail::las_put(&valid[static_cast<std::size_t>(131 + 8 * k)], 0.001);
    const std::size_t n = std::min(size - 1, valid.size());
    std::memcpy(&valid[0], data + 1, n);
    bytes = valid;
  } else {
    bytes.assign(reinterpret_cast<const char*>(data), size);
  }
  std::istringstream in(bytes);
  std::uint64_t seen = 0;
  try {
    const hamilton::LasHeader h = hamilton::detail::las_read_stream(
        in, bytes.size(), "fuzz.las", [&](const hamilton::LasHeader&, const hamilton::LasPoint* p, std::size_t n) {
          for (std::size_t i = 0; i < n; ++i) {
            FUZZ_CHECK(p[i].return_number <= 15 && p[i].number_of_returns <= 15);
            FUZZ_CHECK(std::abs(p[i].scan_angle) <= 200.0f);
          }
          seen += n;
        });
    FUZZ_CHECK(seen == h.point_count);
    FUZZ_CHECK(h.point_format <= 10);
    FUZZ_CHECK(h.record_length >= 20);
    FUZZ_CHECK(h.offset_to_points + h.point_count * h.record_length <= bytes.size());
    (void)h.wkt();
  } catch (const std::runtime_error&) {
  }
}

}  // namespace hamilton_fuzz
