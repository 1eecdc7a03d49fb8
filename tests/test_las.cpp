// Tests of hamilton/las.hpp: PDAL's LAS test files (tests/data/pdal/las, with their origin) read
// against PDAL's expected values (LAS 1.2, formats 0–3) and against what their producers wrote in
// the headers (bounds, returns by number; LAS 1.2 format 1, 1.4 formats 6 and 7); the LAS 1.4
// writer read back; bad files and bad points refused with messages naming them, and no output
// file left behind.
#include <hamilton/las.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::string data(const std::string& name) { return std::string(HAMILTON_TEST_DATA_DIR) + "/pdal/las/" + name; }

bool exists(const std::string& path) { return std::ifstream(path).good(); }

/// A scratch file name apart for each process (ctest runs builds side by side in one directory).
std::string scratch(const std::string& name) {
  return "hamilton_test_las_" + std::to_string(std::random_device{}()) + "_" + name;
}

std::vector<char> bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::vector<char>& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(b.data(), static_cast<std::streamsize>(b.size()));
}

/// The decoded points against the header their producer wrote: the bounds (to half a count:
/// producers take them from the scaled values) and the returns by number.
void check_against_header(const hamilton::LasHeader& h, const std::vector<hamilton::LasPoint>& p) {
  REQUIRE(p.size() == h.point_count);
  Eigen::Vector3d lo = p[0].position, hi = p[0].position;
  std::array<std::uint64_t, 15> by_return{};
  for (const hamilton::LasPoint& q : p) {
    lo = lo.cwiseMin(q.position);
    hi = hi.cwiseMax(q.position);
    if (q.return_number >= 1 && q.return_number <= 15) ++by_return[q.return_number - 1u];
  }
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(lo[k] - h.min[k]) <= 0.5 * h.scale[k] + 1e-9);
    CHECK(std::abs(hi[k] - h.max[k]) <= 0.5 * h.scale[k] + 1e-9);
  }
  const std::size_t listed = h.version_minor >= 4 ? 15 : 5;
  for (std::size_t k = 0; k < listed; ++k) {
    INFO("return " << k + 1);
    CHECK(by_return[k] == h.points_by_return[k]);
  }
}

}  // namespace

TEST_CASE("read_las: PDAL's LAS 1.2 permutations, formats 0-3, PDAL's expected first point", "[las]") {
  for (int format = 0; format <= 3; ++format) {
    INFO("format " << format);
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> p = hamilton::read_las(data("1.2_" + std::to_string(format) + ".las"), &h);
    CHECK(h.version_major == 1);
    CHECK(h.version_minor == 2);
    CHECK(h.point_format == format);
    REQUIRE(p.size() == 1);
    // PDAL: 470692.440000, 4602888.900000, 16.000000; GPS time 1205902800 (formats 1, 3);
    // RGB 255, 12, 234 (formats 2, 3). The scale is 0.01: within a hundredth of a count.
    CHECK(std::abs(p[0].position.x() - 470692.44) < 1e-4 * 0.01);
    CHECK(std::abs(p[0].position.y() - 4602888.90) < 1e-3 * 0.01);
    CHECK(std::abs(p[0].position.z() - 16.0) < 1e-6);
    CHECK(p[0].gps_time == (format == 1 || format == 3 ? 1205902800.0 : 0.0));
    const bool rgb = format == 2 || format == 3;
    CHECK(p[0].color[0] == (rgb ? 255 : 0));
    CHECK(p[0].color[1] == (rgb ? 12 : 0));
    CHECK(p[0].color[2] == (rgb ? 234 : 0));
  }
}

TEST_CASE("read_las: PDAL's 1.2-with-color.las, points 0-2 and 100-102 as PDAL expects, and the header", "[las]") {
  hamilton::LasHeader h;
  const std::vector<hamilton::LasPoint> p = hamilton::read_las(data("1.2-with-color.las"), &h);
  REQUIRE(p.size() == 1065);
  CHECK(h.point_format == 3);
  CHECK(h.record_length == 34);
  const double expected[6][3] = {{637012.24, 849028.31, 431.66}, {636896.33, 849087.70, 446.39},
                                 {636784.74, 849106.66, 426.71}, {636661.06, 849854.13, 424.90},
                                 {636568.18, 850179.49, 441.80}, {636554.63, 850040.03, 499.11}};
  const std::size_t index[6] = {0, 1, 2, 100, 101, 102};
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) CHECK(std::abs(p[index[i]].position[k] - expected[i][k]) < 1e-6);
  }
  CHECK(p[0].color == std::array<std::uint16_t, 4>{68, 77, 88, 0});  // PDAL's red, green, blue of point 0
  check_against_header(h, p);
}

