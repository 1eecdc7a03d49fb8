// Tests of hamilton/sensor_returns.hpp: the binary and CSV returns files written here and read
// back exactly (every double through the shortest decimal), streamed in blocks; CSV quoting as
// R's write.csv writes it; and every bad file an error naming it, the line and the record.
#include <hamilton/sensor_returns.hpp>

#include <catch2/catch.hpp>

#include <charconv>
#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

struct TempFile {
  std::string path = "hamilton_test_returns_" + std::to_string(std::random_device{}());
  ~TempFile() { std::remove(path.c_str()); }
  void write(const std::string& text) const { std::ofstream(path, std::ios::binary) << text; }
};

std::vector<hamilton::SensorReturn> read_csv(const std::string& path, std::vector<std::string>* extra = nullptr,
                                             hamilton::CsvReturnsHeader* header = nullptr) {
  std::vector<hamilton::SensorReturn> out;
  std::size_t per_row = 0;
  hamilton::read_csv_returns_blocks(
      path,
      [&](const hamilton::CsvReturnsHeader& h) {
        per_row = h.extra.size();
        if (header) *header = h;
      },
      [&](const hamilton::SensorReturn* r, const std::string* e, std::size_t n) {
        out.insert(out.end(), r, r + n);
        if (extra) extra->insert(extra->end(), e, e + n * per_row);
      });
  return out;
}

std::string csv_error(const std::string& text) {
  TempFile f;
  f.write(text);
  try {
    (void)read_csv(f.path);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    CHECK(what.find(f.path) != std::string::npos);
    return what;
  }
  return "";
}

}  // namespace

TEST_CASE("read_binary_returns_blocks and read_csv_returns_blocks read back what was written, in blocks",
          "[sensor_returns]") {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> U(-4000, 4000);
  std::vector<double> v;
  std::string csv = "x,time, Y,note,z\r\n";
  const std::size_t n = 150000;  // three blocks of 65 536 and the rest
  for (std::size_t i = 0; i < n; ++i) {
    const double r[4] = {345600 + static_cast<double>(i) * 1e-5, U(g), U(g), U(g)};
    v.insert(v.end(), r, r + 4);
    char b[160], *p = b;
    for (const int k : {1, 0, 2}) {
      p = std::to_chars(p, b + sizeof b, r[k]).ptr;
      *p++ = ',';
    }
    p += std::snprintf(p, 20, "n%zu,", i);
    p = std::to_chars(p, b + sizeof b, r[3]).ptr;
    csv.append(b, p);
    csv += i + 1 == n ? "" : (i % 2 ? "\n" : "\r\n");  // mixed line ends, the last unterminated
    if (i == 7) csv += "\n  \n";                       // empty lines are skipped
  }
  TempFile bin, text;
  std::ofstream(bin.path, std::ios::binary)
      .write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(double)));
  text.write(csv);
  std::vector<hamilton::SensorReturn> a;
  std::size_t blocks = 0;
  hamilton::read_binary_returns_blocks(bin.path, [&](const hamilton::SensorReturn* r, std::size_t m) {
    a.insert(a.end(), r, r + m);
    ++blocks;
  });
  CHECK(blocks == 3);
  std::vector<std::string> extra;
  hamilton::CsvReturnsHeader h;
  const std::vector<hamilton::SensorReturn> b = read_csv(text.path, &extra, &h);
  CHECK(h.extra_names() == std::vector<std::string>{"note"});
  CHECK(h.names[2] == "Y");
  REQUIRE(a.size() == n);
  REQUIRE(b.size() == n);
  REQUIRE(extra.size() == n);
  bool same = true;
  for (std::size_t i = 0; i < n; ++i) {
    const hamilton::SensorReturn& r = a[i];
    same = same && r.time == v[4 * i] && r.point.x() == v[4 * i + 1] && r.point.y() == v[4 * i + 2] &&
           r.point.z() == v[4 * i + 3];
    same = same && b[i].time == r.time && b[i].point == r.point && extra[i] == "n" + std::to_string(i);
  }
  CHECK(same);
  CHECK(hamilton::read_csv_returns_header(text.path).names.size() == 5);
}

