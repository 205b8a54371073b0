canyon_test(lidar_frontend_test
  SOURCES
    synthetic_scans.cc
    deskew_test.cc
    plane_features_test.cc
    local_map_test.cc
    point_grid_test.cc
    point_to_plane_factor_test.cc
    scan_to_map_test.cc
    real_sweep_test.cc
  DEPS canyon_estimator canyon_core Ceres::ceres
)
