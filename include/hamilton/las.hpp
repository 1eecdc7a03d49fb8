// hamilton/las.hpp — the ASPRS LAS point cloud format: a reader for LAS 1.0–1.4, point data
// record formats 0–10 (not LAZ), and a streaming writer of LAS 1.4, point format 6, 7 (with RGB)
// or 8 (RGB and near infrared), with the coordinate reference system as an OGC WKT record.
//
// Conventions: coordinates in the file are int32 counts of a scale
// (per axis) from an offset, X = x_int · scale + offset; LasPoint holds the scaled values.
// GPS time is as written: seconds of the GPS week, or adjusted standard GPS time (GPS seconds
// since 1980-01-06 00:00:00 minus 10⁹) when bit 0 of the global encoding is set
// (LasHeader::adjusted_standard_gps_time; hamilton/gps_time.hpp converts). The scan angle is
// in degrees: legacy formats 0–5 store a whole degree (int8), 6–10 units of 0.006°.
// Return number and number of returns have 3 bits in formats 0–5 and 4 in 6–10. Everything
// little-endian, as the format is. The specification: ASPRS, "LAS Specification 1.4 – R15"
// (2019).
//
// Input policy (docs/input_policy.md): every reader throws std::runtime_error naming the file
// and what is wrong — not a LAS file, a header or VLR that does not fit, a point format this
// reader does not know or that is compressed (LAZ), a record length below the format's, a
// file shorter than its points (naming the first missing record); the writer throws
// std::runtime_error naming the file when it cannot write, and std::invalid_argument for a
// coordinate that does not fit the int32 range at the chosen scale and offset, naming the point.
// The writer writes to a temporary file beside the target and renames it only on close(): a
// writer destroyed without close(), or an error, leaves no output file.
#pragma once

#include <hamilton/core/parallel.hpp>
#include <hamilton/core/scalar.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <functional>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamilton {

/// One variable-length record (or extended VLR) of a LAS file.
struct LasVlr {
  std::string user_id;      ///< e.g. "LASF_Projection"
  std::uint16_t record_id = 0;  ///< e.g. 2112 (OGC WKT), 34735 (GeoTIFF keys)
  std::string description;  ///< as written (trailing NULs removed)
  std::vector<char> data;   ///< the payload
};

/// The public header block of a LAS file, with its VLRs.
struct LasHeader {
  std::uint8_t version_major = 1;  ///< 1
  std::uint8_t version_minor = 4;  ///< 0–4
  std::uint16_t file_source_id = 0;  ///< flight line or source number
  std::uint16_t global_encoding = 0;  ///< bit 0: adjusted standard GPS time; bit 4: WKT CRS
  std::string system_identifier;      ///< as written (trailing NULs removed)
  std::string generating_software;    ///< as written (trailing NULs removed)
  std::uint16_t creation_day = 0;     ///< day of the year, 1–366
  std::uint16_t creation_year = 0;    ///< four digits
  std::uint16_t header_size = 0;      ///< bytes: 227 (1.0–1.2), 235 (1.3), 375 (1.4)
  std::uint32_t offset_to_points = 0;  ///< bytes from the start of the file
  std::uint8_t point_format = 0;       ///< 0–10
  std::uint16_t record_length = 0;     ///< bytes a point (the format's, plus extra bytes)
  std::uint64_t point_count = 0;       ///< the 1.4 count where present and non-zero, else the legacy one
  std::array<std::uint64_t, 15> points_by_return{};  ///< returns 1–15 (1–5 before 1.4)
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.001);  ///< per axis
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();          ///< per axis
  Eigen::Vector3d min = Eigen::Vector3d::Zero();             ///< bounds, scaled (as written)
  Eigen::Vector3d max = Eigen::Vector3d::Zero();             ///< bounds, scaled (as written)
  std::vector<LasVlr> vlrs;                                  ///< VLRs, then EVLRs (1.4)

  /// Whether GPS times are adjusted standard GPS time (global encoding bit 0) rather than
  /// seconds of the week.
  bool adjusted_standard_gps_time() const { return (global_encoding & 1u) != 0; }
  /// The OGC WKT of the LASF_Projection record 2112, or "" if the file has none.
  std::string wkt() const {
    for (const LasVlr& v : vlrs) {
      if (v.user_id == "LASF_Projection" && v.record_id == 2112) {
        std::string s(v.data.begin(), v.data.end());
        while (!s.empty() && s.back() == '\0') s.pop_back();
        return s;
      }
    }
    return "";
  }
};

