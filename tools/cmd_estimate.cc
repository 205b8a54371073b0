// `canyon estimate`: positions a rover from RINEX files.
//
//   canyon estimate --rover R.obs --nav N [N ...] -m spp -o OUT
//   canyon estimate DATASET -m spp -o OUT        (DATASET/gnss/rover.obs, DATASET/gnss/nav.rnx)
//   --base B.obs --base-pos=X,Y,Z                (parsed and checked now; used by -m rtk)
// Writes OUT/solution.pos (RTKLIB .pos, xyz, GPST week/tow, antenna position), OUT/solution.csv
// (one row per rover epoch, columns in docs/spp.md) and OUT/run.json, all through StagedOutput.
// Exit codes: 0 done, 1 the job failed (nothing solved, writing failed), 2 bad input.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/ephemeris/ephemeris_store.h"
#include "core/rinex/rinex_nav.h"
#include "core/rinex/rinex_obs.h"
#include "core/solution/pos_file.h"
#include "core/staged_output.h"
#include "estimator/spp/spp_processor.h"
#include "tools/command_registry.h"
#include "tools/progress_bar.h"
#include "tools/estimate_rtk.h"
#include "tools/estimate_lio.h"
#include "tools/estimate_tdla.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;

struct EstimateArgs {
  std::string dataset;
  std::string rover;
  std::string base;
  std::vector<std::string> navs;
  std::string base_pos;
  std::string method = "spp";
  std::string out;
  std::string smoothing = "doppler";
  double elevation_mask_deg = 15.0;
  std::string init_pose;       // -m lio
  int lio_window = 10;         // -m lio
  int lio_map_keyframes = lio::LioOptions{}.map_keyframes;  // lio, lc, 3dla*
  double lio_max_duration_s = 0.0;
  int pcm_window = 60;            // 3dla-ne: --pcm-window
  double vs_weight = 1.0;         // 3dla*: --vs-weight
  double doppler_ratio = tdla::TdlaWeightOptions{}.doppler_to_code_ratio;  // 3dla*: --doppler-ratio
  double code_outlier_sigma = 0.0;  // 3dla*: --code-outlier-sigma
  double nlos_cn0_margin = tdla::NlosMapOptions{}.cn0_margin_db;            // 3dla-ne
  double nlos_cn0_only_margin = tdla::NlosMapOptions{}.cn0_only_margin_db;  // 3dla-ne
  double code_cn0_margin = tdla::NlosMapOptions{}.code_deweight_margin_db;   // 3dla-ne
  std::string map_offset = "drift";  // 3dla*: --map-offset
  std::string nlos_map = "corrected";  // 3dla-ne: --nlos-map
  int cold_fix_confirm = tdla::TdlaWindowOptions{}.cold_fix_confirm_epochs;      // 3dla*
  double cold_fix_max_adop = tdla::TdlaWindowOptions{}.cold_fix_max_adop_cycles;  // 3dla*
  std::string vs_map = "fixed";        // 3dla*: --vs-map
  std::string lidar_loss = "cauchy";   // lio, lc, 3dla*: --lidar-loss
  int ground_patch_window = lio::LioOptions{}.features.max_patch_half_window;  // lio, lc, 3dla*
  std::string code_loss = "cauchy";    // 3dla*: --code-loss
  std::string partial_fix = "on";      // 3dla*: --partial-fix
  double offset_rw_horizontal = tdla::TdlaWindowOptions{}.map_offset_rw_m_per_sqrt_m;  // 3dla*
  double offset_rw_up = tdla::TdlaWindowOptions{}.drift_rw_up_m_per_sqrt_m;            // 3dla*
  int min_code_pairs = tdla::TdlaWindowOptions{}.min_epoch_code_pairs;                 // 3dla*
  int vs_map_keyframes = tdla::VsOptions{}.fixed_map_keyframes;                        // 3dla*
  int hold_min_pairs = tdla::TdlaWindowOptions{}.hold_min_pairs;                       // 3dla*
  int cold_fix_min_pairs = tdla::TdlaWindowOptions{}.cold_fix_min_ambiguities;         // 3dla*
  double phase_ratio = tdla::TdlaWeightOptions{}.code_to_phase_ratio;  // 3dla*: --phase-ratio
  double ambiguity_ratio = tdla::TdlaWeightOptions{}.ambiguity_to_phase_ratio;  // --ambiguity-ratio
  double nlos_hold_s = tdla::NlosMapOptions{}.flag_hold_s;  // 3dla-ne: --nlos-hold
  double link_jump_gate_m = tdla::TdlaWindowOptions{}.link_jump_gate_m;  // 3dla*: --link-jump-gate
  std::string link_jump = "suspend";  // 3dla*: --link-jump
  double td_threshold_cycles = tdla::TdSlipOptions{}.threshold_cycles;  // 3dla*: --td-threshold
};

