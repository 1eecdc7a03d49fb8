// Tests of the program hamilton-georeference, run as a user runs it (std::system, its exit status,
// its stderr, its output files): a synthetic survey (200 Hz SBET with the wander angle drifting,
// returns up to 3.5 km away, boresight, lever arm and time offset, analytic truth) into UTM, ECEF,
// geodetic and a local frame, as CSV and LAS, from binary, CSV and LAS input, on one and two
// threads; PDAL's Optech CSD sample against PDAL's expected first return; and the errors a user
// meets (a truncated SBET, a return outside the trajectory, a malformed LAS or CSV, bad options).
#include <hamilton/geodesy.hpp>
#include <hamilton/gps_time.hpp>
#include <hamilton/las.hpp>
#include <hamilton/optech_csd.hpp>
#include <hamilton/transverse_mercator.hpp>
#include <hamilton/rotation.hpp>
#include <hamilton/sensor_returns.hpp>
#include <hamilton/uncertainty.hpp>

#include <catch2/catch.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <support/synthetic_flight.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef HAMILTON_GEOREFERENCE_PROGRAM
#error "HAMILTON_GEOREFERENCE_PROGRAM must name the program under test"
#endif

namespace fs = std::filesystem;
using Eigen::Vector3d;
using hamilton::Geodetic;

namespace {

const double pi = 3.14159265358979323846;
const double deg = pi / 180;

/// A directory of its own for one test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("hamilton_program_" + std::to_string(std::random_device{}()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// The program's exit status for arguments (its stderr into err, its stdout discarded).
int run(const std::string& arguments, std::string* err = nullptr, const std::string& dir = "") {
  const std::string err_path = (dir.empty() ? fs::temp_directory_path().string() : dir) + "/stderr_" +
                               std::to_string(std::random_device{}()) + ".txt";
  const std::string command =
      std::string("\"") + HAMILTON_GEOREFERENCE_PROGRAM + "\" " + arguments + " > /dev/null 2> \"" + err_path + "\"";
  const int status = std::system(command.c_str());
  std::ifstream in(err_path);
  std::stringstream s;
  s << in.rdbuf();
  if (err) *err = s.str();
  std::remove(err_path.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The numeric rows of a CSV file after its header line (the header into header).
std::vector<std::vector<double>> read_csv(const std::string& path, std::string* header = nullptr) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = line.find(',', start);
      const std::size_t end = comma == std::string::npos ? line.size() : comma;
      double v = 0;
      const auto r = std::from_chars(line.data() + start, line.data() + end, v);
      row.push_back(r.ec == std::errc() ? v : std::nan(""));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    rows.push_back(row);
  }
  return rows;
}

/// The synthetic survey: the flight's SBET, and returns in the sensor frame with their truth.
struct Survey {
  const hamilton_test::Flight flight;
  const hamilton::Quaterniond boresight = hamilton::from_roll_pitch_heading(0.3 * deg, -0.2 * deg, 0.9 * deg);
  const Vector3d lever_arm = Vector3d(0.42, -0.13, 0.27);
  const double time_offset = 0.0021;
  std::vector<double> times;        // sensor time
  std::vector<Vector3d> points;     // sensor frame
  std::vector<Vector3d> truth;      // ECEF

  /// n returns over the flight, ranges 50 m to 3.5 km in every direction below the aircraft.
  explicit Survey(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      const double t = 345600 + 0.5 + 119.0 * static_cast<double>(i) / static_cast<double>(n);
      const double a = 0.9 * std::sin(0.37 * static_cast<double>(i)), b = 0.9 * std::cos(0.53 * static_cast<double>(i));
      const double range = 50 + 3450 * (0.5 + 0.5 * std::sin(0.011 * static_cast<double>(i)));
      const Vector3d p = range * Vector3d(std::sin(a) * std::cos(b), std::sin(b), std::cos(a) * std::cos(b));
      times.push_back(t);
      points.push_back(p);
      const double ti = t + time_offset - 345600;
      truth.push_back(flight.position_ecef(ti) +
                      hamilton::rotate(flight.attitude_ecef(ti), Vector3d(hamilton::rotate(boresight, p) + lever_arm)));
    }
  }
  /// The calibration as the program's options.
  std::string calibration() const {
    const hamilton::RollPitchHeading<double> b = hamilton::to_roll_pitch_heading(boresight);
    char s[300];
    std::snprintf(s, sizeof s, "--boresight %.17g,%.17g,%.17g --lever-arm %.17g,%.17g,%.17g --time-offset %.17g",
                  b.roll / deg, b.pitch / deg, b.heading / deg, lever_arm.x(), lever_arm.y(), lever_arm.z(),
                  time_offset);
    return s;
  }
  void write_sbet(const std::string& path, int first = 0, int last = 24000) const {
    std::ofstream out(path, std::ios::binary);
    for (int i = first; i <= last; ++i) {
      const hamilton::SbetRecord r = flight.record(i / 200.0);
      const double v[17] = {r.time, r.latitude, r.longitude, r.height, r.velocity.x(), r.velocity.y(), r.velocity.z(),
                            r.roll, r.pitch, r.heading, r.wander, 0, 0, 0, 0, 0, 0};
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  }
  /// Writes dir/flight.sbet and dir/returns.bin; the program's options that name them.
  std::string write_files(const TempDir& dir) const {
    write_sbet(dir / "flight.sbet");
    write_binary(dir / "returns.bin");
    return "--trajectory " + dir / "flight.sbet" + " --points " + dir / "returns.bin";
  }
  /// Writes dir/flight.sbet; the program's options for it, the calibration and no progress bar
  /// (the returns left to name).
  std::string write_trajectory(const TempDir& dir) const {
    write_sbet(dir / "flight.sbet");
    return "--trajectory " + dir / "flight.sbet" + " " + calibration() + " --no-progress";
  }
  void write_binary(const std::string& path) const {
    std::ofstream out(path, std::ios::binary);
    for (std::size_t i = 0; i < times.size(); ++i) {
      const double v[4] = {times[i], points[i].x(), points[i].y(), points[i].z()};
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  }
  /// Metres between a geodetic output row (longitude, latitude in degrees; height) and truth i.
  double geodetic_error(const std::vector<double>& row, std::size_t i) const {
    const Vector3d x = hamilton::to_ecef(Geodetic<double>{row[1] * deg, row[0] * deg, row[2]});
    return (x - truth[i]).norm();
  }
};

/// The worst error of an output CSV in frame crs against the survey's truth (metres).
double worst_error(const Survey& s, const std::string& csv, const std::string& crs) {
  const std::vector<std::vector<double>> rows = read_csv(csv);
  REQUIRE(rows.size() == s.times.size());
  double worst = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    double e = 0;
    if (crs == "ecef") {
      e = (Vector3d(rows[i][0], rows[i][1], rows[i][2]) - s.truth[i]).norm();
    } else if (crs == "geodetic") {
      e = s.geodetic_error(rows[i], i);
    } else {  // utm:32N, against the scalar projection of the truth
      const Geodetic<double> g = hamilton::to_geodetic(s.truth[i]);
      const hamilton::GridPoint<double> u = hamilton::utm_forward(g, 32, true);
      e = (Vector3d(rows[i][0], rows[i][1], rows[i][2]) - Vector3d(u.easting, u.northing, g.height)).norm();
    }
    worst = std::max(worst, e);
  }
  return worst;
}

}  // namespace

