// The `sensors.gnss.city` keys of a scene file: defaults, values and errors naming the key.
#include <gtest/gtest.h>

#include "core/config/scene_config.h"

namespace canyon::config {
namespace {

const char* kScene = R"(name: t
city: {layout: none}
sensors:
  gnss: {ephemeris: synthetic, city: CITY}
)";

Result<SceneConfig> Parse(const std::string& city) {
  std::string text = kScene;
  text.replace(text.find("CITY"), 4, city);
  return ParseSceneConfigString(text, "t.yaml", "");
}

TEST(GnssCityConfig, DefaultsAndValues) {
  const GnssCityConfig d;
  EXPECT_TRUE(d.reflections);
  EXPECT_EQ(d.max_bounces, 1);
  EXPECT_FALSE(d.ground_reflections);
  auto s = Parse("{max_bounces: 2, ground_reflections: true, max_reflector_distance_m: 150}");
  ASSERT_TRUE(s.ok()) << s.error().ToString();
  EXPECT_EQ(s->sensors.gnss.city.max_bounces, 2);
  EXPECT_TRUE(s->sensors.gnss.city.ground_reflections);
  EXPECT_EQ(s->sensors.gnss.city.max_reflector_distance_m, 150.0);
}

TEST(GnssCityConfig, BadValuesNameTheKey) {
  auto bad = Parse("{max_bounces: 3}");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().ToString().find("max_bounces"), std::string::npos) << bad.error().ToString();
  EXPECT_EQ(bad.error().file, "t.yaml");
  auto unknown = Parse("{reflektions: false}");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().ToString().find("reflektions"), std::string::npos);
}

TEST(GnssReceiverConfig, LoopThresholdsDefaultReadAndOutOfOrderNameTheKey) {
  const GnssReceiverConfig d;
  EXPECT_EQ(d.code_tracking_cn0_dbhz, 12.0);
  EXPECT_EQ(d.code_acquisition_cn0_dbhz, 15.0);
  EXPECT_EQ(d.carrier_tracking_cn0_dbhz, 22.0);
  EXPECT_EQ(d.carrier_acquisition_cn0_dbhz, 28.0);
  const std::string head = "name: t\ncity: {layout: none}\nsensors:\n  gnss: {ephemeris: synthetic, ";
  auto ok = ParseSceneConfigString(head + "code_tracking_cn0_dbhz: 10, carrier_tracking_cn0_dbhz: 25}\n",
                                   "t.yaml", "");
  ASSERT_TRUE(ok.ok()) << ok.error().ToString();
  EXPECT_EQ(ok->sensors.gnss.receiver.code_tracking_cn0_dbhz, 10.0);
  EXPECT_EQ(ok->sensors.gnss.receiver.carrier_tracking_cn0_dbhz, 25.0);
  for (const auto& [yaml, key] :
       {std::pair<std::string, std::string>{"code_acquisition_cn0_dbhz: 11}", "code_acquisition_cn0_dbhz"},
        {"carrier_tracking_cn0_dbhz: 11}", "carrier_tracking_cn0_dbhz"},
        {"carrier_acquisition_cn0_dbhz: 20}", "carrier_acquisition_cn0_dbhz"}}) {
    auto bad = ParseSceneConfigString(head + yaml + "\n", "t.yaml", "");
    ASSERT_FALSE(bad.ok()) << yaml;
    EXPECT_NE(bad.error().ToString().find(key), std::string::npos) << bad.error().ToString();
  }
}

}  // namespace
}  // namespace canyon::config