Result<Eigen::Vector3d> ParseBasePos(const std::string& text) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x)) {
      return BadInput("--base-pos: '" + item + "' is not a number (expected X,Y,Z in metres)");
    }
    v.push_back(x);
  }
  if (v.size() != 3) {
    return BadInput("--base-pos needs 3 numbers X,Y,Z (ECEF m), got " + std::to_string(v.size()));
  }
  const Eigen::Vector3d p(v[0], v[1], v[2]);
  if (p.norm() < 6.0e6 || p.norm() > 7.0e6) {
    return BadInput("--base-pos is not near the earth's surface (|p| = " +
                    std::to_string(p.norm()) + " m)");
  }
  return p;
}

// Fills rover/base/nav from the dataset folder when they were not given.
Status ResolveInputs(EstimateArgs* a) {
  if (!a->dataset.empty()) {
    const fs::path d(a->dataset);
    if (!fs::is_directory(d)) return NotFound("dataset folder not found", a->dataset);
    if (a->rover.empty()) a->rover = (d / "gnss" / "rover.obs").string();
    if (a->navs.empty()) a->navs.push_back((d / "gnss" / "nav.rnx").string());
    if (a->base.empty() && fs::exists(d / "gnss" / "base.obs")) {
      a->base = (d / "gnss" / "base.obs").string();
    }
  }
  if (a->rover.empty()) return BadInput("give a DATASET folder or --rover R.obs");
  if (a->navs.empty()) return BadInput("give at least one --nav file");
  for (const std::string& f : a->navs) {
    if (!fs::exists(f)) return NotFound("navigation file not found", f);
  }
  if (!fs::exists(a->rover)) return NotFound("rover observation file not found", a->rover);
  if (!a->base.empty() && !fs::exists(a->base)) {
    return NotFound("base observation file not found", a->base);
  }
  return Status::Ok();
}

std::string SatList(const std::vector<SatId>& sats) {
  std::string s;
  for (const SatId& x : sats) s += (s.empty() ? "" : " ") + x.ToString();
  return s;
}

std::string FormatCsv(const std::vector<SppEpochResult>& res) {
  std::ostringstream o;
  o << "week,tow,valid,source,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,num_observed,num_used,"
       "num_excluded,used,excluded,residual_rms_m,pdop,chi2_passed,rcv_clock_m,obs_tow,"
       "failure\n";
  char buf[512];
  for (const SppEpochResult& r : res) {
    std::snprintf(buf, sizeof(buf), "%d,%.3f,%d,%s,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%zu,%zu,",
                  r.solution_time.week(), r.solution_time.tow_s(), r.valid ? 1 : 0,
                  r.source.c_str(),
                  r.pos_ecef_m.x(), r.pos_ecef_m.y(), r.pos_ecef_m.z(), r.vel_ecef_mps.x(),
                  r.vel_ecef_mps.y(), r.vel_ecef_mps.z(), r.num_observed, r.used.size(),
                  r.excluded.size());
    o << buf << SatList(r.used) << "," << SatList(r.excluded) << ",";
    std::snprintf(buf, sizeof(buf), "%.4f,%.3f,%d,%.3f,%.3f,", r.residual_rms_m, r.pdop,
                  r.chi2_passed ? 1 : 0, r.receiver_clock_m, r.time.tow_s());
    o << buf << r.failure << "\n";
  }
  return o.str();
}

