// Tests of hamilton/sbet.hpp on PDAL's recorded test files (tests/data/pdal, BSD): every field
// bit for bit against an independent decoding (tests/data/pdal/make_expected.py, Python's struct),
// PDAL's own expected values, smrmsg against PDAL's CSV dump; the truncated file and the other bad
// inputs refused with the file and the record named; the GPS week rollover unwrapped; the wander
// angle's convention against the recorded positions differenced.
#include <hamilton/geodesy.hpp>
#include <hamilton/sbet.hpp>

#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::string data(const std::string& name) { return std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/" + name; }

std::vector<double> hex_values(const std::string& line) {
  std::vector<double> v;
  std::istringstream in(line);
  std::string word;
  while (in >> word) v.push_back(std::strtod(word.c_str(), nullptr));
  return v;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<double> fields(const hamilton::SbetRecord& r) {
  return {r.time,        r.latitude,  r.longitude,        r.height,           r.velocity.x(),     r.velocity.y(),
          r.velocity.z(), r.roll,     r.pitch,            r.heading,          r.wander,           r.acceleration.x(),
          r.acceleration.y(), r.acceleration.z(), r.angular_rate.x(), r.angular_rate.y(), r.angular_rate.z()};
}

std::vector<double> fields(const hamilton::SmrmsgRecord& r) {
  return {r.time,           r.position_rms.x(), r.position_rms.y(), r.position_rms.z(), r.velocity_rms.x(),
          r.velocity_rms.y(), r.velocity_rms.z(), r.roll_rms,      r.pitch_rms,        r.heading_rms};
}

// A file of little-endian doubles (this host is little-endian: x86-64, ARM), removed on scope exit;
// named apart for each process (ctest runs this test's builds side by side in one directory).
struct TempFile {
  std::string path;
  TempFile(const std::string& name, const std::vector<double>& values, std::size_t extra_bytes = 0)
      : path("hamilton_test_sbet_" + std::to_string(std::random_device{}()) + "_" + name) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(double)));
    for (std::size_t i = 0; i < extra_bytes; ++i) out.put('\0');
  }
  ~TempFile() { std::remove(path.c_str()); }
};

// n SBET records at 200 Hz from time t0, at (0.5, −2.0) rad, every other field a small number.
std::vector<double> sbet_values(std::size_t n, double t0) {
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    v.push_back(t0 + static_cast<double>(i) / 200);
    v.push_back(0.5);
    v.push_back(-2.0);
    for (int k = 3; k < 17; ++k) v.push_back(0.01 * k);
  }
  return v;
}

}  // namespace

TEST_CASE("read_sbet: PDAL's 2-points.sbet bit for bit, and PDAL's expected values", "[sbet]") {
  const std::vector<hamilton::SbetRecord> r = hamilton::read_sbet(data("2-points.sbet"));
  REQUIRE(r.size() == 2);
  std::ifstream expected(data("2-points_expected.txt"));
  std::string line;
  for (std::size_t i = 0; i < 2; ++i) {
    REQUIRE(std::getline(expected, line));
    const std::vector<double> e = hex_values(line), got = fields(r[i]);
    REQUIRE(e.size() == 17);
    for (std::size_t k = 0; k < 17; ++k) {
      INFO("record " << i << ", field " << k);
      CHECK(same_bits(got[k], e[k]));
    }
  }
  // PDAL's SbetReaderTest (testReadAsRadians), printed with 16 digits: within 1e-15 relative.
  const double pdal[2][17] = {
      {1.516310028360710e+05, 5.680211852972264e-01, -2.041654392303940e+00, 1.077152953296560e+02,
       -2.332420866600025e+00, -3.335067504871401e-01, -3.093961631767838e-02, -2.813407149321339e-02,
       -2.429905393889139e-02, 3.046773230278662e+00, -2.198414736922658e-02, 7.859639737752390e-01,
       7.849084719295495e-01, -2.978807916450262e-01, 6.226807982589819e-05, 9.312162756440178e-03,
       7.217812320996525e-02},
      {1.516310078318641e+05, 5.680211834722869e-01, -2.041654392034053e+00, 1.077151424357507e+02,
       -2.336228229691271e+00, -3.324663118952635e-01, -3.022948961008987e-02, -2.813856631423094e-02,
       -2.425215669392169e-02, 3.047131105236811e+00, -2.198416007932108e-02, 8.397590491636475e-01,
       3.252165276637165e-01, -1.558883225990844e-01, 8.379685112283802e-04, 7.372886784718076e-03,
       7.179027672314571e-02}};
  for (std::size_t i = 0; i < 2; ++i) {
    const std::vector<double> got = fields(r[i]);
    for (std::size_t k = 0; k < 17; ++k) {
      INFO("record " << i << ", field " << k);
      CHECK(std::abs(got[k] - pdal[i][k]) <= 1e-15 * std::abs(pdal[i][k]));
    }
  }
}

