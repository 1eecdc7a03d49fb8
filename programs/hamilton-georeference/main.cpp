// hamilton-georeference: an SBET trajectory and a scanner's returns (sensor frame, sensor time)
// in, a georeferenced point cloud (LAS 1.4 or CSV) out. docs/command_line.md is the guide;
// --help the reference (usage.cpp).
//
// The chain, per return (docs/georeferencing.md, docs/geodesy.md): the SBET's records become a
// pose trajectory in ECEF (ecef_pose_trajectory: the C² attitude spline and cubic Hermite
// positions, or SLERP and linear positions); to_mapping_frame places each return in ECEF with
// the boresight, lever arm and time offset; from ECEF it goes to geodetic coordinates, UTM
// (batch::utm_forward) or a local east-north-up frame. Input is read in chunks of 2^18 returns,
// each computed on every thread and written before the next is read: memory stays bounded.
#include "options.hpp"

#include <hamilton/hamilton.hpp>
#include <hamilton/optech_csd.hpp>
#include <hamilton/sensor_returns.hpp>
#include <hamilton/uncertainty.hpp>

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace georeference {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using hamilton::Geodetic;
using hamilton::LasPoint;

constexpr std::size_t chunk_size = std::size_t(1) << 18;
constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180;

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

/// x with six decimals (a time in a message).
std::string fixed(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6f", x);
  return b;
}

/// An Optech pulse's own INS solution, kept per return when there is no SBET.
struct PulsePose {
  double latitude, longitude, height, roll, pitch, heading;
};

/// A chunk of returns on their way through.
struct Chunk {
  std::vector<double> times;          // sensor time
  std::vector<Vector3d> points;       // sensor frame
  std::vector<LasPoint> attributes;   // LAS fields (position unused), when the input has them
  std::vector<std::string> extra;     // CSV input: the other columns, extra_count a row
  std::vector<PulsePose> poses;       // Optech CSD without --trajectory
  std::size_t extra_count = 0;
  std::uint64_t first = 0;  // the input index of the chunk's first return
  std::size_t size() const { return times.size(); }
  void clear() {
    times.clear();
    points.clear();
    attributes.clear();
    extra.clear();
    poses.clear();
  }
};

// ---------------------------------------------------------------- progress on a terminal
class Progress {
 public:
  Progress(bool on, std::uint64_t total) : on_(on && isatty(STDERR_FILENO) == 1), total_(total) {}
  void update(std::uint64_t done, bool last = false) {
    if (!on_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!last && now - printed_ < std::chrono::milliseconds(200)) return;
    printed_ = now;
    const double s = std::chrono::duration<double>(now - start_).count();
    const double rate = s > 0 ? static_cast<double>(done) / s : 0;
    char line[160];
    if (total_ > 0) {
      const double f = std::min(1.0, static_cast<double>(done) / static_cast<double>(total_));
      char bar[31];
      const int full = static_cast<int>(f * 30);
      for (int i = 0; i < 30; ++i) bar[i] = i < full ? '#' : '.';
      bar[30] = '\0';
      const double eta = rate > 0 ? static_cast<double>(total_ - std::min(total_, done)) / rate : 0;
      std::snprintf(line, sizeof line, "\r[%s] %3.0f%%  %.1f M returns/s  ETA %.0f s   ", bar, 100 * f, rate * 1e-6, eta);
    } else {
      std::snprintf(line, sizeof line, "\r%.1f M returns  %.1f M returns/s   ", static_cast<double>(done) * 1e-6,
                    rate * 1e-6);
    }
    std::fputs(line, stderr);
    if (last) std::fputs("\n", stderr);
  }

 private:
  bool on_;
  std::uint64_t total_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), printed_{};
};

// ---------------------------------------------------------------- the mapping frame
std::string wgs84_geogcs() {
  return "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563,AUTHORITY[\"EPSG\",\"7030\"]],"
         "AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM[\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\","
         "0.0174532925199433,AUTHORITY[\"EPSG\",\"9122\"]],AXIS[\"Latitude\",NORTH],AXIS[\"Longitude\",EAST],"
         "AUTHORITY[\"EPSG\",\"4326\"]]";
}

struct Frame {
  Crs crs = Crs::utm;
  int zone = 0;
  bool north = true;
  Matrix3d ecef_to_enu = Matrix3d::Identity();
  Vector3d enu_origin = Vector3d::Zero();  // ECEF

