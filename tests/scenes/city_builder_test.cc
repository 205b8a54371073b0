// The city builder: closed, outward-oriented meshes, deterministic bytes from the city seed,
// buildings off the road, heights in range, vehicles where they belong.
#include "scenes/city_builder.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "core/config/scene_config.h"
#include "scenes/city_footprints.h"
#include "scenes/city_heights.h"
#include "scenes/city_geometry.h"
#include "scenes/mesh_check.h"
#include "scenes/mesh_io.h"
#include "sim/route_path.h"
#include "tests/util/test_data.h"

namespace canyon::scenes {
namespace {

config::SceneConfig Shipped(const std::string& name) {
  auto c = config::LoadSceneConfig((test::SourceRoot() / "scenes/data" / (name + ".yaml")).string());
  EXPECT_TRUE(c.ok()) << c.error().ToString();
  return c.ok() ? *c : config::SceneConfig{};
}

City Build(const config::SceneConfig& c, uint64_t seed) {
  auto city = BuildCity(c.city, &c.route, seed);
  EXPECT_TRUE(city.ok()) << city.error().ToString();
  return city.ok() ? std::move(*city) : City{};
}

TEST(CityBuilder, MeshesAreClosedAndOutwardOriented) {
  for (const char* name : {"urban_canyon_1", "urban_canyon_2", "single_wall"}) {
    const config::SceneConfig c = Shipped(name);
    const City city = Build(c, c.seeds.city);
    ASSERT_GT(city.static_mesh.num_triangles(), 10u);
    MeshCheckOptions mo;
    mo.ground_may_be_open = false;  // the ground is a closed slab too
    const MeshCheckReport r = CheckMesh(city.ExportMesh(0.0), mo);
    EXPECT_TRUE(r.closed()) << name << ": " << r.Summary();
    EXPECT_TRUE(r.consistently_oriented()) << name << ": " << r.Summary();
    EXPECT_EQ(r.degenerate_faces, 0u) << name << ": " << r.Summary();
    EXPECT_EQ(r.self_intersecting_pairs, 0u) << name << ": " << r.Summary();
    for (const Vehicle& v : city.vehicles) {
      if (!v.moving) continue;
      EXPECT_TRUE(CheckMesh(v.mesh_body).ok()) << CheckMesh(v.mesh_body).Summary();
    }
  }
}

TEST(CityBuilder, SameSeedSameBytesOtherSeedOtherCity) {
  const config::SceneConfig c = Shipped("urban_canyon_2");
  const std::string a = PlyBytes(Build(c, 5).ExportMesh(0.0));
  const std::string b = PlyBytes(Build(c, 5).ExportMesh(0.0));
  const std::string d = PlyBytes(Build(c, 6).ExportMesh(0.0));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, d);
}

TEST(CityBuilder, FootprintsAreSimpleAndOffTheRoad) {
  for (const char* name : {"urban_canyon_1", "urban_canyon_2"}) {
    const config::SceneConfig c = Shipped(name);
    const City city = Build(c, c.seeds.city);
    ASSERT_GT(city.buildings.size(), 50u);
    const std::vector<Eigen::Vector2d> route = RoutePolyline(c.route);
    int polygons = 0, podiums = 0, glass = 0;
    for (const Building& b : city.buildings) {
      FootprintInfo info;
      ASSERT_TRUE(ValidateFootprint(b.footprint_enu_m, &info).ok());
      EXPECT_TRUE(info.counter_clockwise);
      EXPECT_GE(b.height_m, c.city.height.min_m);
      EXPECT_LE(b.height_m, c.city.height.max_m);
      if (b.footprint_enu_m.size() > 4) ++polygons;
      if (b.has_podium) {
        ++podiums;
        ASSERT_TRUE(ValidateFootprint(b.tower_footprint_enu_m).ok());
        EXPECT_LT(b.podium_height_m, b.height_m);
      }
      if (b.glass) ++glass;
      // Every footprint vertex keeps at least half the narrowest street plus the setback from
      // the route's centre line.
      for (const Eigen::Vector2d& p : b.footprint_enu_m) {
        double d = 1e9;
        for (size_t i = 0; i + 1 < route.size(); ++i) d = std::min(d, PointSegmentDistance(p, route[i], route[i + 1]));
        EXPECT_GE(d, 0.5 * c.city.street_width_m.min + c.city.setback_m - 1e-6);
      }
    }
    EXPECT_GT(polygons, 10) << "general polygons (L, chamfered, random) expected";
    EXPECT_GT(podiums, 5);
    EXPECT_GT(glass, 5);
  }
}

TEST(CityBuilder, TreesAreFoliageAndVehiclesAreSized) {
  const config::SceneConfig c = Shipped("urban_canyon_2");
  const City city = Build(c, c.seeds.city);
  ASSERT_GT(city.trees.size(), 50u);
  size_t foliage = 0;
  for (size_t t = 0; t < city.static_mesh.num_triangles(); ++t) {
    const Material& m = city.static_mesh.materials[city.static_mesh.material_ids[t]];
    if (m.surface_class == SurfaceClass::kFoliage) ++foliage;
  }
  EXPECT_GE(foliage, city.trees.size() * 80);  // 80 crown triangles per tree at least
  int buses = 0, moving = 0;
  for (const Vehicle& v : city.vehicles) {
    if (v.kind == VehicleKind::kBus) {
      ++buses;
      EXPECT_DOUBLE_EQ(v.height_m, 4.4);
      EXPECT_NEAR(v.length_m, 11.6, 0.5);
    }
    if (!v.moving) continue;
    ++moving;
    // Constant speed along the track: 0.1 s later the vehicle is 0.1 s * speed further (on a
    // straight stretch the displacement equals the arc length).
    const Eigen::Vector3d p0 = v.track.PoseAt(0.0).translation();
    const Eigen::Vector3d p1 = v.track.PoseAt(0.1).translation();
    EXPECT_NEAR((p1 - p0).norm(), 0.1 * v.track.speed_mps, 0.002 * v.track.speed_mps);
    EXPECT_NEAR(v.track.PoseAt(v.track.Length() / v.track.speed_mps).translation().x(), p0.x(), 1e-6);
  }
  EXPECT_EQ(buses, c.city.vehicles.parked_buses + c.city.vehicles.moving_buses);
  EXPECT_EQ(moving, c.city.vehicles.moving_buses + c.city.vehicles.moving_trucks);
  // The export adds the moving vehicles at t = 0 to the static mesh.
  size_t moving_tris = 0;
  for (const Vehicle& v : city.vehicles) moving_tris += v.moving ? v.mesh_body.num_triangles() : 0;
  EXPECT_EQ(city.ExportMesh(0.0).num_triangles(), city.static_mesh.num_triangles() + moving_tris);
}

// The oncoming vehicles never touch the path the ego drives: over a whole lap of each moving
// vehicle (every 0.25 m), the smallest distance from its footprint to the ego's rounded path
// stays above 0.5 m (measured 0.74 m; on a pure 8 m arc with the lane 3.5 m inside and the axles
// +-0.3 L on the track it would be 8 - hypot(sqrt(4.5^2 - 3.48^2) + 1.25, 5.8) = 0.91 m). On the
// mitred waypoint polyline (before session 6) it was -0.72 m: a bus crossed the ego's right turns.
TEST(CityBuilder, MovingVehiclesKeepClearOfTheDrivePath) {
  for (const char* name : {"urban_canyon_1", "urban_canyon_2"}) {
    SCOPED_TRACE(name);
    const config::SceneConfig c = Shipped(name);
    const City city = Build(c, c.seeds.city);
    auto path = sim::RoutePath::Build(c.route);
    ASSERT_TRUE(path.ok());
    // Path samples in 10 m cells.
    std::map<std::pair<int, int>, std::vector<Eigen::Vector2d>> cells;
    auto cell_of = [](const Eigen::Vector2d& p) {
      return std::make_pair(static_cast<int>(std::floor(p.x() / 10.0)), static_cast<int>(std::floor(p.y() / 10.0)));
    };
    for (double s = 0.0; s < path->length_m(); s += 0.1) {
      const Eigen::Vector2d p = path->At(s).p_en_m;
      cells[cell_of(p)].push_back(p);
    }
    double min_clearance = INFINITY;
    int moving = 0;
    for (const Vehicle& v : city.vehicles) {
      if (!v.moving) continue;
      ++moving;
      const Eigen::Vector2d half(0.5 * v.length_m, 0.5 * v.width_m);
      for (double s = 0.0; s < v.track.Length(); s += 0.25) {
        const Eigen::Isometry3d T = v.track.PoseAt(s / v.track.speed_mps);
        const Eigen::Vector2d c0 = T.translation().head<2>();
        const Eigen::Matrix2d R = T.linear().topLeftCorner<2, 2>();
        const auto [cx, cy] = cell_of(c0);
        for (int dx = -1; dx <= 1; ++dx) {
          for (int dy = -1; dy <= 1; ++dy) {
            auto it = cells.find({cx + dx, cy + dy});
            if (it == cells.end()) continue;
            for (const Eigen::Vector2d& p : it->second) {
              const Eigen::Vector2d q = (R.transpose() * (p - c0)).cwiseAbs() - half;
              min_clearance = std::min(min_clearance, q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0));
            }
          }
        }
      }
    }
    EXPECT_GT(moving, 0);
    EXPECT_GT(min_clearance, 0.5);
    EXPECT_LT(min_clearance, 2.3);  // lane 3.5 m - half width 1.25 m on the straights
    std::printf("%s: smallest clearance of a moving vehicle to the drive path %.3f m\n", name, min_clearance);
  }
}