TEST_CASE("read_sbet: PDAL's badfile.sbet (271 bytes) is refused, naming the file", "[sbet][input]") {
  CHECK_THROWS_WITH(hamilton::read_sbet(data("badfile.sbet")),
                    Catch::Contains("badfile.sbet") && Catch::Contains("271 bytes") &&
                        Catch::Contains("not a whole number of 136-byte records"));
  CHECK_THROWS_WITH(hamilton::read_sbet(data("no-such-file.sbet")), Catch::Contains("cannot open") && Catch::Contains("no-such-file"));
}

TEST_CASE("read_smrmsg: PDAL's file, every record as PDAL's CSV dump prints it, five bit for bit", "[sbet]") {
  const std::vector<hamilton::SmrmsgRecord> r = hamilton::read_smrmsg(data("smrmsg.smrmsg"));
  REQUIRE(r.size() == 21902);
  std::ifstream csv(data("smrmsg.txt"));
  std::string line;
  REQUIRE(std::getline(csv, line));  // the header
  CHECK(line.find("HeadingRMS") != std::string::npos);
  std::size_t i = 0;
  double worst = 0;
  while (std::getline(csv, line)) {
    REQUIRE(i < r.size());
    std::vector<double> printed;
    std::istringstream in(line);
    std::string cell;
    while (std::getline(in, cell, ',')) printed.push_back(std::strtod(cell.c_str(), nullptr));
    REQUIRE(printed.size() == 10);
    const std::vector<double> got = fields(r[i]);
    for (std::size_t k = 0; k < 10; ++k) worst = std::max(worst, std::abs(got[k] - printed[k]));
    ++i;
  }
  CHECK(i == r.size());
  INFO("largest difference from the six-decimal dump: " << worst);
  CHECK(worst <= 5.000001e-7);  // half a unit of the sixth decimal
  // PDAL's SmrmsgReaderTest: the first records (arc-minutes for the angles, as written).
  CHECK(r[0].time == 536258);
  CHECK_THAT(r[0].heading_rms, hamilton_test::within_abs(3.010802, 5e-7));
  CHECK_THAT(r[2].position_rms.z(), hamilton_test::within_abs(0.066672, 5e-7));
  std::ifstream expected(data("smrmsg_expected.txt"));
  int checked = 0;
  while (std::getline(expected, line)) {
    const std::size_t colon = line.find(':');
    const auto index = static_cast<std::size_t>(std::stoul(line.substr(0, colon)));
    const std::vector<double> e = hex_values(line.substr(colon + 1)), got = fields(r.at(index));
    REQUIRE(e.size() == 10);
    for (std::size_t k = 0; k < 10; ++k) {
      INFO("record " << index << ", field " << k);
      CHECK(same_bits(got[k], e[k]));
    }
    ++checked;
  }
  CHECK(checked == 5);
}

TEST_CASE("read_sbet: bad records refused with the file and the record named, nothing returned", "[sbet][input]") {
  {
    std::vector<double> v = sbet_values(5, 1000);
    v[3 * 17] = v[2 * 17];  // record 3 repeats record 2's time
    const TempFile f("repeat.sbet", v);
    CHECK_THROWS_WITH(hamilton::read_sbet(f.path), Catch::Contains(f.path) && Catch::Contains("record 3") &&
                                                       Catch::Contains("times must increase"));
    hamilton::SbetReadOptions lenient;
    lenient.require_increasing_time = false;
    CHECK(hamilton::read_sbet(f.path, lenient).size() == 5);
  }
  {
    std::vector<double> v = sbet_values(4, 1000);
    v[2 * 17 + 1] = 2.0;  // latitude beyond π/2
    const TempFile f("latitude.sbet", v);
    CHECK_THROWS_WITH(hamilton::read_sbet(f.path), Catch::Contains("record 2") && Catch::Contains("latitude"));
  }
  {
    std::vector<double> v = sbet_values(4, 1000);
    v[1 * 17 + 9] = std::nan("");
    const TempFile f("nan.sbet", v);
    CHECK_THROWS_WITH(hamilton::read_sbet(f.path), Catch::Contains("record 1") && Catch::Contains("field 9 is not finite"));
  }
  {
    const TempFile f("truncated.sbet", sbet_values(3, 1000), 100);
    CHECK_THROWS_WITH(hamilton::read_sbet(f.path), Catch::Contains("3 records and 100 bytes"));
  }
}