TEST_CASE("hamilton-georeference: a synthetic survey within 1 mm (spline) and 5 mm (slerp) of the truth in UTM, "
          "ECEF and geodetic coordinates",
          "[program]") {
  TempDir dir;
  const Survey s(200000);
  const std::string base = s.write_files(dir) + " " + s.calibration() + " --no-progress";
  for (const std::string interpolation : {"spline", "slerp"}) {
    const double bar = interpolation == std::string("spline") ? 1e-3 : 5e-3;
    for (const std::string crs : {"ecef", "utm", "geodetic"}) {
      const std::string out = dir / (crs + "_" + interpolation + ".csv");
      std::string err;
      REQUIRE(run(base + " --interpolation " + interpolation + " --crs " + crs + " --output " + out, &err) == 0);
      CHECK(err.empty());
      const double worst = worst_error(s, out, crs == "utm" ? "utm:32N" : crs);
      INFO(interpolation << ", " << crs << ": worst " << worst * 1e3 << " mm");
      CHECK(worst <= bar);
      if (interpolation == std::string("spline")) CHECK(worst <= 1e-5);  // measured: 8e-9 m
    }
  }
}

TEST_CASE("hamilton-georeference: LAS output, coordinates within 1 mm of the CSV's, adjusted GPS time within 1 us, "
          "the CRS record",
          "[program]") {
  TempDir dir;
  const Survey s(50000);
  const std::string base = s.write_files(dir) + " " + s.calibration() + " --gps-week 2345 --no-progress";
  for (const std::string crs : {"utm", "ecef", "geodetic", "enu:47,11,0"}) {
    INFO("--crs " << crs);
    REQUIRE(run(base + " --crs " + crs + " --output " + dir / "out.csv") == 0);
    REQUIRE(run(base + " --crs " + crs + " --output " + dir / "out.las") == 0);
    const std::vector<std::vector<double>> rows = read_csv(dir / "out.csv");
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> points = hamilton::read_las(dir / "out.las", &h);
    REQUIRE(points.size() == rows.size());
    CHECK(h.version_minor == 4);
    CHECK(h.point_format == 6);
    CHECK(h.adjusted_standard_gps_time());
    CHECK((h.global_encoding & 16) != 0);
    const std::string wkt = h.wkt();
    if (crs == "utm") CHECK(wkt.find("WGS 84 / UTM zone 32N") != std::string::npos);
    if (crs == "utm") CHECK(wkt.find("\"32632\"") != std::string::npos);
    if (crs == "ecef") CHECK(wkt.find("\"4978\"") != std::string::npos);
    if (crs == "geodetic") CHECK(wkt.find("\"4326\"") != std::string::npos);
    CHECK(!wkt.empty());
    const bool degrees = crs == "geodetic";
    double worst = 0, worst_time = 0;
    Vector3d lo = Vector3d::Constant(1e300), hi = Vector3d::Constant(-1e300);
    for (std::size_t i = 0; i < points.size(); ++i) {
      Vector3d d = points[i].position - Vector3d(rows[i][0], rows[i][1], rows[i][2]);
      if (degrees) d = Vector3d(d.x() * deg * 6.4e6, d.y() * deg * 6.4e6, d.z());  // upper bounds of metres a degree
      worst = std::max(worst, d.cwiseAbs().maxCoeff());
      const long double expected = 604800.0L * 2345 + static_cast<long double>(s.times[i]) +
                                   static_cast<long double>(s.time_offset) - 1e9L;
      worst_time = std::max(worst_time, static_cast<double>(std::abs(static_cast<long double>(points[i].gps_time) - expected)));
      CHECK(rows[i][3] == points[i].gps_time);
      lo = lo.cwiseMin(points[i].position);
      hi = hi.cwiseMax(points[i].position);
    }
    INFO("LAS against CSV: " << worst * 1e3 << " mm, time " << worst_time * 1e6 << " us");
    CHECK(worst <= (degrees ? 2.0e-3 : 1.0e-3));  // half the 1 mm scale (1.1 mm of latitude in degrees), and rounding
    CHECK(worst_time <= 1e-6);
    CHECK(h.point_count == points.size());
    CHECK(h.points_by_return[0] == points.size());
    CHECK((h.min - lo).cwiseAbs().maxCoeff() == 0);
    CHECK((h.max - hi).cwiseAbs().maxCoeff() == 0);
  }
}

