# core/: what both the simulation side and the estimator need. Depends on no other folder of ours.
configure_file(version.h.in ${CMAKE_BINARY_DIR}/generated/core/version.h @ONLY)

canyon_library(canyon_core
  SOURCES
    error.cc
    gnss_time.cc
    geodesy.cc
    sat_id.cc
    signals.cc
    observation.cc
    rinex/rinex_text.cc
    rinex/rinex_file.cc
    rinex/rinex_obs_codes.cc
    rinex/rinex_obs_header.cc
    rinex/rinex_obs_record.cc
    rinex/rinex_obs_body2.cc
    rinex/rinex_obs_body3.cc
    rinex/rinex_obs_reader.cc
    rinex/rinex_nav_records.cc
    rinex/rinex_nav_reader.cc
    rinex/rinex_obs_writer.cc
    rinex/rinex_nav_writer.cc
    random.cc
    staged_output.cc
    ephemeris/kepler_orbit.cc
    ephemeris/glonass_orbit.cc
    ephemeris/ephemeris_store.cc
    atmosphere/klobuchar.cc
    atmosphere/troposphere.cc
    solution/pos_file.cc
    truth/truth_readers.cc
    config/yaml_reader.cc
    config/route_config.cc
    config/imu_model_config.cc
    csv_columns.cc
    trajectory.cc
    evaluation/csv_table.cc
    evaluation/satellites_csv.cc
    evaluation/truth_track.cc
    evaluation/truth_track_trajectory.cc
    evaluation/truth_track_llh.cc
    evaluation/ambiguity_truth.cc
    evaluation/gnss_truth_key.cc
    evaluation/metrics.cc
    evaluation/evaluate.cc
    evaluation/nlos_metrics.cc
    evaluation/comparison_table.cc
    evaluation/relative_error.cc
    imu/gravity.cc
    imu/imu_csv.cc
    imu/allan.cc
    imu/strapdown.cc
    config/value_range.cc
    config/city_config.cc
    config/gnss_config.cc
    config/lidar_config.cc
    config/lidar_model_config.cc
    lidar/sweep_geometry.cc
    lidar/lidar_sweep.cc
    lidar/sweep_file.cc
    dataset_meta.cc
    lidar/point_cloud_export.cc
    config/imu_config.cc
    config/scene_config.cc
    config/opencv_yaml.cc
    urbannav/urbannav_calib.cc
    urbannav/tum_trajectory.cc
    urbannav/rosbag_reader.cc
    urbannav/rosbag_writer.cc
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json ZLIB::ZLIB
)
target_include_directories(canyon_core PUBLIC ${CMAKE_BINARY_DIR}/generated)
# ROS bag reading stays private to core/urbannav/rosbag_reader.cc. The ROS 1 message headers
# use std::allocator<void>::rebind, removed in C++20, so this one file is compiled as C++17.
set_source_files_properties(urbannav/rosbag_reader.cc urbannav/rosbag_writer.cc PROPERTIES
  INCLUDE_DIRECTORIES "${rosbag_storage_INCLUDE_DIRS}" COMPILE_OPTIONS "-std=c++17"
  SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(canyon_core PRIVATE ${rosbag_storage_LIBRARIES} rostime roscpp_serialization cpp_common)
