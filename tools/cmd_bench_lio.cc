// `canyon bench lio [--dataset DIR | --scene SCENE --seconds S]`: the LiDAR/IMU odometry
// (`canyon estimate -m lio`: read the sweeps, deskew, features, scan-to-map, window solve, write)
// on a short simulated dataset, in process, medians of 5 repetitions. Without --dataset the
// first S seconds of the scene (urban_canyon_1) are simulated once into a temporary folder.
// Prints the real-time factor in CPU time (one core; the goal of issue #10 is >= 2x) and the
// per-stage CPU timings of the last run (run.json).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "estimator/lio/lio_run.h"
#include "tools/bench_runner.h"
#include "tools/command_registry.h"
#include "tools/simulate_dataset.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;

struct BenchLioArgs {
  std::string dataset;  // empty: simulate
  std::string scene = "scenes/data/urban_canyon_1.yaml";
  double seconds = 5.0;
  int repetitions = 5;
};

int Run(const BenchLioArgs& a) {
  if (a.repetitions < 1) return ReportError(BadInput("--repetitions must be >= 1"));
  const fs::path tmp = fs::temp_directory_path() / ("canyon_bench_lio_" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(tmp, ec);
  std::string dataset = a.dataset;
  if (dataset.empty()) {
    if (!(a.seconds > 0.5)) return ReportError(BadInput("--seconds must be > 0.5"));
    if (!fs::exists(a.scene)) {
      return ReportError(NotFound("scene file not found (run from the source tree or give --scene)",
                                  a.scene));
    }
    SimulateOptions so;
    so.scene_path = a.scene;
    so.out_dir = (tmp / "ds").string();
    so.duration_s = a.seconds;
    so.progress = false;
    std::cout << "simulating " << a.seconds << " s of " << a.scene << " ...\n";
    auto sim = RunSimulate(so);
    if (!sim.ok()) return ReportError(sim.error());
    dataset = so.out_dir;
  } else if (!fs::is_directory(dataset)) {
    return ReportError(NotFound("dataset folder not found", dataset));
  }
  const std::string out = (tmp / "out").string();
  lio::LioRunRequest req{dataset, out, "", 10, a.dataset.empty() ? 0.0 : a.seconds};
  auto first = lio::RunLioOnDataset(req);  // warm-up, and a clear error before benchmarking
  if (!first.ok()) return ReportError(first.error());

  ClearBenchmarks();
  benchmark::RegisterBenchmark("lio/estimate", [req](benchmark::State& st) {
    for (auto _ : st) {
      auto r = lio::RunLioOnDataset(req);
      if (!r.ok()) {
        st.SkipWithError(r.error().ToString().c_str());
        break;
      }
      benchmark::DoNotOptimize(r->frames);
    }
  })->Unit(benchmark::kMillisecond)->Iterations(1);
  BenchOptions bo;
  bo.repetitions = a.repetitions;
  const auto medians = RunBenchmarks(bo);
  auto it = medians.find("lio/estimate");
  if (it == medians.end() || !(it->second.cpu_time_s > 0.0)) {
    return ReportError(Failure("benchmark produced no timing"));
  }
  std::ifstream in(fs::path(out) / "run.json");
  const nlohmann::json run = nlohmann::json::parse(in, nullptr, false);
  const double data_s = run.is_object() ? run.value("data_duration_s", 0.0) : 0.0;
  std::printf("lio: %s, %d sweeps (%.1f s of data), %d keyframes\n", dataset.c_str(),
              first->frames, data_s, first->keyframes);
  std::printf("median of %d: %.3f s CPU, %.3f s wall per run (read, estimate, write)\n",
              a.repetitions, it->second.cpu_time_s, it->second.real_time_s);
  if (run.is_object() && run.contains("timings_s")) {
    std::printf("stages of the last run (CPU s):");
    for (const char* k : {"read_sweeps", "deskew", "features", "correspondences", "optimisation",
                          "marginalisation", "map"}) {
      if (run["timings_s"].contains(k)) std::printf(" %s %.3f", k, run["timings_s"][k].get<double>());
    }
    std::printf("\n");
  }
  std::printf("x_real_time_cpu %.2f\n", data_s / it->second.cpu_time_s);
  std::printf("x_real_time_wall %.2f\n", data_s / it->second.real_time_s);
  fs::remove_all(tmp, ec);
  return 0;
}

}  // namespace

void RegisterBenchLioCommand(CommandRegistry& r) {
  auto a = std::make_shared<BenchLioArgs>();
  CLI::App* app = r.AddTo(BenchApp(), "lio",
                          "LiDAR/IMU odometry (-m lio) on a short simulated dataset (one core)",
                          [a] { return Run(*a); });
  app->add_option("--dataset", a->dataset,
                  "An existing simulated dataset (its first --seconds); default: simulate one")
      ->capture_default_str();
  app->add_option("--scene", a->scene, "Scene to simulate")->capture_default_str();
  app->add_option("--seconds", a->seconds, "Seconds of data")->capture_default_str();
  app->add_option("--repetitions", a->repetitions, "Benchmark repetitions")->capture_default_str();
}

}  // namespace canyon::cli
