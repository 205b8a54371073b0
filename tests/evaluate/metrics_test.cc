// Evaluator: closed-form metrics on synthetic truth and solutions; integer checks against
// synthetic per-receiver truth integers; RTKLIB's and our GSI solutions against the static
// reference.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/evaluation/evaluate.h"
#include "core/evaluation/metrics.h"
#include "core/evaluation/satellites_csv.h"
#include "core/evaluation/truth_track.h"
#include "core/geodesy.h"
#include "core/solution/pos_file.h"
#include "core/trajectory.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& p, const std::string& s) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << s;
}

// week,tow,lat,lon,h truth of a static point at `n` epochs, 1 s apart.
std::string LlhCsv(const Eigen::Vector3d& p, int week, double tow0, int n) {
  const Geodetic g = EcefToGeodetic(p);
  std::string s;
  char buf[160];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof(buf), "%d,%.3f,%.11f,%.11f,%.5f\n", week, tow0 + i,
                  g.lat_rad * kRadToDeg, g.lon_rad * kRadToDeg, g.h_m);
    s += buf;
  }
  return s;
}

PosRecord Rec(int week, double tow, const Eigen::Vector3d& p, int q) {
  PosRecord r;
  r.time = GpsTime::FromWeekTow(week, tow);
  r.pos_ecef_m = p;
  r.quality = q;
  return r;
}