/// One point of a LAS file, scaled; fields a format does not have are zero.
struct LasPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< X, Y, Z (scaled and offset)
  double gps_time = 0;                    ///< seconds (see the header comment for the time base)
  std::uint16_t intensity = 0;            ///< as recorded
  std::uint8_t return_number = 1;         ///< 1–15 (1–7 in formats 0–5)
  std::uint8_t number_of_returns = 1;     ///< 1–15 (1–7 in formats 0–5)
  std::uint8_t classification = 0;        ///< ASPRS class (formats 0–5: the low 5 bits)
  std::uint8_t classification_flags = 0;  ///< synthetic, key-point, withheld, overlap (bits 0–3)
  std::uint8_t scanner_channel = 0;       ///< 0–3 (formats 6–10)
  bool scan_direction = false;            ///< the scan direction flag
  bool edge_of_flight_line = false;       ///< the edge of flight line flag
  float scan_angle = 0;                   ///< degrees, positive to the right of the flight direction
  std::uint8_t user_data = 0;             ///< as recorded
  std::uint16_t point_source_id = 0;      ///< as recorded
  std::array<std::uint16_t, 4> color{};   ///< red, green, blue, near infrared (formats 2, 3, 5, 7, 8, 10)
};

namespace detail {

/// The record length of each point data format 0–10, without extra bytes.
inline int las_format_length(int format) {
  static const int lengths[11] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  return format >= 0 && format <= 10 ? lengths[format] : -1;
}

template <typename U>
U las_get(const char* p) {
  U v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <typename U>
void las_put(char* p, U v) {
  std::memcpy(p, &v, sizeof v);
}

/// A fixed-size text field without its trailing NULs.
inline std::string las_text(const char* p, std::size_t n) {
  std::size_t end = 0;
  while (end < n && p[end] != '\0') ++end;
  return std::string(p, end);
}

/// Whether every component is finite (by bits, so also under -ffast-math).
inline bool finite3(const Eigen::Vector3d& v) { return is_finite(v.x()) && is_finite(v.y()) && is_finite(v.z()); }

[[noreturn]] inline void las_fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("hamilton::read_las: " + path + ": " + what);
}

/// Decodes one point record of `format` (scaled by the header's scale and offset).
inline LasPoint las_decode(const char* r, int format, const LasHeader& h) {
  LasPoint p;
  p.position = Eigen::Vector3d(las_get<std::int32_t>(r) * h.scale.x() + h.offset.x(),
                               las_get<std::int32_t>(r + 4) * h.scale.y() + h.offset.y(),
                               las_get<std::int32_t>(r + 8) * h.scale.z() + h.offset.z());
  p.intensity = las_get<std::uint16_t>(r + 12);
  const auto b14 = static_cast<std::uint8_t>(r[14]);
  if (format <= 5) {
    p.return_number = static_cast<std::uint8_t>(b14 & 7u);
    p.number_of_returns = static_cast<std::uint8_t>((b14 >> 3) & 7u);
    p.scan_direction = (b14 & 0x40u) != 0;
    p.edge_of_flight_line = (b14 & 0x80u) != 0;
    const auto c = static_cast<std::uint8_t>(r[15]);
    p.classification = static_cast<std::uint8_t>(c & 31u);
    p.classification_flags = static_cast<std::uint8_t>(c >> 5);
    p.scan_angle = static_cast<float>(static_cast<std::int8_t>(r[16]));
    p.user_data = static_cast<std::uint8_t>(r[17]);
    p.point_source_id = las_get<std::uint16_t>(r + 18);
    int at = 20;
    if (format == 1 || format == 3 || format == 4 || format == 5) {
      p.gps_time = las_get<double>(r + at);
      at += 8;
    }
    if (format == 2 || format == 3 || format == 5) {
      for (int k = 0; k < 3; ++k) p.color[static_cast<std::size_t>(k)] = las_get<std::uint16_t>(r + at + 2 * k);
    }
  } else {
    p.return_number = static_cast<std::uint8_t>(b14 & 15u);
    p.number_of_returns = static_cast<std::uint8_t>(b14 >> 4);
    const auto b15 = static_cast<std::uint8_t>(r[15]);
    p.classification_flags = static_cast<std::uint8_t>(b15 & 15u);
    p.scanner_channel = static_cast<std::uint8_t>((b15 >> 4) & 3u);
    p.scan_direction = (b15 & 0x40u) != 0;
    p.edge_of_flight_line = (b15 & 0x80u) != 0;
    p.classification = static_cast<std::uint8_t>(r[16]);
    p.user_data = static_cast<std::uint8_t>(r[17]);
    p.scan_angle = static_cast<float>(las_get<std::int16_t>(r + 18) * 0.006);
    p.point_source_id = las_get<std::uint16_t>(r + 20);
    p.gps_time = las_get<double>(r + 22);
    if (format == 7 || format == 8 || format == 10) {
      for (int k = 0; k < 3; ++k) p.color[static_cast<std::size_t>(k)] = las_get<std::uint16_t>(r + 30 + 2 * k);
    }
    if (format == 8 || format == 10) p.color[3] = las_get<std::uint16_t>(r + 36);
  }
  return p;
}

/// The VLRs (between the header and the points) and extended VLRs (after them) of a LAS file
/// whose header h has been read; checks that each fits, and that the file holds every point.
inline void las_read_vlrs(std::istream& in, std::uint64_t size, const std::string& path, std::uint32_t vlr_count,
                          std::uint64_t evlr_start, std::uint32_t evlr_count, LasHeader& h) {
  // The VLRs, between the header and the points (so at most (offset − header)/54 of them).
  std::uint64_t at = h.header_size;
  for (std::uint32_t i = 0; i < vlr_count; ++i) {
    if (at + 54 > h.offset_to_points) {
      las_fail(path, "VLR " + std::to_string(i) + " of " + std::to_string(vlr_count) + " does not fit before the points");
    }
    char v[54];
    in.seekg(static_cast<std::streamoff>(at));
    in.read(v, 54);
    LasVlr r;
    r.user_id = las_text(v + 2, 16);
    r.record_id = las_get<std::uint16_t>(v + 18);
    const std::uint16_t length = las_get<std::uint16_t>(v + 20);
    r.description = las_text(v + 22, 32);
    if (at + 54 + length > h.offset_to_points) {
      las_fail(path, "VLR " + std::to_string(i) + " (" + r.user_id + ", " + std::to_string(r.record_id) + ") runs past the points");
    }
    r.data.resize(length);
    in.read(r.data.data(), length);
    h.vlrs.push_back(std::move(r));
    at += 54 + std::uint64_t(length);
  }
  if (h.point_count > (size - h.offset_to_points) / h.record_length) {
    const std::uint64_t whole = (size - h.offset_to_points) / h.record_length;
    las_fail(path, "truncated: the header counts " + std::to_string(h.point_count) + " points, the file holds " +
                       std::to_string(whole) + " (record " + std::to_string(whole) + " is missing)");
  }
  const std::uint64_t end = h.offset_to_points + h.point_count * h.record_length;  // (no overflow: ≤ size)
  // Extended VLRs (1.4), after the points.
  if (evlr_count > 0) {
    if (evlr_start < end || evlr_start > size) las_fail(path, "the extended VLRs start inside the points or past the file");
    at = evlr_start;
    for (std::uint32_t i = 0; i < evlr_count; ++i) {
      if (at + 60 > size) las_fail(path, "extended VLR " + std::to_string(i) + " does not fit in the file");
      char v[60];
      in.seekg(static_cast<std::streamoff>(at));
      in.read(v, 60);
      LasVlr r;
      r.user_id = las_text(v + 2, 16);
      r.record_id = las_get<std::uint16_t>(v + 18);
      const std::uint64_t length = las_get<std::uint64_t>(v + 20);
      r.description = las_text(v + 28, 32);
      if (length > size - at - 60) las_fail(path, "extended VLR " + std::to_string(i) + " runs past the end of the file");
      r.data.resize(static_cast<std::size_t>(length));
      in.read(r.data.data(), static_cast<std::streamsize>(length));
      h.vlrs.push_back(std::move(r));
      at += 60 + length;
    }
  }
}

/// The header and VLRs of an open file of `size` bytes; checks everything the points need.
inline LasHeader las_read_header(std::istream& in, std::uint64_t size, const std::string& path) {
  char b[375] = {};
  if (size < 227) las_fail(path, "shorter (" + std::to_string(size) + " bytes) than a LAS header (227 bytes)");
  in.read(b, static_cast<std::streamsize>(std::min<std::uint64_t>(size, 375)));
  if (std::memcmp(b, "LASF", 4) != 0) las_fail(path, "not a LAS file (no \"LASF\" signature)");
  LasHeader h;
  h.file_source_id = las_get<std::uint16_t>(b + 4);
  h.global_encoding = las_get<std::uint16_t>(b + 6);
  h.version_major = static_cast<std::uint8_t>(b[24]);
  h.version_minor = static_cast<std::uint8_t>(b[25]);
  if (h.version_major != 1 || h.version_minor > 4) {
    las_fail(path, "LAS version " + std::to_string(h.version_major) + "." + std::to_string(h.version_minor) +
                       " is not 1.0-1.4");
  }
  h.system_identifier = las_text(b + 26, 32);
  h.generating_software = las_text(b + 58, 32);
  h.creation_day = las_get<std::uint16_t>(b + 90);
  h.creation_year = las_get<std::uint16_t>(b + 92);
  h.header_size = las_get<std::uint16_t>(b + 94);
  const std::uint16_t needed = h.version_minor >= 4 ? 375 : h.version_minor == 3 ? 235 : 227;
  if (h.header_size < needed || h.header_size > size) {
    las_fail(path, "header size " + std::to_string(h.header_size) + " bytes, where LAS 1." +
                       std::to_string(h.version_minor) + " needs " + std::to_string(needed) + " within the file");
  }
  h.offset_to_points = las_get<std::uint32_t>(b + 96);
  const std::uint32_t vlr_count = las_get<std::uint32_t>(b + 100);
  const auto raw_format = static_cast<std::uint8_t>(b[104]);
  if ((raw_format & 0xC0u) != 0) las_fail(path, "compressed points (LAZ) are not read; decompress them first");
  h.point_format = raw_format;
  h.record_length = las_get<std::uint16_t>(b + 105);
  const int format_length = las_format_length(h.point_format);
  if (format_length < 0) las_fail(path, "point data format " + std::to_string(h.point_format) + " is not 0-10");
  if (h.record_length < format_length) {
    las_fail(path, "point record length " + std::to_string(h.record_length) + " is below format " +
                       std::to_string(h.point_format) + "'s " + std::to_string(format_length) + " bytes");
  }
  h.point_count = las_get<std::uint32_t>(b + 107);
  for (int k = 0; k < 5; ++k) h.points_by_return[static_cast<std::size_t>(k)] = las_get<std::uint32_t>(b + 111 + 4 * k);
  for (int k = 0; k < 3; ++k) {
    h.scale[k] = las_get<double>(b + 131 + 8 * k);
    h.offset[k] = las_get<double>(b + 155 + 8 * k);
    h.max[k] = las_get<double>(b + 179 + 16 * k);
    h.min[k] = las_get<double>(b + 187 + 16 * k);
  }
  std::uint64_t evlr_start = 0;
  std::uint32_t evlr_count = 0;
  if (h.version_minor >= 4) {
    evlr_start = las_get<std::uint64_t>(b + 235);
    evlr_count = las_get<std::uint32_t>(b + 243);
    const std::uint64_t count14 = las_get<std::uint64_t>(b + 247);
    if (count14 != 0 || h.point_count == 0) h.point_count = count14;
    for (int k = 0; k < 15; ++k) h.points_by_return[static_cast<std::size_t>(k)] = las_get<std::uint64_t>(b + 255 + 8 * k);
  }
  if (!(h.scale.x() > 0 && h.scale.y() > 0 && h.scale.z() > 0) || !finite3(h.scale) || !finite3(h.offset)) {
    las_fail(path, "scale factors must be positive and finite, offsets finite");
  }
  if (h.offset_to_points > size) las_fail(path, "the offset to the points is past the end of the file");
  if (h.offset_to_points < h.header_size) las_fail(path, "the offset to the points is inside the header");
  las_read_vlrs(in, size, path, vlr_count, evlr_start, evlr_count, h);
  if (!in) las_fail(path, "read error");
  return h;
}

}  // namespace detail

