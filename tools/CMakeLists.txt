# tools/: the `canyon` CLI. Parses the command line and wires the libraries together.
canyon_library(canyon_tools
  SOURCES
    command_registry.cc
    cmd_version.cc
    cmd_demo.cc
    cmd_simulate.cc
    simulate_dataset.cc
    simulate_lidar.cc
    cmd_bench_gnss.cc
    cmd_bench.cc
    cmd_bench_rinex.cc
    cmd_allan.cc
    cmd_estimate.cc
    estimate_rtk.cc
    estimate_lio.cc
    estimate_tdla.cc
    cmd_evaluate.cc
    cmd_urbannav.cc
    urbannav_import.cc
    urbannav_truth.cc
    urbannav_bag.cc
    cmd_compare_real.cc
    compare_real.cc
    compare_real_stats.cc
    cmd_oracle.cc
    oracle_dataset.cc
    cmd_bench_rtk.cc
    cmd_scene.cc
    cmd_bench_scene.cc
    cmd_bench_embree.cc
    cmd_bench_lidar.cc
    cmd_bench_lio.cc
    cmd_lambda.cc
    cmd_bench_lambda.cc
    cmd_report.cc
    bench_runner.cc
    progress_bar.cc
    cmd_montecarlo.cc
    cmd_bench_montecarlo.cc
    cmd_stress.cc
  DEPS canyon_core canyon_estimator CLI11::CLI11 benchmark::benchmark
)

target_link_libraries(canyon_tools PUBLIC canyon_scenes canyon_sim)  # scene build, bench scene
target_link_libraries(canyon_tools PUBLIC canyon_sensors)  # bench lidar
target_link_libraries(canyon_tools PUBLIC canyon_reports)  # report
target_link_libraries(canyon_tools PUBLIC canyon_montecarlo)  # montecarlo, bench montecarlo

# compare-real finds its plot script in the source tree (override with --plot-script).
set_source_files_properties(cmd_compare_real.cc PROPERTIES COMPILE_DEFINITIONS
  CANYON_COMPARE_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/compare_real_plot.py")

add_executable(canyon main.cc)
target_link_libraries(canyon PRIVATE canyon_tools)
canyon_target_options(canyon)
