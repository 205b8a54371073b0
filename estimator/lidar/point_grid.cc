#include "estimator/lidar/point_grid.h"

#include <algorithm>

namespace canyon::lidar {
namespace {

double Dist2(const Eigen::Vector3d& q, const Eigen::Vector3d& p) {
  double d2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = q[i] - p[i];
    d2 += d * d;
  }
  return d2;
}

}  // namespace

void PointGrid::Build(const std::vector<Eigen::Vector3d>* points, double radius_m) {
  points_ = points;
  radius_m_ = radius_m;
  cell_m_ = radius_m * (1.0 + 1e-9);
  const std::vector<Eigen::Vector3d>& pts = *points_;
  size_t cap = 16;
  while (cap < 2 * pts.size()) cap <<= 1;
  slots_.assign(cap, Slot{});
  std::vector<uint32_t>& slot_of = slot_of_;
  slot_of.resize(pts.size());
  for (size_t n = 0; n < pts.size(); ++n) {
    const Eigen::Vector3d& p = pts[n];
    const uint64_t key = Key(Coord(p.x()), Coord(p.y()), Coord(p.z()));
    const size_t i = Probe(key);
    slots_[i].key = key;
    ++slots_[i].count;
    slot_of[n] = static_cast<uint32_t>(i);
  }
  uint32_t next = 0;
  for (Slot& s : slots_) {
    s.begin = next;
    next += s.count;
    s.count = 0;
  }
  order_.resize(pts.size());
  for (size_t n = 0; n < pts.size(); ++n) {
    Slot& s = slots_[slot_of[n]];
    order_[s.begin + s.count++] = static_cast<uint32_t>(n);
  }
}

uint64_t PointGrid::Key(int64_t i, int64_t j, int64_t k) {
  // 21 bits per axis (+-1e6 cells); cells further out alias, which only adds candidates that
  // the distance test then rejects.
  const auto c = [](int64_t v) { return static_cast<uint64_t>(v + (int64_t{1} << 20)) & 0x1FFFFF; };
  return (c(i) << 42) | (c(j) << 21) | c(k);
}

size_t PointGrid::Probe(uint64_t key) const {
  uint64_t h = key * 0x9E3779B97F4A7C15ULL;
  h ^= h >> 29;
  const size_t mask = slots_.size() - 1;
  size_t i = static_cast<size_t>(h) & mask;
  while (slots_[i].key != key && slots_[i].key != kEmpty) i = (i + 1) & mask;
  return i;
}

template <class F>
bool PointGrid::ForEachNear(const Eigen::Vector3d& q, int reach, F&& f) const {
  const std::vector<Eigen::Vector3d>& pts = *points_;
  const int64_t ci = Coord(q.x()), cj = Coord(q.y()), ck = Coord(q.z());
  for (int64_t i = ci - reach; i <= ci + reach; ++i) {
    for (int64_t j = cj - reach; j <= cj + reach; ++j) {
      for (int64_t k = ck - reach; k <= ck + reach; ++k) {
        const Slot& s = slots_[Probe(Key(i, j, k))];
        if (s.key == kEmpty) continue;
        for (uint32_t m = s.begin; m < s.begin + s.count; ++m) {
          if (!f(order_[m], Dist2(q, pts[order_[m]]))) return false;
        }
      }
    }
  }
  return true;
}

bool PointGrid::AtLeastWithinRadius(const Eigen::Vector3d& q, int k) const {
  if (k <= 0) return true;
  if (size() == 0) return false;
  const double r2 = radius_m_ * radius_m_;
  int found = 0;
  return !ForEachNear(q, 1, [&](uint32_t, double d2) {
    found += d2 <= r2 ? 1 : 0;
    return found < k;
  });
}

int PointGrid::NearestWithin(const Eigen::Vector3d& q, int k, double max_distance_m,
                             uint32_t* indices, double* squared_distances) const {
  if (k <= 0 || size() == 0 || !q.allFinite()) return 0;
  const double max_d2 = max_distance_m * max_distance_m;
  const double r2 = radius_m_ * radius_m_;
  // The k smallest (squared distance, index) pairs seen so far, ascending, in the caller's arrays.
  int n = 0;
  const auto before = [&](double d2, uint32_t i, int j) {
    return d2 < squared_distances[j] || (d2 == squared_distances[j] && i < indices[j]);
  };
  const auto search = [&](int reach, double within2) {
    n = 0;
    ForEachNear(q, reach, [&](uint32_t i, double d2) {
      if (!(d2 <= within2) || (n == k && !before(d2, i, k - 1))) return true;
      int j = n < k ? n++ : k - 1;
      for (; j > 0 && before(d2, i, j - 1); --j) {
        squared_distances[j] = squared_distances[j - 1];
        indices[j] = indices[j - 1];
      }
      squared_distances[j] = d2;
      indices[j] = i;
      return true;
    });
    return n == k;
  };
  // The cells next to q's hold every point within radius_m: k of them that close are the k
  // nearest. Otherwise every cell that can hold a point within max_distance_m.
  if (!search(1, std::min(r2, max_d2)) && max_d2 > r2) {
    search(static_cast<int>(std::floor(max_distance_m / radius_m_)) + 1, max_d2);
  }
  return n;
}

}  // namespace canyon::lidar
