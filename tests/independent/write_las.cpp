// Writes a LAS file with hamilton::LasWriter for read_las.mjs to read with @loaders.gl/las, and
// the values it was given (header: scale and offset; then x, y, z, intensity, classification of
// every point, at full precision) to a CSV beside it.
//   usage: write_las FILE.las EXPECTED.csv
#include <hamilton/las.hpp>

#include <cstdio>
#include <random>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_las FILE.las EXPECTED.csv\n");
    return 2;
  }
  hamilton::LasWriterOptions options;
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
  }
  hamilton::LasWriter w(argv[1], options);
  w.write(points.data(), points.size());
  w.close();
  std::FILE* f = std::fopen(argv[2], "w");
  if (!f) return 1;
  std::fprintf(f, "scale=%.17g %.17g %.17g;offset=%.17g %.17g %.17g\nx,y,z,intensity,classification\n",
               options.scale.x(), options.scale.y(), options.scale.z(), options.offset.x(), options.offset.y(),
               options.offset.z());
  for (const hamilton::LasPoint& p : points) {
    std::fprintf(f, "%.17g,%.17g,%.17g,%d,%d\n", p.position.x(), p.position.y(), p.position.z(), p.intensity,
                 p.classification);
  }
  return std::fclose(f) == 0 ? 0 : 1;
}
