// hamilton/optech_csd.hpp — Optech's CSD ("corrected sensor data") files read: per laser pulse
// its time, up to four ranges and intensities, the scan angle, and the real-time INS solution
// (geodetic position, roll, pitch, heading); in the header the GPS week and the calibration
// (misalignment angles and IMU offsets, whose sums are the boresight angles).
//
// Layout (as PDAL's readers.optech reads it; little-endian, packed): a header of header_size
// bytes (2048 in the files seen) starting with "CSD\0", vendor (64 bytes), software (32),
// format version (float32), header size, GPS week (uint16), first and last time (float64),
// pulse count (uint32), strip count (uint16), 256 strip offsets (uint32), misalignment roll,
// pitch, heading and IMU offsets roll, pitch, heading (float64, radians), temperature (°C),
// pressure (mbar); then pulses of 69 bytes: time (float64, GPS seconds of week), return count
// (uint8), 4 ranges (float32, m), 4 intensities (uint16), scan angle, roll, pitch, heading
// (float32, radians), latitude, longitude (float64, radians), ellipsoidal height (float32, m).
//
// Frames (docs/command_line.md): Optech's sensor frame has x to the right, y forward, z up, and
// a pulse of range r at scan angle θ is (r sin θ, 0, −r cos θ) in it; its attitude matrix is
// R3(heading) R1(−pitch) R2(−roll) (R_i a rotation of the frame about axis i) from that frame to
// east-north-up, which is the INS convention R_z(h) R_y(p) R_x(r) (body x forward, y right,
// z down → north, east, down) with the axes permuted (x ↔ y, z → −z) on both sides. So the angles are hamilton's roll, pitch and
// heading as they are, the pulse is optech_sensor_point in the body axes, and the boresight is
// from_roll_pitch_heading of the summed calibration angles (optech_boresight).
//
// Input policy (docs/input_policy.md): the readers throw std::runtime_error naming the file and
// what is wrong: no "CSD" signature, a header size below the fixed fields or past the end, a
// file shorter than its pulses (naming the first missing one), a pulse whose time, position or
// angles are not finite or whose latitude is beyond ±90° (naming the pulse, counted from 0).
// Longitudes beyond ±2π (seen in files, PDAL notes) are brought back by one turn.
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hamilton {

/// The header of an Optech CSD file (see the file's header comment).
struct OptechCsdHeader {
  std::string vendor;                          ///< e.g. "Optech Incorporated"
  std::string software;                        ///< e.g. "DASHMap"
  float format_version = 0;                    ///< e.g. 5.201
  std::uint16_t header_size = 0;               ///< bytes before the first pulse
  std::uint16_t gps_week = 0;                  ///< the GPS week of the pulses' times
  double min_time = 0;                         ///< the first pulse's time, GPS seconds of week
  double max_time = 0;                         ///< the last pulse's time, GPS seconds of week
  std::uint32_t pulse_count = 0;               ///< pulses in the file
  std::uint16_t strip_count = 0;               ///< flight strips
  std::array<double, 3> misalignment{};        ///< roll, pitch, heading, radians
  std::array<double, 3> imu_offsets{};         ///< roll, pitch, heading, radians
  double temperature = 0;                      ///< °C
  double pressure = 0;                         ///< mbar
};

/// One laser pulse of an Optech CSD file, as written (longitude brought within ±2π).
struct OptechCsdPulse {
  double time = 0;                           ///< GPS seconds of week
  std::uint8_t return_count = 0;             ///< returns recorded (ranges used: up to 4)
  std::array<float, 4> range{};              ///< metres
  std::array<std::uint16_t, 4> intensity{};  ///< as recorded
  float scan_angle = 0;                      ///< radians
  float roll = 0;                            ///< radians
  float pitch = 0;                           ///< radians
  float heading = 0;                         ///< radians, true
  double latitude = 0;                       ///< radians
  double longitude = 0;                      ///< radians
  float height = 0;                          ///< ellipsoidal, metres
};

/// The boresight R_s^b of a CSD file: from_roll_pitch_heading of misalignment + IMU offset, per
/// angle (see the header comment for the frames).
inline Quaterniond optech_boresight(const OptechCsdHeader& h) {
  return from_roll_pitch_heading(h.misalignment[0] + h.imu_offsets[0], h.misalignment[1] + h.imu_offsets[1],
                                 h.misalignment[2] + h.imu_offsets[2]);
}

/// A pulse's return of range r at scan angle θ in hamilton's body axes (x forward, y right,
/// z down): (0, r sin θ, r cos θ).
inline Eigen::Vector3d optech_sensor_point(double range, double scan_angle) {
  return Eigen::Vector3d(0, range * std::sin(scan_angle), range * std::cos(scan_angle));
}

namespace detail {

[[noreturn]] inline void csd_fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("hamilton::read_optech_csd: " + path + ": " + what);
}

template <typename U>
U csd_get(const char* p) {
  U v;
  std::memcpy(&v, p, sizeof v);  // little-endian hosts (x86, ARM): the file's order
  return v;
}

/// The fixed fields of the header, in bytes.
inline constexpr std::size_t csd_fixed_header = 4 + 64 + 32 + 4 + 2 + 2 + 8 + 8 + 4 + 2 + 256 * 4 + 8 * 8;
/// Bytes of one pulse.
inline constexpr std::size_t csd_pulse_bytes = 69;

inline OptechCsdHeader csd_read_header(std::istream& in, std::uint64_t size, const std::string& path) {
  if (size < csd_fixed_header) {
    csd_fail(path, "shorter (" + std::to_string(size) + " bytes) than a CSD header (" +
                       std::to_string(csd_fixed_header) + " bytes)");
  }
  std::vector<char> b(csd_fixed_header);
  in.read(b.data(), static_cast<std::streamsize>(b.size()));
  if (!in) csd_fail(path, "read error");
  if (std::memcmp(b.data(), "CSD", 4) != 0) csd_fail(path, "not an Optech CSD file (no \"CSD\" signature)");
  OptechCsdHeader h;
  h.vendor = std::string(b.data() + 4, strnlen(b.data() + 4, 64));
  h.software = std::string(b.data() + 68, strnlen(b.data() + 68, 32));
  h.format_version = csd_get<float>(b.data() + 100);
  h.header_size = csd_get<std::uint16_t>(b.data() + 104);
  h.gps_week = csd_get<std::uint16_t>(b.data() + 106);
  h.min_time = csd_get<double>(b.data() + 108);
  h.max_time = csd_get<double>(b.data() + 116);
  h.pulse_count = csd_get<std::uint32_t>(b.data() + 124);
  h.strip_count = csd_get<std::uint16_t>(b.data() + 128);
  const char* c = b.data() + 130 + 256 * 4;
  for (std::size_t k = 0; k < 3; ++k) {
    h.misalignment[k] = csd_get<double>(c + 8 * k);
    h.imu_offsets[k] = csd_get<double>(c + 24 + 8 * k);
  }
  h.temperature = csd_get<double>(c + 48);
  h.pressure = csd_get<double>(c + 56);
  if (h.header_size < csd_fixed_header || h.header_size > size) {
    csd_fail(path, "header size " + std::to_string(h.header_size) + " is below the fixed fields (" +
                       std::to_string(csd_fixed_header) + ") or past the end of the file");
  }
  for (std::size_t k = 0; k < 3; ++k) {
    if (!is_finite(h.misalignment[k]) || !is_finite(h.imu_offsets[k])) {
      csd_fail(path, "the misalignment angles or IMU offsets are not finite");
    }
  }
  const std::uint64_t room = (size - h.header_size) / csd_pulse_bytes;
  if (h.pulse_count > room) {
    csd_fail(path, "truncated: the header gives " + std::to_string(h.pulse_count) + " pulses, the file holds " +
                       std::to_string(room) + " (pulse " + std::to_string(room) + " is missing)");
  }
  return h;
}

/// Decodes and checks pulse `index` at p.
inline OptechCsdPulse csd_pulse(const char* p, std::uint64_t index, const std::string& path) {
  OptechCsdPulse q;
  q.time = csd_get<double>(p);
  q.return_count = static_cast<std::uint8_t>(p[8]);
  for (std::size_t k = 0; k < 4; ++k) {
    q.range[k] = csd_get<float>(p + 9 + 4 * k);
    q.intensity[k] = csd_get<std::uint16_t>(p + 25 + 2 * k);
  }
  q.scan_angle = csd_get<float>(p + 33);
  q.roll = csd_get<float>(p + 37);
  q.pitch = csd_get<float>(p + 41);
  q.heading = csd_get<float>(p + 45);
  q.latitude = csd_get<double>(p + 49);
  q.longitude = csd_get<double>(p + 57);
  q.height = csd_get<float>(p + 65);
  const double two_pi = 6.283185307179586;
  const bool finite = is_finite(q.time) && is_finite(q.scan_angle) && is_finite(q.roll) && is_finite(q.pitch) &&
                      is_finite(q.heading) && is_finite(q.latitude) && is_finite(q.longitude) && is_finite(q.height);
  if (!finite || !(std::abs(q.latitude) <= 1.5707963267948966) || !(std::abs(q.longitude) <= 3 * two_pi)) {
    csd_fail(path, "pulse " + std::to_string(index) +
                       ": time, position or angles not finite, latitude beyond ±90° or longitude beyond ±3 turns");
  }
  if (q.longitude < -two_pi) q.longitude += two_pi;
  if (q.longitude > two_pi) q.longitude -= two_pi;
  const std::size_t used = std::min<std::size_t>(q.return_count, 4);
  for (std::size_t k = 0; k < used; ++k) {
    if (!is_finite(q.range[k])) csd_fail(path, "pulse " + std::to_string(index) + ": range not finite");
  }
  return q;
}

/// The pulses of a CSD stream of `size` bytes to block(header, pulses, n) in blocks of up to
/// 65 536; `path` names it in errors (the fuzzer passes bytes in memory).
inline OptechCsdHeader csd_read_stream(
    std::istream& in, std::uint64_t size, const std::string& path,
    const std::function<void(const OptechCsdHeader&, const OptechCsdPulse*, std::size_t)>& block) {
  const OptechCsdHeader h = csd_read_header(in, size, path);
  in.seekg(static_cast<std::streamoff>(h.header_size));
  constexpr std::size_t chunk = 65536;
  std::vector<char> raw(std::min<std::size_t>(chunk, h.pulse_count) * csd_pulse_bytes);
  std::vector<OptechCsdPulse> pulses;
  for (std::uint64_t done = 0; done < h.pulse_count;) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(chunk, h.pulse_count - done));
    in.read(raw.data(), static_cast<std::streamsize>(n * csd_pulse_bytes));
    if (!in) csd_fail(path, "read error at pulse " + std::to_string(done));
    pulses.clear();
    for (std::size_t i = 0; i < n; ++i) pulses.push_back(csd_pulse(raw.data() + csd_pulse_bytes * i, done + i, path));
    block(h, pulses.data(), n);
    done += n;
  }
  return h;
}

}  // namespace detail

/// Reads the header of an Optech CSD file (and checks that the file holds its pulses).
inline OptechCsdHeader read_optech_csd_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) detail::csd_fail(path, "cannot open");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  return detail::csd_read_header(in, size, path);
}

/// Streams the pulses of an Optech CSD file to block(header, pulses, n) in blocks of up to
/// 65 536, in file order. Returns the header. Throws as the header comment says.
inline OptechCsdHeader read_optech_csd_blocks(
    const std::string& path,
    const std::function<void(const OptechCsdHeader&, const OptechCsdPulse*, std::size_t)>& block) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) detail::csd_fail(path, "cannot open");
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  return detail::csd_read_stream(in, size, path, block);
}

/// Reads every pulse of an Optech CSD file.
inline std::vector<OptechCsdPulse> read_optech_csd(const std::string& path, OptechCsdHeader* header = nullptr) {
  std::vector<OptechCsdPulse> out;
  const OptechCsdHeader h = read_optech_csd_blocks(
      path, [&](const OptechCsdHeader&, const OptechCsdPulse* p, std::size_t n) { out.insert(out.end(), p, p + n); });
  if (header) *header = h;
  return out;
}

}  // namespace hamilton