/// Reads the header and VLRs of a LAS file (see the header comment for what is checked).
inline LasHeader read_las_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) detail::las_fail(path, "cannot open");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  return detail::las_read_header(in, size, path);
}

namespace detail {

/// The points of a LAS stream of `size` bytes (a file, or bytes in memory for the fuzzer) to
/// block in chunks of up to 65 536; `path` names it in errors.
inline LasHeader las_read_stream(std::istream& in, std::uint64_t size, const std::string& path,
                                 const std::function<void(const LasHeader&, const LasPoint*, std::size_t)>& block) {
  const LasHeader h = las_read_header(in, size, path);
  constexpr std::size_t chunk = 65536;
  const auto first = static_cast<std::size_t>(std::min<std::uint64_t>(chunk, h.point_count));
  std::vector<char> raw(first * h.record_length);
  std::vector<LasPoint> points(first);
  in.seekg(static_cast<std::streamoff>(h.offset_to_points));
  for (std::uint64_t done = 0; done < h.point_count;) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(chunk, h.point_count - done));
    in.read(raw.data(), static_cast<std::streamsize>(n * h.record_length));
    if (!in) las_fail(path, "read error at record " + std::to_string(done));
    for (std::size_t i = 0; i < n; ++i) points[i] = las_decode(raw.data() + i * h.record_length, h.point_format, h);
    block(h, points.data(), n);
    done += n;
  }
  return h;
}

}  // namespace detail