std::vector<PosRecord> ToPosRecords(const std::vector<SppEpochResult>& res) {
  std::vector<PosRecord> out;
  for (const SppEpochResult& r : res) {
    if (!r.valid) continue;
    PosRecord p;
    p.time = r.solution_time;
    p.pos_ecef_m = r.pos_ecef_m;
    p.quality = static_cast<int>(SolutionQuality::kSingle);
    p.num_sats = static_cast<int>(r.used.size());
    const Eigen::Matrix3d& c = r.cov_pos_m2;
    p.sd_m = {std::sqrt(std::max(0.0, c(0, 0))), std::sqrt(std::max(0.0, c(1, 1))),
              std::sqrt(std::max(0.0, c(2, 2))), SignedSqrt(c(0, 1)), SignedSqrt(c(1, 2)),
              SignedSqrt(c(2, 0))};
    out.push_back(p);
  }
  return out;
}

int RunEstimate(EstimateArgs a) {
  const auto t0 = std::chrono::steady_clock::now();
  if (a.method == "lio") {  // LiDAR/IMU only: no GNSS inputs (tools/estimate_lio.h)
    return RunLioEstimate(
        {a.dataset, a.out, a.init_pose, a.lio_window, a.lio_max_duration_s, a.lidar_loss,
         a.ground_patch_window, a.lio_map_keyframes});
  }
  Status st = ResolveInputs(&a);
  if (!st) return ReportError(st.error());
  std::optional<Eigen::Vector3d> base_pos;
  if (!a.base_pos.empty()) {
    Result<Eigen::Vector3d> bp = ParseBasePos(a.base_pos);
    if (!bp) return ReportError(bp.error());
    base_pos = *bp;
  }
  if (a.method == "rtk" && a.base.empty()) {  // also for any later base-station method
    return ReportError(BadInput(
        "method '" + a.method + "' needs base-station observations, and " +
        (a.dataset.empty() ? std::string("no --base B.obs was given")
                           : "dataset " + a.dataset + " has no gnss/base.obs") +
        " (SPP and LIO run without one). For UrbanNav Hong Kong, download the HKSC base RINEX "
        "of the day from the Lands Department's SatRef service (www.geodetic.gov.hk, e.g. "
        "hksc137c.21o for 2021-05-17) and import again with canyon urbannav --base B.obs "
        "(see docs/urbannav.md)"));
  }
  if (a.method == "lc" || a.method == "3dla" || a.method == "3dla-ne" ||
      a.method == "3dla-cl") {  // tools/estimate_tdla.h
    return RunTdlaEstimate({a.method, a.dataset, a.rover, a.base, a.navs, base_pos, a.out,
                            a.elevation_mask_deg, a.init_pose, a.lio_window,
                            a.lio_max_duration_s, a.pcm_window, a.vs_weight, a.nlos_map,
                            a.doppler_ratio, a.map_offset, a.code_outlier_sigma,
                            a.cold_fix_confirm, a.cold_fix_max_adop, a.vs_map, a.lidar_loss,
                            a.code_loss, a.partial_fix, a.nlos_cn0_margin,
                            a.nlos_cn0_only_margin, a.ground_patch_window, a.code_cn0_margin,
                            a.offset_rw_horizontal, a.offset_rw_up, a.min_code_pairs,
                            a.vs_map_keyframes, a.hold_min_pairs, a.cold_fix_min_pairs,
                            a.phase_ratio, a.ambiguity_ratio, a.nlos_hold_s, a.link_jump_gate_m, a.link_jump,
                            a.td_threshold_cycles, a.lio_map_keyframes});
  }
  if (a.method == "rtk") {
    return RunRtkEstimate({a.dataset, a.rover, a.base, a.navs, base_pos, a.out,
                           a.elevation_mask_deg});
  }
  if (a.method != "spp") {
    return ReportError(BadInput("method '" + a.method + "' is not available (known: spp, rtk, lio, lc, 3dla, 3dla-ne, 3dla-cl)"));
  }
  SppOptions opt;
  opt.elevation_mask_deg = a.elevation_mask_deg;
  if (a.smoothing == "none") {
    opt.smoothing = SppSmoothing::kNone;
  } else if (a.smoothing != "doppler") {
    return ReportError(BadInput("--spp-smoothing must be 'none' or 'doppler'"));
  }
  std::string why;
  if (!opt.IsValid(&why)) return ReportError(BadInput("options: " + why));

  Result<ObsData> obs = ReadRinexObs(a.rover);
  if (!obs) return ReportError(obs.error());
  for (const Error& w : obs->warnings) Warn(w.ToString());
  EphemerisStore eph;
  for (const std::string& f : a.navs) {
    Result<NavData> nav = ReadRinexNav(f);
    if (!nav) return ReportError(nav.error());
    for (const Error& w : nav->warnings) Warn(w.ToString());
    eph.Add(*nav);
  }
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<SppEpochResult> res;
  {
    ProgressBar bar("estimate spp", static_cast<int64_t>(obs->epochs.size()), "epochs");
    res = RunSpp(*obs, eph, opt, [&bar](int64_t done, int64_t) { bar.Update(done); });
  }
  const auto t2 = std::chrono::steady_clock::now();

  const std::vector<PosRecord> pos = ToPosRecords(res);
  PosHeaderInfo info;
  info.program = "canyon estimate -m " + a.method;
  info.input_files.push_back(a.rover);
  for (const std::string& f : a.navs) info.input_files.push_back(f);
  info.elevation_mask_deg = opt.elevation_mask_deg;
  std::array<bool, kNumSystems> seen{};
  for (const SppEpochResult& r : res) {
    for (const SatId& s : r.used) seen[static_cast<int>(s.system)] = true;
  }
  info.navi_sys.clear();
  const char* names[kNumSystems] = {"GPS", "GLO", "GAL", "BDS", "QZS", "SBS", "IRN"};
  for (int k = 0; k < kNumSystems; ++k) {
    if (seen[k]) info.navi_sys += (info.navi_sys.empty() ? "" : " ") + std::string(names[k]);
  }

  Result<StagedOutput> out = StagedOutput::Begin(a.out);
  if (!out) return ReportError(out.error());
  nlohmann::json run;
  run["dataset"] = a.dataset;
  run["rover"] = a.rover;
  run["base"] = a.base;
  run["nav"] = a.navs;
  run["method"] = a.method;
  run["options"] = {{"elevation_mask_deg", opt.elevation_mask_deg},
                    {"smoothing", a.smoothing},
                    {"weighting", {{"T", opt.weighting.t_dbhz}, {"A", opt.weighting.a_big},
                                   {"a", opt.weighting.a_dbhz}, {"F", opt.weighting.f_dbhz},
                                   {"sigma0_m", opt.weighting.sigma0_m}}},
                    {"fde_alpha", opt.fde.alpha},
                    {"ionosphere", "klobuchar"},
                    {"troposphere", "saastamoinen+niell"}};
  run["epochs"] = res.size();
  run["solutions"] = pos.size();
  run["timings_s"] = {{"read", std::chrono::duration<double>(t1 - t0).count()},
                      {"estimate", std::chrono::duration<double>(t2 - t1).count()}};
  for (auto [name, text] : {std::pair<std::string, std::string>{"solution.pos",
                                                                 FormatPosFile(info, pos)},
                            {"solution.csv", FormatCsv(res)},
                            {"run.json", run.dump(2) + "\n"}}) {
    Status w = WriteFileAtomic(out->Path(name), text);
    if (!w) return ReportError(w.error());
  }
  Status c = out->Commit();
  if (!c) return ReportError(c.error());
  std::cout << "canyon estimate: " << pos.size() << " of " << res.size()
            << " epochs solved -> " << (fs::path(a.out) / "solution.pos").string() << "\n";
  if (pos.empty()) return ReportError(Failure("no epoch could be solved"));
  return 0;
}

}  // namespace