  /// The CRS as OGC WKT (version 1, as LAS 1.4 R15 cites).
  std::string wkt() const {
    switch (crs) {
      case Crs::utm: {
        const std::string name = "WGS 84 / UTM zone " + std::to_string(zone) + (north ? "N" : "S");
        const int epsg = (north ? 32600 : 32700) + zone;
        return "PROJCS[\"" + name + "\"," + wgs84_geogcs() +
               ",PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"latitude_of_origin\",0],PARAMETER[\"central_meridian\"," +
               std::to_string(6 * zone - 183) + "],PARAMETER[\"scale_factor\",0.9996],PARAMETER[\"false_easting\",500000],"
               "PARAMETER[\"false_northing\"," + (north ? "0" : "10000000") +
               "],UNIT[\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],AXIS[\"Easting\",EAST],AXIS[\"Northing\",NORTH],"
               "AUTHORITY[\"EPSG\",\"" + std::to_string(epsg) + "\"]]";
      }
      case Crs::ecef:
        return "GEOCCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563,AUTHORITY[\"EPSG\","
               "\"7030\"]],AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM[\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT["
               "\"metre\",1,AUTHORITY[\"EPSG\",\"9001\"]],AXIS[\"Geocentric X\",OTHER],AXIS[\"Geocentric Y\",OTHER],"
               "AXIS[\"Geocentric Z\",NORTH],AUTHORITY[\"EPSG\",\"4978\"]]";
      case Crs::geodetic:
        return wgs84_geogcs();
      case Crs::enu:
        return "LOCAL_CS[\"east-north-up on WGS 84\",LOCAL_DATUM[\"tangent plane\",0],UNIT[\"metre\",1],"
               "AXIS[\"East\",EAST],AXIS[\"North\",NORTH]]";
    }
    return "";
  }

  /// n ECEF positions into the frame's coordinates (geo and grid: room for n, scratch).
  void convert(const Vector3d* ecef, std::size_t n, Vector3d* out, Geodetic<double>* geo,
               hamilton::GridPoint<double>* grid) const {
    if (crs == Crs::ecef) {
      std::copy(ecef, ecef + n, out);
      return;
    }
    if (crs == Crs::enu) {
      for (std::size_t i = 0; i < n; ++i) out[i] = ecef_to_enu * (ecef[i] - enu_origin);
      return;
    }
    hamilton::batch::to_geodetic(ecef, n, geo);
    if (crs == Crs::geodetic) {
      for (std::size_t i = 0; i < n; ++i) out[i] = Vector3d(geo[i].longitude / deg, geo[i].latitude / deg, geo[i].height);
      return;
    }
    hamilton::batch::utm_forward(geo, n, zone, north, grid);
    for (std::size_t i = 0; i < n; ++i) out[i] = Vector3d(grid[i].easting, grid[i].northing, geo[i].height);
  }
};

// ---------------------------------------------------------------- writers
/// The names of the LAS attributes read from CSV input columns: the first field_count are
/// carried into CSV output from LAS and CSD input, the colour's (red, green, blue, near
/// infrared) where the input has them.
const char* const attribute_names[] = {"intensity", "return_number", "number_of_returns", "classification",
                                       "scan_angle",  "user_data",     "point_source_id",   "red",
                                       "green",       "blue",          "nir"};
constexpr std::size_t field_count = 7, attribute_count = 11;

/// The colour channels the input's points have: 0, 3 (red, green, blue: LAS formats 2, 3, 5, 7,
/// or CSV columns red, green or blue) or 4 (and near infrared: LAS formats 8, 10, or a CSV
/// column nir). They choose the output's LAS point format, 6, 7 or 8.
std::size_t colour_channels(PointsFormat format, const std::string& path) {
  if (format == PointsFormat::las) {
    const int f = hamilton::read_las_header(path).point_format;
    return f == 8 || f == 10 ? 4 : f == 2 || f == 3 || f == 5 || f == 7 ? 3 : 0;
  }
  if (format != PointsFormat::csv) return 0;
  std::size_t channels = 0;
  for (const std::string& name : hamilton::read_csv_returns_header(path).extra_names()) {
    const std::string n = lower(name);
    if (n == "nir") channels = 4;
    if ((n == "red" || n == "green" || n == "blue") && channels == 0) channels = 3;
  }
  return channels;
}

