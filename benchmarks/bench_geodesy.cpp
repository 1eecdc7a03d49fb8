// Geodesy per point, hamilton beside GeographicLib (where installed) on the same 4096 points of a
// survey block (47° N ± 1°, zone 32 ± 3°, heights to 3 km): geodetic → ECEF, ECEF → geodetic, UTM
// forward with convergence and scale, UTM inverse (per point, and the batch forms at each SIMD
// level).
#include <hamilton/dispatch.hpp>
#include <hamilton/geodesy.hpp>
#include <hamilton/transverse_mercator.hpp>

#include <benchmark/benchmark.h>

#ifdef HAMILTON_BENCH_HAVE_GEOGRAPHICLIB
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/UTMUPS.hpp>
#endif

#include <random>
#include <vector>

namespace {

const double deg = 3.14159265358979323846 / 180;

struct Points {
  std::vector<hamilton::Geodetic<double>> geodetic;
  std::vector<Eigen::Vector3d> ecef;
  std::vector<hamilton::GridPoint<double>> utm;
  Points() {
    std::mt19937_64 g(7);
    std::uniform_real_distribution<double> U(-1, 1);
    for (int i = 0; i < 4096; ++i) {
      const hamilton::Geodetic<double> p{(47 + U(g)) * deg, (9 + 3 * U(g)) * deg, 1500 + 1500 * U(g)};
      geodetic.push_back(p);
      ecef.push_back(hamilton::to_ecef(p));
      utm.push_back(hamilton::utm_forward(p, 32, true));
    }
  }
};

const Points& points() {
  static const Points p;
  return p;
}

void to_ecef_hamilton(benchmark::State& state) {
  const Points& p = points();
  for (auto _ : state) {
    for (const auto& g : p.geodetic) benchmark::DoNotOptimize(hamilton::to_ecef(g));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

void to_geodetic_hamilton(benchmark::State& state) {
  const Points& p = points();
  for (auto _ : state) {
    for (const auto& x : p.ecef) benchmark::DoNotOptimize(hamilton::to_geodetic(x));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

// batch::to_geodetic over the 4096 points at the SIMD level state.range(0) (as utm_forward_batch).
void to_geodetic_batch_hamilton(benchmark::State& state) {
  const Points& p = points();
  std::vector<hamilton::Geodetic<double>> out(p.ecef.size());
  hamilton::set_simd_limit(static_cast<hamilton::SimdLevel>(state.range(0)));
  for (auto _ : state) {
    hamilton::batch::to_geodetic(p.ecef.data(), p.ecef.size(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  hamilton::set_simd_limit(hamilton::SimdLevel::avx512);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

void utm_forward_hamilton(benchmark::State& state) {
  const Points& p = points();
  const hamilton::TransverseMercator<double> tm = hamilton::TransverseMercator<double>::utm();
  for (auto _ : state) {
    for (const auto& g : p.geodetic) benchmark::DoNotOptimize(hamilton::utm_forward(g, 32, true, tm));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

// batch::utm_forward over the 4096 points at the SIMD level state.range(0) (0 baseline, 1 avx2,
// 2 avx512; capped by the CPU).
void utm_forward_batch_hamilton(benchmark::State& state) {
  const Points& p = points();
  std::vector<hamilton::GridPoint<double>> out(p.geodetic.size());
  hamilton::set_simd_limit(static_cast<hamilton::SimdLevel>(state.range(0)));
  for (auto _ : state) {
    hamilton::batch::utm_forward(p.geodetic.data(), p.geodetic.size(), 32, true, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  hamilton::set_simd_limit(hamilton::SimdLevel::avx512);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

// batch::utm_inverse over the 4096 grid points at the SIMD level state.range(0).
void utm_inverse_batch_hamilton(benchmark::State& state) {
  const Points& p = points();
  std::vector<double> easting, northing;
  for (const auto& u : p.utm) {
    easting.push_back(u.easting);
    northing.push_back(u.northing);
  }
  std::vector<hamilton::Geodetic<double>> out(easting.size());
  hamilton::set_simd_limit(static_cast<hamilton::SimdLevel>(state.range(0)));
  for (auto _ : state) {
    hamilton::batch::utm_inverse(easting.data(), northing.data(), easting.size(), 32, true, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  hamilton::set_simd_limit(hamilton::SimdLevel::avx512);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

void utm_inverse_hamilton(benchmark::State& state) {
  const Points& p = points();
  const hamilton::TransverseMercator<double> tm = hamilton::TransverseMercator<double>::utm();
  for (auto _ : state) {
    for (const auto& u : p.utm) benchmark::DoNotOptimize(hamilton::utm_inverse(u.easting, u.northing, 32, true, tm));
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

#ifdef HAMILTON_BENCH_HAVE_GEOGRAPHICLIB
void to_ecef_geographiclib(benchmark::State& state) {
  const Points& p = points();
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  for (auto _ : state) {
    for (const auto& g : p.geodetic) {
      double x, y, z;
      earth.Forward(g.latitude / deg, g.longitude / deg, g.height, x, y, z);
      benchmark::DoNotOptimize(x + y + z);
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

void to_geodetic_geographiclib(benchmark::State& state) {
  const Points& p = points();
  const GeographicLib::Geocentric& earth = GeographicLib::Geocentric::WGS84();
  for (auto _ : state) {
    for (const auto& x : p.ecef) {
      double lat, lon, h;
      earth.Reverse(x.x(), x.y(), x.z(), lat, lon, h);
      benchmark::DoNotOptimize(lat + lon + h);
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

void utm_forward_geographiclib(benchmark::State& state) {
  const Points& p = points();
  for (auto _ : state) {
    for (const auto& g : p.geodetic) {
      int zone = 32;
      bool north = true;
      double x, y, gamma, k;
      GeographicLib::UTMUPS::Forward(g.latitude / deg, g.longitude / deg, zone, north, x, y, gamma, k, 32);
      benchmark::DoNotOptimize(x + y + gamma + k);
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}

void utm_inverse_geographiclib(benchmark::State& state) {
  const Points& p = points();
  for (auto _ : state) {
    for (const auto& u : p.utm) {
      double lat, lon;
      GeographicLib::UTMUPS::Reverse(32, true, u.easting, u.northing, lat, lon);
      benchmark::DoNotOptimize(lat + lon);
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 4096);
}
#endif

}  // namespace

BENCHMARK(to_ecef_hamilton)->Name("to_ecef/hamilton");
BENCHMARK(to_geodetic_hamilton)->Name("to_geodetic/hamilton");
BENCHMARK(to_geodetic_batch_hamilton)->Name("to_geodetic_batch/hamilton/baseline")->Arg(0);
BENCHMARK(to_geodetic_batch_hamilton)->Name("to_geodetic_batch/hamilton/avx2")->Arg(1);
BENCHMARK(to_geodetic_batch_hamilton)->Name("to_geodetic_batch/hamilton/avx512")->Arg(2);
BENCHMARK(utm_forward_hamilton)->Name("utm_forward/hamilton");
BENCHMARK(utm_forward_batch_hamilton)->Name("utm_forward_batch/hamilton/baseline")->Arg(0);
BENCHMARK(utm_forward_batch_hamilton)->Name("utm_forward_batch/hamilton/avx2")->Arg(1);
BENCHMARK(utm_forward_batch_hamilton)->Name("utm_forward_batch/hamilton/avx512")->Arg(2);
BENCHMARK(utm_inverse_hamilton)->Name("utm_inverse/hamilton");
BENCHMARK(utm_inverse_batch_hamilton)->Name("utm_inverse_batch/hamilton/baseline")->Arg(0);
BENCHMARK(utm_inverse_batch_hamilton)->Name("utm_inverse_batch/hamilton/avx2")->Arg(1);
BENCHMARK(utm_inverse_batch_hamilton)->Name("utm_inverse_batch/hamilton/avx512")->Arg(2);
#ifdef HAMILTON_BENCH_HAVE_GEOGRAPHICLIB
BENCHMARK(to_ecef_geographiclib)->Name("to_ecef/GeographicLib");
BENCHMARK(to_geodetic_geographiclib)->Name("to_geodetic/GeographicLib");
BENCHMARK(utm_forward_geographiclib)->Name("utm_forward/GeographicLib");
BENCHMARK(utm_inverse_geographiclib)->Name("utm_inverse/GeographicLib");
#endif

BENCHMARK_MAIN();