TEST_CASE("read_las: LAS 1.2 format 1 and 1.4 formats 6 and 7 agree with their headers and carry a WKT", "[las]") {
  for (const char* name : {"autzen.las", "test1_4.las", "autzen-bmx-2023.las"}) {
    INFO(name);
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> p = hamilton::read_las(data(name), &h);
    check_against_header(h, p);
    if (h.version_minor == 4) {
      CHECK(h.point_format >= 6);
      CHECK((h.global_encoding & 16u) != 0);  // the CRS as WKT
      CHECK(h.wkt().find("PROJCS") != std::string::npos);
      for (const hamilton::LasPoint& q : p) {
        REQUIRE(q.return_number >= 1);
        REQUIRE(q.return_number <= q.number_of_returns);
      }
    }
  }
  // autzen-bmx-2023.las: the legacy count is 0 (format 7), the 1.4 count 687.
  CHECK(hamilton::read_las_header(data("autzen-bmx-2023.las")).point_count == 687);
  CHECK(hamilton::read_las_header(data("test1_4.las")).point_count == 1000);
  // Streaming gives the same points as reading the whole file.
  const std::vector<hamilton::LasPoint> all = hamilton::read_las(data("test1_4.las"));
  std::size_t seen = 0;
  bool same = true;
  hamilton::read_las_blocks(data("test1_4.las"), [&](const hamilton::LasHeader&, const hamilton::LasPoint* q, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i, ++seen) same = same && q[i].position == all[seen].position && q[i].gps_time == all[seen].gps_time;
  });
  CHECK(seen == all.size());
  CHECK(same);
}

TEST_CASE("LasWriter: LAS 1.4 format 6 read back to the count, every field, header counts and bounds", "[las]") {
  const std::string path = scratch("written.las");
  hamilton::LasWriterOptions options;
  options.offset = Eigen::Vector3d(500000, 5400000, 0);
  options.adjusted_standard_gps_time = true;
  options.wkt = "PROJCS[\"WGS 84 / UTM zone 32N\",GEOGCS[\"WGS 84\"]]";
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<hamilton::LasPoint> points(100000);
  for (std::size_t i = 0; i < points.size(); ++i) {
    hamilton::LasPoint& p = points[i];
    p.position = Eigen::Vector3d(500000 + 2000 * U(g), 5400000 + 3000 * U(g), 100 + 50 * U(g));
    p.gps_time = 4.2e8 + 86400 * U(g);  // adjusted standard GPS time, 2023
    p.intensity = static_cast<std::uint16_t>(i * 7);
    p.number_of_returns = static_cast<std::uint8_t>(1 + i % 5);
    p.return_number = static_cast<std::uint8_t>(1 + (i / 5) % p.number_of_returns);
    p.classification = static_cast<std::uint8_t>(i % 19);
    p.scan_angle = static_cast<float>(-30 + 60 * U(g));
    p.point_source_id = 7;
    p.edge_of_flight_line = i % 11 == 0;
  }
  {
    hamilton::LasWriter w(path, options);
    w.write(points.data(), 40000);
    w.write(points.data() + 40000, points.size() - 40000);
    CHECK(!exists(path));  // (only the temporary file until close)
    w.close();
  }
  hamilton::LasHeader h;
  const std::vector<hamilton::LasPoint> back = hamilton::read_las(path, &h);
  std::remove(path.c_str());
  CHECK(h.version_minor == 4);
  CHECK(h.point_format == 6);
  CHECK(h.header_size == 375);
  CHECK(h.adjusted_standard_gps_time());
  CHECK((h.global_encoding & 16u) != 0);
  CHECK(h.wkt() == options.wkt);
  REQUIRE(back.size() == points.size());
  check_against_header(h, back);
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = std::max(worst, (back[i].position - points[i].position).cwiseAbs().maxCoeff());
    REQUIRE(back[i].gps_time == points[i].gps_time);
    REQUIRE(back[i].intensity == points[i].intensity);
    REQUIRE(back[i].return_number == points[i].return_number);
    REQUIRE(back[i].number_of_returns == points[i].number_of_returns);
    REQUIRE(back[i].classification == points[i].classification);
    REQUIRE(back[i].edge_of_flight_line == points[i].edge_of_flight_line);
    REQUIRE(std::abs(back[i].scan_angle - points[i].scan_angle) <= 0.003f + 1e-5f);
  }
  INFO("worst coordinate error " << worst << " m");
  CHECK(worst <= 0.0005 + 1e-9);  // half the 1 mm scale
}