class Writer {
 public:
  virtual ~Writer() = default;
  /// n returns: coordinates in the frame, output times, THU95 and TVU95 (two a return, or
  /// null), the chunk (attributes, extra columns).
  virtual void write(hamilton::Threads threads, const Vector3d* xyz, const double* times, const float* uncertainty,
                     const Chunk& c, std::size_t n) = 0;
  virtual void close() = 0;
  virtual std::uint64_t count() const = 0;
};

class LasOutput : public Writer {
 public:
  LasOutput(std::string path, hamilton::LasWriterOptions options, bool geodetic)
      : path_(std::move(path)), options_(std::move(options)), geodetic_(geodetic) {}
  void write(hamilton::Threads threads, const Vector3d* xyz, const double* times, const float* uncertainty,
             const Chunk& c, std::size_t n) override {
    if (!writer_) {  // the offset near the data: the first return's, rounded
      const double step = geodetic_ ? 1.0 : 1000.0;
      if (n > 0) {
        for (int k = 0; k < 3; ++k) options_.offset[k] = std::round(xyz[0][k] / step) * step;
        options_.offset[2] = std::round(xyz[0][2] / 1000.0) * 1000.0;
      }
      writer_ = std::make_unique<hamilton::LasWriter>(path_, options_);
    }
    writer_->write(threads, xyz, times, c.attributes.empty() ? nullptr : c.attributes.data(), uncertainty, n);
  }
  void close() override {
    if (!writer_) writer_ = std::make_unique<hamilton::LasWriter>(path_, options_);
    writer_->close();
  }
  std::uint64_t count() const override { return writer_ ? writer_->count() : 0; }

 private:
  std::string path_;
  hamilton::LasWriterOptions options_;
  bool geodetic_;
  std::unique_ptr<hamilton::LasWriter> writer_;
};

/// Appends the shortest decimal that reads back as v.
template <typename T>
void append_number(std::string& s, T v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  s.append(b, r.ptr);
}

class CsvOutput : public Writer {
 public:
  /// attributes: the input's LAS fields as columns (the first field_count names of
  /// attribute_names), then its colour channels (colour of them: 0, 3 or 4).
  CsvOutput(std::string path, const std::string& header, bool attributes, std::size_t colour)
      : path_(std::move(path)), temporary_(path_ + ".tmp"), attributes_(attributes), colour_(colour) {
    f_ = std::fopen(temporary_.c_str(), "wb");
    if (!f_) fail("cannot write " + temporary_);
    put(header + "\n");
  }
  ~CsvOutput() override {
    if (f_) {
      std::fclose(f_);
      std::remove(temporary_.c_str());
    }
  }
  void write(hamilton::Threads, const Vector3d* xyz, const double* times, const float* uncertainty, const Chunk& c,
             std::size_t n) override {
    text_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        append_number(text_, xyz[i][k]);
        text_ += ',';
      }
      append_number(text_, times[i]);
      if (uncertainty) {
        for (int k = 0; k < 2; ++k) {
          text_ += ',';
          append_number(text_, uncertainty[2 * i + static_cast<std::size_t>(k)]);
        }
      }
      for (std::size_t k = 0; k < c.extra_count; ++k) (text_ += ',') += hamilton::csv_field(c.extra[i * c.extra_count + k]);
      if (attributes_) {
        const LasPoint& a = c.attributes[i];
        const double v[] = {double(a.intensity), double(a.return_number), double(a.number_of_returns),
                            double(a.classification), double(a.scan_angle), double(a.user_data),
                            double(a.point_source_id)};
        for (const double x : v) {
          text_ += ',';
          append_number(text_, x);
        }
        for (std::size_t k = 0; k < colour_; ++k) {
          text_ += ',';
          append_number(text_, a.color[k]);
        }
      }
      text_ += '\n';
    }
    put(text_);
    count_ += n;
  }
  void close() override {
    const bool ok = std::fclose(f_) == 0;
    f_ = nullptr;
    if (!ok || std::rename(temporary_.c_str(), path_.c_str()) != 0) {
      std::remove(temporary_.c_str());
      fail("cannot write " + path_);
    }
  }
  std::uint64_t count() const override { return count_; }

 private:
  void put(const std::string& s) {
    if (std::fwrite(s.data(), 1, s.size(), f_) != s.size()) fail("cannot write " + temporary_);
  }
  std::string path_, temporary_, text_;
  bool attributes_;
  std::size_t colour_;
  std::FILE* f_ = nullptr;
  std::uint64_t count_ = 0;
};

