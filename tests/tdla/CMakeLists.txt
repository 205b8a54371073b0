canyon_test(tdla_test
  SOURCES
    tdla_test_util.cc
    factors_test.cc
    weights_vs_test.cc
    window_ambiguity_test.cc
    td_slip_test.cc
    nlos_map_test.cc
    cn0_template_test.cc
    pose_graph_test.cc
    cold_fix_gate_test.cc
    code_reanchor_test.cc
  DEPS canyon_estimator canyon_core Ceres::ceres
)
canyon_test(tdla_evaluate_test
  SOURCES evaluate_tdla_test.cc
  DEPS canyon_core
)
canyon_test(tdla_pipeline_test
  SOURCES tdla_pipeline_test.cc
  DEPS canyon_estimator canyon_core
  TIMEOUT 600
)
add_dependencies(tdla_pipeline_test canyon)
# The issue's 10-minute, 3-seed goal runs: hours of CPU, so label `long` (make validate-long),
# outside make test and make validate (CI).
canyon_test(tdla_validation_test
  SOURCES tdla_validation_test.cc
  DEPS canyon_core
  LABELS long
  TIMEOUT 14400
)
add_dependencies(tdla_validation_test canyon)