TEST_CASE("LasWriter: the threaded form and the arrays form write the serial form's bytes", "[las]") {
  std::mt19937_64 g(37);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<hamilton::LasPoint> points(200000);
  std::vector<Eigen::Vector3d> positions(points.size());
  std::vector<double> times(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    hamilton::LasPoint& p = points[i];
    p.position = positions[i] = Eigen::Vector3d(2000 * U(g), 3000 * U(g), 50 * U(g));
    p.gps_time = times[i] = 4.2e8 + 86400 * U(g);
    p.intensity = static_cast<std::uint16_t>(i * 7);
    p.number_of_returns = static_cast<std::uint8_t>(1 + i % 5);
    p.return_number = static_cast<std::uint8_t>(1 + (i / 5) % p.number_of_returns);
    p.classification = static_cast<std::uint8_t>(i % 19);
  }
  const std::string serial = scratch("serial.las"), threaded = scratch("threaded.las"), arrays = scratch("arrays.las"),
                    defaults = scratch("defaults.las");
  {
    hamilton::LasWriter a(serial, hamilton::LasWriterOptions()), b(threaded, hamilton::LasWriterOptions()),
        c(arrays, hamilton::LasWriterOptions()), d(defaults, hamilton::LasWriterOptions());
    a.write(points.data(), points.size());
    b.write(hamilton::Threads{4}, points.data(), 70000);
    b.write(hamilton::Threads{3}, points.data() + 70000, points.size() - 70000);
    c.write(hamilton::Threads{2}, positions.data(), times.data(), points.data(), points.size());
    d.write(hamilton::Threads{2}, positions.data(), times.data(), nullptr, points.size());
    a.close();
    b.close();
    c.close();
    d.close();
  }
  CHECK(bytes_of(serial) == bytes_of(threaded));
  CHECK(bytes_of(serial) == bytes_of(arrays));
  const std::vector<hamilton::LasPoint> back = hamilton::read_las(defaults);
  REQUIRE(back.size() == points.size());
  CHECK(back[5].return_number == 1);
  CHECK(back[5].intensity == 0);
  CHECK(back[5].gps_time == times[5]);
  // A refused point in a threaded write: named, and nothing of the call written.
  {
    const std::string refused = scratch("refused.las");
    hamilton::LasWriter w(refused, hamilton::LasWriterOptions());
    positions[150000].x() = std::nan("");
    CHECK_THROWS_WITH(w.write(hamilton::Threads{2}, positions.data(), times.data(), nullptr, positions.size()),
                      Catch::Contains("point 150000"));
    CHECK(w.count() == 0);
  }
  for (const std::string& p : {serial, threaded, arrays, defaults}) std::remove(p.c_str());
}