TEST(Metrics, ClosedFormOnSyntheticSolution) {
  const fs::path dir = test::TempDir("eval_closed_form");
  const Eigen::Vector3d p(-3976219.187, 3382371.604, 3652511.141);
  const LocalFrame frame = LocalFrame::FromEcef(p);
  WriteText(dir / "truth.csv", LlhCsv(p, 2100, 1000.0, 10));
  // 10 truth epochs; solutions: 7 fixed 3 cm east, 1 fixed 50 cm up (wrong by the 10 cm rule),
  // 1 float 1 m north, 1 epoch missing.
  std::vector<PosRecord> recs;
  for (int i = 0; i < 7; ++i) recs.push_back(Rec(2100, 1000.0 + i, frame.EnuToEcef({0.03, 0, 0}), 1));
  recs.push_back(Rec(2100, 1007.0, frame.EnuToEcef({0, 0, 0.5}), 1));
  recs.push_back(Rec(2100, 1008.0, frame.EnuToEcef({0, 1.0, 0}), 2));
  WriteText(dir / "sol.pos", FormatPosFile(PosHeaderInfo{}, recs));
  EvaluateRequest req;
  req.solution_pos = dir / "sol.pos";
  req.truth = dir / "truth.csv";
  auto res = Evaluate(req);
  ASSERT_TRUE(res.ok()) << res.error().ToString();
  const Metrics& m = res->metrics;
  EXPECT_EQ(m.epochs, 10);
  EXPECT_EQ(m.epochs_source, "truth");
  EXPECT_NEAR(m.fix_rate, 0.8, 1e-12);
  EXPECT_NEAR(m.availability, 0.9, 1e-12);
  EXPECT_NEAR(m.wrong_fix_rate, 1.0 / 8.0, 1e-12);
  // 2D errors: 7 x 0.03, 0, 1.0; 3D: 7 x 0.03, 0.5, 1.0.
  std::vector<double> e2 = {0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.0, 1.0};
  std::vector<double> e3 = {0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.03, 0.5, 1.0};
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / v.size();
  };
  auto sd = [&](const std::vector<double>& v) {
    const double mu = mean(v);
    double s = 0;
    for (double x : v) s += (x - mu) * (x - mu);
    return std::sqrt(s / v.size());
  };
  // .pos files carry 0.1 mm per coordinate.
  const double tol = 2e-4;
  EXPECT_NEAR(m.err2d.mean, mean(e2), tol);
  EXPECT_NEAR(m.err3d.mean, mean(e3), tol);
  EXPECT_NEAR(m.err2d.std, sd(e2), tol);
  EXPECT_NEAR(m.err3d.std, sd(e3), tol);
  EXPECT_NEAR(m.err2d.max, 1.0, tol);
  EXPECT_NEAR(m.err3d.max, 1.0, tol);
  const nlohmann::json j = MetricsToJson(m);
  for (const char* k : {"epochs", "fix_rate", "wrong_fix_rate", "availability", "err2d_mean",
                        "err2d_max", "err2d_std", "err3d_mean", "err3d_max", "err3d_std"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
  EXPECT_FALSE(j.contains("nlos_precision"));
}

TEST(Metrics, TruthInterpolatedBetweenSamples) {
  TruthTrack t;
  t.time = {GpsTime::FromWeekTow(2000, 10.0), GpsTime::FromWeekTow(2000, 11.0)};
  t.p_ant_ecef_m = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3)};
  auto mid = TruthAt(t, GpsTime::FromWeekTow(2000, 10.25), 0.005, 1.5);
  ASSERT_TRUE(mid);
  EXPECT_NEAR((*mid - Eigen::Vector3d(0.25, 0.5, 0.75)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(TruthAt(t, GpsTime::FromWeekTow(2000, 12.0), 0.005, 1.5));
  t.time[1] = GpsTime::FromWeekTow(2000, 20.0);  // gap too long to interpolate
  EXPECT_FALSE(TruthAt(t, GpsTime::FromWeekTow(2000, 15.0), 0.005, 1.5));
}

// A DATASET with trajectory truth and per-receiver integers; one epoch with a wrong integer
// (but a small position error) must count as a wrong fix.
TEST(Metrics, WrongIntegersFromSatellitesCsv) {
  const fs::path ds = test::TempDir("eval_integers");
  const Eigen::Vector3d p(-3976219.187, 3382371.604, 3652511.141);
  std::vector<TruthRecord> truth;
  for (int i = 0; i < 4; ++i) {
    TruthRecord r;
    r.time = GpsTime::FromWeekTow(2100, 100.0 + i);
    r.p_ant_ecef_m = p;
    r.p_body_ecef_m = p;
    truth.push_back(r);
  }
  fs::create_directories(ds / "truth");
  ASSERT_TRUE(WriteTrajectoryCsv((ds / "truth" / "trajectory.csv").string(), truth).ok());
  // Rover integers G01 10, G02 20; base G01 1, G02 5: true DD (G02 vs master G01) = 15 - 9 = 6.
  std::string rover = "week,tow,sat,class,signal,ambiguity\n", base = rover;
  for (int i = 0; i < 4; ++i) {
    char b[128];
    std::snprintf(b, sizeof(b), "2100,%d,G01,los,1C,10\n2100,%d,G02,los,1C,20\n", 100 + i, 100 + i);
    rover += b;
    std::snprintf(b, sizeof(b), "2100,%d,G01,los,1C,1\n2100,%d,G02,los,1C,5\n", 100 + i, 100 + i);
    base += b;
  }
  WriteText(ds / "truth" / "gnss.csv", rover);
  WriteText(ds / "truth" / "gnss_base.csv", base);
  const fs::path out = ds / "out";
  std::vector<PosRecord> recs;
  std::string sats = SatellitesCsvHeader() + "\n";
  for (int i = 0; i < 4; ++i) {
    recs.push_back(Rec(2100, 100.0 + i, p + Eigen::Vector3d(0.01, 0, 0), 1));
    SatelliteRow w, s;
    w.time = s.time = GpsTime::FromWeekTow(2100, 100.0 + i);
    w.sat = SatId{GnssSystem::kGps, 1};
    s.sat = SatId{GnssSystem::kGps, 2};
    w.master[0] = s.master[0] = w.sat;
    w.fixed_ambiguity[0] = 0;
    s.fixed_ambiguity[0] = i == 2 ? 7 : 6;  // epoch 2 wrong
    w.signal[0] = s.signal[0] = "1C";
    sats += FormatSatelliteRow(w) + "\n" + FormatSatelliteRow(s) + "\n";
  }
  WriteText(out / "solution.pos", FormatPosFile(PosHeaderInfo{}, recs));
  WriteText(out / "satellites.csv", sats);
  // The CLI end to end: canyon evaluate OUT --truth DATASET.
  const auto r = test::RunCanyon("evaluate '" + out.string() + "' --truth '" + ds.string() +
                                 "' --epochs");
  ASSERT_EQ(r.status, 0) << r.output;
  // Per epoch: epoch 2 (tow 102) has the wrong integer, every epoch is 1 cm off (ECEF x: 7.8 mm
  // of it horizontal at this point).
  std::ifstream je(out / "judged_epochs.csv");
  std::string line;
  std::getline(je, line);
  EXPECT_EQ(line, "week,tow,quality,has_truth,err2d_m,err3d_m,integer_checks,integer_errors,wrong_fix");
  std::vector<std::string> lines;
  while (std::getline(je, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1], "2100,101.000,1,1,0.0078,0.0100,1,0,0");
  EXPECT_EQ(lines[2], "2100,102.000,1,1,0.0078,0.0100,1,1,1");
  std::ifstream in(out / "metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["epochs"], 4);
  EXPECT_DOUBLE_EQ(j["fix_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["wrong_fix_rate"].get<double>(), 0.25);
  EXPECT_EQ(j["fixed_judged_by_integers"], 4);
  EXPECT_EQ(j["integer_truth"], true);
}

TEST(EvaluateCli, BadInputExitsTwo) {
  const fs::path dir = test::TempDir("eval_bad");
  WriteText(dir / "sol.pos", "% empty\n");
  WriteText(dir / "truth.csv", "2100,10.0,22.0,114.0,10.0\n2100,11.0,abc,114.0,10.0\n");
  auto r = test::RunCanyon("evaluate --solution '" + (dir / "sol.pos").string() +
                           "' --truth '" + (dir / "missing.csv").string() + "' -o '" +
                           dir.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  r = test::RunCanyon("evaluate --solution '" + (dir / "sol.pos").string() + "' --truth '" +
                      (dir / "truth.csv").string() + "' -o '" + dir.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("truth.csv"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace canyon