/// Streams the points of a LAS file to block(header, points, count) in blocks of up to 65 536,
/// in file order; memory stays bounded whatever the file's size. Returns the header.
inline LasHeader read_las_blocks(const std::string& path,
                                 const std::function<void(const LasHeader&, const LasPoint*, std::size_t)>& block) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) detail::las_fail(path, "cannot open");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  return detail::las_read_stream(in, size, path, block);
}

/// Reads every point of a LAS file (read_las_blocks for files larger than memory).
inline std::vector<LasPoint> read_las(const std::string& path, LasHeader* header = nullptr) {
  std::vector<LasPoint> out;
  const LasHeader h = read_las_blocks(path, [&](const LasHeader& hh, const LasPoint* p, std::size_t n) {
    if (out.empty()) out.reserve(static_cast<std::size_t>(hh.point_count));
    out.insert(out.end(), p, p + n);
  });
  if (header) *header = h;
  return out;
}

/// A field LasWriter adds to each point after the format's bytes (30, 36 or 38): a float32, named
/// in the file's extra-bytes record (LASF_Spec 4) so that readers show it by name.
struct LasExtraField {
  std::string name;         ///< up to 31 characters, e.g. "thu95"
  std::string description;  ///< up to 31 characters
};

/// What LasWriter writes besides the points.
struct LasWriterOptions {
  Eigen::Vector3d scale = Eigen::Vector3d::Constant(0.001);  ///< metres per count (1 mm)
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();          ///< near the data (the writer does not choose)
  bool adjusted_standard_gps_time = false;  ///< global encoding bit 0: times are GPS seconds − 10⁹
  std::string wkt;                           ///< OGC WKT of the CRS; "" for none
  std::string system_identifier = "hamilton";                    ///< up to 32 characters
  std::string generating_software = "hamilton";                 ///< up to 32 characters
  std::uint16_t file_source_id = 0;                              ///< flight line or source number
  std::uint16_t creation_day = 0;                                ///< day of the year, 1–366 (0: unknown)
  std::uint16_t creation_year = 0;                               ///< four digits (0: unknown)
  std::vector<LasExtraField> extra_fields;  ///< float32 fields after each record's format bytes (none by default)
  /// 6 (30 bytes a point), 7 (36: LasPoint::color's red, green, blue) or 8 (38: and near
  /// infrared, color[3]); the writer refuses any other.
  std::uint8_t point_format = 6;
};