// ---------------------------------------------------------------- the run
struct Run {
  const Options& o;
  hamilton::Threads threads;
  std::optional<hamilton::PoseTrajectory<double>> trajectory;
  hamilton::GeoreferenceParameters<double> g;
  Frame frame;
  int gps_week = -1;
  bool input_adjusted_time = false;  // LAS input with adjusted standard GPS time
  std::unique_ptr<Writer> writer;
  Chunk chunk;
  std::vector<Vector3d> xyz;
  std::vector<double> out_times;
  std::vector<float> out_uncertainty;  // THU95, TVU95 a return (with --uncertainty)
  std::optional<hamilton::UncertaintyBudget> budget;
  std::optional<hamilton::EpochAccuracy> accuracy;  // --smrmsg: per-epoch position and attitude σ
  static constexpr std::size_t block = 2048;
  std::uint64_t read = 0, dropped = 0;
  Progress progress;
  // The chunk being written, on a thread of its own while the next one is read and computed.
  Chunk pending;
  std::vector<Vector3d> pending_xyz;
  std::vector<double> pending_times;
  std::vector<float> pending_uncertainty;
  std::thread writing;
  std::exception_ptr write_error;

  Run(const Options& options, std::uint64_t total)
      : o(options), threads(o.threads ? hamilton::Threads{o.threads} : hamilton::Threads::all()),
        progress(o.progress, total) {}
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;
  ~Run() {
    if (writing.joinable()) writing.join();
  }

  /// Waits for the chunk being written; rethrows the writer's error.
  void finish_writing() {
    if (writing.joinable()) writing.join();
    if (write_error) std::rethrow_exception(std::exchange(write_error, nullptr));
  }
  /// Hands the computed chunk to the writer's thread (after the previous one is written).
  void write_chunk() {
    finish_writing();
    std::swap(pending, chunk);
    std::swap(pending_xyz, xyz);
    std::swap(pending_times, out_times);
    std::swap(pending_uncertainty, out_uncertainty);
    // One thread writes when the threads compute: the writer's own encoding serial (one more
    // thread than --threads runs while it does).
    writing = std::thread([this] {
      try {
        writer->write(hamilton::Threads{1}, pending_xyz.data(), pending_times.data(),
                      budget ? pending_uncertainty.data() : nullptr, pending, pending.size());
      } catch (...) {
        write_error = std::current_exception();
      }
    });
  }

