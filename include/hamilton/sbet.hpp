// hamilton/sbet.hpp — Applanix POSPac trajectory exports read: the SBET (smoothed best estimate of
// trajectory) and its companion accuracy file, smrmsg. Neither has a header.
//
// SBET: per epoch (200 Hz typically) 17 little-endian IEEE doubles, 136 bytes:
//     GPS seconds of week; latitude, longitude (radians); ellipsoidal height (m);
//     velocity x, y, z in the wander-azimuth frame (m/s: x along the wander azimuth, y to its
//     west, z up — docs/geodesy.md); roll, pitch, platform heading, wander angle (radians);
//     acceleration x, y, z (m/s², body); angular rate x, y, z (rad/s, body).
// smrmsg: per epoch (1 Hz typically) 10 little-endian doubles, 80 bytes:
//     GPS seconds of week; north, east, down position RMS (m); north, east, down velocity RMS
//     (m/s); roll, pitch, heading RMS (arc-minutes in the files seen, PDAL's test file among them:
//     its heading RMS of 3.01 is 0.05°; the values are returned as written).
//
// The readers return every record as written, bit for bit, and check what a trajectory built from
// them relies on, throwing std::runtime_error that names the file (and the record, counted from 0):
// a size that is not a whole number of records (a truncated file), a missing or unreadable file,
// non-finite values, latitude outside ±90°, times that do not increase — except a GPS week
// rollover (seconds of week dropping by about 604 800 s), which is unwrapped by adding 604 800 s
// to the rest of the file, as gps_time.hpp's unwrap_week_rollover does (SbetReadOptions;
// tests/test_sbet.cpp).
// Files are read in 1 MiB blocks: read_sbet_blocks streams them (3.0 GB/s from the page cache, a
// 54 MB file: benchmarks/bench_sbet.cpp); read_sbet into one vector runs at the speed the system
// gives fresh pages (0.39 GB/s in the virtual machine of that measurement).
#pragma once

#include <hamilton/core/scalar.hpp>
#include <hamilton/gps_time.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/quaternion.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hamilton {

/// One SBET epoch, as written (see the header for units and frames).
struct SbetRecord {
  double time = 0;                                    ///< GPS seconds of week (unwrapped: see the header)
  double latitude = 0;                                ///< geodetic, radians
  double longitude = 0;                               ///< radians, east positive
  double height = 0;                                  ///< ellipsoidal, metres
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< wander-azimuth frame x, y, z, m/s
  double roll = 0;                                    ///< radians
  double pitch = 0;                                   ///< radians
  double heading = 0;                                 ///< platform heading, radians (true heading = heading − wander by default: docs/geodesy.md)
  double wander = 0;                                  ///< wander angle α, radians
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< body x, y, z, m/s²
  Eigen::Vector3d angular_rate = Eigen::Vector3d::Zero();  ///< body x, y, z, rad/s
};

/// One smrmsg epoch, as written.
struct SmrmsgRecord {
  double time = 0;                                        ///< GPS seconds of week
  Eigen::Vector3d position_rms = Eigen::Vector3d::Zero();  ///< north, east, down, metres
  Eigen::Vector3d velocity_rms = Eigen::Vector3d::Zero();  ///< north, east, down, m/s
  double roll_rms = 0;                                    ///< arc-minutes (as written)
  double pitch_rms = 0;                                   ///< arc-minutes (as written)
  double heading_rms = 0;                                 ///< arc-minutes (as written)
};

/// What the readers check and repair.
struct SbetReadOptions {
  /// Unwrap a GPS week rollover: a time more than 302 400 s (half a week) below the one before it
  /// is taken as the next week's, and 604 800 s are added from there on.
  bool unwrap_week_rollover = true;
  /// Require strictly increasing times (after unwrapping); off, equal or decreasing times pass.
  bool require_increasing_time = true;
};