TEST_CASE("hamilton-georeference: one thread and two write the same bytes, CSV and LAS input give the binary "
          "input's results",
          "[program]") {
  TempDir dir;
  const Survey s(300000);
  const std::string base = s.write_trajectory(dir);
  s.write_binary(dir / "returns.bin");
  REQUIRE(run(base + " --points " + dir / "returns.bin" + " --threads 1 --output " + dir / "one.las") == 0);
  REQUIRE(run(base + " --points " + dir / "returns.bin" + " --threads 2 --output " + dir / "two.las") == 0);
  const auto bytes = [](const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(bytes(dir / "one.las").size() > 300000 * 30);
  CHECK(bytes(dir / "one.las") == bytes(dir / "two.las"));

  // The same returns as CSV (shortest round-trip decimals, so the same doubles) with an extra
  // column, and as LAS (sensor coordinates at 0.1 mm, read back for the binary reference).
  {
    std::ofstream csv(dir / "returns.csv");
    csv << "x, Y ,z,time,note\n";
    char b[200];
    for (std::size_t i = 0; i < s.times.size(); ++i) {
      std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g,n%zu\r\n", s.points[i].x(), s.points[i].y(), s.points[i].z(),
                    s.times[i], i);
      csv << b;
    }
  }
  REQUIRE(run(base + " --points " + dir / "returns.csv" + " --output " + dir / "from_csv.csv") == 0);
  REQUIRE(run(base + " --points " + dir / "returns.bin" + " --output " + dir / "from_bin.csv") == 0);
  std::string header;
  const auto from_csv = read_csv(dir / "from_csv.csv", &header);
  const auto from_bin = read_csv(dir / "from_bin.csv");
  CHECK(header == "x,y,z,time,note");
  REQUIRE(from_csv.size() == from_bin.size());
  bool same = true;
  for (std::size_t i = 0; i < from_csv.size(); ++i) {
    for (int k = 0; k < 4; ++k) same = same && from_csv[i][static_cast<std::size_t>(k)] == from_bin[i][static_cast<std::size_t>(k)];
  }
  CHECK(same);
  {
    std::ifstream in(dir / "from_csv.csv");
    std::string line;
    std::getline(in, line);
    std::getline(in, line);
    CHECK(line.substr(line.rfind(',') + 1) == "n0");  // the extra column carried through
  }
  {
    hamilton::LasWriterOptions o;
    o.scale = Vector3d::Constant(1e-4);
    hamilton::LasWriter w(dir / "returns.las", o);
    std::vector<hamilton::LasPoint> p(s.times.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      p[i].position = s.points[i];
      p[i].gps_time = s.times[i];
      p[i].intensity = static_cast<std::uint16_t>(i % 4096);
      p[i].classification = 2;
    }
    w.write(p.data(), p.size());
    w.close();
  }
  const std::vector<hamilton::LasPoint> sensor = hamilton::read_las(dir / "returns.las");
  {
    std::ofstream out(dir / "rounded.bin", std::ios::binary);
    for (const hamilton::LasPoint& p : sensor) {
      const double v[4] = {p.gps_time, p.position.x(), p.position.y(), p.position.z()};
      out.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  }
  REQUIRE(run(base + " --points " + dir / "returns.las" + " --output " + dir / "from_las.las") == 0);
  REQUIRE(run(base + " --points " + dir / "rounded.bin" + " --output " + dir / "rounded.las") == 0);
  const std::vector<hamilton::LasPoint> a = hamilton::read_las(dir / "from_las.las");
  const std::vector<hamilton::LasPoint> b = hamilton::read_las(dir / "rounded.las");
  REQUIRE(a.size() == b.size());
  bool equal = true, carried = true;
  for (std::size_t i = 0; i < a.size(); ++i) {
    equal = equal && a[i].position == b[i].position && a[i].gps_time == b[i].gps_time;
    carried = carried && a[i].intensity == i % 4096 && a[i].classification == 2;
  }
  CHECK(equal);
  CHECK(carried);
}

TEST_CASE("hamilton-georeference: the input's colour carried (RGB: LAS format 7, with near infrared: 8), in LAS "
          "and CSV output",
          "[program]") {
  TempDir dir;
  const Survey s(20000);
  const std::string base = s.write_trajectory(dir);
  const auto colour_of = [](std::size_t i, std::size_t k) { return static_cast<std::uint16_t>((i * 7919 + k * 4099) % 65536); };
  for (const std::uint8_t format : {std::uint8_t(6), std::uint8_t(7), std::uint8_t(8)}) {
    INFO("input format " << int(format));
    hamilton::LasWriterOptions o;
    o.scale = Vector3d::Constant(1e-4);
    o.point_format = format;
    std::vector<hamilton::LasPoint> p(s.times.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      p[i].position = s.points[i];
      p[i].gps_time = s.times[i];
      for (std::size_t k = 0; k < 4; ++k) p[i].color[k] = colour_of(i, k);
    }
    {
      hamilton::LasWriter w(dir / "in.las", o);
      w.write(p.data(), p.size());
      w.close();
    }
    REQUIRE(run(base + " --points " + dir / "in.las" + " --output " + dir / "out.las") == 0);
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> out = hamilton::read_las(dir / "out.las", &h);
    CHECK(h.point_format == format);
    REQUIRE(out.size() == p.size());
    const std::size_t channels = format == 8 ? 4 : format == 7 ? 3 : 0;
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      for (std::size_t k = 0; k < 4; ++k) wrong += out[i].color[k] != (k < channels ? colour_of(i, k) : 0);
    }
    CHECK(wrong == 0);
    // CSV output: the colour's columns after the other fields.
    REQUIRE(run(base + " --points " + dir / "in.las" + " --output " + dir / "out.csv") == 0);
    std::string header;
    const auto rows = read_csv(dir / "out.csv", &header);
    const std::string names[] = {"", "", "", ",red,green,blue", ",red,green,blue,nir"};
    CHECK(header == "x,y,z,time,intensity,return_number,number_of_returns,classification,scan_angle,user_data,"
                    "point_source_id" + names[channels]);
    REQUIRE(rows.size() == p.size());
    wrong = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      REQUIRE(rows[i].size() == 11 + channels);
      for (std::size_t k = 0; k < channels; ++k) wrong += rows[i][11 + k] != colour_of(i, k);
    }
    CHECK(wrong == 0);
  }
  // CSV input with colour columns: format 7 (red, green, blue), 8 with nir.
  for (const bool nir : {false, true}) {
    INFO("nir column: " << nir);
    {
      std::ofstream csv(dir / "in.csv");
      csv << "time,x,y,z,Blue,red,green" << (nir ? ",NIR" : "") << "\n";
      char b[300];
      for (std::size_t i = 0; i < s.times.size(); ++i) {
        std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g,%d,%d,%d", s.times[i], s.points[i].x(), s.points[i].y(),
                      s.points[i].z(), colour_of(i, 2), colour_of(i, 0), colour_of(i, 1));
        csv << b;
        if (nir) csv << ',' << colour_of(i, 3);
        csv << "\n";
      }
    }
    REQUIRE(run(base + " --points " + dir / "in.csv" + " --output " + dir / "csv.las") == 0);
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> out = hamilton::read_las(dir / "csv.las", &h);
    CHECK(h.point_format == (nir ? 8 : 7));
    REQUIRE(out.size() == s.times.size());
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < out.size(); ++i) {
      for (std::size_t k = 0; k < 4; ++k) wrong += out[i].color[k] != (k < 3 || nir ? colour_of(i, k) : 0);
    }
    CHECK(wrong == 0);
  }
  // A legacy format with colour: PDAL's LAS 1.2 format 3 file, its records' coordinates and
  // times moved into the survey (the colour bytes kept), gives format 7 with PDAL's colours.
  {
    const std::string pdal = std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/las/1.2-with-color.las";
    std::vector<hamilton::LasPoint> expected = hamilton::read_las(pdal);
    std::ifstream in(pdal, std::ios::binary);
    std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint32_t offset = 0;
    std::memcpy(&offset, b.data() + 96, 4);
    REQUIRE(b[104] == 3);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      char* r = &b[offset + 34 * i];
      const std::int32_t xyz[3] = {static_cast<std::int32_t>(100 * (i % 50)), 0, 50000};  // 0.01 m counts
      const double t = 345600.5 + 0.05 * static_cast<double>(i);
      std::memcpy(r, xyz, sizeof xyz);
      std::memcpy(r + 20, &t, 8);
    }
    std::ofstream(dir / "legacy.las", std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
    REQUIRE(run(base + " --points " + dir / "legacy.las" + " --output " + dir / "legacy_out.las") == 0);
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> out = hamilton::read_las(dir / "legacy_out.las", &h);
    CHECK(h.point_format == 7);
    REQUIRE(out.size() == expected.size());
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < out.size(); ++i) wrong += out[i].color != expected[i].color;
    CHECK(wrong == 0);
    CHECK(expected[0].color == std::array<std::uint16_t, 4>{68, 77, 88, 0});  // PDAL's first point's colour
  }
}

