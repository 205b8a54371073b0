// Planar feature extraction (LOAM, Zhang & Singh 2014, Sec. V-A; the paper's Sec. III-C):
// 1. Smoothness per ring: c_i = |sum_{j in S, j != i} (p_j - p_i)| / (|S| * |p_i|) over the
//    `curvature_half_window` neighbours each side on the same ring (in firing order).
//    Points next to a range jump (occlusion boundary) or with a neighbour gap are not candidates.
// 2. Each ring is cut into `sectors_per_ring` equal index sectors; in each, the lowest-c points
//    below `max_smoothness` are taken (at most `max_per_sector`), skipping the neighbours of an
//    already selected point (even spread).
// 3. Planarity check of the local patch: the 2w+1 ring neighbours of the point plus, on two
//    other rings (r-1 and r+1; r+1, r+2 on the lowest ring; r-2, r-1 on the highest), the
//    nearest point (k-d tree per ring, within patch_radius_m) and its w neighbours each side
//    along that ring; all three windows widen to half the distance of the farther other ring
//    (at most max_patch_half_window columns each side: the ground's rings are far apart).
//    (Nearest neighbours in 3D alone would all sit on the point's own ring: the rings are ~8x
//    sparser than the columns, and a line says nothing about a plane.)
//    Eigenvalues l1 <= l2 <= l3 of the patch covariance must satisfy l1 <= max_plane_ratio * l2
//    (thin) and l2 >= min_spread_ratio * l3 (not a line), and every patch point must be within
//    max_patch_distance_m of the plane. The normal is the eigenvector of l1, pointing to the
//    sensor.
// 4. Optional voxel downsampling of the kept features (one per voxel, the point nearest the
//    voxel's centroid of features, deterministic).
// Points are taken as given (deskew first). Output in the same (LiDAR) frame.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "estimator/lidar/scan_cloud.h"

namespace canyon::lidar {

struct PlaneFeatureOptions {
  int curvature_half_window = 5;   // LOAM: 5 each side
  double max_smoothness = 0.02;    // c threshold (dimensionless)
  int sectors_per_ring = 6;        // LOAM: 6
  int max_per_sector = 40;         // features per sector and ring
  double min_range_m = 1.5;
  double max_range_m = 80.0;
  double max_neighbour_gap_ratio = 0.1;  // |r_j - r_i| / r_i above: occlusion edge, rejected
  double patch_radius_m = 2.0;     // the other rings' nearest points must be within this
  // The patch's ring windows widen (up to this many columns each side) to half the distance of
  // the farther other ring, so that a ground patch is not three short parallel strokes.
  int max_patch_half_window = 15;
  double max_patch_distance_m = 0.1;  // every patch point within this of the patch plane
  double max_plane_ratio = 0.05;   // l1 / l2 at most
  double min_spread_ratio = 0.05;  // l2 / l3 at least
  double voxel_size_m = 0.0;       // 0: no downsampling
  bool IsValid(std::string* why) const;
};

struct PlaneFeatureStats {
  size_t num_input = 0;
  size_t num_candidates = 0;        // smooth enough and selected per sector
  size_t num_rejected_patch = 0;    // failed the eigenvalue check
  size_t num_rejected_voxel = 0;
  size_t num_features = 0;
};

struct PlanarFeatures {
  std::vector<Eigen::Vector3d> points_lidar_m;
  std::vector<Eigen::Vector3d> normals_lidar;   // unit, from the patch
  std::vector<int> source_index;                // into ScanCloud::points
  PlaneFeatureStats stats;
};

// Needs rings (cloud.has_ring); a cloud without rings gives an empty result with
// num_input set (call AssignRingsByElevation first).
PlanarFeatures ExtractPlanarFeatures(const ScanCloud& cloud, const PlaneFeatureOptions& options);

// Smoothness c_i of every point (NaN where undefined: ring ends, gaps); exposed for tests.
std::vector<double> ComputeSmoothness(const ScanCloud& cloud, const PlaneFeatureOptions& options);

// One point per voxel (the one nearest its voxel's centroid); indices into `points`, ascending.
std::vector<int> VoxelDownsample(const std::vector<Eigen::Vector3d>& points, double voxel_size_m);

}  // namespace canyon::lidar