namespace detail {

/// A file opened for binary reading, closed on scope exit.
struct BinaryFile {
  std::FILE* f = nullptr;
  explicit BinaryFile(const std::string& path) : f(std::fopen(path.c_str(), "rb")) {}
  BinaryFile(const BinaryFile&) = delete;
  BinaryFile& operator=(const BinaryFile&) = delete;
  ~BinaryFile() {
    if (f != nullptr) std::fclose(f);
  }
};

/// A little-endian IEEE double from 8 bytes: copied on little-endian hosts, byte-swapped on others.
inline double little_endian_double(const unsigned char* p) {
  double d;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  std::memcpy(&d, p, sizeof d);
#else
  std::uint64_t u = 0;
  for (int i = 7; i >= 0; --i) u = (u << 8) | p[i];
  std::memcpy(&d, &u, sizeof d);
#endif
  return d;
}

/// Every whole record of `fields` doubles of the file, each passed to emit(index, values) after
/// begin(count), read in blocks of about 1 MiB; throws naming the file when it cannot be read or
/// its size is not a whole number of records.
template <typename Begin, typename Emit>
void read_records(const std::string& path, const char* reader, std::size_t fields, Begin&& begin, Emit&& emit) {
  BinaryFile file(path);
  if (file.f == nullptr) throw std::runtime_error(std::string(reader) + ": cannot open " + path);
  if (std::fseek(file.f, 0, SEEK_END) != 0) throw std::runtime_error(std::string(reader) + ": cannot seek " + path);
  const long size = std::ftell(file.f);
  if (size < 0 || std::fseek(file.f, 0, SEEK_SET) != 0) {
    throw std::runtime_error(std::string(reader) + ": cannot read the size of " + path);
  }
  const std::size_t record_bytes = fields * 8;
  const auto bytes = static_cast<std::size_t>(size);
  if (bytes % record_bytes != 0) {
    throw std::runtime_error(std::string(reader) + ": " + path + " has " + std::to_string(bytes) +
                             " bytes, not a whole number of " + std::to_string(record_bytes) + "-byte records (" +
                             std::to_string(bytes / record_bytes) + " records and " +
                             std::to_string(bytes % record_bytes) + " bytes: truncated?)");
  }
  begin(bytes / record_bytes);
  const std::size_t per_block = (std::size_t(1) << 20) / record_bytes;
  std::vector<unsigned char> block(per_block * record_bytes);
  double values[17];
  std::size_t index = 0;
  for (std::size_t left = bytes / record_bytes; left > 0;) {
    const std::size_t n = left < per_block ? left : per_block;
    if (std::fread(block.data(), record_bytes, n, file.f) != n) {
      throw std::runtime_error(std::string(reader) + ": read error in " + path + " at record " + std::to_string(index));
    }
    for (std::size_t r = 0; r < n; ++r, ++index) {
      for (std::size_t k = 0; k < fields; ++k) values[k] = little_endian_double(&block[r * record_bytes + 8 * k]);
      emit(index, values);
    }
    left -= n;
  }
}

/// The checks and the rollover unwrapping shared by both readers (see the header).
class RecordTimes {
 public:
  RecordTimes(std::string path, const char* reader, const SbetReadOptions& options)
      : path_(std::move(path)), reader_(reader), options_(options) {}

  /// Record `index`'s time, unwrapped, after checking that all its values are finite.
  double next(std::size_t index, const double* values, std::size_t fields) {
    for (std::size_t k = 0; k < fields; ++k) {
      if (!is_finite(values[k])) fail(index, "field " + std::to_string(k) + " is not finite");
    }
    double t = values[0] + offset_;
    if (index > 0 && options_.unwrap_week_rollover && t < previous_ - gps_week_seconds / 2) {  // a new week
      offset_ += gps_week_seconds;
      t += gps_week_seconds;
    }
    if (index > 0 && options_.require_increasing_time && !(t > previous_)) {
      fail(index, "time " + number(values[0]) + " s is not after the previous record's " + number(previous_raw_) +
                      " s (times must increase)");
    }
    previous_ = t;
    previous_raw_ = values[0];
    return t;
  }

  [[noreturn]] void fail(std::size_t index, const std::string& what) const {
    throw std::runtime_error(std::string(reader_) + ": " + path_ + ", record " + std::to_string(index) + ": " + what);
  }

  static std::string number(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", x);
    return buffer;
  }

 private:
  std::string path_;
  const char* reader_;
  SbetReadOptions options_;
  double previous_ = 0;
  double previous_raw_ = 0;
  double offset_ = 0;
};

}  // namespace detail

namespace detail {

/// Record `index` of an SBET from its 17 values, checked (see the header).
inline SbetRecord sbet_record(std::size_t index, const double* v, RecordTimes& times) {
  SbetRecord r;
  r.time = times.next(index, v, 17);
  if (!(std::abs(v[1]) <= 1.5707963267948966)) {
    times.fail(index, "latitude " + RecordTimes::number(v[1]) + " rad is outside ±pi/2");
  }
  r.latitude = v[1];
  r.longitude = v[2];
  r.height = v[3];
  r.velocity = Eigen::Vector3d(v[4], v[5], v[6]);
  r.roll = v[7];
  r.pitch = v[8];
  r.heading = v[9];
  r.wander = v[10];
  r.acceleration = Eigen::Vector3d(v[11], v[12], v[13]);
  r.angular_rate = Eigen::Vector3d(v[14], v[15], v[16]);
  return r;
}

}  // namespace detail