TEST_CASE("hamilton-georeference: CSV input quoted as R's write.csv writes it, its text columns quoted again in CSV "
          "output where they need it",
          "[program]") {
  TempDir dir;
  const Survey s(2000);
  const std::string base = s.write_trajectory(dir);
  s.write_binary(dir / "returns.bin");
  {
    std::ofstream csv(dir / "quoted.csv");
    csv << "\"time\",\"x\",\"y\",\"z\",\"site, line\",\"intensity\"\n";
    char b[300];
    for (std::size_t i = 0; i < s.times.size(); ++i) {
      std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g,\"A, \"\"%zu\"\"\",\"%zu\"\n", s.times[i], s.points[i].x(),
                    s.points[i].y(), s.points[i].z(), i, i % 1000);
      csv << b;
    }
  }
  REQUIRE(run(base + " --points " + dir / "quoted.csv" + " --output " + dir / "quoted_out.csv") == 0);
  REQUIRE(run(base + " --points " + dir / "returns.bin" + " --output " + dir / "bin_out.csv") == 0);
  // The output is CSV that the program's own reader takes: its text column read back as given.
  hamilton::CsvReturnsHeader h;
  std::vector<std::string> text;
  std::vector<hamilton::SensorReturn> back;
  {
    std::ifstream in(dir / "quoted_out.csv");
    std::string header;
    std::getline(in, header);
    CHECK(header == "x,y,z,time,\"site, line\",intensity");
  }
  hamilton::read_csv_returns_blocks(
      dir / "quoted_out.csv", [&](const hamilton::CsvReturnsHeader& got) { h = got; },
      [&](const hamilton::SensorReturn* r, const std::string* e, std::size_t n) {
        back.insert(back.end(), r, r + n);
        text.insert(text.end(), e, e + 2 * n);
      });
  CHECK(h.extra_names() == std::vector<std::string>{"site, line", "intensity"});
  const auto reference = read_csv(dir / "bin_out.csv");
  REQUIRE(back.size() == reference.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < back.size(); ++i) {
    wrong += text[2 * i] != "A, \"" + std::to_string(i) + "\"" || text[2 * i + 1] != std::to_string(i % 1000);
    wrong += back[i].point != Vector3d(reference[i][0], reference[i][1], reference[i][2]) || back[i].time != reference[i][3];
  }
  CHECK(wrong == 0);
  // To LAS, the quoted intensity column fills the intensity field.
  REQUIRE(run(base + " --points " + dir / "quoted.csv" + " --output " + dir / "quoted.las") == 0);
  const std::vector<hamilton::LasPoint> las = hamilton::read_las(dir / "quoted.las");
  REQUIRE(las.size() == s.times.size());
  wrong = 0;
  for (std::size_t i = 0; i < las.size(); ++i) wrong += las[i].intensity != i % 1000;
  CHECK(wrong == 0);
}

