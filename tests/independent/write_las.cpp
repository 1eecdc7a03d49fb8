// Writes a LAS file with hamilton::LasWriter for read_las.mjs to read with @loaders.gl/las, and
// the values it was given (header: scale, offset and point format; then x, y, z, intensity,
// classification of every point, at full precision, and red, green, blue for format 7) to a CSV
// beside it.
//   usage: write_las FILE.las EXPECTED.csv [FORMAT]      (FORMAT 6, the default, or 7)
#include <hamilton/las.hpp>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  const bool colour = argc == 4 && std::string(argv[3]) == "7";
  if (argc != 3 && !(argc == 4 && (colour || std::string(argv[3]) == "6"))) {
    std::fprintf(stderr, "usage: write_las FILE.las EXPECTED.csv [6|7]\n");
    return 2;
  }
  hamilton::LasWriterOptions options;
  options.point_format = colour ? 7 : 6;
  options.offset = Eigen::Vector3d(500000, 5400000, 0);
  options.adjusted_standard_gps_time = true;
  options.wkt = "PROJCS[\"WGS 84 / UTM zone 32N\",GEOGCS[\"WGS 84\"]]";
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<hamilton::LasPoint> points(20000);
  for (std::size_t i = 0; i < points.size(); ++i) {
    hamilton::LasPoint& p = points[i];
    p.position = Eigen::Vector3d(500000 - 1500 + 3000 * U(g), 5400000 + 4000 * U(g), -20 + 900 * U(g));
    p.gps_time = 4.2e8 + static_cast<double>(i) * 1e-5;
    p.intensity = static_cast<std::uint16_t>(i % 65536);
    p.classification = static_cast<std::uint8_t>(i % 23);
    for (std::size_t k = 0; k < 3; ++k) p.color[k] = static_cast<std::uint16_t>((i * 7919 + k * 4099) % 65536);
  }
  hamilton::LasWriter w(argv[1], options);
  w.write(points.data(), points.size());
  w.close();
  std::FILE* f = std::fopen(argv[2], "w");
  if (!f) return 1;
  std::fprintf(f, "scale=%.17g %.17g %.17g;offset=%.17g %.17g %.17g;format=%d\nx,y,z,intensity,classification%s\n",
               options.scale.x(), options.scale.y(), options.scale.z(), options.offset.x(), options.offset.y(),
               options.offset.z(), colour ? 7 : 6, colour ? ",red,green,blue" : "");
  for (const hamilton::LasPoint& p : points) {
    std::fprintf(f, "%.17g,%.17g,%.17g,%d,%d", p.position.x(), p.position.y(), p.position.z(), p.intensity,
                 p.classification);
    if (colour) std::fprintf(f, ",%d,%d,%d", p.color[0], p.color[1], p.color[2]);
    std::fprintf(f, "\n");
  }
  return std::fclose(f) == 0 ? 0 : 1;
}