TEST_CASE("LasWriter: extra float fields after format 6's 30 bytes, described in the extra-bytes record", "[las]") {
  const std::string path = scratch("extra.las");
  hamilton::LasWriterOptions options;
  options.wkt = "GEOGCS[\"WGS 84\"]";
  options.extra_fields = {{"thu95", "horizontal uncertainty, 95 %"}, {"tvu95", "vertical uncertainty, 95 %"}};
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> times;
  std::vector<float> extra;
  for (int i = 0; i < 1000; ++i) {
    positions.emplace_back(i * 0.5, -i * 0.25, 100 + i);
    times.push_back(1e5 + i);
    extra.push_back(0.01f * static_cast<float>(i));
    extra.push_back(0.02f * static_cast<float>(i) + 0.5f);
  }
  {
    hamilton::LasWriter w(path, options);
    w.write(hamilton::Threads{2}, positions.data(), times.data(), nullptr, extra.data(), 600);
    w.write(hamilton::Threads{1}, positions.data() + 600, times.data() + 600, nullptr, extra.data() + 1200, 400);
    w.close();
  }
  hamilton::LasHeader h;
  const std::vector<hamilton::LasPoint> back = hamilton::read_las(path, &h);
  REQUIRE(back.size() == 1000);
  CHECK(h.record_length == 38);
  CHECK(h.wkt() == options.wkt);
  CHECK(back[999].position == positions[999]);
  CHECK(back[999].gps_time == times[999]);
  const hamilton::LasVlr* spec = nullptr;
  for (const hamilton::LasVlr& v : h.vlrs) {
    if (v.user_id == "LASF_Spec" && v.record_id == 4) spec = &v;
  }
  REQUIRE(spec != nullptr);
  REQUIRE(spec->data.size() == 2 * 192);
  CHECK(spec->data[2] == 9);  // float
  CHECK(std::string(spec->data.data() + 4) == "thu95");
  CHECK(std::string(spec->data.data() + 192 + 4) == "tvu95");
  CHECK(std::string(spec->data.data() + 192 + 160) == "vertical uncertainty, 95 %");
  const std::vector<char> bytes = bytes_of(path);
  bool same = true;
  for (std::size_t i = 0; i < 1000; ++i) {
    float a = 0, b = 0;
    std::memcpy(&a, bytes.data() + h.offset_to_points + 38 * i + 30, 4);
    std::memcpy(&b, bytes.data() + h.offset_to_points + 38 * i + 34, 4);
    same = same && a == extra[2 * i] && b == extra[2 * i + 1];
  }
  CHECK(same);
  std::remove(path.c_str());
}

TEST_CASE("LasWriter: formats 7 and 8 carry the colour (and near infrared), extra fields after them", "[las]") {
  for (const std::uint8_t format : {std::uint8_t(7), std::uint8_t(8)}) {
    INFO("format " << int(format));
    const std::string path = scratch("colour.las");
    hamilton::LasWriterOptions options;
    options.point_format = format;
    options.extra_fields = {{"thu95", ""}};
    std::vector<hamilton::LasPoint> points(3000);
    std::vector<float> extra(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      hamilton::LasPoint& p = points[i];
      p.position = Eigen::Vector3d(0.001 * double(i), 2.0, -1.0);
      p.gps_time = 1e5 + double(i);
      p.intensity = static_cast<std::uint16_t>(i);
      p.classification = 6;
      for (std::size_t k = 0; k < 4; ++k) p.color[k] = static_cast<std::uint16_t>((i * 7919 + k * 1237) % 65536);
      extra[i] = 0.25f * static_cast<float>(i);
    }
    std::vector<Eigen::Vector3d> positions;
    std::vector<double> times;
    for (const hamilton::LasPoint& p : points) {
      positions.push_back(p.position);
      times.push_back(p.gps_time);
    }
    {
      hamilton::LasWriter w(path, options);
      w.write(hamilton::Threads{2}, positions.data(), times.data(), points.data(), extra.data(), points.size());
      w.close();
    }
    hamilton::LasHeader h;
    const std::vector<hamilton::LasPoint> back = hamilton::read_las(path, &h);
    const std::size_t record = format == 7 ? 36 + 4 : 38 + 4;
    CHECK(h.point_format == format);
    CHECK(h.record_length == record);
    REQUIRE(back.size() == points.size());
    const std::vector<char> bytes = bytes_of(path);
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const char* r = bytes.data() + h.offset_to_points + record * i;
      // The specification's layout: red, green, blue at bytes 30, 32, 34, near infrared at 36.
      for (std::size_t k = 0; k < (format == 8 ? 4u : 3u); ++k) {
        std::uint16_t c = 0;
        std::memcpy(&c, r + 30 + 2 * k, 2);
        wrong += c != points[i].color[k];
        wrong += back[i].color[k] != points[i].color[k];
      }
      if (format == 7) wrong += back[i].color[3] != 0;
      float x = 0;
      std::memcpy(&x, r + record - 4, 4);
      wrong += x != extra[i];
      wrong += back[i].intensity != points[i].intensity || back[i].gps_time != points[i].gps_time;
    }
    CHECK(wrong == 0);
    std::remove(path.c_str());
  }
  // Format 6 has no colour: it reads back as 0.
  const std::string path = scratch("no_colour.las");
  hamilton::LasPoint p;
  p.color = {1, 2, 3, 4};
  {
    hamilton::LasWriter w(path, hamilton::LasWriterOptions());
    w.write(&p, 1);
    w.close();
  }
  CHECK(hamilton::read_las(path)[0].color == std::array<std::uint16_t, 4>{});
  std::remove(path.c_str());
  for (const std::uint8_t format : {std::uint8_t(0), std::uint8_t(3), std::uint8_t(5), std::uint8_t(9), std::uint8_t(10)}) {
    hamilton::LasWriterOptions bad;
    bad.point_format = format;
    CHECK_THROWS_WITH(hamilton::LasWriter(path, bad), Catch::Contains("point format " + std::to_string(format)));
    CHECK(!exists(path + ".tmp"));
  }
}