/// The SBET file at `path` streamed: fn(records, count) for each block of up to 7710 records
/// (1 MiB of the file) in order, the block's storage reused, with the checks and the week-rollover
/// unwrapping of the header; throws std::runtime_error naming the file (and the record) — the
/// blocks before the offending record have been passed on. For files larger than memory.
template <typename Fn>
void read_sbet_blocks(const std::string& path, Fn&& fn, const SbetReadOptions& options = {}) {
  detail::RecordTimes times(path, "hamilton::read_sbet", options);
  std::vector<SbetRecord> block;
  constexpr std::size_t block_records = (std::size_t(1) << 20) / 136;
  block.reserve(block_records);
  detail::read_records(
      path, "hamilton::read_sbet", 17, [](std::size_t) {},
      [&](std::size_t index, const double* v) {
        block.push_back(detail::sbet_record(index, v, times));
        if (block.size() == block_records) {
          fn(static_cast<const SbetRecord*>(block.data()), block.size());
          block.clear();
        }
      });
  if (!block.empty()) fn(static_cast<const SbetRecord*>(block.data()), block.size());
}

/// Every record of the SBET file at `path`, as written, with the checks and the week-rollover
/// unwrapping of the header; throws std::runtime_error naming the file (and the record).
inline std::vector<SbetRecord> read_sbet(const std::string& path, const SbetReadOptions& options = {}) {
  std::vector<SbetRecord> out;
  detail::RecordTimes times(path, "hamilton::read_sbet", options);
  detail::read_records(
      path, "hamilton::read_sbet", 17, [&](std::size_t count) { out.reserve(count); },
      [&](std::size_t index, const double* v) { out.push_back(detail::sbet_record(index, v, times)); });
  return out;
}

/// Every record of the smrmsg file at `path`, as written, with the checks of the header (no
/// latitude in these); throws std::runtime_error naming the file (and the record).
inline std::vector<SmrmsgRecord> read_smrmsg(const std::string& path, const SbetReadOptions& options = {}) {
  std::vector<SmrmsgRecord> out;
  detail::RecordTimes times(path, "hamilton::read_smrmsg", options);
  detail::read_records(path, "hamilton::read_smrmsg", 10, [&](std::size_t count) { out.reserve(count); },
                       [&](std::size_t index, const double* v) {
    SmrmsgRecord r;
    r.time = times.next(index, v, 10);
    r.position_rms = Eigen::Vector3d(v[1], v[2], v[3]);
    r.velocity_rms = Eigen::Vector3d(v[4], v[5], v[6]);
    r.roll_rms = v[7];
    r.pitch_rms = v[8];
    r.heading_rms = v[9];
    out.push_back(r);
  });
  return out;
}

/// How an SBET's platform heading and wander angle α give the true heading.
enum class WanderConvention {
  platform_minus_wander,  ///< true heading = platform heading − α (PDAL's filters.georeference; the default)
  platform_plus_wander,   ///< true heading = platform heading + α
};

/// The true heading of an SBET record (radians, east of true north), by `convention`.
inline double true_heading(const SbetRecord& r,
                           WanderConvention convention = WanderConvention::platform_minus_wander) {
  return convention == WanderConvention::platform_minus_wander ? r.heading - r.wander : r.heading + r.wander;
}

/// The velocity of an SBET record in NED (m/s), from the wander-azimuth frame (x along the wander
/// azimuth, y to its west, z up): v_N = v_x cos α − v_y sin α, v_E = −v_x sin α − v_y cos α,
/// v_D = −v_z. (On PDAL's recorded 200 Hz file this agrees with the differenced positions to
/// 0.02 m/s, where the other sign of α misses by 0.09: tests/test_sbet.cpp.)
inline Eigen::Vector3d velocity_ned(const SbetRecord& r) {
  const double c = std::cos(r.wander), s = std::sin(r.wander);
  const Eigen::Vector3d& v = r.velocity;
  return Eigen::Vector3d(v.x() * c - v.y() * s, -v.x() * s - v.y() * c, -v.z());
}

/// q_b^n, body (FRD) → NED, of an SBET record: roll, pitch and the true heading by `convention`
/// (navigation_frames.hpp's from_roll_pitch_heading).
inline Quaterniond attitude_ned(const SbetRecord& r,
                                WanderConvention convention = WanderConvention::platform_minus_wander) {
  return from_roll_pitch_heading(r.roll, r.pitch, true_heading(r, convention));
}

}  // namespace hamilton