TEST(CityBuilder, GridLayoutFillsBlocksAndKeepsTheRouteFree) {
  config::CityOptions o;
  o.layout = "grid";
  o.grid_size_m = {600, 600};
  config::RouteOptions r;
  r.waypoints_enu_m = {{-300, -300}, {300, 300}};  // a diagonal, not on a grid street
  r.loop = false;
  auto city = BuildCity(o, &r, 3);
  ASSERT_TRUE(city.ok()) << city.error().ToString();
  ASSERT_GT(city->buildings.size(), 40u);
  Corridor corridor;
  corridor.points = RoutePolyline(r);
  corridor.half_width_m = {0.5 * o.street_width_m.min};
  for (const Building& b : city->buildings) {
    for (const Eigen::Vector2d& p : b.footprint_enu_m) EXPECT_GT(corridor.Clearance(p), 0.0);
  }
  EXPECT_GT(city->MeanStreetWidth(), o.street_width_m.min - 1e-9);
  EXPECT_LT(city->MeanStreetWidth(), o.street_width_m.max + 1e-9);
}

TEST(CityBuilder, SelfIntersectingExplicitFootprintNamesLineAndKey) {
  config::CityOptions o;
  o.layout = "none";
  config::ExplicitBuilding b;
  b.footprint_enu_m = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};  // a bow tie
  b.height_m = 20;
  b.file = "x.yaml";
  b.line = 12;
  b.key = "city.buildings[0].footprint_enu_m";
  o.buildings.push_back(b);
  auto city = BuildCity(o, nullptr, 1);
  ASSERT_FALSE(city.ok());
  EXPECT_EQ(city.error().file, "x.yaml");
  EXPECT_EQ(city.error().line, 12);
  EXPECT_EQ(city.error().field, "city.buildings[0].footprint_enu_m");
  EXPECT_EQ(city.error().ExitCode(), 2);
}

TEST(CityHeights, DistributionsHaveTheConfiguredMoments) {
  for (const char* type : {"normal", "lognormal"}) {
    config::HeightDistribution h{type, 40.0, 12.0, 0.0, 1000.0};  // bounds far out
    RandomStream rng(9, "test.heights");
    const int n = 40000;
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; ++i) {
      const double x = DrawHeight(h, rng);
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 40.0, 0.4) << type;  // 1 %: ~6 standard errors
    EXPECT_NEAR(sd, 12.0, 0.4) << type;
  }
  config::HeightDistribution u{"uniform", 0.0, 0.0, 15.0, 60.0};
  RandomStream rng(1, "test.uniform");
  for (int i = 0; i < 1000; ++i) {
    const double x = DrawHeight(u, rng);
    EXPECT_GE(x, 15.0);
    EXPECT_LT(x, 60.0);
  }
}

}  // namespace
}  // namespace canyon::scenes
