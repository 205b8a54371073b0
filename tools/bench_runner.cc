#include "tools/bench_runner.h"

#include <algorithm>
#include <vector>

#include <benchmark/benchmark.h>

namespace canyon::cli {
namespace {

// Collects the per-repetition runs and reports medians; forwards to the console reporter.
class MedianCollector : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      auto& s = samples_[r.run_name.function_name + r.run_name.args];
      s.real.push_back(r.GetAdjustedRealTime() * TimeUnitSeconds(r.time_unit));
      s.cpu.push_back(r.GetAdjustedCPUTime() * TimeUnitSeconds(r.time_unit));
      for (const auto& [name, c] : r.counters) s.counters[name].push_back(c.value);
    }
    ConsoleReporter::ReportRuns(runs);
  }

  std::map<std::string, BenchMedian> Medians() const {
    std::map<std::string, BenchMedian> out;
    for (const auto& [name, s] : samples_) {
      BenchMedian m;
      m.real_time_s = Median(s.real);
      m.cpu_time_s = Median(s.cpu);
      for (const auto& [cname, v] : s.counters) m.counters[cname] = Median(v);
      out[name] = m;
    }
    return out;
  }

 private:
  struct Samples {
    std::vector<double> real, cpu;
    std::map<std::string, std::vector<double>> counters;
  };
  static double TimeUnitSeconds(benchmark::TimeUnit u) {
    switch (u) {
      case benchmark::kNanosecond: return 1e-9;
      case benchmark::kMicrosecond: return 1e-6;
      case benchmark::kMillisecond: return 1e-3;
      case benchmark::kSecond: return 1.0;
    }
    return 1.0;
  }
  static double Median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  std::map<std::string, Samples> samples_;
};

}  // namespace

std::map<std::string, BenchMedian> RunBenchmarks(const BenchOptions& options) {
  std::vector<std::string> args_s = {"canyon-bench",
                                     "--benchmark_repetitions=" + std::to_string(options.repetitions),
                                     "--benchmark_filter=" + options.filter};
  if (options.interleave) args_s.push_back("--benchmark_enable_random_interleaving=true");
  if (options.min_time_s > 0) {
    args_s.push_back("--benchmark_min_time=" + std::to_string(options.min_time_s));
  }
  std::vector<char*> argv;
  for (auto& a : args_s) argv.push_back(a.data());
  int argc = static_cast<int>(argv.size());
  benchmark::Initialize(&argc, argv.data());
  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  return reporter.Medians();
}

void ClearBenchmarks() { benchmark::ClearRegisteredBenchmarks(); }

}  // namespace canyon::cli
