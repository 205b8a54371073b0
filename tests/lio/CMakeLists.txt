canyon_test(lio_test
  SOURCES
    imu_preintegration_test.cc
    imu_factor_test.cc
    marginalization_test.cc
    relative_error_test.cc
    lio_estimator_test.cc
    lio_corridor_test.cc
    robust_loss_test.cc
    lidar_meta_test.cc
  DEPS canyon_estimator Ceres::ceres
)
canyon_test(lio_validation_test
  SOURCES lio_dataset_test.cc
  DEPS canyon_estimator
  LABELS validation
  TIMEOUT 1200
)
# Simulates 8 s of urban_canyon_1 with a non-default LiDAR mounting, then runs the CLI.
canyon_test(lio_extrinsic_test
  SOURCES lio_extrinsic_dataset_test.cc
  DEPS canyon_core
  LABELS validation
  TIMEOUT 900
)
add_dependencies(lio_extrinsic_test canyon)