TEST_CASE("hamilton-georeference: memory bounded whatever the input's size (3e6 returns, peak below 256 MB)",
          "[program]") {
  // 96 MB of returns in, 90 MB of LAS out: read whole, they alone would pass the bar the
  // program's chunks keep it under (56 MB measured in a Release build). Under AddressSanitizer,
  // whose shadow memory adds its own, only the run is checked.
  TempDir dir;
  const Survey s(1000);
  s.write_sbet(dir / "flight.sbet");
  {
    std::ofstream out(dir / "many.bin", std::ios::binary);
    std::vector<double> block;
    const std::size_t n = 3000000;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = 345600 + 1 + 118.0 * static_cast<double>(i) / static_cast<double>(n);
      block.insert(block.end(), {t, 0.0, 300.0 * std::sin(0.001 * static_cast<double>(i)), 1400.0});
      if (block.size() == 4 * 65536 || i + 1 == n) {
        out.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(block.size() * sizeof(double)));
        block.clear();
      }
    }
  }
  rusage before{};
  getrusage(RUSAGE_CHILDREN, &before);
  REQUIRE(run("--trajectory " + dir / "flight.sbet" + " --points " + dir / "many.bin" + " --no-progress --output " +
              dir / "many.las") == 0);
  rusage after{};
  getrusage(RUSAGE_CHILDREN, &after);
  CHECK(hamilton::read_las_header(dir / "many.las").point_count == 3000000);
  const double peak_mb = static_cast<double>(after.ru_maxrss) / 1024.0;
  INFO("peak resident memory of the program: " << peak_mb << " MB (the largest child so far: " << before.ru_maxrss / 1024
                                                << " MB before)");
#if defined(__SANITIZE_ADDRESS__)
  CHECK(peak_mb > 0);
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  CHECK(peak_mb > 0);
#else
  CHECK(peak_mb <= 256);
#endif
#else
  CHECK(peak_mb <= 256);
#endif
}

