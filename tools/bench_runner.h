// `canyon bench ...`: Google Benchmark under the CLI. Each bench subcommand registers its
// benchmarks with benchmark::RegisterBenchmark, then calls RunBenchmarks, which runs them with
// repetitions (default 5) and returns the median real time per iteration of each, so the
// command can print its own figures (rates, ratios against a reference run in the same call).
#pragma once

#include <map>
#include <string>

namespace canyon::cli {

struct BenchOptions {
  int repetitions = 5;
  double min_time_s = 0.0;  // 0 = Google Benchmark's default
  std::string filter = ".*";
  // Interleave the repetitions of different benchmarks in random order, so that a ratio of two
  // of them (1 vs 2 workers) is not biased by the machine's state drifting during the run.
  bool interleave = false;
};

struct BenchMedian {
  double real_time_s = 0.0;  // median real time per iteration
  double cpu_time_s = 0.0;
  std::map<std::string, double> counters;  // median of each user counter
};

// Runs the registered benchmarks whose names match the filter. Returns name -> medians.
// Prints Google Benchmark's console table to stdout as well.
std::map<std::string, BenchMedian> RunBenchmarks(const BenchOptions& options);
// Clears registered benchmarks (so one process can run several bench subcommands in tests).
void ClearBenchmarks();

}  // namespace canyon::cli
