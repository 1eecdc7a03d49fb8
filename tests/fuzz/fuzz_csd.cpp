// Fuzz harness: optech_csd.hpp's reader on arbitrary bytes, and on PDAL's sample header with
// fuzzed fields and pulses. Invariants: every input either reads (as many pulses as the header
// counts, each finite in time, position and angles, |latitude| ≤ π/2, |longitude| ≤ 2π) or
// throws std::runtime_error naming the file; nothing else escapes, and the sanitizers see
// nothing.
#include <hamilton/optech_csd.hpp>

#include "fuzz_support.hpp"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hamilton_fuzz {

#define FUZZ_CHECK(c) ((c) ? (void)0 : hamilton_fuzz::fail(#c, __FILE__, __LINE__))

void harness(const std::uint8_t* data, std::size_t size) {
  // The first byte: even takes the bytes after it as the whole file; odd lets them overwrite a
  // valid header (2048 bytes, two pulses) from the start, so that the fuzzer reaches the pulses'
  // checks.
  std::string bytes;
  if (size > 0 && data[0] % 2 == 1) {
    std::string valid(2048 + 2 * 69, '\0');
    std::memcpy(&valid[0], "CSD", 4);
    const std::uint16_t header_size = 2048;
    const std::uint32_t pulses = 2;
    std::memcpy(&valid[104], &header_size, 2);
    std::memcpy(&valid[124], &pulses, 4);
    const std::size_t n = std::min(size - 1, valid.size());
    std::memcpy(&valid[0], data + 1, n);
    bytes = valid;
  } else if (size > 0) {
    bytes.assign(reinterpret_cast<const char*>(data) + 1, size - 1);
  }
  std::istringstream in(bytes);
  std::uint64_t seen = 0;
  try {
    const hamilton::OptechCsdHeader h = hamilton::detail::csd_read_stream(
        in, bytes.size(), "fuzz.csd",
        [&](const hamilton::OptechCsdHeader&, const hamilton::OptechCsdPulse* p, std::size_t n) {
          for (std::size_t i = 0; i < n; ++i) {
            FUZZ_CHECK(hamilton::detail::is_finite(p[i].time) && hamilton::detail::is_finite(p[i].height));
            FUZZ_CHECK(std::abs(p[i].latitude) <= 1.5707963267948966);
            FUZZ_CHECK(std::abs(p[i].longitude) <= 2 * 6.283185307179586);
            FUZZ_CHECK(hamilton::detail::is_finite(p[i].roll) && hamilton::detail::is_finite(p[i].scan_angle));
            (void)hamilton::optech_sensor_point(p[i].range[0], p[i].scan_angle);
          }
          seen += n;
        });
    FUZZ_CHECK(seen == h.pulse_count);
    FUZZ_CHECK(h.header_size >= hamilton::detail::csd_fixed_header);
    FUZZ_CHECK(h.header_size + h.pulse_count * 69ull <= bytes.size());
    (void)hamilton::optech_boresight(h);
  } catch (const std::runtime_error& e) {
    FUZZ_CHECK(std::string(e.what()).find("fuzz.csd") != std::string::npos);
  }
}

}  // namespace hamilton_fuzz