TEST_CASE("read_sbet: a GPS week rollover inside the file is unwrapped", "[sbet]") {
  // 200 Hz across the end of a week: 604 799.99 s, then 0.00 s of the next week.
  std::vector<double> v = sbet_values(6, 604799.985);
  for (std::size_t i = 0; i < 6; ++i) {
    if (v[i * 17] >= 604800) v[i * 17] -= 604800;
  }
  const TempFile f("rollover.sbet", v);
  const std::vector<hamilton::SbetRecord> r = hamilton::read_sbet(f.path);
  REQUIRE(r.size() == 6);
  for (std::size_t i = 1; i < r.size(); ++i) CHECK_THAT(r[i].time - r[i - 1].time, hamilton_test::within_abs(0.005, 1e-9));
  CHECK(r.back().time > 604800);
  hamilton::SbetReadOptions keep;
  keep.unwrap_week_rollover = false;
  CHECK_THROWS_WITH(hamilton::read_sbet(f.path, keep), Catch::Contains("record 3"));
}

TEST_CASE("the wander angle: velocity_ned agrees with PDAL's recorded positions differenced, the other sign does not",
          "[sbet]") {
  const std::vector<hamilton::SbetRecord> r = hamilton::read_sbet(data("2-points.sbet"));
  // The displacement in ECEF, into NED at the midpoint, over the 5 ms between the epochs.
  const Eigen::Vector3d x0 = hamilton::to_ecef(hamilton::Geodetic<double>{r[0].latitude, r[0].longitude, r[0].height});
  const Eigen::Vector3d x1 = hamilton::to_ecef(hamilton::Geodetic<double>{r[1].latitude, r[1].longitude, r[1].height});
  const hamilton::Quaterniond q_ne =
      hamilton::ned_to_ecef((r[0].latitude + r[1].latitude) / 2, (r[0].longitude + r[1].longitude) / 2);
  const Eigen::Vector3d differenced = hamilton::rotate(q_ne.conjugate(), Eigen::Vector3d(x1 - x0)) / (r[1].time - r[0].time);
  const Eigen::Vector3d recorded = (hamilton::velocity_ned(r[0]) + hamilton::velocity_ned(r[1])) / 2;
  INFO("differenced " << differenced.transpose() << " m/s, recorded " << recorded.transpose() << " m/s");
  CHECK((recorded - differenced).cwiseAbs().maxCoeff() <= 0.03);
  // α with the other sign (v_N = v_x cos α + v_y sin α, v_E = v_x sin α − v_y cos α) misses east.
  Eigen::Vector3d other = Eigen::Vector3d::Zero();
  for (const hamilton::SbetRecord& e : r) {
    const double c = std::cos(e.wander), s = std::sin(e.wander);
    other += Eigen::Vector3d(e.velocity.x() * c + e.velocity.y() * s, e.velocity.x() * s - e.velocity.y() * c, -e.velocity.z()) / 2;
  }
  CHECK((other - differenced).cwiseAbs().maxCoeff() > 0.05);
  // The attitude: roll, pitch and the true heading (platform − wander, PDAL's) as an INS's.
  const hamilton::Quaterniond q = hamilton::attitude_ned(r[0]);
  CHECK(hamilton::is_same_rotation(q, hamilton::from_roll_pitch_heading(r[0].roll, r[0].pitch, r[0].heading - r[0].wander), 1e-15));
  CHECK(hamilton::true_heading(r[0], hamilton::WanderConvention::platform_plus_wander) == r[0].heading + r[0].wander);
}