  /// The times of the chunk checked against the trajectory's span: the first outside named, or
  /// (--outside drop) every one outside left out.
  void check_span() {
    if (!trajectory) return;
    const double t0 = trajectory->start_time(), t1 = trajectory->end_time();
    std::size_t kept = 0;
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      const double t = chunk.times[i] + o.time_offset;
      if (t >= t0 && t <= t1) {
        if (kept != i) move_return(i, kept);
        ++kept;
        continue;
      }
      if (!o.drop_outside) {
        fail(o.points + ": return " + std::to_string(chunk.first + i) + " at time " + fixed(chunk.times[i]) +
             " (INS time " + fixed(t) + ") is outside the trajectory's span [" + fixed(t0) + ", " + fixed(t1) +
             "] of " + o.trajectory + " (--outside drop leaves such returns out)");
      }
      ++dropped;
    }
    resize(kept);
  }
  void move_return(std::size_t from, std::size_t to) {
    chunk.times[to] = chunk.times[from];
    chunk.points[to] = chunk.points[from];
    if (!chunk.attributes.empty()) chunk.attributes[to] = chunk.attributes[from];
    for (std::size_t k = 0; k < chunk.extra_count; ++k) {
      chunk.extra[to * chunk.extra_count + k] = std::move(chunk.extra[from * chunk.extra_count + k]);
    }
  }
  void resize(std::size_t n) {
    chunk.times.resize(n);
    chunk.points.resize(n);
    if (!chunk.attributes.empty()) chunk.attributes.resize(n);
    chunk.extra.resize(n * chunk.extra_count);
  }

  /// ECEF of an Optech pulse's return from the pulse's own INS solution.
  Vector3d pulse_ecef(const PulsePose& p, const Vector3d& sensor) const {
    const hamilton::Quaterniond q = hamilton::ned_to_ecef(p.latitude, p.longitude) *
                                    hamilton::from_roll_pitch_heading(p.roll, p.pitch, p.heading);
    return hamilton::to_ecef(Geodetic<double>{p.latitude, p.longitude, p.height}) +
           hamilton::rotate(q, Vector3d(hamilton::rotate(g.boresight, sensor) + g.lever_arm));
  }

  /// THU95 and TVU95 of the chunk's returns [s, s + m) (ECEF positions ecef, UTM grid points
  /// grid when the frame is UTM) into out_uncertainty: the covariance in the local frame at each
  /// return, the horizontal part scaled by the UTM point scale (the grid's own metres).
  void uncertainty(std::size_t s, std::size_t m, const Vector3d* ecef, const hamilton::GridPoint<double>* grid,
                   std::vector<Eigen::Matrix3d>& covariance) {
    if (trajectory) {
      hamilton::return_covariance_enu(*trajectory, g, *budget, chunk.times.data() + s, chunk.points.data() + s, ecef,
                                      m, covariance.data(), accuracy ? &*accuracy : nullptr);
    } else {  // an Optech pulse's own solution: its pose, no rates (the time offset's σ is refused)
      for (std::size_t i = 0; i < m; ++i) {
        const PulsePose& p = chunk.poses[s + i];
        hamilton::ReturnGeometry e;
        e.ned_to_ecef = hamilton::to_rotation_matrix(hamilton::ned_to_ecef(p.latitude, p.longitude));
        e.body_to_ecef = hamilton::ned_to_ecef(p.latitude, p.longitude) *
                         hamilton::from_roll_pitch_heading(p.roll, p.pitch, p.heading);
        e.boresight = g.boresight;
        e.lever_arm = g.lever_arm;
        e.sensor_point = chunk.points[s + i];
        const Geodetic<double> at = hamilton::to_geodetic(ecef[i]);
        hamilton::UncertaintyBudget b = *budget;
        if (accuracy) {
          const Eigen::Matrix<double, 6, 1> sigma = accuracy->sigmas(chunk.times[s + i]);
          b.position_ned = sigma.head<3>();
          b.attitude = sigma.tail<3>();
        }
        covariance[i] = hamilton::ecef_to_enu_covariance(hamilton::return_covariance_ecef(e, b), at.latitude,
                                                         at.longitude);
      }
    }
    for (std::size_t i = 0; i < m; ++i) {
      const hamilton::Uncertainty95 u = hamilton::uncertainty95(covariance[i]);
      const double k = frame.crs == Crs::utm ? grid[i].scale : 1.0;
      out_uncertainty[2 * (s + i)] = static_cast<float>(k * u.horizontal);
      out_uncertainty[2 * (s + i) + 1] = static_cast<float>(u.vertical);
    }
  }

  void flush() {
    const std::uint64_t in_chunk = chunk.size();
    check_span();
    const std::size_t n = chunk.size();
    xyz.resize(n);
    out_times.resize(n);
    if (budget) out_uncertainty.resize(2 * n);
    // Each thread takes whole blocks of 2048 returns through every step, so that the
    // intermediate arrays stay in its cache (to_mapping_frame computes each block as its
    // threaded form does: the same results).
    hamilton::detail::parallel_ranges(threads, n, block, [&](std::size_t first, std::size_t count) {
      std::vector<Vector3d> ecef(block);
      std::vector<Geodetic<double>> geo(block);
      std::vector<hamilton::GridPoint<double>> grid(block);
      std::vector<Eigen::Matrix3d> covariance(budget ? block : 0);
      for (std::size_t s = first; s < first + count; s += block) {
        const std::size_t m = std::min(block, first + count - s);
        if (trajectory) {
          hamilton::to_mapping_frame(*trajectory, g, chunk.times.data() + s, chunk.points.data() + s, m, ecef.data());
        } else {
          for (std::size_t i = 0; i < m; ++i) ecef[i] = pulse_ecef(chunk.poses[s + i], chunk.points[s + i]);
        }
        frame.convert(ecef.data(), m, xyz.data() + s, geo.data(), grid.data());
        if (budget) uncertainty(s, m, ecef.data(), grid.data(), covariance);
        for (std::size_t i = s; i < s + m; ++i) {
          const double t = chunk.times[i] + (trajectory ? o.time_offset : 0.0);
          out_times[i] = gps_week >= 0 ? hamilton::to_adjusted_standard_gps_time(hamilton::gps_seconds(gps_week, t)) : t;
        }
      }
    });
    write_chunk();
    read += in_chunk;
    chunk.clear();
    chunk.extra_count = pending.extra_count;
    chunk.first = read;
    progress.update(read);
  }
  void maybe_flush() {
    if (chunk.size() >= chunk_size) flush();
  }
};