TEST_CASE("read_csv_returns_blocks: every bad file an error naming it, the line and the record",
          "[sensor_returns][input]") {
  CHECK(csv_error("").find("empty") != std::string::npos);
  CHECK(csv_error("x,y,z\n1,2,3\n").find("no column time") != std::string::npos);
  CHECK(csv_error("time,x,y,z,X\n").find("names column x twice") != std::string::npos);
  const std::string fields = csv_error("time,x,y,z\n1,2,3,4\n\n5,6,7\n");
  CHECK(fields.find("line 4 (record 1) has 3 fields, the header 4") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n1,2,3,4\n5,6,seven,8\n").find("line 3 (record 1): column y") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n1,2,3,nan\n").find("column z is not a finite number") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n1e400,2,3,4\n").find("column time") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n1,2,3,4 5\n").find("column z") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n" + std::string(std::size_t(3) << 20, '1')).find("over 1 MiB") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n 1 ,+2,\t3,4\n").empty());  // spaces around a number and a '+' are fine
}

TEST_CASE("read_csv_returns_blocks: RFC 4180 quoting (R's write.csv), undone, and csv_field quotes where needed",
          "[sensor_returns][input]") {
  TempFile f;
  // As R's write.csv writes: every name and text quoted, "" for a quote; numbers quoted too here.
  f.write("\"time\",\"x\", \"Y\" ,\"z\",\"note\",\"empty\"\r\n"
          "1,2,3,4,\"a, \"\"b\"\"\",\"\"\n"
          "\"5.5\", 6 ,7,8,\"\"\"\",\n"
          "9,10,11,12,plain \"inner\" quote, \"c\" \n");
  std::vector<std::string> extra;
  hamilton::CsvReturnsHeader h;
  const std::vector<hamilton::SensorReturn> r = read_csv(f.path, &extra, &h);
  CHECK(h.names == std::vector<std::string>{"time", "x", "Y", "z", "note", "empty"});
  REQUIRE(r.size() == 3);
  CHECK(r[1].time == 5.5);
  CHECK(r[1].point == Eigen::Vector3d(6, 7, 8));
  CHECK(extra == std::vector<std::string>{"a, \"b\"", "", "\"", "", "plain \"inner\" quote", "c"});
  // What is wrong is named with the line and the record.
  CHECK(csv_error("time,x,y,z,note\n1,2,3,4,\"open\n").find("line 2 (record 0): a quoted field is not closed") !=
        std::string::npos);
  CHECK(csv_error("time,x,y,z,note\n1,2,3,4,ok\n1,2,3,4,\"a\"b\n").find("line 3 (record 1): text follows") !=
        std::string::npos);
  CHECK(csv_error("\"time,x,y,z\n").find("line 1: a quoted field is not closed") != std::string::npos);
  CHECK(csv_error("time,x,y,z\n\"1\"2,2,3,4\n").find("text follows") != std::string::npos);
  // csv_field: quoted only where a comma, a quote or a line break needs it; read back as given.
  CHECK(hamilton::csv_field("n0") == "n0");
  CHECK(hamilton::csv_field(" a b ") == " a b ");
  CHECK(hamilton::csv_field("a,b") == "\"a,b\"");
  CHECK(hamilton::csv_field("say \"hi\"") == "\"say \"\"hi\"\"\"");
  const std::vector<std::string> texts = {"", "a,b", "\"", "\"\"", " \"x", ",", "a\"\"b,", "  ", "x y"};
  std::string file = "time,x,y,z";
  for (std::size_t k = 0; k < texts.size(); ++k) file += ",c" + std::to_string(k);
  file += "\n1,2,3,4";
  for (const std::string& t : texts) file += "," + hamilton::csv_field(t);
  f.write(file + "\n");
  extra.clear();
  REQUIRE(read_csv(f.path, &extra).size() == 1);
  CHECK(extra == texts);
}

TEST_CASE("read_binary_returns_blocks: a size that is not whole records, a non-finite value, a missing file",
          "[sensor_returns][input]") {
  TempFile f;
  std::vector<double> v = {1, 2, 3, 4, 5, 6, 7, 8};
  const auto write = [&](std::size_t bytes) {
    std::ofstream(f.path, std::ios::binary).write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(bytes));
  };
  const auto error = [&](const std::string& path) -> std::string {
    try {
      hamilton::read_binary_returns_blocks(path, [](const hamilton::SensorReturn*, std::size_t) {});
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  };
  write(63);
  CHECK(error(f.path).find(f.path) != std::string::npos);
  CHECK(error(f.path).find("63 bytes") != std::string::npos);
  v[6] = std::nan("");
  write(64);
  CHECK(error(f.path).find("record 1: coordinate is not finite") != std::string::npos);
  CHECK(error("no_such_returns.bin").find("cannot open") != std::string::npos);
}
