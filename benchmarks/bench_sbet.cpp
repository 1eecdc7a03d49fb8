// Reading an SBET: a 54 MB file of 400 000 epochs (33 minutes at 200 Hz), written once to the
// working directory and then read from the page cache, streamed by read_sbet_blocks and into one
// vector by read_sbet. Reported as bytes per second of the file.
#include <hamilton/sbet.hpp>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

const std::string& sbet_file() {
  static const std::string path = [] {
    const std::string p = "hamilton_bench_sbet.sbet";
    std::vector<double> v;
    const std::size_t n = 400000;
    v.reserve(n * 17);
    for (std::size_t i = 0; i < n; ++i) {
      v.push_back(345600.0 + static_cast<double>(i) / 200);
      v.push_back(0.82);
      v.push_back(0.15);
      for (int k = 3; k < 17; ++k) v.push_back(0.01 * k);
    }
    std::FILE* f = std::fopen(p.c_str(), "wb");
    if (f == nullptr || std::fwrite(v.data(), sizeof(double), v.size(), f) != v.size()) std::abort();
    std::fclose(f);
    return p;
  }();
  return path;
}

void read_sbet_blocks(benchmark::State& state) {
  const std::string& path = sbet_file();
  std::size_t records = 0;
  for (auto _ : state) {
    double sum = 0;
    records = 0;
    hamilton::read_sbet_blocks(path, [&](const hamilton::SbetRecord* r, std::size_t n) {
      records += n;
      sum += r[n - 1].height;
    });
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(records * 136));
}

void read_sbet(benchmark::State& state) {
  const std::string& path = sbet_file();
  std::size_t records = 0;
  for (auto _ : state) {
    const std::vector<hamilton::SbetRecord> r = hamilton::read_sbet(path);
    records = r.size();
    benchmark::DoNotOptimize(r.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(records * 136));
}

}  // namespace

BENCHMARK(read_sbet_blocks)->Name("read_sbet_blocks/54MB")->Unit(benchmark::kMillisecond);
BENCHMARK(read_sbet)->Name("read_sbet/54MB")->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::remove(sbet_file().c_str());
  return 0;
}
