// The tightly coupled 3DLA pipeline (estimator/tdla/tdla_run.h) end to end on a short
// simulated urban_canyon_1 dataset (made here with `canyon simulate`, 6 s), judged against
// the simulator's truth; and the same run with GNSS faults written into the rover RINEX
// (outage, epochs with 1 and 2 satellites).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/evaluation/csv_table.h"
#include "core/evaluation/evaluate.h"
#include "core/evaluation/satellites_csv.h"
#include "core/rinex/rinex_obs.h"
#include "core/signals.h"
#include "core/solution/pos_file.h"
#include "estimator/tdla/tdla_run.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

namespace canyon::tdla {
namespace {

namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("canyon_tdla_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// A 6 s (or duration_s) urban_canyon_1 dataset (GNSS 10 Hz, LiDAR 10 Hz, IMU 100 Hz).
fs::path SimulateShort(const fs::path& dir, int duration_s = 6) {
  const test::CommandResult r = test::RunCanyon(
      "simulate " + (test::SourceRoot() / "scenes/data/urban_canyon_1.yaml").string() +
      " --duration " + std::to_string(duration_s) + " -o " + dir.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return dir;
}

Metrics EvaluateRun(const fs::path& out, const fs::path& dataset) {
  EvaluateRequest req;
  req.solution_pos = out / "solution.pos";
  req.satellites_csv = out / "satellites.csv";
  req.epochs_csv = out / "tdla_epochs.csv";
  req.truth = dataset;
  auto ev = Evaluate(req);
  EXPECT_TRUE(ev.ok()) << (ev.ok() ? "" : ev.error().ToString());
  return ev.ok() ? ev->metrics : Metrics{};
}

// The integer run.json gives for `key` (a "gnss" counter), -1 when absent.
int RunJsonCount(const fs::path& out, const std::string& key) {
  std::ifstream js(out / "run.json");
  const std::string text((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  const std::string quoted = "\"" + key + "\":";
  const size_t at = text.find(quoted);
  return at == std::string::npos ? -1 : std::stoi(text.substr(at + quoted.size()));
}

// A 3dla-ne request on the dataset folder `data` (its own RINEX, no output folder yet).
TdlaRunRequest NeRequest(const fs::path& data) {
  TdlaRunRequest req;
  req.method = "3dla-ne";
  req.dataset = data.string();
  return req;
}

// req run on `rover` (empty: the dataset's own) into a fresh TempDir(name), which it returns.
fs::path RunInto(TdlaRunRequest& req, const std::string& rover, const std::string& name) {
  const fs::path out = TempDir(name);
  req.rover = rover;
  req.out = out.string();
  const auto r = RunTdlaOnDataset(req);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().ToString());
  return out;
}

// A short simulated dataset and a 3dla-ne run on it with the clean RINEX (TempDir(prefix +
// "data"), TempDir(prefix + "clean")); req stays set up for the faulted runs after it.
struct CleanRun {
  fs::path data, clean;
  TdlaRunRequest req;
  bool ok = false;
};
CleanRun SimulateAndRunClean(const std::string& prefix) {
  CleanRun r;
  r.data = SimulateShort(TempDir(prefix + "data"));
  r.req = NeRequest(r.data);
  r.clean = TempDir(prefix + "clean");
  r.req.out = r.clean.string();
  r.ok = RunTdlaOnDataset(r.req).ok();
  return r;
}

// The highest satellite used in 40 epochs or more of a run that is never a master (a low one
// has a code sigma of metres from its C/N0, and a few metres are no outlier for it).
SatId HighestNonMaster(const fs::path& run, const std::set<SatId>& skip = {}) {
  auto rows = ReadSatellitesCsv(run / "satellites.csv");
  EXPECT_TRUE(rows.ok()) << rows.error().ToString();
  std::map<SatId, int> used;
  std::map<SatId, double> elevation;
  std::set<SatId> masters;
  for (const SatelliteRow& r : rows.ok() ? *rows : std::vector<SatelliteRow>{}) {
    if (r.used) ++used[r.sat];
    elevation[r.sat] = r.elevation_deg;
    if (r.master[0]) masters.insert(*r.master[0]);
  }
  SatId victim;
  double highest = -90.0;
  for (const auto& [sat, n] : used) {
    if (masters.count(sat) == 0 && skip.count(sat) == 0 && n >= 40 && elevation[sat] > highest) {
      victim = sat, highest = elevation[sat];
    }
  }
  EXPECT_GT(highest, 30.0);
  return victim;
}

// DATASET/gnss/NAME: the rover RINEX with `metres` added to the victims' pseudoranges (and
// their C/N0 lowered by cn0_drop_db) from the 21st epoch on; returns that epoch's TOW (-1 when
// the file could not be made).
double WithCodeBias(const fs::path& data, const std::set<SatId>& victims, double metres,
                    const std::string& name, double cn0_drop_db = 0.0) {
  auto rover = ReadRinexObs((data / "gnss" / "rover.obs").string());
  EXPECT_TRUE(rover.ok()) << rover.error().ToString();
  if (!rover.ok() || rover->epochs.size() < 21) return -1.0;
  for (size_t k = 20; k < rover->epochs.size(); ++k) {
    for (SatObservation& so : rover->epochs[k].sats) {
      if (victims.count(so.sat) == 0) continue;
      for (SignalObservation& sg : so.signals) {
        if (sg.has_code()) sg.pseudorange_m += metres;
        if (sg.has_cn0()) sg.cn0_dbhz -= cn0_drop_db;
      }
    }
  }
  if (!WriteRinexObs304(*rover, (data / "gnss" / name).string()).ok()) return -1.0;
  return rover->epochs[20].time.tow_s();
}

TEST(TdlaPipeline, ThreeDlaNeTracksTruthWithoutWrongFixes) {
  const fs::path data = SimulateShort(TempDir("data"));
  const fs::path out = TempDir("out");
  TdlaRunRequest req = NeRequest(data);
  req.out = out.string();
  auto run = RunTdlaOnDataset(req);
  ASSERT_TRUE(run.ok()) << run.error().ToString();
  // One output per processed sweep (60 sweeps; the first makes the first keyframe).
  EXPECT_GE(run->frames, 55);
  EXPECT_EQ(run->fixed + run->float_ + run->no_gnss, run->frames);
  EXPECT_GE(run->float_ + run->fixed, run->frames - 3);  // GNSS in every frame but the first two
  const Metrics m = EvaluateRun(out, data);
  // Every rover epoch has a solution, also the one before the first sweep ends (it is carried
  // back from the first keyframe).
  EXPECT_DOUBLE_EQ(m.availability, 1.0);
  // The antenna against the truth: the start is known to centimetres and 6 s of LIO + GNSS
  // keep it there (LIO alone drifts ~2 cm/s here). Fixing starts once the moving vehicle has
  // filled the NLOS map and the C/N0 template (measured: 49 % of the epochs fixed, mean 4 cm).
  EXPECT_LT(m.err3d.mean, 0.10);
  EXPECT_LT(m.err3d.max, 0.20);
  EXPECT_GE(m.fix_rate, 0.30);
  EXPECT_LT(m.err3d_fixed.max, 0.10);
  EXPECT_EQ(m.wrong_fixed_epochs, 0);
  EXPECT_TRUE(fs::exists(out / "tdla_epochs.csv"));
  EXPECT_TRUE(fs::exists(out / "run.json"));
  fs::remove_all(data);
  fs::remove_all(out);
}

TEST(TdlaPipeline, GnssOutageAndFewSatellitesKeepRunning) {
  const fs::path data = SimulateShort(TempDir("fdata"));
  // Rover RINEX with faults: epochs 15..29 without satellites, 30..39 with 2, 40..44 with 1.
  auto rover = ReadRinexObs((data / "gnss" / "rover.obs").string());
  ASSERT_TRUE(rover.ok()) << rover.error().ToString();
  std::map<double, int> kept;  // tow -> satellites kept
  for (size_t k = 0; k < rover->epochs.size(); ++k) {
    auto& sats = rover->epochs[k].sats;
    if (k >= 15 && k < 30) sats.clear();
    else if (k >= 30 && k < 40 && sats.size() > 2) sats.resize(2);
    else if (k >= 40 && k < 45 && sats.size() > 1) sats.resize(1);
    kept[std::round(rover->epochs[k].time.tow_s() * 10) / 10] = static_cast<int>(sats.size());
  }
  const fs::path faulty = data / "gnss" / "rover_faults.obs";
  ASSERT_TRUE(WriteRinexObs304(*rover, faulty.string()).ok());
  const fs::path out = TempDir("fout");
  TdlaRunRequest req = NeRequest(data);
  req.rover = faulty.string();
  req.out = out.string();
  auto run = RunTdlaOnDataset(req);
  ASSERT_TRUE(run.ok()) << run.error().ToString();
  EXPECT_GE(run->frames, 55);
  auto pos = ReadPosFile(out / "solution.pos");
  ASSERT_TRUE(pos.ok());
  int outage_frames = 0;
  for (const PosRecord& p : pos->records) {
    auto it = kept.find(std::round(p.time.tow_s() * 10) / 10);
    if (it == kept.end() || it->second > 2) continue;
    ++outage_frames;
    // No DD carrier with fewer than 3 satellites: marked as without GNSS, never fixed.
    EXPECT_EQ(p.quality, 5) << "tow " << p.time.tow_s() << " sats " << it->second;
  }
  EXPECT_GE(outage_frames, 25);
  const Metrics m = EvaluateRun(out, data);
  EXPECT_LT(m.err3d.max, 0.5);  // the LIO carries the outage
  fs::remove_all(data);
  fs::remove_all(out);
}

// Fix and hold through a stretch with too few satellites for a fix of its own: from t = 5 s
// the rover RINEX keeps only the satellites of 3 DD pairs fixed just before (their masters and
// the highest fixed satellites; fewer than the 4 code pairs an epoch needs and the 4 pairs
// LAMBDA needs), all of them on chains held since the first fix.
// With hold_min_pairs = 3 those epochs stay fixed on the held integers, within 15 cm of the
// truth and with the true integers (3 is the default); with 0 they are left to the LIO.
TEST(TdlaPipeline, HeldChainsKeepTheFixThroughFewSatellites) {
  const fs::path data = SimulateShort(TempDir("hdata"), 8);
  TdlaRunRequest req = NeRequest(data);
  const fs::path clean = RunInto(req, "", "hclean");
  // The pairs fixed at t0 + 4.9 s, per system its master and its fixed satellites, highest
  // first; 3 pairs from the system with the most, then the other.
  auto rows = ReadSatellitesCsv(clean / "satellites.csv");
  ASSERT_TRUE(rows.ok()) << rows.error().ToString();
  auto rover = ReadRinexObs((data / "gnss" / "rover.obs").string());
  ASSERT_TRUE(rover.ok()) << rover.error().ToString();
  const GpsTime t_cut = rover->epochs.front().time.PlusSeconds(5.0);
  std::map<GnssSystem, std::optional<SatId>> master;
  std::map<GnssSystem, std::vector<std::pair<double, SatId>>> fixed;
  for (const SatelliteRow& r : *rows) {
    if (std::abs(r.time - t_cut.PlusSeconds(-0.1)) > 1e-3 || !r.fixed_ambiguity[0]) continue;
    if (r.master[0] && *r.master[0] == r.sat) master[r.sat.system] = r.sat;
    else fixed[r.sat.system].push_back({r.elevation_deg, r.sat});
  }
  std::vector<GnssSystem> systems;
  for (auto& [system, v] : fixed) {
    std::sort(v.rbegin(), v.rend());
    if (master[system]) systems.push_back(system);
  }
  std::sort(systems.begin(), systems.end(),
            [&](GnssSystem a, GnssSystem b) { return fixed[a].size() > fixed[b].size(); });
  std::set<SatId> keep;
  int pairs = 0;
  for (GnssSystem system : systems) {
    for (size_t k = 0; k < fixed[system].size() && pairs < 3; ++k, ++pairs) {
      keep.insert(*master[system]);
      keep.insert(fixed[system][k].second);
    }
  }
  ASSERT_EQ(pairs, 3);
  for (ObsEpoch& e : rover->epochs) {
    if (e.time < t_cut) continue;
    std::erase_if(e.sats, [&](const SatObservation& s) { return keep.count(s.sat) == 0; });
  }
  ASSERT_TRUE(WriteRinexObs304(*rover, (data / "gnss" / "rover_four.obs").string()).ok());
  const std::string four = (data / "gnss" / "rover_four.obs").string();
  auto fixed_after_cut = [&](const fs::path& out) {
    auto pos = ReadPosFile(out / "solution.pos");
    EXPECT_TRUE(pos.ok());
    int n = 0, fix = 0;
    for (const PosRecord& p : pos.ok() ? pos->records : std::vector<PosRecord>{}) {
      if (p.time < t_cut) continue;
      ++n;
      fix += p.quality == 1;
    }
    EXPECT_GE(n, 25);
    return n > 0 ? static_cast<double>(fix) / n : 0.0;
  };
  req.window.hold_min_pairs = 3;
  const fs::path held = RunInto(req, four, "hheld");
  EXPECT_GE(fixed_after_cut(held), 0.9);
  const Metrics m = EvaluateRun(held, data);
  EXPECT_EQ(m.wrong_fixed_epochs, 0);
  // 3 pairs are a weak geometry for the carriers' own errors (phase centre, multipath): the
  // fixed epochs' worst 3D error was 0.112 m here, 0.077 m in the run with every satellite.
  EXPECT_LT(m.err3d_fixed.max, 0.15) << "clean run: " << EvaluateRun(clean, data).err3d_fixed.max;
  req.window.hold_min_pairs = 0;
  const fs::path off = RunInto(req, four, "hoff");
  EXPECT_EQ(fixed_after_cut(off), 0.0);
  for (const fs::path& d : {data, clean, held, off}) fs::remove_all(d);
}

// The cold-fix gate's pair count (cold_fix_min_ambiguities) on a short run whose fixes all
// follow its first, cold one: above the largest epoch's DD carrier pairs nothing is fixed; at
// the smallest count of an epoch with a fix the run is the same as with no limit.
TEST(TdlaPipeline, ColdFixNeedsThePairsOfItsEpoch) {
  const fs::path data = SimulateShort(TempDir("cdata"), 6);
  TdlaRunRequest req = NeRequest(data);
  req.window.cold_fix_min_ambiguities = 0;
  const fs::path free_run = RunInto(req, "", "cfree");
  // tdla_epochs.csv: quality (1 = fixed) and num_ambiguities per frame.
  int fixed = 0, most = 0, fewest_fixed = 1000;
  auto table = CsvTable::Read(free_run / "tdla_epochs.csv");
  ASSERT_TRUE(table.ok()) << table.error().ToString();
  const int qcol = table->Column("quality"), ncol = table->Column("num_ambiguities");
  ASSERT_GE(qcol, 0);
  ASSERT_GE(ncol, 0);
  for (size_t i = 0; i < table->rows().size(); ++i) {
    auto quality = table->Integer(i, qcol);
    auto pairs = table->Integer(i, ncol);
    ASSERT_TRUE(quality.ok() && pairs.ok());
    most = std::max(most, static_cast<int>(*pairs));
    if (*quality == 1) ++fixed, fewest_fixed = std::min(fewest_fixed, static_cast<int>(*pairs));
  }
  ASSERT_GT(fixed, 10);
  auto fixed_epochs = [&](const fs::path& out) { return EvaluateRun(out, data).fixed_epochs; };
  req.window.cold_fix_min_ambiguities = most + 1;
  const fs::path none = RunInto(req, "", "cnone");
  EXPECT_EQ(fixed_epochs(none), 0);
  req.window.cold_fix_min_ambiguities = fewest_fixed;
  const fs::path same = RunInto(req, "", "csame");
  EXPECT_EQ(fixed_epochs(same), fixed_epochs(free_run));
  EXPECT_EQ(fixed_epochs(free_run), fixed);
  for (const fs::path& d : {data, free_run, none, same}) fs::remove_all(d);
}

// Bytes of a file ("" when it cannot be read).
std::string FileBytes(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The same run twice in one process gives the same bytes, also when the heap is laid out
// otherwise: before the second run blocks of mixed sizes are allocated and freed in a shuffled
// order, so that its allocations come back in an order unrelated to their addresses. Any
// result that follows pointer order (a std::map / std::set keyed by a parameter block, Ceres's
// Problem::GetParameterBlocks) then differs; in a fresh heap pointer order is mostly allocation
// order and hides it. Session 15 found the window's information matrix taking its columns by
// pointer: LAMBDA ratios and, over minutes, positions changed with the standard output going to
// a file or to /dev/null. 20 s: with those columns put back, this test fails (solution.pos and
// tdla_epochs.csv differ); over 6 s the outputs happened to agree.
TEST(TdlaPipeline, SameRunGivesTheSameBytesWhateverTheHeapLayout) {
  const fs::path data = SimulateShort(TempDir("ddata"), 20);
  TdlaRunRequest req = NeRequest(data);
  const fs::path first = RunInto(req, "", "dfirst");
  std::vector<std::unique_ptr<char[]>> blocks;
  uint64_t state = 12345;
  const auto next = [&state] {  // xorshift64: a fixed shuffle, no std::rand
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  for (int i = 0; i < 20000; ++i) blocks.emplace_back(new char[16 + next() % 2048]);
  for (size_t i = blocks.size() - 1; i > 0; --i) std::swap(blocks[i], blocks[next() % (i + 1)]);
  blocks.resize(blocks.size() / 2);  // the freed half, in shuffled order, is reused first
  const fs::path second = RunInto(req, "", "dsecond");
  for (const char* name : {"solution.pos", "satellites.csv", "tdla_epochs.csv"}) {
    const std::string a = FileBytes(first / name), b = FileBytes(second / name);
    EXPECT_GT(a.size(), 1000u) << name;
    EXPECT_TRUE(a == b) << name << " differs between two runs of the same request";
  }
  EXPECT_GT(EvaluateRun(first, data).fixed_epochs, 10);  // a run that fixes: LAMBDA took part
  for (const fs::path& d : {data, first, second}) fs::remove_all(d);
}

// Runs of NLOS flags (satellites.csv, per satellite) that a clear epoch ends sooner than hold_s
// after their first flag. With the hold every verdict of "blocked" keeps the flag for hold_s, so a
// run lasts longer than that.
int ShortFlagRuns(const fs::path& run, double hold_s) {
  auto rows = ReadSatellitesCsv(run / "satellites.csv");
  EXPECT_TRUE(rows.ok()) << rows.error().ToString();
  std::map<SatId, GpsTime> run_start;
  int n = 0;
  for (const SatelliteRow& r : rows.ok() ? *rows : std::vector<SatelliteRow>{}) {
    auto it = run_start.find(r.sat);
    if (r.nlos_flag) {
      if (it == run_start.end()) run_start.emplace(r.sat, r.time);
    } else if (it != run_start.end()) {
      if (r.time - it->second < hold_s - 0.05) ++n;  // half an epoch of 10 Hz GNSS
      run_start.erase(it);
    }
  }
  return n;
}

// --nlos-hold: a satellite judged NLOS stays NLOS for the hold after its last such epoch. Without the hold the verdict flickers: the same run has flags that last less.
TEST(TdlaPipeline, NlosFlagHoldKeepsABlockedSatelliteOut) {
  const fs::path data = SimulateShort(TempDir("ndata"), 6);
  TdlaRunRequest req = NeRequest(data);
  constexpr double kHoldS = 0.5;
  const fs::path off = RunInto(req, "", "noff");
  req.window.nlos.flag_hold_s = kHoldS;
  const fs::path on = RunInto(req, "", "non");
  EXPECT_GT(ShortFlagRuns(off, kHoldS), 0);
  EXPECT_EQ(ShortFlagRuns(on, kHoldS), 0);
  // The hold takes out satellites, not the solution: the run still fixes.
  EXPECT_GT(EvaluateRun(on, data).fixed_epochs, 0);
  req.window.nlos.flag_hold_s = -1.0;
  EXPECT_FALSE(RunTdlaOnDataset(req).ok());  // options are validated up front
  for (const fs::path& d : {data, off, on}) fs::remove_all(d);
}

// An NLOS the map misses looks like a pseudorange with metres of excess delay on one satellite.
// Written into the rover RINEX (+20 m from the 21st epoch on), its DD code residual stands out
// after the solve: the satellite leaves code and carrier (satellites.csv used = 0) and the
// fixed solution keeps to the truth. Without the check (max_code_residual_sigma = 0, the
// default) the satellite stays in every epoch.
TEST(TdlaPipeline, PseudorangeOutlierLeavesTheWindow) {
  CleanRun run = SimulateAndRunClean("o");
  const fs::path &data = run.data, &clean = run.clean;
  TdlaRunRequest& req = run.req;
  ASSERT_TRUE(run.ok);
  const SatId victim = HighestNonMaster(clean);
  const double t_fault = WithCodeBias(data, {victim}, 20.0, "rover_code_fault.obs");
  ASSERT_GT(t_fault, 0.0);
  req.rover = (data / "gnss" / "rover_code_fault.obs").string();
  auto used_after = [&](const fs::path& out, int* epochs) {
    auto r = ReadSatellitesCsv(out / "satellites.csv");
    EXPECT_TRUE(r.ok());
    int n = 0;
    *epochs = 0;
    for (const SatelliteRow& row : r.ok() ? *r : std::vector<SatelliteRow>{}) {
      if (row.sat != victim || row.time.tow_s() < t_fault + 1.0) continue;
      ++*epochs;
      n += row.used ? 1 : 0;
    }
    return n;
  };
  const fs::path on = TempDir("oon");
  req.out = on.string();
  req.window.max_code_residual_sigma = 4.0;  // off by default
  ASSERT_TRUE(RunTdlaOnDataset(req).ok());
  int epochs_on = 0;
  const int used_on = used_after(on, &epochs_on);
  const fs::path off = TempDir("ooff");
  req.out = off.string();
  req.window.max_code_residual_sigma = 0.0;
  ASSERT_TRUE(RunTdlaOnDataset(req).ok());
  int epochs_off = 0;
  const int used_off = used_after(off, &epochs_off);
  ASSERT_GE(epochs_on, 20);
  EXPECT_LE(used_on, epochs_on / 10) << victim.ToString();
  EXPECT_GE(used_off, epochs_off * 9 / 10) << victim.ToString();
  const Metrics m = EvaluateRun(on, data);
  EXPECT_LT(m.err3d.max, 0.20);
  EXPECT_EQ(m.wrong_fixed_epochs, 0);
  for (const fs::path& d : {data, clean, on, off}) fs::remove_all(d);
}

// Reflected codes on line-of-sight satellites (urban_canyon_2: 5-15 m for seconds, the carrier
// clean) pull a Huber window by their count; the Cauchy code loss (the default) lets them go.
// Two high satellites +12 m from the 21st epoch on; no fix (ratio threshold out of reach), so
// every epoch is the float solution. Measured 3D mean: 0.0135 m without the bias, 0.0145 m
// with it under Cauchy, 0.0331 m under Huber (the same at +8 m: Huber's pull is bounded, not 0).
TEST(TdlaPipeline, CauchyCodeLossResistsReflectedCodes) {
  CleanRun run = SimulateAndRunClean("m");
  const fs::path &data = run.data, &clean = run.clean;
  TdlaRunRequest& req = run.req;
  ASSERT_TRUE(run.ok);
  const SatId a = HighestNonMaster(clean);
  const SatId b = HighestNonMaster(clean, {a});
  ASSERT_GT(WithCodeBias(data, {a, b}, 12.0, "rover_multipath.obs"), 0.0);
  req.window.ratio_threshold = 1e9;  // no fix: the float solution alone
  auto float_error = [&](const std::string& rover, lio::RobustLoss l) {
    req.window.code_loss = l;
    const fs::path out = RunInto(req, rover, std::string("m") + lio::RobustLossName(l));
    const double e = EvaluateRun(out, data).err3d.mean;
    fs::remove_all(out);
    return e;
  };
  const double clean_err = float_error("", lio::RobustLoss::kCauchy);
  const std::string bad = (data / "gnss" / "rover_multipath.obs").string();
  const double cauchy = float_error(bad, lio::RobustLoss::kCauchy);
  const double huber = float_error(bad, lio::RobustLoss::kHuber);
  EXPECT_LT(cauchy, 1.3 * clean_err);
  EXPECT_GT(huber, 1.8 * clean_err);
  for (const fs::path& d : {data, clean}) fs::remove_all(d);
}

TEST(TdlaPipeline, FadedCodesLoseTheirWeight) {
  // A high satellite whose C/N0 drops 6 dB from the 21st epoch on (a strong reflection beside
  // the direct signal) and whose code runs 15 m long: its DD codes lose weight for the C/N0
  // deficit (code_deweight_margin_db, here 2 dB) while the satellite stays in the solution
  // (alone in its elevation bin, it pulls its own template down part of the way, and the NLOS
  // test's 10 dB lets it through: measured 68 codes deweighted against 44 in the clean run, 31
  // epochs with it in), and the float stays where the clean run is.
  CleanRun run = SimulateAndRunClean("w");
  const fs::path &data = run.data, &clean = run.clean;
  TdlaRunRequest& req = run.req;
  ASSERT_TRUE(run.ok);
  const SatId a = HighestNonMaster(clean);
  const double tow0 = WithCodeBias(data, {a}, 15.0, "rover_faded.obs", 6.0);
  ASSERT_GT(tow0, 0.0);
  req.window.ratio_threshold = 1e9;  // no fix: the float solution alone
  struct Out {
    double err3d_m = 0.0;
    int deweighted = -1, victim_used = 0;
  };
  auto run_with = [&](const std::string& rover, double margin_db) {
    req.window.nlos.code_deweight_margin_db = margin_db;
    const fs::path out = RunInto(req, rover, "w" + std::to_string(static_cast<int>(10 * margin_db)));
    Out o;
    o.err3d_m = EvaluateRun(out, data).err3d.mean;
    o.deweighted = RunJsonCount(out, "codes_deweighted");
    auto rows = ReadSatellitesCsv(out / "satellites.csv");
    for (const SatelliteRow& r : rows.ok() ? *rows : std::vector<SatelliteRow>{}) {
      o.victim_used += r.sat == a && r.used && r.time.tow_s() > tow0 + 0.05;
    }
    fs::remove_all(out);
    return o;
  };
  const std::string faded = (data / "gnss" / "rover_faded.obs").string();
  const Out c = run_with("", 2.0), f = run_with(faded, 2.0), off = run_with(faded, 0.0);
  std::cout << "deweighted DD codes: clean " << c.deweighted << ", faded " << f.deweighted
            << " (" << f.victim_used << " epochs with the faded satellite in), off "
            << off.deweighted << "; 3D mean " << c.err3d_m << " / " << f.err3d_m << " / "
            << off.err3d_m << " m\n";
  EXPECT_GT(f.victim_used, 20);
  EXPECT_GE(f.deweighted, c.deweighted + f.victim_used * 8 / 10);
  EXPECT_EQ(off.deweighted, 0);
  EXPECT_LT(f.err3d_m, 1.3 * c.err3d_m);
  for (const fs::path& d : {data, clean}) fs::remove_all(d);
}

// The masters of both systems blocked at once: with the bridge (bridge_master_changes, the
// default) the chains of their groups go on through the old master's chains and so does the
// fix; without it every chain restarts and nothing is fixed for min_lock_s.
TEST(TdlaPipeline, LostMastersKeepTheChainsThroughTheOldMastersChains) {
  CleanRun run = SimulateAndRunClean("mc");
  ASSERT_TRUE(run.ok);
  auto clean_pos = ReadPosFile(run.clean / "solution.pos");
  auto rows = ReadSatellitesCsv(run.clean / "satellites.csv");
  auto rover = ReadRinexObs((run.data / "gnss" / "rover.obs").string());
  ASSERT_TRUE(clean_pos.ok() && rows.ok() && rover.ok());
  // The cut: the first epoch after ten fixed ones in a row of the clean run, 15 epochs before
  // the end at least.
  std::map<int64_t, int> quality;  // tow in 0.1 s -> clean quality
  for (const PosRecord& p : clean_pos->records) quality[std::llround(p.time.tow_s() * 10)] = p.quality;
  auto tenth = [](GpsTime t) { return std::llround(t.tow_s() * 10); };
  size_t cut = 0;
  for (size_t k = 10; k + 15 < rover->epochs.size() && cut == 0; ++k) {
    bool fixed_run = true;
    for (size_t j = k - 10; j < k; ++j) fixed_run = fixed_run && quality[tenth(rover->epochs[j].time)] == 1;
    if (fixed_run) cut = k;
  }
  ASSERT_GT(cut, 0u) << "no ten fixed epochs in a row in the clean run";
  std::set<SatId> masters;
  for (const SatelliteRow& r : *rows) {
    if (tenth(r.time) == tenth(rover->epochs[cut - 1].time) && r.master[0]) masters.insert(*r.master[0]);
  }
  ASSERT_GE(masters.size(), 2u);
  for (size_t k = cut; k < rover->epochs.size(); ++k) {
    std::erase_if(rover->epochs[k].sats, [&](const SatObservation& so) { return masters.count(so.sat) != 0; });
  }
  const fs::path lost = run.data / "gnss" / "rover_masters_lost.obs";
  ASSERT_TRUE(WriteRinexObs304(*rover, lost.string()).ok());
  const int64_t t0 = tenth(rover->epochs[cut].time);
  auto fixed_after_cut = [&](bool bridge, const std::string& name, Metrics* m) {
    TdlaRunRequest req = run.req;
    req.window.bridge_master_changes = bridge;
    RunInto(req, lost.string(), name);
    *m = EvaluateRun(req.out, run.data);
    auto pos = ReadPosFile(fs::path(req.out) / "solution.pos");
    int n = 0;
    for (const PosRecord& p : pos.ok() ? pos->records : std::vector<PosRecord>{}) {
      const int64_t t = tenth(p.time);
      n += t >= t0 && t < t0 + 15 && p.quality == 1 ? 1 : 0;
    }
    fs::remove_all(req.out);
    return n;
  };
  Metrics bridged, restarted;
  const int n_bridged = fixed_after_cut(true, "mcb", &bridged);
  const int n_restarted = fixed_after_cut(false, "mcr", &restarted);
  // Measured: 15 of 15 fixed with the bridge, 0 without (whole run 49 % against 16 %).
  EXPECT_GE(n_bridged, 10) << "without the bridge: " << n_restarted;
  EXPECT_EQ(n_restarted, 0) << "with the bridge: " << n_bridged;
  EXPECT_EQ(bridged.wrong_fixed_epochs, 0);
  EXPECT_EQ(restarted.wrong_fixed_epochs, 0);
  fs::remove_all(run.data);
  fs::remove_all(run.clean);
}

// A reflection's onset while the satellite was away, without LLI: a high satellite (not a
// master) drops out for 0.5 s (epochs 21-25) and comes back with code and carrier 9.4 m long
// and its C/N0 7 dB down (below the fix gate's 5 dB, above the C/N0-only NLOS margin of 10 dB),
// as urban_canyon_2 seed 1's master did. 3dla-ne without the triple difference (the link gate
// alone judges it): the gate takes the carrier out before the solve (the carried ambiguity
// is 49 cycles off the prediction; link_jump_suspends); with the gate off the linked carrier
// enters the solve, pulls the window and is found only afterwards as a post-fit outlier.
TEST(TdlaPipeline, CarrierJumpAfterAGapLeavesBeforeTheSolve) {
  CleanRun run = SimulateAndRunClean("j");
  ASSERT_TRUE(run.ok);
  const SatId victim = HighestNonMaster(run.clean);
  auto rover = ReadRinexObs((run.data / "gnss" / "rover.obs").string());
  ASSERT_TRUE(rover.ok()) << rover.error().ToString();
  ASSERT_GT(rover->epochs.size(), 40u);
  constexpr double kExcessM = 9.4;
  for (size_t k = 20; k < rover->epochs.size(); ++k) {
    std::erase_if(rover->epochs[k].sats, [&](const SatObservation& so) { return k < 25 && so.sat == victim; });
    for (SatObservation& so : rover->epochs[k].sats) {
      if (so.sat != victim) continue;
      for (SignalObservation& sg : so.signals) {
        const std::optional<double> lambda_m = WavelengthM(victim.system, sg.signal.band);
        if (sg.has_code()) sg.pseudorange_m += kExcessM;
        if (sg.has_carrier() && lambda_m) sg.carrier_cycles += kExcessM / *lambda_m;
        if (sg.has_cn0()) sg.cn0_dbhz -= 7.0;
      }
    }
  }
  const fs::path jumped = run.data / "gnss" / "rover_jump.obs";
  ASSERT_TRUE(WriteRinexObs304(*rover, jumped.string()).ok());
  struct Out {
    Metrics m;
    int jumps = -1, outliers = -1;
  };
  auto run_with = [&](double gate_m, const std::string& name) {
    TdlaRunRequest req = run.req;
    req.method = "3dla-ne";
    req.window.triple_difference = false;
    req.window.link_jump_gate_m = gate_m;
    const fs::path out = RunInto(req, jumped.string(), name);
    Out o;
    o.jumps = RunJsonCount(out, "link_jumps");
    o.outliers = RunJsonCount(out, "phase_outliers");
    o.m = EvaluateRun(out, run.data);
    fs::remove_all(out);
    return o;
  };
  const Out on = run_with(TdlaWindowOptions{}.link_jump_gate_m, "jon");
  const Out off = run_with(0.0, "joff");
  EXPECT_GE(on.jumps, 1);
  EXPECT_EQ(off.jumps, 0);
  // 3dla-cl (the LLI alone) has no link gate either.
  {
    TdlaRunRequest req = run.req;
    req.method = "3dla-cl";
    const fs::path out = RunInto(req, jumped.string(), "jcl");
    EXPECT_EQ(RunJsonCount(out, "link_jumps"), 0);
    EXPECT_EQ(RunJsonCount(out, "td_slips"), 0);
    fs::remove_all(out);
  }
  EXPECT_LT(on.outliers, off.outliers);
  // Measured: 1 jump, 1 carrier outlier against 3, 3D max 0.101 against 0.102 m, 30 fixed
  // epochs in both, none wrong against 3 (with --link-jump restart 3 as well: the victim's
  // reflected carrier on a new chain).
  EXPECT_LT(on.m.err3d.max, 0.2);
  EXPECT_EQ(on.m.wrong_fixed_epochs, 0);
  EXPECT_GT(on.m.fixed_epochs, 0);
  fs::remove_all(run.data);
  fs::remove_all(run.clean);
}

TEST(TdlaPipeline, MethodsAndOptionsAreValidated) {
  TdlaWindowOptions o;
  EXPECT_TRUE(ApplyTdlaMethod("3dla", &o));
  EXPECT_FALSE(o.nlos_exclusion);
  EXPECT_TRUE(o.lidar_slip_detection);
  EXPECT_TRUE(ApplyTdlaMethod("3dla-cl", &o));
  EXPECT_TRUE(o.nlos_exclusion);
  EXPECT_FALSE(o.lidar_slip_detection);
  EXPECT_TRUE(ApplyTdlaMethod("3dla-ne", &o));
  EXPECT_TRUE(o.nlos_exclusion && o.lidar_slip_detection);
  EXPECT_FALSE(ApplyTdlaMethod("3dla-xx", &o));
  std::string why;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.max_phase_residual_m = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_phase_residual_m"), std::string::npos);
  o = {};
  o.cold_fix_max_adop_cycles = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("cold_fix_max_adop_cycles"), std::string::npos);
  o = {};
  o.cold_fix_confirm_epochs = 0;
  EXPECT_FALSE(o.IsValid(&why));
  o = {};
  o.cold_fix_min_ambiguities = -1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("cold_fix_min_ambiguities"), std::string::npos);
  o = {};
  o.cold_fix_recent_s = -0.1;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("cold_fix_recent_s"), std::string::npos);
  o = {};
  o.vs.fixed_map_keyframes = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("fixed_map_keyframes"), std::string::npos);
  o = {};
  o.link_jump_gate_m = -0.5;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("link_jump_gate_m"), std::string::npos);
  o = {};
  o.link_jump_gate_mps = -1.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("link_jump_gate_mps"), std::string::npos);
  o = {};
  o.slips.threshold_cycles = 0.0;  // --td-threshold
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("threshold_cycles"), std::string::npos);
  lio::LioOptions lo;  // --lio-map-keyframes
  EXPECT_TRUE(lo.IsValid(&why)) << why;
  lo.map_keyframes = 0;
  EXPECT_FALSE(lo.IsValid(&why));
  EXPECT_NE(why.find("map_keyframes"), std::string::npos);
  TdlaRunRequest req;
  req.dataset = "/nonexistent/dataset";
  req.out = TempDir("bad").string();
  auto r = RunTdlaOnDataset(req);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::kNotFound);
}

}  // namespace
}  // namespace canyon::tdla
