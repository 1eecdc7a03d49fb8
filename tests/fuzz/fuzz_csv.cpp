// Fuzz harness: sensor_returns.hpp's CSV reader on arbitrary text, and on a valid header with
// fuzzed rows. Invariants: every input either reads (each return finite, as many extra fields a
// row as the header has other columns, the header naming time, x, y and z, each extra field
// without a line break and given back as itself when csv_field writes it) or throws
// std::runtime_error naming the file; nothing else escapes, and the sanitizers see nothing.
#include <hamilton/sensor_returns.hpp>

#include "fuzz_support.hpp"

#include <cstdio>
#include <deque>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton_fuzz {

#define FUZZ_CHECK(c) ((c) ? (void)0 : hamilton_fuzz::fail(#c, __FILE__, __LINE__))

void harness(const std::uint8_t* data, std::size_t size) {
  // The first byte: even takes the bytes as the whole file; odd puts a header line before them.
  std::string text;
  if (size > 0 && data[0] % 2 == 1) {
    text = "time, x,Y ,z,intensity,note\n";
    text.append(reinterpret_cast<const char*>(data) + 1, size - 1);
  } else {
    text.assign(reinterpret_cast<const char*>(data), size);
  }
  std::FILE* f = fmemopen(text.empty() ? nullptr : &text[0], text.size(), "rb");
  if (f == nullptr) return;  // (fmemopen takes no empty buffer on some libcs)
  std::size_t extra_count = 0, rows = 0;
  std::vector<std::string_view> fields;
  std::deque<std::string> unescaped;
  try {
    hamilton::detail::csv_returns_stream(
        f, "fuzz.csv",
        [&](const hamilton::CsvReturnsHeader& h) {
          FUZZ_CHECK(h.names.size() == h.extra.size() + 4);
          FUZZ_CHECK(h.time < h.names.size() && h.x < h.names.size() && h.y < h.names.size() && h.z < h.names.size());
          extra_count = h.extra.size();
        },
        [&](const hamilton::SensorReturn* r, const std::string* extra, std::size_t n) {
          for (std::size_t i = 0; i < n; ++i) {
            FUZZ_CHECK(hamilton::detail::is_finite(r[i].time));
            FUZZ_CHECK(hamilton::detail::is_finite(r[i].point.x()) && hamilton::detail::is_finite(r[i].point.y()) &&
                       hamilton::detail::is_finite(r[i].point.z()));
            for (std::size_t k = 0; k < extra_count; ++k) {
              const std::string& e = extra[i * extra_count + k];
              FUZZ_CHECK(e.find('\n') == std::string::npos);
              // Written by csv_field, the field reads back as itself, alone.
              const std::string written = hamilton::csv_field(e);
              FUZZ_CHECK(hamilton::detail::split_fields(written, fields, unescaped) == nullptr);
              FUZZ_CHECK(fields.size() == 1 && fields[0] == e);
            }
          }
          rows += n;
        });
  } catch (const std::runtime_error& e) {
    FUZZ_CHECK(std::string(e.what()).find("fuzz.csv") != std::string::npos);
  }
  std::fclose(f);
  FUZZ_CHECK(rows <= text.size());
}

}  // namespace hamilton_fuzz
