// `canyon bench montecarlo`: model-level Monte Carlo trials (kind ambiguity) at n = 10 (GPS
// L1+L2, 6 satellites, single epoch, code 0.3 m and phase 3 mm zenith; four random skies):
// trials per second on 1 worker and on 2 workers in the same run (parallel efficiency =
// rate(2) / (2 rate(1))), and the end-to-end rate of `canyon montecarlo` into an SQLite store.
// Each iteration runs a block of trials; medians of repetitions (default 5), real time.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "montecarlo/campaign.h"
#include "montecarlo/runner.h"
#include "montecarlo/trial.h"
#include "tools/bench_runner.h"
#include "tools/command_registry.h"

namespace canyon::cli {
namespace {

constexpr int64_t kBlock = 20000;  // trials per iteration

montecarlo::Campaign BenchCampaign(int64_t trials_per_geometry) {
  montecarlo::Campaign c;
  c.name = "bench_montecarlo";
  c.kind = "ambiguity";
  c.seed = 2024;
  c.ambiguity.trials_per_geometry = trials_per_geometry;
  for (int g = 0; g < 4; ++g) {
    montecarlo::AmbiguityGeometry geo;
    geo.name = "gps6_" + std::to_string(g);
    geo.satellites_per_system = {6};
    c.ambiguity.geometries.push_back(geo);
  }
  return c;
}

void RegisterThreads(std::shared_ptr<montecarlo::TrialExecutor> ex, int64_t total, int threads) {
  const std::string name = "montecarlo/ambiguity_n10/workers:" + std::to_string(threads);
  benchmark::RegisterBenchmark(name.c_str(), [ex, total, threads](benchmark::State& s) {
    int64_t offset = 0;
    for (auto _ : s) {
      std::vector<std::thread> pool;
      std::vector<int64_t> sink(threads, 0);
      for (int t = 0; t < threads; ++t) {
        pool.emplace_back([&, t] {
          int64_t local = 0;  // a local sum: sink[t] neighbours share a cache line
          for (int64_t k = t; k < kBlock; k += threads) {
            const montecarlo::TrialRecord r = ex->Run((offset + k) % total);
            local += static_cast<int64_t>(r.metrics_json.size());
          }
          sink[t] = local;
        });
      }
      for (auto& th : pool) th.join();
      benchmark::DoNotOptimize(sink);
      offset += kBlock;
    }
    s.counters["trials_per_s"] =
        benchmark::Counter(static_cast<double>(kBlock) * s.iterations(), benchmark::Counter::kIsRate);
  })->Unit(benchmark::kMillisecond)->UseRealTime();
}

}  // namespace

void RegisterBenchMonteCarloCommand(CommandRegistry& r) {
  auto reps = std::make_shared<int>(5);
  CLI::App* app = r.AddTo(
      BenchApp(), "montecarlo", "Model-level Monte Carlo trials per second (n = 10), 1 vs 2 workers",
      [reps] {
        if (*reps < 1) return ReportError(BadInput("--reps must be >= 1"));
        const montecarlo::Campaign c = BenchCampaign(1'000'000);
        Result<std::unique_ptr<montecarlo::TrialExecutor>> ex = montecarlo::MakeExecutor(c, "");
        if (!ex) return ReportError(ex.error());
        std::shared_ptr<montecarlo::TrialExecutor> shared(std::move(*ex));
        ClearBenchmarks();
        RegisterThreads(shared, c.NumTrials(), 1);
        RegisterThreads(shared, c.NumTrials(), 2);
        // End to end: a fresh store each iteration, 1 worker, kBlock trials.
        const std::string db = (std::filesystem::temp_directory_path() /
                                ("canyon_bench_mc_" + std::to_string(getpid()) + ".sqlite"))
                                   .string();
        benchmark::RegisterBenchmark("montecarlo/ambiguity_n10/store_workers:1",
                                     [db](benchmark::State& s) {
          const montecarlo::Campaign small = BenchCampaign(kBlock / 4);
          montecarlo::RunOptions o;
          o.threads = 1;
          for (auto _ : s) {
            s.PauseTiming();
            std::filesystem::remove(db);
            s.ResumeTiming();
            Result<montecarlo::RunReport> rep = montecarlo::RunCampaignThreads(small, db, o);
            if (!rep) s.SkipWithError(rep.error().ToString().c_str());
          }
          s.counters["trials_per_s"] = benchmark::Counter(
              static_cast<double>(kBlock) * s.iterations(), benchmark::Counter::kIsRate);
        })->Unit(benchmark::kMillisecond)->UseRealTime();
        BenchOptions bo;
        bo.repetitions = *reps;
        bo.interleave = true;
        const auto med = RunBenchmarks(bo);
        std::filesystem::remove(db);
        auto rate = [&med](const std::string& k) {
          auto it = med.find(k);
          return it == med.end() ? 0.0 : static_cast<double>(kBlock) / it->second.real_time_s;
        };
        const double r1 = rate("montecarlo/ambiguity_n10/workers:1");
        const double r2 = rate("montecarlo/ambiguity_n10/workers:2");
        const double rs = rate("montecarlo/ambiguity_n10/store_workers:1");
        const double eff = r1 > 0 ? r2 / (2.0 * r1) : 0.0;
        std::printf(
            "\nModel-level trials, n = 10 (rounding, bootstrapping, ILS, ratio test, partial AR per "
            "trial), medians of %d:\n"
            "  1 worker : %.0f trials/s  [goal >= 50000 per core: %s]\n"
            "  2 workers: %.0f trials/s, parallel efficiency %.1f %%  [goal >= 90 %%: %s] "
            "(%u hardware threads here)\n"
            "  end to end into SQLite, 1 worker: %.0f trials/s\n",
            *reps, r1, r1 >= 50000 ? "met" : "missed", r2, 100.0 * eff,
            eff >= 0.9 ? "met" : "missed", std::thread::hardware_concurrency(), rs);
        return 0;
      });
  app->add_option("--reps", *reps, "Repetitions (medians reported)")->capture_default_str();
}

}  // namespace canyon::cli
