// hamilton-georeference end to end, as a user runs it: a 120 s, 200 Hz SBET (wander angle
// drifting) and 5·10⁶ returns in the binary format (160 MB), to a UTM LAS 1.4 file, on 1 and 2
// threads, and on 2 with --uncertainty; the whole process timed (read, georeference, project,
// encode, write, rename), from the page cache. Counters: returns/s, and the child process's peak resident memory (MB).
// The files are written once to the temporary directory and removed at exit.
//   ./build/benchmarks/bench_program --benchmark_repetitions=3
#include <hamilton/geodesy.hpp>
#include <hamilton/navigation_frames.hpp>
#include <hamilton/rotation.hpp>

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#ifndef HAMILTON_GEOREFERENCE_PROGRAM
#error "HAMILTON_GEOREFERENCE_PROGRAM must name the program"
#endif

namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

const double deg = 3.14159265358979323846 / 180;

/// The survey's files, written on first use.
struct Files {
  fs::path dir = fs::temp_directory_path() / "hamilton_bench_program";
  std::size_t returns = 5000000;
  Files() {
    fs::create_directories(dir);
    {  // the SBET: straight and level at 47° N, 11° E, 70 m/s north, gentle roll, wander drifting
      std::ofstream out(dir / "flight.sbet", std::ios::binary);
      for (int i = 0; i <= 24000; ++i) {
        const double t = i / 200.0, w = 0.3 + 0.002 * t;
        const double v[17] = {345600 + t, 47 * deg + 1.1e-5 * t, 11 * deg, 1500, 70 * std::cos(w), -70 * std::sin(w), 0,
                              0.02 * std::sin(0.5 * t), 0.01, w, w, 0, 0, 0, 0, 0, 0};
        out.write(reinterpret_cast<const char*>(v), sizeof v);
      }
    }
    std::ofstream(dir / "budget.txt") << "position_north = 0.05\nposition_east = 0.05\nposition_down = 0.10\n"
                                         "roll = 0.0025\npitch = 0.0025\nheading = 0.003\nboresight_roll = 0.001\n"
                                         "boresight_pitch = 0.001\nboresight_yaw = 0.004\nlever_arm_x = 0.02\n"
                                         "lever_arm_y = 0.02\nlever_arm_z = 0.02\nrange = 0.02\nscan_angle = 0.001\n";
    std::ofstream out(dir / "returns.bin", std::ios::binary);
    std::vector<double> block;
    for (std::size_t i = 0; i < returns; ++i) {  // 100 lines/s, ±30°, 1.5 km below
      const double t = 345600 + 1 + 118.0 * static_cast<double>(i) / static_cast<double>(returns);
      const double a = (-30 + 60 * static_cast<double>(i % 500) / 499) * deg, r = 1500 / std::cos(a);
      block.insert(block.end(), {t, 0.0, r * std::sin(a), r * std::cos(a)});
      if (block.size() == 4 * 65536 || i + 1 == returns) {
        out.write(reinterpret_cast<const char*>(block.data()), static_cast<std::streamsize>(block.size() * sizeof(double)));
        block.clear();
      }
    }
  }
  ~Files() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const Files& files() {
  static const Files f;
  return f;
}

// state.range(0) threads; state.range(1) 1: with --uncertainty (THU95, TVU95 as extra bytes).
void BM_program_binary_to_utm_las(benchmark::State& state) {
  const Files& f = files();
  const std::string command = std::string("\"") + HAMILTON_GEOREFERENCE_PROGRAM + "\" --trajectory " +
                              (f.dir / "flight.sbet").string() + " --points " + (f.dir / "returns.bin").string() +
                              " --boresight 0.1,-0.05,0.2 --lever-arm 0.3,-0.1,0.5 --crs utm --gps-week 2345" +
                              " --threads " + std::to_string(state.range(0)) +
                              (state.range(1) ? " --uncertainty " + (f.dir / "budget.txt").string() : std::string()) +
                              " --output " + (f.dir / "out.las").string();
  double seconds = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(command.c_str());
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      state.SkipWithError("hamilton-georeference failed");
      return;
    }
    state.SetIterationTime(s);
    seconds += s;
  }
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  state.counters["returns_per_s"] =
      benchmark::Counter(static_cast<double>(f.returns) * static_cast<double>(state.iterations()) / seconds);
  state.counters["peak_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // the largest child so far
}
BENCHMARK(BM_program_binary_to_utm_las)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