void RegisterEstimateCommand(CommandRegistry& r) {
  auto a = std::make_shared<EstimateArgs>();
  CLI::App* app = r.Add("estimate", "Position a rover from RINEX files (-m spp, rtk)",
                        [a] { return RunEstimate(*a); });
  app->add_option("dataset", a->dataset, "Dataset folder (gnss/rover.obs, gnss/nav.rnx)");
  app->add_option("--rover", a->rover, "Rover RINEX observation file");
  app->add_option("--base", a->base, "Base RINEX observation file (-m rtk)");
  app->add_option("--nav", a->navs, "RINEX navigation file(s)")->expected(1, -1);
  app->add_option("--base-pos", a->base_pos, "Base antenna ECEF position X,Y,Z (m)");
  app->add_option("-m,--method", a->method, "Method: spp, rtk, lio, lc, 3dla, 3dla-ne, 3dla-cl")->capture_default_str();
  app->add_option("-o,--out", a->out, "Output folder")->required();
  app->add_option("--spp-smoothing", a->smoothing, "spp: doppler (filter) or none")
      ->capture_default_str();
  app->add_option("--elevation-mask", a->elevation_mask_deg, "Elevation mask (deg)")
      ->capture_default_str();
  app->add_option("--init-pose", a->init_pose,
                  "lio: initial body pose e,n,u,qw,qx,qy,qz[,ve,vn,vu] (default: first truth row)");
  app->add_option("--lio-window", a->lio_window, "lio: keyframes in the sliding window")
      ->capture_default_str();
  app->add_option("--lio-map-keyframes", a->lio_map_keyframes,
                  "lio, lc, 3dla*: keyframes whose features form the LiDAR's local map (a "
                  "keyframe every 1 m, 5 deg or 0.5 s; docs/lio.md \"Local map\")")
      ->capture_default_str();
  app->add_option("--pcm-window", a->pcm_window, "3dla-ne: keyframes of the NLOS point-cloud map (n_NL)")
      ->capture_default_str();
  app->add_option("--vs-weight", a->vs_weight, "3dla*: multiplies the virtual-satellite balancing weight")
      ->capture_default_str();
  app->add_option("--nlos-map", a->nlos_map, "3dla-ne: corrected (pose graph) or drifted")
      ->capture_default_str();
  app->add_option("--cold-fix-confirm", a->cold_fix_confirm,
                  "3dla*: a fix without held integers under it waits until LAMBDA gave the same "
                  "integers this many frames in a row (1 = at once)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app->add_option("--cold-fix-max-adop", a->cold_fix_max_adop,
                  "3dla*: the largest ADOP (cycles) of a fix without held integers under it")
      ->check(CLI::Range(0.01, 10.0))
      ->capture_default_str();
  app->add_option("--vs-map", a->vs_map,
                  "3dla*: the virtual satellites' planes from the LIO's local map (lio, on the "
                  "map pose), the NLOS point-cloud map (nlos) or its fixed keyframes only "
                  "(fixed), both on the world pose when the map is corrected")
      ->check(CLI::IsMember({"lio", "fixed", "nlos"}))
      ->capture_default_str();
  app->add_option("--lidar-loss", a->lidar_loss,
                  "lio, lc, 3dla*: robust loss of the LiDAR point-to-plane factors in the last "
                  "registration round, Huber before it (cauchy redescends: a passing bus is "
                  "dropped, not just bounded)")
      ->check(CLI::IsMember({"huber", "cauchy"}))
      ->capture_default_str();
  app->add_option("--code-loss", a->code_loss,
                  "3dla*: robust loss of the DD code factors, scale 1 sigma")
      ->check(CLI::IsMember({"huber", "cauchy"}))
      ->capture_default_str();
  app->add_option("--partial-fix", a->partial_fix,
                  "3dla*: on = when all fixable pairs fail the ratio / ADOP tests, the pairs "
                  "with the largest variance leave until the rest passes")
      ->check(CLI::IsMember({"on", "off"}))
      ->capture_default_str();
  app->add_option("--phase-ratio", a->phase_ratio,
                  "3dla*: sigma_code / sigma_phase of the DD factors; the paper: 100")
      ->capture_default_str();
  app->add_option("--nlos-hold", a->nlos_hold_s,
                  "3dla-ne: seconds a satellite judged NLOS (by the map or its C/N0) stays NLOS "
                  "after its last such epoch (0 = each epoch on its own, the paper)")
      ->capture_default_str();
  app->add_option("--link-jump-gate", a->link_jump_gate_m,
                  "3dla*: an ambiguity carried on to a new epoch has jumped (see --link-jump) when it "
                  "parts from the predicted state by more than this (m) plus 1 m per second of gap "
                  "along the line of sight (0 = off: the LLI and the triple difference alone)")
      ->capture_default_str();
  app->add_option("--link-jump", a->link_jump,
                  "3dla*: what a jump beyond --link-jump-gate does: suspend = the satellite's "
                  "carrier leaves for 1 s (a reflection's onset), restart = a new chain")
      ->check(CLI::IsMember({"suspend", "restart"}))
      ->capture_default_str();
  app->add_option("--td-threshold", a->td_threshold_cycles,
                  "3dla*: a carrier whose triple difference (epoch to epoch, clock and motion "
                  "removed) exceeds this many cycles has slipped (the paper's N_TD threshold)")
      ->capture_default_str();
  app->add_option("--ambiguity-ratio", a->ambiguity_ratio,
                  "3dla*: sigma_N / sigma_phase of the link between an ambiguity's epochs (eq. 15); "
                  "the paper: 1")
      ->capture_default_str();
  app->add_option("--doppler-ratio", a->doppler_ratio,
                  "3dla*: sigma_Doppler (m/s) / sigma_code (m); the paper: 1")
      ->capture_default_str();
  app->add_option("--map-offset", a->map_offset,
                  "3dla*: drift = the GNSS sees the LIO map pose plus an offset that follows a "
                  "drift rate (m per m driven, ENU); drift-vehicle = the rate in the vehicle's "
                  "yawed frame; on = a random-walking offset without the rate; off = the map "
                  "pose itself (the paper)")
      ->check(CLI::IsMember({"drift", "drift-vehicle", "on", "off"}))
      ->capture_default_str();
  app->add_option("--code-outlier-sigma", a->code_outlier_sigma,
                  "3dla*: a post-fit DD code residual beyond this many sigmas takes its satellite out "
                  "for 5 s (0 = off)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  app->add_option("--ground-patch-window", a->ground_patch_window,
                  "lio, lc, 3dla*: the planar-feature patch's ring windows widen on the ground up "
                  "to this many columns each side (5 = fixed windows; 15 brings the ground in: "
                  "docs/lio.md \"Ground patches\")")
      ->check(CLI::Range(5, 100))
      ->capture_default_str();
  app->add_option("--nlos-cn0-margin", a->nlos_cn0_margin,
                  "3dla-ne: a satellite the map blocks only above an open-topped wall column is "
                  "NLOS when its C/N0 is this far below the line-of-sight template (dB)")
      ->check(CLI::Range(0.0, 59.9))
      ->capture_default_str();
  app->add_option("--nlos-cn0-only-margin", a->nlos_cn0_only_margin,
                  "3dla-ne: a satellite the map finds clear is NLOS when its C/N0 is this far "
                  "below the line-of-sight template (dB; 0 = the map alone decides)")
      ->check(CLI::Range(0.0, 59.9))
      ->capture_default_str();
  app->add_option("--code-cn0-margin", a->code_cn0_margin,
                  "3dla-ne: a DD code whose C/N0 (or its master's) is this far below the "
                  "line-of-sight template keeps its carrier, its code sigma grows 10x (dB; 0 = off)")
      ->check(CLI::Range(0.0, 59.9))
      ->capture_default_str();
  app->add_option("--offset-rw-horizontal", a->offset_rw_horizontal,
                  "3dla*: the map offset's random walk east and north (m per sqrt(m) driven)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  app->add_option("--offset-rw-up", a->offset_rw_up,
                  "3dla*: the map offset's random walk up with the drift rate (m per sqrt(m) "
                  "driven; without the rate the horizontal one)")
      ->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  app->add_option("--min-code-pairs", a->min_code_pairs,
                  "3dla*: an epoch with fewer DD code pairs adds no GNSS factor (the LIO carries it)")
      ->check(CLI::Range(0, 50))
      ->capture_default_str();
  app->add_option("--hold-min-pairs", a->hold_min_pairs,
                  "3dla*: an epoch with too few pairs for LAMBDA (or too few code pairs) is fixed "
                  "on its carriers of held chains when it has this many (0 = off)")
      ->check(CLI::Range(0, 50))
      ->capture_default_str();
  app->add_option("--cold-fix-min-pairs", a->cold_fix_min_pairs,
                  "3dla*: a fix without held integers under it, more than 5 s after the last fix, "
                  "needs this many DD carrier pairs in its epoch (0 = no limit)")
      ->check(CLI::Range(0, 50))
      ->capture_default_str();
  app->add_option("--vs-map-keyframes", a->vs_map_keyframes,
                  "3dla*: with --vs-map fixed, the newest fixed keyframes the map keeps")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app->add_option("--lio-max-duration", a->lio_max_duration_s, "lio: process only this many seconds (0: all)");
}

}  // namespace canyon::cli
