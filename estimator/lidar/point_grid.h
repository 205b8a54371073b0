// A uniform grid over a vector of 3D points for fixed-radius and bounded k-nearest searches
// (the LIO's local map, the 3DLA NLOS and VS maps). Built in linear time, where a k-d tree's
// build dominated maps rebuilt after every keyframe or batch. The cell edge is a hair above
// `radius_m`, so every point within radius_m of a query lies in the 3 x 3 x 3 cells around it
// whatever the rounding of x / cell; cells live in an open-addressing hash table, each a range
// of the point indices sorted by cell (ascending within a cell). Squared distances are summed
// over x, y, z in that order (as nanoflann's L2 adaptor does), so the neighbours, their order
// and the tests on them are those of the k-d trees before, up to exact ties (here by index).
// The points must outlive the grid and not change.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace canyon::lidar {

class PointGrid {
 public:
  PointGrid() = default;  // empty: no points
  PointGrid(const std::vector<Eigen::Vector3d>* points, double radius_m) { Build(points, radius_m); }
  // (Re)builds over `points`, reusing the grid's buffers (a map rebuilt after every keyframe
  // would otherwise fault in fresh pages each time).
  void Build(const std::vector<Eigen::Vector3d>* points, double radius_m);

  size_t size() const { return points_ ? points_->size() : 0; }
  double radius_m() const { return radius_m_; }

  // True when at least k points lie within radius_m of q (the k-th nearest within it).
  bool AtLeastWithinRadius(const Eigen::Vector3d& q, int k) const;
  // The k nearest points within max_distance_m of q, nearest first (ties by index): returns
  // how many were found (at most k; fewer when fewer lie that close). Searches the cells next
  // to q's first and widens to max_distance_m only when fewer than k lie within radius_m.
  int NearestWithin(const Eigen::Vector3d& q, int k, double max_distance_m, uint32_t* indices,
                    double* squared_distances) const;

 private:
  struct Slot {
    uint64_t key = kEmpty;
    uint32_t begin = 0, count = 0;
  };
  static constexpr uint64_t kEmpty = ~uint64_t{0};

  int64_t Coord(double x) const { return static_cast<int64_t>(std::floor(x / cell_m_)); }
  static uint64_t Key(int64_t i, int64_t j, int64_t k);
  size_t Probe(uint64_t key) const;  // the slot holding key, or the empty slot where it goes
  // f(index, squared distance) for every point in the cells within `reach` cells of q's;
  // f returns false to stop. False when stopped.
  template <class F>
  bool ForEachNear(const Eigen::Vector3d& q, int reach, F&& f) const;

  const std::vector<Eigen::Vector3d>* points_ = nullptr;
  double radius_m_ = 1.0, cell_m_ = 1.0;
  std::vector<uint32_t> order_, slot_of_;
  std::vector<Slot> slots_;  // size a power of two, at least twice the points
};

}  // namespace canyon::lidar