// ---------------------------------------------------------------- readers into the run
/// A CSV attribute column's value as a LAS field (named attribute_names[k]).
void set_attribute(LasPoint& p, std::size_t k, const std::string& text, const std::string& where) {
  double v = 0;
  if (!hamilton::detail::parse_double(text, v) || !hamilton::detail::is_finite(v)) {
    fail(where + ": column " + attribute_names[k] + " is not a number: \"" + text + "\"");
  }
  const double most[] = {65535, 15, 15, 255, 180, 255, 65535, 65535, 65535, 65535, 65535};
  if (k != 4 && (v != std::floor(v) || v < 0 || v > most[k])) {
    fail(where + ": column " + attribute_names[k] + " is not a whole number from 0 to " +
         std::to_string(static_cast<int>(most[k])) + ": \"" + text + "\"");
  }
  switch (k) {
    case 0: p.intensity = static_cast<std::uint16_t>(v); break;
    case 1: p.return_number = static_cast<std::uint8_t>(v); break;
    case 2: p.number_of_returns = static_cast<std::uint8_t>(v); break;
    case 3: p.classification = static_cast<std::uint8_t>(v); break;
    case 4: p.scan_angle = static_cast<float>(std::max(-180.0, std::min(180.0, v))); break;
    case 5: p.user_data = static_cast<std::uint8_t>(v); break;
    case 6: p.point_source_id = static_cast<std::uint16_t>(v); break;
    default: p.color[k - field_count] = static_cast<std::uint16_t>(v); break;
  }
}

void read_binary(Run& run) {
  hamilton::read_binary_returns_blocks(run.o.points, [&](const hamilton::SensorReturn* r, std::size_t n) {
    for (std::size_t done = 0; done < n;) {  // as much of the block as the chunk takes
      const std::size_t at = run.chunk.size(), take = std::min(n - done, chunk_size - at);
      run.chunk.times.resize(at + take);
      run.chunk.points.resize(at + take);
      for (std::size_t i = 0; i < take; ++i) {
        run.chunk.times[at + i] = r[done + i].time;
        run.chunk.points[at + i] = r[done + i].point;
      }
      done += take;
      run.maybe_flush();
    }
  });
}

void read_csv(Run& run, bool las_output) {
  std::vector<std::size_t> attribute_of;  // per extra column: attribute index, or 99
  bool any_attribute = false;
  hamilton::read_csv_returns_blocks(
      run.o.points,
      [&](const hamilton::CsvReturnsHeader& h) {
        for (const std::string& name : h.extra_names()) {
          std::size_t k = 0;
          while (k < attribute_count && lower(name) != attribute_names[k]) ++k;
          attribute_of.push_back(k < attribute_count ? k : 99);
          any_attribute = any_attribute || k < attribute_count;
        }
        if (!las_output) run.chunk.extra_count = h.extra.size();
      },
      [&](const hamilton::SensorReturn* r, const std::string* extra, std::size_t n) {
        const std::size_t e = attribute_of.size();
        for (std::size_t i = 0; i < n; ++i) {
          run.chunk.times.push_back(r[i].time);
          run.chunk.points.push_back(r[i].point);
          if (las_output && any_attribute) {
            LasPoint p;
            for (std::size_t k = 0; k < e; ++k) {
              if (attribute_of[k] != 99) {
                set_attribute(p, attribute_of[k], extra[i * e + k],
                              run.o.points + ", record " + std::to_string(run.read + run.chunk.size() - 1));
              }
            }
            run.chunk.attributes.push_back(p);
          }
          for (std::size_t k = 0; k < run.chunk.extra_count; ++k) run.chunk.extra.push_back(extra[i * e + k]);
          run.maybe_flush();
        }
      });
}

