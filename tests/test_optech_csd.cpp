// Tests of hamilton/optech_csd.hpp on PDAL's sample (tests/data/pdal/optech/sample.csd) against
// PDAL's expected header and first pulse (test/unit/io/OptechReaderTest.cpp), the frames'
// convention against Optech's own matrix written out, and the errors of bad files.
#include <hamilton/optech_csd.hpp>
#include <hamilton/rotation_matrix.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

const std::string sample = std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/optech/sample.csd";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// The message of the runtime_error that reading path throws ("" if none).
std::string error_of(const std::string& path) {
  try {
    (void)hamilton::read_optech_csd(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("read_optech_csd: PDAL's sample, its header and first pulse as PDAL expects them", "[optech_csd]") {
  hamilton::OptechCsdHeader h;
  const std::vector<hamilton::OptechCsdPulse> pulses = hamilton::read_optech_csd(sample, &h);
  CHECK(h.vendor == "Optech Incorporated");
  CHECK(h.software == "DASHMap");
  CHECK(h.format_version == 5.2010002f);
  CHECK(h.header_size == 2048);
  CHECK(h.gps_week == 1660);
  CHECK(h.min_time == 575644.74484563898);
  CHECK(h.max_time == 575644.75883187703);
  CHECK(h.pulse_count == 1000);
  CHECK(h.strip_count == 1);
  CHECK(h.misalignment[0] == 0.028000000000000001);
  CHECK(h.misalignment[1] == 0.014);
  CHECK(h.misalignment[2] == 0.002);
  CHECK(h.imu_offsets[0] == 0.002250602070446688);
  CHECK(h.imu_offsets[1] == -0.0021128955924643355);
  CHECK(h.imu_offsets[2] == 0.0054852207731677788);
  CHECK(h.temperature == 13);
  CHECK(h.pressure == 1026.75);
  REQUIRE(pulses.size() == 1000);
  CHECK(pulses[0].time == 5.756447448456390e5);
  CHECK(pulses[0].return_count == 1);
  CHECK(pulses[0].range[0] == 8.27356689453125e2f);
  CHECK(pulses[0].intensity[0] == 384);
  CHECK(std::abs(pulses[0].scan_angle * 180 / 3.14159265358979323846 - -14.555161476135254) <= 1e-6);
  // Every pulse in the header's time span, the longitude brought within ±2π (PDAL's sample has
  // them below −2π) and near −82.55°.
  bool in_span = true, near = true;
  for (const hamilton::OptechCsdPulse& p : pulses) {
    in_span = in_span && p.time >= h.min_time && p.time <= h.max_time;
    near = near && std::abs(p.longitude * 180 / 3.14159265358979323846 - -82.554) < 0.01;
  }
  CHECK(in_span);
  CHECK(near);
}

TEST_CASE("optech_csd: Optech's attitude matrix R3(h) R1(-p) R2(-r) is the INS convention with the axes permuted",
          "[optech_csd]") {
  // Optech's matrix (sensor x right, y forward, z up → east, north, up) from its factors, R_i(a)
  // the frame rotation (passive) about axis i; against P R(from_roll_pitch_heading) P with P
  // swapping x and y and negating z.
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> U(-3, 3);
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const double r = U(g) / 3, p = U(g) / 3, h = U(g);
    const auto R1 = [](double a) {
      Eigen::Matrix3d m;
      m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
      return m;
    };
    const auto R2 = [](double a) {
      Eigen::Matrix3d m;
      m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
      return m;
    };
    Eigen::Matrix3d R3;
    R3 << std::cos(h), std::sin(h), 0, -std::sin(h), std::cos(h), 0, 0, 0, 1;
    const Eigen::Matrix3d optech = R3 * R1(-p) * R2(-r);
    Eigen::Matrix3d P;
    P << 0, 1, 0, 1, 0, 0, 0, 0, -1;
    const Eigen::Matrix3d ours = P * hamilton::to_rotation_matrix(hamilton::from_roll_pitch_heading(r, p, h)) * P;
    worst = std::max(worst, (optech - ours).cwiseAbs().maxCoeff());
  }
  CHECK(worst <= 1e-15);
  // The pulse: Optech's (r sin θ, 0, −r cos θ) in its axes is (0, r sin θ, r cos θ) in ours.
  const Eigen::Vector3d s = hamilton::optech_sensor_point(100, 0.3);
  CHECK(s.x() == 0);
  CHECK(std::abs(s.y() - 100 * std::sin(0.3)) <= 1e-13);
  CHECK(std::abs(s.z() - 100 * std::cos(0.3)) <= 1e-13);
}

TEST_CASE("read_optech_csd: a truncated file, a wrong signature or header size, a bad pulse, each an error naming "
          "the file",
          "[optech_csd][input]") {
  const std::string bytes = read_bytes(sample);
  REQUIRE(bytes.size() == 2048 + 1000 * 69);
  const std::string path = "hamilton_test_" + std::to_string(std::random_device{}()) + ".csd";
  const auto write = [&](const std::string& b) {
    std::ofstream(path, std::ios::binary).write(b.data(), static_cast<std::streamsize>(b.size()));
  };
  write(bytes.substr(0, bytes.size() - 1));
  std::string e = error_of(path);
  CHECK(e.find(path) != std::string::npos);
  CHECK(e.find("pulse 999 is missing") != std::string::npos);
  std::string b = bytes;
  b[0] = 'X';
  write(b);
  CHECK(error_of(path).find("no \"CSD\" signature") != std::string::npos);
  b = bytes;
  b[104] = 10;
  b[105] = 0;  // header size 10
  write(b);
  CHECK(error_of(path).find("header size 10") != std::string::npos);
  b = bytes;
  const double nan = std::nan("");
  std::memcpy(&b[2048 + 5 * 69 + 49], &nan, 8);  // pulse 5's latitude
  write(b);
  CHECK(error_of(path).find("pulse 5:") != std::string::npos);
  write(bytes.substr(0, 100));
  CHECK(error_of(path).find("shorter") != std::string::npos);
  std::remove(path.c_str());
  CHECK(error_of("no_such_file.csd").find("cannot open") != std::string::npos);
}