TEST_CASE("hamilton-georeference --uncertainty: THU95 and TVU95 within 2 % of an independent linearisation, in CSV "
          "and as LAS extra bytes",
          "[program][uncertainty]") {
  // The budget of docs/uncertainty.md, with a time offset's σ too; the reference differentiates
  // the survey's analytic truth numerically (central differences of each input of the equation,
  // written here on the flight's closed form), not hamilton's Jacobian.
  TempDir dir;
  const Survey s(2000);
  const std::string files = s.write_files(dir);
  std::ofstream(dir / "budget.txt") << "position_north = 0.05\nposition_east = 0.05\nposition_down = 0.10\n"
                                       "roll = 0.0025\npitch = 0.0025\nheading = 0.003\nboresight_roll = 0.001\n"
                                       "boresight_pitch = 0.001\nboresight_yaw = 0.004\nlever_arm_x = 0.02\n"
                                       "lever_arm_y = 0.02\nlever_arm_z = 0.02\nrange = 0.02\nscan_angle = 0.001\n"
                                       "time_offset = 0.0002\n";
  const std::string base =
      files + " " + s.calibration() + " --crs ecef --no-progress --uncertainty " + dir / "budget.txt";
  std::string err;
  REQUIRE(run(base + " --output " + dir / "u.csv", &err) == 0);
  REQUIRE(run(base + " --output " + dir / "u.las") == 0);
  std::string header;
  const auto rows = read_csv(dir / "u.csv", &header);
  CHECK(header == "x,y,z,time,thu95,tvu95");
  REQUIRE(rows.size() == s.times.size());
  const double sigma[15] = {0.05, 0.05, 0.10, 0.0025 * deg, 0.0025 * deg, 0.003 * deg, 0.001 * deg, 0.001 * deg,
                            0.004 * deg, 0.02, 0.02, 0.02, 0.0002, 0.02, 0.001 * deg};
  const double step[15] = {1e-3, 1e-3, 1e-3, 1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-7, 1e-3, 1e-3, 1e-3, 1e-6, 1e-3, 1e-7};
  const hamilton::RollPitchHeading<double> bs = hamilton::to_roll_pitch_heading(s.boresight);
  const auto truth = [&](std::size_t i, int k, double e) {  // input k perturbed by e
    double d[15] = {};
    d[k] = e;
    const double ti = s.times[i] + s.time_offset + d[12] - 345600;
    const hamilton_test::Flight& f = s.flight;
    const hamilton::Quaterniond ne = hamilton::ned_to_ecef(f.lat(ti), f.lon(ti));
    const hamilton::Quaterniond q =
        ne * hamilton::from_roll_pitch_heading(f.roll(ti) + d[3], f.pitch(ti) + d[4], f.heading(ti) + d[5]);
    const hamilton::Quaterniond b = hamilton::from_roll_pitch_heading(bs.roll + d[6], bs.pitch + d[7], bs.heading + d[8]);
    const Vector3d p0 = s.points[i];
    const Vector3d p = hamilton::rotate(hamilton::from_axis_angle(Vector3d::UnitX(), d[14]), Vector3d(p0 * (1 + d[13] / p0.norm())));
    return Vector3d(f.position_ecef(ti) + hamilton::rotate(ne, Vector3d(d[0], d[1], d[2])) +
                    hamilton::rotate(q, Vector3d(hamilton::rotate(b, p) + s.lever_arm + Vector3d(d[9], d[10], d[11]))));
  };
  double worst_h = 0, worst_v = 0;
  for (std::size_t i = 0; i < rows.size(); i += 5) {
    const hamilton::Geodetic<double> at = hamilton::to_geodetic(s.truth[i]);
    const Eigen::Matrix3d M = hamilton::to_rotation_matrix(hamilton::enu_to_ecef(at.latitude, at.longitude)).transpose();
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 15; ++k) {
      const Vector3d j = M * (truth(i, k, step[k]) - truth(i, k, -step[k])) / (2 * step[k]);
      c += sigma[k] * sigma[k] * j * j.transpose();
    }
    const double thu = 1.7308 * std::sqrt(c(0, 0) + c(1, 1)), tvu = 1.96 * std::sqrt(c(2, 2));
    worst_h = std::max(worst_h, std::abs(rows[i][4] / thu - 1));
    worst_v = std::max(worst_v, std::abs(rows[i][5] / tvu - 1));
  }
  INFO("THU95 within " << worst_h * 100 << " %, TVU95 within " << worst_v * 100 << " % of the numerical linearisation");
  CHECK(worst_h <= 0.02);
  CHECK(worst_v <= 0.02);
  // The LAS file: the same values as float extra bytes after the 30 bytes of format 6, named.
  hamilton::LasHeader h;
  const std::vector<hamilton::LasPoint> points = hamilton::read_las(dir / "u.las", &h);
  REQUIRE(points.size() == rows.size());
  CHECK(h.record_length == 38);
  bool named = false;
  for (const hamilton::LasVlr& v : h.vlrs) {
    named = named || (v.user_id == "LASF_Spec" && v.record_id == 4 && v.data.size() == 384 &&
                      std::string(v.data.data() + 4) == "thu95" && std::string(v.data.data() + 196) == "tvu95");
  }
  CHECK(named);
  std::ifstream in(dir / "u.las", std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  bool same = true;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    float thu = 0, tvu = 0;
    std::memcpy(&thu, bytes.data() + h.offset_to_points + 38 * i + 30, 4);
    std::memcpy(&tvu, bytes.data() + h.offset_to_points + 38 * i + 34, 4);
    same = same && thu == static_cast<float>(rows[i][4]) && tvu == static_cast<float>(rows[i][5]);
  }
  CHECK(same);
  // --smrmsg: the position and attitude σ per epoch. An smrmsg file of the budget's own values
  // (0.0025° = 0.15 arc-minutes, 0.003° = 0.18) gives the budget's result; twice those, more.
  for (const double scale : {1.0, 2.0}) {
    std::ofstream out(dir / "accuracy.smrmsg", std::ios::binary);
    for (int i = 0; i <= 120; ++i) {
      const double r[10] = {345600.0 + i, 0.05 * scale, 0.05 * scale, 0.10 * scale, 0.01, 0.01, 0.01,
                            0.15 * scale, 0.15 * scale, 0.18 * scale};
      out.write(reinterpret_cast<const char*>(r), sizeof r);
    }
    out.close();
    REQUIRE(run(base + " --smrmsg " + dir / "accuracy.smrmsg" + " --output " + dir / "e.csv") == 0);
    const auto epoch_rows = read_csv(dir / "e.csv");
    REQUIRE(epoch_rows.size() == rows.size());
    double worst = 0, least_ratio = 1e300;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      worst = std::max(worst, std::abs(epoch_rows[i][4] / rows[i][4] - 1));
      least_ratio = std::min(least_ratio, epoch_rows[i][4] / rows[i][4]);
    }
    INFO("smrmsg scaled by " << scale << ": THU95 against the budget's, worst " << worst << ", least ratio "
                             << least_ratio);
    if (scale == 1.0) CHECK(worst <= 1e-6);
    if (scale == 2.0) CHECK(least_ratio >= 1.2);
  }
  CHECK(run(base.substr(0, base.find(" --uncertainty")) + " --smrmsg x.smrmsg --output " + dir / "n.csv", &err) == 2);
  CHECK(err.find("--smrmsg needs --uncertainty") != std::string::npos);
  // A bad budget: named by its line, exit 1, no output.
  std::ofstream(dir / "bad.txt") << "range = 0.02\nscan_angel = 0.001\n";
  CHECK(run(files + " --uncertainty " + dir / "bad.txt" + " --output " + dir / "bad.csv",
            &err) == 1);
  CHECK(err.find("line 2: unknown key \"scan_angel\"") != std::string::npos);
  CHECK(!fs::exists(dir / "bad.csv"));
}