void read_las_points(Run& run) {
  hamilton::read_las_blocks(run.o.points, [&](const hamilton::LasHeader& h, const LasPoint* p, std::size_t n) {
    if (h.adjusted_standard_gps_time() && run.gps_week < 0) {
      fail(run.o.points + " has adjusted standard GPS times: give --gps-week WEEK (the trajectory's GPS week) to "
           "match them to its seconds of week");
    }
    const double week_start = run.gps_week >= 0 ? hamilton::gps_seconds(run.gps_week, 0) : 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = h.adjusted_standard_gps_time()
                           ? hamilton::from_adjusted_standard_gps_time(p[i].gps_time) - week_start
                           : p[i].gps_time;
      run.chunk.times.push_back(t);
      run.chunk.points.push_back(p[i].position);
      run.chunk.attributes.push_back(p[i]);
      run.maybe_flush();
    }
  });
}

void read_csd(Run& run) {
  hamilton::read_optech_csd_blocks(
      run.o.points, [&](const hamilton::OptechCsdHeader&, const hamilton::OptechCsdPulse* p, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
          const std::size_t returns = std::min<std::size_t>(p[i].return_count, 4);
          for (std::size_t k = 0; k < returns; ++k) {
            run.chunk.times.push_back(p[i].time);
            run.chunk.points.push_back(hamilton::optech_sensor_point(p[i].range[k], p[i].scan_angle));
            LasPoint a;
            a.intensity = p[i].intensity[k];
            a.return_number = static_cast<std::uint8_t>(k + 1);
            a.number_of_returns = p[i].return_count;
            a.scan_angle = static_cast<float>(p[i].scan_angle / deg);
            run.chunk.attributes.push_back(a);
            if (!run.trajectory) {
              run.chunk.poses.push_back(PulsePose{p[i].latitude, p[i].longitude, p[i].height, p[i].roll, p[i].pitch,
                                                  p[i].heading});
            }
            run.maybe_flush();
          }
        }
      });
}

// ---------------------------------------------------------------- setting up
std::uint64_t file_size(const std::string& path) {
  std::error_code ec;
  const auto s = std::filesystem::file_size(path, ec);
  return ec ? 0 : static_cast<std::uint64_t>(s);
}

/// The returns the input holds, where its header or size says (0 where it does not: CSV).
std::uint64_t expected_returns(const Options& o) {
  switch (o.format) {
    case PointsFormat::binary: return file_size(o.points) / 32;
    case PointsFormat::las: return hamilton::read_las_header(o.points).point_count;
    case PointsFormat::optech_csd: return hamilton::read_optech_csd_header(o.points).pulse_count;
    case PointsFormat::csv: return 0;
  }
  return 0;
}

