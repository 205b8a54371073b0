// The LiDAR extrinsic and time offset in meta.json (core/dataset_meta.h): write -> parse round
// trip, the UrbanNav `extrinsics.lidar` fallback, absent keys, and bad values naming the key.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/dataset_meta.h"

namespace canyon {
namespace {

using nlohmann::json;

Eigen::Matrix3d SomeRotation() {
  return (Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(LidarMeta, WriteThenParseRoundTrips) {
  LidarMeta m;
  m.has_extrinsic = true;
  m.R_lidar_to_body = SomeRotation();
  m.p_lidar_in_body_m = Eigen::Vector3d(0.35, -0.6, 1.1);
  m.has_time_offset = true;
  m.time_offset_s = 0.0123;
  json meta = {{"origin", {{"lat_deg", 22.3}}}};
  WriteLidarMeta(m, &meta["lidar"]);
  // Through text, as a dataset stores it.
  const json back = json::parse(meta.dump(2));
  ASSERT_EQ(back["lidar"]["R_lidar_to_body"].size(), 9u);
  auto r = ParseLidarMeta(back, "meta.json");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_TRUE(r->has_extrinsic);
  EXPECT_TRUE(r->has_time_offset);
  EXPECT_LT((r->R_lidar_to_body - m.R_lidar_to_body).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((r->p_lidar_in_body_m - m.p_lidar_in_body_m).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_DOUBLE_EQ(r->time_offset_s, 0.0123);
  // Row-major: element (0, 1) is the second number.
  EXPECT_DOUBLE_EQ(back["lidar"]["R_lidar_to_body"][1].get<double>(), m.R_lidar_to_body(0, 1));
}

TEST(LidarMeta, AbsentKeysGiveTheUrbanNavDefaultAndNoFlags) {
  auto r = ParseLidarMeta(json{{"lidar", {{"enabled", true}}}}, "meta.json");
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->has_extrinsic);
  EXPECT_FALSE(r->has_time_offset);
  EXPECT_TRUE(r->R_lidar_to_body.isIdentity(0.0));
  EXPECT_EQ(r->p_lidar_in_body_m, Eigen::Vector3d(0.0, 0.0, 0.28));
  EXPECT_EQ(r->time_offset_s, 0.0);
}

TEST(LidarMeta, UrbanNavExtrinsicsObjectIsTheFallback) {
  const Eigen::Matrix3d R = SomeRotation();
  json rows = json::array();
  for (int i = 0; i < 3; ++i) rows.push_back({R(i, 0), R(i, 1), R(i, 2)});
  const json meta = {{"lidar", {{"enabled", true}}},
                     {"extrinsics", {{"lidar", {{"p_in_body_m", {0.1, 0.2, 0.3}}, {"R_to_body", rows}}}}}};
  auto r = ParseLidarMeta(meta, "meta.json");
  ASSERT_TRUE(r.ok()) << r.error().ToString();
  EXPECT_TRUE(r->has_extrinsic);
  EXPECT_LT((r->R_lidar_to_body - R).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(r->p_lidar_in_body_m, Eigen::Vector3d(0.1, 0.2, 0.3));
}

TEST(LidarMeta, BadValuesNameTheKey) {
  const json not_rotation = {{"lidar", {{"R_lidar_to_body", {1, 0, 0, 0, 2, 0, 0, 0, 1}}}}};
  auto a = ParseLidarMeta(not_rotation, "ds/meta.json");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().ToString().find("lidar.R_lidar_to_body"), std::string::npos) << a.error().ToString();
  EXPECT_NE(a.error().ToString().find("ds/meta.json"), std::string::npos);
  const json short_p = {{"lidar", {{"p_lidar_in_body_m", {0.0, 0.3}}}}};
  auto b = ParseLidarMeta(short_p, "meta.json");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().ToString().find("lidar.p_lidar_in_body_m"), std::string::npos);
  const json text_offset = {{"lidar", {{"time_offset_s", "4 ms"}}}};
  auto c = ParseLidarMeta(text_offset, "meta.json");
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().ToString().find("lidar.time_offset_s"), std::string::npos);
  const json huge_offset = {{"lidar", {{"time_offset_s", 5.0}}}};
  EXPECT_FALSE(ParseLidarMeta(huge_offset, "meta.json").ok());
}

}  // namespace
}  // namespace canyon