TEST_CASE("hamilton-georeference: PDAL's Optech CSD sample, the first return within 2 cm of PDAL's first-order "
          "value, which this test reproduces",
          "[program]") {
  TempDir dir;
  const std::string csd = std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/optech/sample.csd";
  std::string err;
  REQUIRE(run("--points " + csd + " --crs geodetic --no-progress --output " + dir / "csd.csv", &err) == 0);
  CHECK(err.empty());
  const std::vector<std::vector<double>> rows = read_csv(dir / "csd.csv");
  // PDAL's OptechReaderTest.cpp: point 0 at -82.554028877408555°, 36.534611447321907°, 344.80889224602356 m.
  const Vector3d pdal = hamilton::to_ecef(Geodetic<double>{36.534611447321907 * deg, -82.554028877408555 * deg, 344.80889224602356});
  REQUIRE(rows.size() >= 1000);
  const Vector3d ours = hamilton::to_ecef(Geodetic<double>{rows[0][1] * deg, rows[0][0] * deg, rows[0][2]});
  const double difference = (ours - pdal).norm();
  INFO("rigorous against PDAL's first-order update: " << difference * 100 << " cm");
  CHECK(difference <= 0.02);
  CHECK(difference >= 0.005);  // the first-order update's error at 827 m range, not rounding
  CHECK(rows[0][3] == 575644.74484563898 + 604800.0 * 1660 - 1e9);  // the file's GPS week: adjusted time

  // PDAL's method, written here from its description: the pulse rotated into east-north-up by the
  // Optech matrices, then added to the position as Δλ = e / (N cos φ), Δφ = n / M, Δh = u. It gives
  // PDAL's expected value, so the difference above is the method's, not the reading's.
  hamilton::OptechCsdHeader h;
  const std::vector<hamilton::OptechCsdPulse> pulses = hamilton::read_optech_csd(csd, &h);
  const hamilton::OptechCsdPulse& p = pulses[0];
  const Vector3d ned = hamilton::rotate(
      hamilton::from_roll_pitch_heading<double>(p.roll, p.pitch, p.heading),
      Vector3d(hamilton::rotate(hamilton::optech_boresight(h), hamilton::optech_sensor_point(p.range[0], p.scan_angle))));
  const double a = 6378137, f = 1 / 298.257223563, e2 = f * (2 - f);
  const double w = std::sqrt(1 - e2 * std::sin(p.latitude) * std::sin(p.latitude));
  const double n_radius = a / w, m_radius = a * (1 - e2) / (w * w * w);
  const double lon = (p.longitude + ned.y() / (n_radius * std::cos(p.latitude))) / deg;
  const double lat = (p.latitude + ned.x() / m_radius) / deg;
  const double height = p.height - ned.z();
  CHECK(std::abs(lon - -82.554028877408555) <= 1e-10);
  CHECK(std::abs(lat - 36.534611447321907) <= 1e-10);
  CHECK(std::abs(height - 344.80889224602356) <= 1e-6);
  CHECK(h.gps_week == 1660);
  CHECK(h.pulse_count == 1000);
  CHECK(std::abs(p.range[0] - 827.356689453125) <= 1e-9);
}

