#include "scenes/city_builder.h"

#include <algorithm>
#include <cmath>

#include "core/geodesy.h"
#include "core/random.h"
#include "scenes/city_crowns.h"
#include "scenes/city_footprints.h"
#include "scenes/city_heights.h"
#include "scenes/city_layout.h"
#include "scenes/city_vehicles.h"
#include "scenes/mesh_check.h"
#include "sim/route_path.h"

namespace canyon::scenes {
namespace {

using config::CityOptions;
using config::RangeD;

// Parts of one object are disjoint closed shells (so each object passes CheckMesh): the tower
// stands 2 cm above the podium roof, the trunk ends 5 cm below the crown.
constexpr double kTowerGap_m = 0.02;
constexpr double kTrunkGap_m = 0.05;

double Draw(const RangeD& r, RandomStream& rng) { return r.min == r.max ? r.min : rng.Uniform(r.min, r.max); }

struct MaterialIds {
  uint16_t ground, concrete, roof, glass, foliage, vehicle;
};

MaterialIds SetUpMaterials(TriangleMesh* mesh) {
  MaterialIds ids{};
  for (const Material& m : DefaultMaterials()) {
    const uint16_t i = mesh->MaterialIndex(m);
    switch (m.surface_class) {
      case SurfaceClass::kGround: ids.ground = i; break;
      case SurfaceClass::kFacade: ids.concrete = i; break;
      case SurfaceClass::kRoof: ids.roof = i; break;
      case SurfaceClass::kGlass: ids.glass = i; break;
      case SurfaceClass::kFoliage: ids.foliage = i; break;
      case SurfaceClass::kVehicle: ids.vehicle = i; break;
    }
  }
  return ids;
}

// A closed prism over a simple footprint (mesh_check.h): walls `wall`, top and bottom `cap`
// (indices into mesh->materials).
Status AppendPrism(const std::vector<Eigen::Vector2d>& footprint, double z0, double z1, uint16_t wall,
                   uint16_t cap, uint32_t object_id, TriangleMesh* mesh) {
  ExtrusionMaterials em;
  em.facade = mesh->materials[wall];
  em.roof = mesh->materials[cap];
  em.bottom = mesh->materials[cap];
  const TriangleMesh prism = ExtrudeFootprint(footprint, z0, z1, em, object_id);
  if (prism.num_triangles() == 0) return BadInput("cannot extrude footprint");
  mesh->Append(prism);
  return Status::Ok();
}

std::vector<Eigen::Vector2d> Rect(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
}

std::vector<Eigen::Vector2d> RegularPolygon(const Eigen::Vector2d& c, double r, int n) {
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    p.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

class Builder {
 public:
  Builder(const CityOptions& o, uint64_t seed)
      : o_(o),
        layout_rng_(seed, "city.layout"),
        building_rng_(seed, "city.buildings"),
        tree_rng_(seed, "city.trees"),
        vehicle_rng_(seed, "city.vehicles") {
    mat_ = SetUpMaterials(&city_.static_mesh);
  }

  Result<City> Build(const std::vector<Eigen::Vector2d>& route, bool closed,
                     const std::vector<Eigen::Vector2d>& drive_path) {
    for (const config::ExplicitBuilding& b : o_.buildings) {
      if (Status s = AddExplicit(b); !s.ok()) return s.error();
    }
    CityLayout layout;
    if (o_.layout != "none" || route.size() >= 2) {
      auto l = MakeCityLayout(o_, route, layout_rng_);
      if (!l.ok()) return l.error();
      layout = std::move(*l);
    }
    if (o_.layout != "none") {
      for (const Lot& lot : layout.lots) {
        if (Status s = AddLotBuilding(lot); !s.ok()) return s.error();
      }
    } else {
      for (size_t i = 0; i + 1 < route.size(); ++i) {  // the route's road, for the metrics
        city_.streets.push_back({route[i], route[i + 1], 2.0 * layout.route_corridor.half_width_m[i]});
      }
    }
    if (o_.layout != "none" || route.size() >= 2) {
      city_.streets.insert(city_.streets.end(), layout.streets.begin(), layout.streets.end());
    }
    if (Status s = AddVehicles(layout.route_corridor, closed, drive_path); !s.ok()) return s.error();
    if (o_.layout != "none") {
      if (Status s = AddTrees(layout); !s.ok()) return s.error();
    }
    if (o_.ground.enabled) {
      if (Status s = AddGround(route); !s.ok()) return s.error();
    }
    return std::move(city_);
  }

 private:
  Status AddExplicit(const config::ExplicitBuilding& b) {
    std::vector<Eigen::Vector2d> fp = b.footprint_enu_m;
    if (Status s = ValidateFootprint(fp); !s.ok()) {
      return BadInput(s.error().message, b.file, b.line, b.key);
    }
    MakeCounterClockwise(&fp);
    Building out;
    out.object_id = next_id_++;
    out.footprint_enu_m = fp;
    out.height_m = b.height_m;
    out.glass = b.material == "glass";
    const uint16_t wall = out.glass ? mat_.glass : mat_.concrete;
    if (Status s = AppendPrism(fp, b.base_m, b.height_m, wall, mat_.roof, out.object_id,
                                 &city_.static_mesh);
        !s.ok()) {
      return BadInput(s.error().message, b.file, b.line, b.key);
    }
    city_.buildings.push_back(std::move(out));
    return Status::Ok();
  }

  // Every lot draws the same number of deviates up to its footprint, so a skipped lot never
  // shifts the next lot's shape.
  Status AddLotBuilding(const Lot& lot) {
    RandomStream& rng = building_rng_;
    const bool filled = rng.Bernoulli(o_.fill_probability);
    const double height = DrawHeight(o_.height, rng);
    const bool podium = rng.Bernoulli(o_.podium.probability);
    const double podium_h = Draw(o_.podium.height_m, rng);
    const double inset = Draw(o_.podium.tower_inset_m, rng);
    const bool glass = rng.Bernoulli(o_.glass_probability);
    RandomStream shape_rng(rng.Next());
    if (!filled) return Status::Ok();
    const FootprintShape shape = PickFootprintShape(o_.shapes, shape_rng);
    Building b;
    b.object_id = next_id_;
    b.height_m = height;
    const bool with_podium = podium && height > podium_h + 10.0 &&
                             std::min(lot.half_u_m, lot.half_v_m) > inset + 4.0;
    const bool tower = with_podium || height >= 40.0;
    b.glass = tower && glass;
    const uint16_t tower_wall = b.glass ? mat_.glass : mat_.concrete;
    TriangleMesh part;
    part.materials = city_.static_mesh.materials;
    if (with_podium) {
      const auto c = lot.Corners();
      b.footprint_enu_m.assign(c.begin(), c.end());
      b.has_podium = true;
      b.podium_height_m = podium_h;
      b.tower_footprint_enu_m = MakeFootprint(lot.Inset(inset), shape, shape_rng);
      if (!ValidateFootprint(b.tower_footprint_enu_m).ok()) return Status::Ok();  // skip the lot
      if (Status s = AppendPrism(b.footprint_enu_m, 0.0, podium_h, mat_.concrete, mat_.roof, b.object_id, &part);
          !s.ok()) {
        return Status::Ok();
      }
      if (Status s = AppendPrism(b.tower_footprint_enu_m, podium_h + kTowerGap_m, height, tower_wall, mat_.roof,
                                 b.object_id, &part);
          !s.ok()) {
        return Status::Ok();
      }
    } else {
      b.footprint_enu_m = MakeFootprint(lot, shape, shape_rng);
      if (!ValidateFootprint(b.footprint_enu_m).ok()) return Status::Ok();
      if (Status s = AppendPrism(b.footprint_enu_m, 0.0, height, tower_wall, mat_.roof, b.object_id, &part);
          !s.ok()) {
        return Status::Ok();
      }
    }
    city_.static_mesh.Append(part);
    ++next_id_;
    city_.buildings.push_back(std::move(b));
    return Status::Ok();
  }

  Status AddVehicles(const Corridor& corridor, bool closed, const std::vector<Eigen::Vector2d>& drive_path) {
    std::vector<Vehicle> vehicles = PlaceVehicles(o_.vehicles, corridor, closed, drive_path, vehicle_rng_);
    for (Vehicle& v : vehicles) {
      v.object_id = next_id_++;
      TriangleMesh m = VehicleMesh(v.kind, v.object_id);
      if (v.moving) {
        v.mesh_body = std::move(m);
      } else {
        for (Eigen::Vector3d& p : m.vertices_enu_m) p = v.T_body_to_enu * p;
        city_.static_mesh.Append(m);
        parked_.push_back(v.T_body_to_enu.translation().head<2>());
        parked_radius_.push_back(0.5 * v.length_m);
      }
      city_.vehicles.push_back(std::move(v));
    }
    return Status::Ok();
  }

  // Crowns stay on the sidewalk side: at most kOverhang over the road, 0.2 m off the facades.
  Status AddTrees(const CityLayout& layout) {
    constexpr double kOverhang = 1.0;
    const config::TreeOptions& t = o_.trees;
    RandomStream& rng = tree_rng_;
    for (const TreeSlot& slot : layout.tree_slots) {
      const bool planted = rng.Bernoulli(t.probability);
      double r = Draw(t.crown_radius_m, rng);
      const double crown_h = Draw(t.crown_height_m, rng);
      const double trunk_h = Draw(t.trunk_height_m, rng);
      if (!planted) continue;
      r = std::min(r, 0.5 * (slot.room_m + kOverhang - 0.2));
      if (r < 0.5) continue;
      const double off = std::clamp(t.kerb_offset_m, std::max(r - kOverhang, t.trunk_radius_m),
                                    std::max(slot.room_m - r - 0.2, t.trunk_radius_m));
      const Eigen::Vector2d p = slot.kerb_enu_m + slot.into_sidewalk * off;
      if (!layout.route_corridor.points.empty() &&
          layout.route_corridor.Clearance(p) < t.trunk_radius_m) {
        continue;
      }
      bool blocked = false;
      for (size_t i = 0; i < parked_.size() && !blocked; ++i) {
        blocked = (parked_[i] - p).norm() < parked_radius_[i] + r + 0.5;
      }
      if (blocked || InsideAnyLot(layout, p, r)) continue;
      Tree tree;
      tree.object_id = next_id_++;
      tree.p_enu_m = p;
      tree.crown_center_enu_m = p;
      tree.trunk_height_m = trunk_h;
      tree.crown_radius_m = r;
      tree.crown_height_m = crown_h;
      if (Status s = AppendPrism(RegularPolygon(p, t.trunk_radius_m, 6), 0.0, trunk_h - kTrunkGap_m,
                                 mat_.foliage, mat_.foliage, tree.object_id, &city_.static_mesh);
          !s.ok()) {
        return s;
      }
      AppendCrown(Eigen::Vector3d(p.x(), p.y(), trunk_h + 0.5 * crown_h), r, 0.5 * crown_h,
                  mat_.foliage, tree.object_id, &city_.static_mesh);
      city_.trees.push_back(tree);
    }
    return Status::Ok();
  }

  // True when the crown (radius r around p) reaches into a lot; lots near p only (brute force
  // over lots whose centre is within 100 m).
  bool InsideAnyLot(const CityLayout& layout, const Eigen::Vector2d& p, double r) const {
    for (const Lot& lot : layout.lots) {
      const Eigen::Vector2d d = p - lot.center_enu_m;
      if (d.squaredNorm() > 1e4) continue;
      if (std::abs(d.dot(lot.u)) < lot.half_u_m + r + 0.2 && std::abs(d.dot(lot.v)) < lot.half_v_m + r + 0.2) {
        return true;
      }
    }
    return false;
  }

  Status AddGround(const std::vector<Eigen::Vector2d>& route) {
    Eigen::Vector2d lo(0, 0), hi(0, 0);
    for (const Eigen::Vector3d& v : city_.static_mesh.vertices_enu_m) {
      lo = lo.cwiseMin(v.head<2>());
      hi = hi.cwiseMax(v.head<2>());
    }
    for (const Eigen::Vector2d& p : route) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector2d m = Eigen::Vector2d::Constant(o_.ground.margin_m + 1.0);
    return AppendPrism(Rect(lo - m, hi + m), -1.0, 0.0, mat_.ground, mat_.ground, 0, &city_.static_mesh);
  }

  const CityOptions& o_;
  RandomStream layout_rng_, building_rng_, tree_rng_, vehicle_rng_;
  City city_;
  MaterialIds mat_{};
  uint32_t next_id_ = 1;
  std::vector<Eigen::Vector2d> parked_;
  std::vector<double> parked_radius_;
};

}  // namespace

std::vector<Eigen::Vector2d> RoutePolyline(const config::RouteOptions& route) {
  std::vector<Eigen::Vector2d> p = route.waypoints_enu_m;
  if (route.loop && p.size() >= 3) p.push_back(p.front());
  return p;
}

TriangleMesh VehicleMesh(VehicleKind kind, uint32_t object_id) {
  TriangleMesh m;
  const MaterialIds mat = SetUpMaterials(&m);
  const VehicleSize sz = SizeOf(kind);
  const double hl = 0.5 * sz.length_m, hw = 0.5 * sz.width_m;
  constexpr double kClearance = 0.3;  // body above the road
  if (kind == VehicleKind::kBus) {
    (void)AppendPrism(Rect({-hl, -hw}, {hl, hw}), kClearance, sz.height_m, mat.vehicle, mat.vehicle,
                      object_id, &m);
  } else {  // cab in front (2.2 m, 3.0 m tall), box behind
    (void)AppendPrism(Rect({hl - 2.2, -hw}, {hl, hw}), kClearance, 3.0, mat.vehicle, mat.vehicle,
                      object_id, &m);
    (void)AppendPrism(Rect({-hl, -hw}, {hl - 2.3, hw}), kClearance, sz.height_m, mat.vehicle,
                      mat.vehicle, object_id, &m);
  }
  return m;
}

Result<City> BuildCity(const CityOptions& options, const config::RouteOptions* route, uint64_t seed) {
  std::string why;
  if (!options.IsValid(&why)) return BadInput("city: " + why);
  std::vector<Eigen::Vector2d> polyline;
  bool closed = false;
  if (route) {
    polyline = RoutePolyline(*route);
    closed = route->loop && route->waypoints_enu_m.size() >= 3;
  }
  if (options.layout == "route_blocks" && polyline.size() < 2) {
    return BadInput("city.layout route_blocks needs a route with at least 2 waypoints");
  }
  // The path the ego really drives (rounded corners), every 0.5 m: the moving vehicles' lane.
  std::vector<Eigen::Vector2d> drive_path;
  if (route && polyline.size() >= 2) {
    auto path = sim::RoutePath::Build(*route);
    if (!path.ok()) return path.error();
    const int n = std::max(2, static_cast<int>(std::ceil(path->length_m() / 0.5)));
    const int last = closed ? n - 1 : n;  // a loop's point at s = length is its first again
    for (int k = 0; k <= last; ++k) drive_path.push_back(path->At(path->length_m() * k / n).p_en_m);
  }
  Builder b(options, seed);
  return b.Build(polyline, closed, drive_path);
}

}  // namespace canyon::scenes