int run(const Options& o) {
  const auto dot = o.output.find_last_of('.');
  const std::string ext = dot == std::string::npos ? "" : lower(o.output.substr(dot + 1));
  if (ext != "las" && ext != "csv") throw UsageError("--output: " + o.output + " ends neither in .las nor in .csv");
  std::error_code ec;
  if (std::filesystem::equivalent(o.output, o.points, ec)) throw UsageError("--output is the --points file");

  Run r(o, expected_returns(o));
  double first_latitude = 0, first_longitude = 0;
  if (!o.trajectory.empty()) {
    const std::vector<hamilton::SbetRecord> records = hamilton::read_sbet(o.trajectory);
    if (records.size() < 2) fail(o.trajectory + ": fewer than two records");
    hamilton::PoseOptions<double> po;
    if (o.slerp) {
      po.attitude = hamilton::AttitudeInterpolation::slerp;
      po.position = hamilton::PositionInterpolation::linear;
    }
    r.trajectory.emplace(hamilton::ecef_pose_trajectory(
        records, po,
        o.plus_wander ? hamilton::WanderConvention::platform_plus_wander
                      : hamilton::WanderConvention::platform_minus_wander));
    first_latitude = records.front().latitude;
    first_longitude = records.front().longitude;
  }
  r.gps_week = o.gps_week;
  if (!o.uncertainty.empty()) {
    r.budget = hamilton::read_uncertainty_budget(o.uncertainty);
    if (!o.smrmsg.empty()) r.accuracy.emplace(hamilton::read_smrmsg(o.smrmsg));
    if (o.trajectory.empty() && r.budget->time_offset > 0) {
      throw UsageError("--uncertainty: a time_offset sigma needs --trajectory (the rates of an SBET)");
    }
  }
  if (o.format == PointsFormat::optech_csd) {
    const hamilton::OptechCsdHeader h = hamilton::read_optech_csd_header(o.points);
    if (!o.boresight_given) r.g.boresight = hamilton::optech_boresight(h);
    if (r.gps_week < 0) r.gps_week = h.gps_week;
    if (o.trajectory.empty()) {
      bool got = false;
      hamilton::read_optech_csd_blocks(o.points, [&](const hamilton::OptechCsdHeader&, const hamilton::OptechCsdPulse* p, std::size_t n) {
        if (!got && n > 0) {
          first_latitude = p[0].latitude;
          first_longitude = p[0].longitude;
          got = true;
        }
      });
    }
  }
  if (o.boresight_given) {
    r.g.boresight = hamilton::from_roll_pitch_heading(o.boresight[0] * deg, o.boresight[1] * deg, o.boresight[2] * deg);
  }
  r.g.lever_arm = Vector3d(o.lever_arm[0], o.lever_arm[1], o.lever_arm[2]);
  r.g.time_offset = o.time_offset;

  r.frame.crs = o.crs;
  r.frame.zone = o.zone;
  r.frame.north = o.north;
  if (o.crs == Crs::utm && o.zone == 0) {
    r.frame.zone = hamilton::utm_zone(first_latitude, first_longitude);
    r.frame.north = first_latitude >= 0;
  }
  if (o.crs == Crs::enu) {
    const double lat = o.enu_origin[0] * deg, lon = o.enu_origin[1] * deg;
    r.frame.enu_origin = hamilton::to_ecef(Geodetic<double>{lat, lon, o.enu_origin[2]});
    r.frame.ecef_to_enu = hamilton::to_rotation_matrix(hamilton::enu_to_ecef(lat, lon)).transpose();
  }

  const bool las = ext == "las";
  const bool attributes = o.format == PointsFormat::las || o.format == PointsFormat::optech_csd;
  const std::size_t colour = colour_channels(o.format, o.points);
  if (las) {
    hamilton::LasWriterOptions lo;
    lo.point_format = colour == 4 ? 8 : colour == 3 ? 7 : 6;
    lo.wkt = r.frame.wkt();
    lo.adjusted_standard_gps_time = r.gps_week >= 0;
    lo.generating_software = "hamilton-georeference";
    if (r.budget) {
      lo.extra_fields = {{"thu95", "horizontal uncertainty 95 %, m"}, {"tvu95", "vertical uncertainty 95 %, m"}};
    }
    if (o.crs == Crs::geodetic) lo.scale = Vector3d(1e-8, 1e-8, 0.001);  // degrees: 1.1 mm of latitude
    r.writer = std::make_unique<LasOutput>(o.output, lo, o.crs == Crs::geodetic);
  } else {
    std::string header = o.crs == Crs::geodetic ? "longitude,latitude,height,time" : "x,y,z,time";
    if (r.budget) header += ",thu95,tvu95";
    if (o.format == PointsFormat::csv) {
      for (const std::string& name : hamilton::read_csv_returns_header(o.points).extra_names()) {
        header += "," + hamilton::csv_field(name);
      }
    }
    if (attributes) {
      for (std::size_t k = 0; k < field_count + colour; ++k) header += std::string(",") + attribute_names[k];
    }
    r.writer = std::make_unique<CsvOutput>(o.output, header, attributes, attributes ? colour : 0);
  }

  switch (o.format) {
    case PointsFormat::binary: read_binary(r); break;
    case PointsFormat::csv: read_csv(r, las); break;
    case PointsFormat::las: read_las_points(r); break;
    case PointsFormat::optech_csd: read_csd(r); break;
  }
  r.flush();
  r.finish_writing();
  r.writer->close();
  r.progress.update(r.read, true);
  if (r.dropped > 0) {
    std::fprintf(stderr, "hamilton-georeference: %llu of %llu returns were outside the trajectory's span and left out\n",
                 static_cast<unsigned long long>(r.dropped), static_cast<unsigned long long>(r.read));
  }
  return 0;
}

}  // namespace
}  // namespace georeference

int main(int argc, char** argv) {
  using georeference::UsageError;
  georeference::Options o;
  try {
    o = georeference::parse_options(argc, argv);
    if (o.help) {
      std::fputs(georeference::usage_text, stdout);
      return 0;
    }
    return georeference::run(o);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "hamilton-georeference: %s\nhamilton-georeference --help tells how to call it.\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hamilton-georeference: %s\n", e.what());
    return 1;
  }
}