TEST_CASE("hamilton-georeference: a bad input is a non-zero exit naming the file and the record, and leaves no output",
          "[program]") {
  TempDir dir;
  const Survey s(1000);
  s.write_sbet(dir / "flight.sbet", 0, 2000);  // 10 s: the later returns are outside
  s.write_binary(dir / "returns.bin");
  const std::string out = dir / "out.las";
  std::string err;

  // A truncated SBET: one byte short.
  s.write_sbet(dir / "short.sbet");
  fs::resize_file(dir / "short.sbet", fs::file_size(dir / "short.sbet") - 1);
  CHECK(run("--trajectory " + dir / "short.sbet" + " --points " + dir / "returns.bin" + " --output " + out, &err) == 1);
  CHECK(err.find("short.sbet") != std::string::npos);
  CHECK(!fs::exists(out));
  CHECK(!fs::exists(out + ".tmp"));

  // A return outside the span: fail names its index and time; drop writes the rest and says so.
  CHECK(run("--trajectory " + dir / "flight.sbet" + " --points " + dir / "returns.bin" + " --output " + out, &err) == 1);
  CHECK(err.find("return 80 ") != std::string::npos);  // the first past 10 s: 0.5 + 0.119 i > 10
  CHECK(err.find("outside the trajectory") != std::string::npos);
  CHECK(!fs::exists(out));
  CHECK(!fs::exists(out + ".tmp"));
  REQUIRE(run("--trajectory " + dir / "flight.sbet" + " --points " + dir / "returns.bin" + " --outside drop --output " +
                  out, &err) == 0);
  CHECK(err.find("920 of 1000 returns") != std::string::npos);
  CHECK(hamilton::read_las(out).size() == 80);
  fs::remove(out);

  // A LAS whose header size is wrong.
  {
    hamilton::LasWriter w(dir / "bad.las", hamilton::LasWriterOptions());
    hamilton::LasPoint p;
    w.write(&p, 1);
    w.close();
    std::fstream f(dir / "bad.las", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(94);
    const char size[2] = {10, 0};
    f.write(size, 2);
  }
  CHECK(run("--trajectory " + dir / "flight.sbet" + " --points " + dir / "bad.las" + " --output " + out, &err) == 1);
  CHECK(err.find("bad.las") != std::string::npos);
  CHECK(!fs::exists(out));

  // A CSV line that does not parse, named by its line.
  {
    std::ofstream csv(dir / "bad.csv");
    csv << "time,x,y,z\n345601,1,2,3\n345601.1,1,2x,3\n";
  }
  CHECK(run("--trajectory " + dir / "flight.sbet" + " --points " + dir / "bad.csv" + " --output " + out, &err) == 1);
  CHECK(err.find("bad.csv") != std::string::npos);
  CHECK(err.find("line 3") != std::string::npos);
  CHECK(!fs::exists(out));

  // A binary file that is not whole records.
  fs::copy_file(dir / "returns.bin", dir / "cut.bin");
  fs::resize_file(dir / "cut.bin", 32 * 10 + 5);
  CHECK(run("--trajectory " + dir / "flight.sbet" + " --points " + dir / "cut.bin" + " --output " + out, &err) == 1);
  CHECK(err.find("cut.bin") != std::string::npos);
  CHECK(!fs::exists(out));

  // Options: unknown, malformed, missing; a configuration file's bad line named.
  CHECK(run("--points " + dir / "returns.bin" + " --output " + out, &err) == 2);
  CHECK(err.find("--trajectory") != std::string::npos);
  CHECK(run("--trajectory x --points y --output z.las --boresight 1,2", &err) == 2);
  CHECK(err.find("--boresight") != std::string::npos);
  CHECK(run("--trajectory x --points y --output z.las --frobnicate 1", &err) == 2);
  CHECK(err.find("--frobnicate") != std::string::npos);
  CHECK(run("--trajectory x --points y --output z.txt", &err) == 2);
  {
    std::ofstream cfg(dir / "bad.conf");
    cfg << "# calibration\nlever_arm = 0.1, 0.2, 0.3\ntime_offset = soon\n";
  }
  CHECK(run("--trajectory x --points y --output z.las --config " + dir / "bad.conf", &err) == 2);
  CHECK(err.find("line 3") != std::string::npos);
  CHECK(!fs::exists(out));
}

TEST_CASE("hamilton-georeference: a configuration file stands in for the flags, and the command line wins",
          "[program]") {
  TempDir dir;
  const Survey s(5000);
  (void)s.write_files(dir);  // (the configuration file names the trajectory, the command line the returns)
  {
    const hamilton::RollPitchHeading<double> b = hamilton::to_roll_pitch_heading(s.boresight);
    std::ofstream cfg(dir / "survey.conf");
    char line[400];
    std::snprintf(line, sizeof line,
                  "# the survey's calibration\ntrajectory = %s\nboresight = %.17g, %.17g, %.17g\n"
                  "lever_arm = %.17g,%.17g,%.17g   # metres\ntime-offset = %.17g\ncrs = utm\n",
                  (dir / "flight.sbet").c_str(), b.roll / deg, b.pitch / deg, b.heading / deg, s.lever_arm.x(),
                  s.lever_arm.y(), s.lever_arm.z(), s.time_offset);
    cfg << line;
  }
  REQUIRE(run("--config " + dir / "survey.conf" + " --crs ecef --points " + dir / "returns.bin" + " --output " +
              dir / "out.csv") == 0);
  CHECK(worst_error(s, dir / "out.csv", "ecef") <= 1e-5);
}

TEST_CASE("hamilton-georeference --help reads like a manual page", "[program]") {
  const std::string path = (fs::temp_directory_path() / ("help_" + std::to_string(std::random_device{}()))).string();
  const int status = std::system((std::string("\"") + HAMILTON_GEOREFERENCE_PROGRAM + "\" --help > " + path).c_str());
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::remove(path.c_str());
  for (const char* section : {"NAME", "SYNOPSIS", "DESCRIPTION", "OPTIONS", "OUTPUT", "EXIT STATUS", "EXAMPLES"}) {
    INFO(section);
    const bool found = text.str().find(std::string("\n") + section + "\n") != std::string::npos ||
                       text.str().rfind(std::string(section) + "\n", 0) == 0;
    CHECK(found);
  }
  for (const char* option : {"--trajectory", "--points-format", "--boresight", "--lever-arm", "--time-offset", "--crs",
                             "--interpolation", "--gps-week", "--outside", "--threads", "--config"}) {
    INFO(option);
    CHECK(text.str().find(option) != std::string::npos);
  }
}
