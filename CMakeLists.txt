cmake_minimum_required(VERSION 3.25)
project(canyon VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release at -O2, not CMake's -O3: a clean `make test` on 2 cores must stay under 15 minutes
# (measured 15 min 55 s at -O3), and GCC 12's -O2 already vectorises with the cheap cost model.
string(REPLACE "-O3" "-O2" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
string(REPLACE "-O3" "-O2" CMAKE_C_FLAGS_RELEASE "${CMAKE_C_FLAGS_RELEASE}")

# Debian's ROS bag libraries need the system Python (the pyenv one lacks ament_package).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "System Python for Debian's ROS packages")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake /usr/share/cmake/geographiclib)
include(CompilerOptions)

# Dependencies: all Debian 12 packages (tools/install_deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GeographicLib REQUIRED)
find_package(nanoflann REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)  # libopenmpi-dev (montecarlo/mpi_runner.cc)
find_package(rosbag_storage QUIET)  # librosbag-storage-dev (core/urbannav/rosbag_reader.cc)
if(NOT rosbag_storage_FOUND)
  message(FATAL_ERROR "rosbag_storage not found: install librosbag-storage-dev and "
                      "libsensor-msgs-dev (tools/install_deps.sh) and configure with /usr/bin/python3 "
                      "first on PATH (see docs/urbannav.md)")
endif()

enable_testing()
include(CanyonTest)

add_subdirectory(core)
add_subdirectory(sim)
add_subdirectory(scenes)
add_subdirectory(sensors)
add_subdirectory(estimator)
add_subdirectory(reports)
add_subdirectory(montecarlo)
add_subdirectory(tools)
add_subdirectory(tests)