TEST_CASE("LAS bad input: a clear error naming the file, and the writer leaves no file", "[las][input]") {
  CHECK_THROWS_WITH(hamilton::read_las(data("no-such-file.las")), Catch::Contains("cannot open") && Catch::Contains("no-such-file.las"));
  CHECK_THROWS_WITH(hamilton::read_las_header(data("garbage_nVariableLength.las")),
                    Catch::Contains("garbage_nVariableLength.las") && Catch::Contains("VLR"));
  const std::vector<char> good = bytes_of(data("test1_4.las"));
  const std::string path = scratch("bad.las");
  std::vector<char> b(good.begin(), good.end() - 10);  // the last record cut short
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains(path) && Catch::Contains("truncated") && Catch::Contains("record 999"));
  b = good;
  b[0] = 'X';
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("not a LAS file"));
  b = good;
  b[94] = static_cast<char>(200);  // header size 200 bytes, below LAS 1.4's 375
  b[95] = 0;
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("header size 200"));
  b = good;
  b[104] = static_cast<char>(6 | 0x80);  // the LAZ bit
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("LAZ"));
  b = good;
  b[104] = 11;
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("format 11"));
  b = good;
  b[105] = 20;  // record length 20 < format 6's 30
  b[106] = 0;
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("record length 20"));
  b = good;
  b[96] = 100;  // the points would start inside the header
  b[97] = b[98] = b[99] = 0;
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("inside the header"));
  b = good;
  b[99] = 0x70;  // the points would start 1.9 GB in, past the end
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("past the end"));
  b.assign(good.begin(), good.begin() + 100);
  write_bytes(path, b);
  CHECK_THROWS_WITH(hamilton::read_las(path), Catch::Contains("shorter"));
  std::remove(path.c_str());

  // The writer: a coordinate beyond int32 at 1 mm names the point; nothing is left behind.
  const std::string out = scratch("refused.las");
  {
    hamilton::LasWriter w(out, hamilton::LasWriterOptions());
    std::vector<hamilton::LasPoint> p(3);
    p[2].position.x() = 3e6;  // 3·10⁹ counts of 1 mm
    CHECK_THROWS_WITH(w.write(p.data(), 3), Catch::Contains("point 2") && Catch::Contains(out));
  }
  CHECK(!exists(out));
  CHECK(!exists(out + ".tmp"));
  {
    hamilton::LasWriter w(out, hamilton::LasWriterOptions());
    hamilton::LasPoint p;
    w.write(&p, 1);
  }  // destroyed without close(): no file
  CHECK(!exists(out));
  CHECK(!exists(out + ".tmp"));
  CHECK_THROWS_AS(hamilton::LasWriter("no-such-directory/x.las", hamilton::LasWriterOptions()), std::runtime_error);
}