/// A LAS 1.4 file of point format 6, 7 or 8 (LasWriterOptions::point_format) written as points
/// arrive: the header and the WKT record (and the extra-bytes record of
/// LasWriterOptions::extra_fields) first (the counts and bounds left to fill), the points, then
/// close() writes the counts, the returns and the bounds and renames the temporary file to `path`.
class LasWriter {
 public:
  /// Opens `path`.tmp (next to path) for writing. Throws std::runtime_error if it cannot.
  LasWriter(const std::string& path, const LasWriterOptions& options)
      : path_(path), temporary_(path + ".tmp"), options_(options) {
    if (!(options.scale.x() > 0 && options.scale.y() > 0 && options.scale.z() > 0) || !detail::finite3(options.scale) ||
        !detail::finite3(options.offset)) {
      throw std::invalid_argument("hamilton::LasWriter: scale factors must be positive and finite, offsets finite");
    }
    if (options.wkt.size() > 65534) throw std::invalid_argument("hamilton::LasWriter: the WKT is over 65534 bytes");
    if (options.extra_fields.size() > 64) throw std::invalid_argument("hamilton::LasWriter: more than 64 extra fields");
    if (options.point_format < 6 || options.point_format > 8) {
      throw std::invalid_argument("hamilton::LasWriter: point format " + std::to_string(options.point_format) +
                                  " is not written (6, 7 or 8)");
    }
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) throw std::runtime_error("hamilton::LasWriter: cannot write " + temporary_);
    std::vector<char> head(375 + vlr_bytes(), '\0');
    out_.write(head.data(), static_cast<std::streamsize>(head.size()));
    min_.setConstant(std::numeric_limits<double>::infinity());
    max_.setConstant(-std::numeric_limits<double>::infinity());
  }
  LasWriter(const LasWriter&) = delete;
  LasWriter& operator=(const LasWriter&) = delete;
  /// Without close(), the temporary file is removed: no output appears.
  ~LasWriter() {
    if (!closed_) {
      out_.close();
      std::remove(temporary_.c_str());
    }
  }

  /// Appends n points (position in the file's frame, metres). Throws std::invalid_argument,
  /// naming the point (counted from the first written), for a coordinate that is not finite or
  /// does not fit int32 at the scale and offset; std::runtime_error if the file cannot be written.
  /// Nothing of a refused call is written.
  void write(const LasPoint* points, std::size_t n) { write(Threads{1}, points, n); }

  /// write on up to threads.count threads (core/parallel.hpp): the records encoded in ranges,
  /// the same bytes as the serial form.
  void write(Threads threads, const LasPoint* points, std::size_t n) {
    write_records(threads, n, [points](std::size_t i) -> const LasPoint& { return points[i]; },
                  [points](std::size_t i) -> const Eigen::Vector3d& { return points[i].position; },
                  [points](std::size_t i) { return points[i].gps_time; });
  }

  /// Appends n points given as positions and GPS times, their other fields from attributes[i]
  /// (its position and time unused), or LasPoint's defaults where attributes is null. Throws as
  /// write does.
  void write(Threads threads, const Eigen::Vector3d* positions, const double* gps_times, const LasPoint* attributes,
             std::size_t n) {
    static const LasPoint defaults;
    write_records(
        threads, n, [attributes](std::size_t i) -> const LasPoint& { return attributes ? attributes[i] : defaults; },
        [positions](std::size_t i) -> const Eigen::Vector3d& { return positions[i]; },
        [gps_times](std::size_t i) { return gps_times[i]; });
  }

  /// The arrays form with the extra fields' values: extra[i k + j] is point i's field j (k the
  /// options' extra_fields.size()); the other forms write them as 0.
  void write(Threads threads, const Eigen::Vector3d* positions, const double* gps_times, const LasPoint* attributes,
             const float* extra, std::size_t n) {
    static const LasPoint defaults;
    write_records(
        threads, n, [attributes](std::size_t i) -> const LasPoint& { return attributes ? attributes[i] : defaults; },
        [positions](std::size_t i) -> const Eigen::Vector3d& { return positions[i]; },
        [gps_times](std::size_t i) { return gps_times[i]; }, extra);
  }

  /// Writes the header (counts, returns, bounds) and renames the file into place. Throws
  /// std::runtime_error if that fails (the temporary file is then removed).
  void close() {
    if (closed_) return;
    std::vector<char> head(375 + vlr_bytes(), '\0');
    char* b = head.data();
    std::memcpy(b, "LASF", 4);
    detail::las_put(b + 4, options_.file_source_id);
    std::uint16_t encoding = options_.adjusted_standard_gps_time ? 1u : 0u;
    encoding = static_cast<std::uint16_t>(encoding | 16u);  // bit 4: the CRS is WKT (required for formats 6-10)
    detail::las_put(b + 6, encoding);
    b[24] = 1;
    b[25] = 4;
    std::memcpy(b + 26, options_.system_identifier.data(), std::min<std::size_t>(31, options_.system_identifier.size()));
    std::memcpy(b + 58, options_.generating_software.data(), std::min<std::size_t>(31, options_.generating_software.size()));
    detail::las_put(b + 90, options_.creation_day);
    detail::las_put(b + 92, options_.creation_year);
    detail::las_put(b + 94, std::uint16_t(375));
    detail::las_put(b + 96, static_cast<std::uint32_t>(375 + vlr_bytes()));
    detail::las_put(b + 100, std::uint32_t((options_.wkt.empty() ? 0 : 1) + (options_.extra_fields.empty() ? 0 : 1)));
    b[104] = static_cast<char>(options_.point_format);
    detail::las_put(b + 105, static_cast<std::uint16_t>(record_bytes()));
    // Legacy counts are 0 for formats 6-10 (the specification), the 1.4 counts below.
    for (int k = 0; k < 3; ++k) {
      detail::las_put(b + 131 + 8 * k, options_.scale[k]);
      detail::las_put(b + 155 + 8 * k, options_.offset[k]);
      detail::las_put(b + 179 + 16 * k, count_ ? max_[k] : 0.0);
      detail::las_put(b + 187 + 16 * k, count_ ? min_[k] : 0.0);
    }
    detail::las_put(b + 247, std::uint64_t(count_));
    for (int k = 0; k < 15; ++k) detail::las_put(b + 255 + 8 * k, by_return_[static_cast<std::size_t>(k)]);
    if (!options_.wkt.empty()) {
      char* v = b + 375;
      std::memcpy(v + 2, "LASF_Projection", 15);
      detail::las_put(v + 18, std::uint16_t(2112));
      detail::las_put(v + 20, static_cast<std::uint16_t>(options_.wkt.size() + 1));
      std::memcpy(v + 22, "OGC WKT coordinate system", 25);
      std::memcpy(v + 54, options_.wkt.data(), options_.wkt.size());
    }
    if (!options_.extra_fields.empty()) {  // the extra-bytes record: 192 bytes a field
      char* v = b + 375 + wkt_vlr_bytes();
      std::memcpy(v + 2, "LASF_Spec", 9);
      detail::las_put(v + 18, std::uint16_t(4));
      detail::las_put(v + 20, static_cast<std::uint16_t>(192 * options_.extra_fields.size()));
      std::memcpy(v + 22, "Extra bytes", 11);
      for (std::size_t k = 0; k < options_.extra_fields.size(); ++k) {
        char* d = v + 54 + 192 * k;
        d[2] = 9;  // float
        const LasExtraField& f = options_.extra_fields[k];
        std::memcpy(d + 4, f.name.data(), std::min<std::size_t>(31, f.name.size()));
        std::memcpy(d + 160, f.description.data(), std::min<std::size_t>(31, f.description.size()));
      }
    }
    out_.seekp(0);
    out_.write(head.data(), static_cast<std::streamsize>(head.size()));
    out_.close();
    closed_ = true;
    if (!out_ || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
      std::remove(temporary_.c_str());
      throw std::runtime_error("hamilton::LasWriter: cannot write " + path_);
    }
  }

  /// Points written so far.
  std::uint64_t count() const { return count_; }

 private:
  /// Encodes n records (fields(i), position(i), time(i)) on up to threads.count threads, then
  /// appends them and adds their bounds and counts; nothing is written if a record is refused.
  template <typename Fields, typename Position, typename Time>
  void write_records(Threads threads, std::size_t n, Fields fields, Position position, Time time,
                     const float* extra = nullptr) {
    const std::size_t bytes = record_bytes(), fields_count = options_.extra_fields.size();
    buffer_.resize(n * bytes);
    std::vector<Summary> parts;  // each range's bounds and counts (their order does not matter)
    std::mutex parts_mutex;
    detail::parallel_ranges(threads, n, 64, [&](std::size_t first, std::size_t count) {
      Summary part;
      for (std::size_t i = first; i < first + count; ++i) {
        encode(i, fields(i), position(i), time(i), part);
        if (fields_count > 0) {
          char* x = buffer_.data() + bytes * i + format_bytes();
          if (extra != nullptr) {
            std::memcpy(x, extra + fields_count * i, 4 * fields_count);
          } else {
            std::memset(x, 0, 4 * fields_count);
          }
        }
      }
      const std::lock_guard<std::mutex> lock(parts_mutex);
      parts.push_back(part);
    });
    for (const Summary& part : parts) {
      for (int k = 0; k < 3; ++k) {
        min_[k] = std::min(min_[k], part.min[k]);
        max_[k] = std::max(max_[k], part.max[k]);
      }
      for (std::size_t r = 0; r < 15; ++r) by_return_[r] += part.by_return[r];
    }
    out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    if (!out_) throw std::runtime_error("hamilton::LasWriter: cannot write " + temporary_);
    count_ += n;
  }

  /// The bounds and return counts of some encoded records.
  struct Summary {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
    std::array<std::uint64_t, 15> by_return{};
  };

  /// Encodes record i of this call into buffer_ (fields p, position x, GPS time t), its bounds
  /// and return count into summary.
  void encode(std::size_t i, const LasPoint& p, const Eigen::Vector3d& x, double t, Summary& summary) {
    char* r = buffer_.data() + record_bytes() * i;
    for (int k = 0; k < 3; ++k) {
      const double counts = std::round((x[k] - options_.offset[k]) / options_.scale[k]);
      // (is_finite by bits: under -ffast-math a comparison would not see NaN.)
      if (!detail::is_finite(x[k]) || !(std::abs(counts) <= 2147483647.0)) {
        throw std::invalid_argument("hamilton::LasWriter: point " + std::to_string(count_ + i) + " of " + path_ +
                                    ": coordinate " + std::to_string(x[k]) +
                                    " is not finite or does not fit int32 at this scale and offset");
      }
      const auto c = static_cast<std::int32_t>(counts);
      detail::las_put(r + 4 * k, c);
      const double v = c * options_.scale[k] + options_.offset[k];
      summary.min[k] = std::min(summary.min[k], v);
      summary.max[k] = std::max(summary.max[k], v);
    }
    detail::las_put(r + 12, p.intensity);
    const auto rn = static_cast<std::uint8_t>(std::min<int>(p.return_number, 15));
    r[14] = static_cast<char>(rn | (std::min<int>(p.number_of_returns, 15) << 4));
    r[15] = static_cast<char>((p.classification_flags & 15u) | ((p.scanner_channel & 3u) << 4) |
                              (p.scan_direction ? 0x40u : 0u) | (p.edge_of_flight_line ? 0x80u : 0u));
    r[16] = static_cast<char>(p.classification);
    r[17] = static_cast<char>(p.user_data);
    const double units = std::round(static_cast<double>(p.scan_angle) / 0.006);
    detail::las_put(r + 18, static_cast<std::int16_t>(std::max(-30000.0, std::min(30000.0, units))));
    detail::las_put(r + 20, p.point_source_id);
    detail::las_put(r + 22, t);
    if (options_.point_format >= 7) {
      for (std::size_t k = 0; k < 3; ++k) detail::las_put(r + 30 + 2 * k, p.color[k]);
    }
    if (options_.point_format == 8) detail::las_put(r + 36, p.color[3]);
    if (rn >= 1) ++summary.by_return[static_cast<std::size_t>(rn - 1)];
  }

  /// Bytes of the WKT record (54 + the text with its NUL) or 0.
  std::size_t wkt_vlr_bytes() const { return options_.wkt.empty() ? 0 : 54 + options_.wkt.size() + 1; }
  /// Bytes of the VLR block: the WKT record, then the extra-bytes record (54 + 192 a field).
  std::size_t vlr_bytes() const {
    return wkt_vlr_bytes() + (options_.extra_fields.empty() ? 0 : 54 + 192 * options_.extra_fields.size());
  }
  /// Bytes of the point format's fields: 30 (format 6), 36 (7) or 38 (8).
  std::size_t format_bytes() const { return static_cast<std::size_t>(detail::las_format_length(options_.point_format)); }
  /// Bytes of a point record: the format's and 4 an extra field.
  std::size_t record_bytes() const { return format_bytes() + 4 * options_.extra_fields.size(); }

  std::string path_, temporary_;
  LasWriterOptions options_;
  std::ofstream out_;
  std::vector<char> buffer_;
  std::uint64_t count_ = 0;
  std::array<std::uint64_t, 15> by_return_{};
  Eigen::Vector3d min_, max_;
  bool closed_ = false;
};

}  // namespace hamilton
