#include "tools/compare_real.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/staged_output.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;

template <typename T>
double Mean(const std::vector<T>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (T x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::vector<double> ToD(const std::vector<int>& v) { return {v.begin(), v.end()}; }

std::string F(double v, int digits = 2) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof(b), "%.*f", digits, v);
  return b;
}

struct Row {
  std::string metric, bin;
  double sim, real;
};

std::vector<Row> Rows(const ReceiverStats& s, const ReceiverStats& r) {
  std::vector<Row> rows;
  auto add = [&](const std::string& m, const std::string& b, double a, double c) {
    rows.push_back({m, b, a, c});
  };
  add("duration_s", "", s.duration_s, r.duration_s);
  add("epochs_analysed", "", s.epochs, r.epochs);
  for (size_t b = 0; b < s.cn0.size() && b < r.cn0.size(); ++b) {
    const std::string bin = F(s.cn0[b].lo_deg, 0) + "-" + F(s.cn0[b].hi_deg, 0);
    add("cn0_count", bin, s.cn0[b].count, r.cn0[b].count);
    add("cn0_mean_dbhz", bin, s.cn0[b].count ? s.cn0[b].mean : NAN, r.cn0[b].count ? r.cn0[b].mean : NAN);
    add("cn0_p10_dbhz", bin, s.cn0[b].count ? s.cn0[b].p10 : NAN, r.cn0[b].count ? r.cn0[b].p10 : NAN);
    add("cn0_p50_dbhz", bin, s.cn0[b].count ? s.cn0[b].p50 : NAN, r.cn0[b].count ? r.cn0[b].p50 : NAN);
    add("cn0_p90_dbhz", bin, s.cn0[b].count ? s.cn0[b].p90 : NAN, r.cn0[b].count ? r.cn0[b].p90 : NAN);
  }
  add("tracked_mean", "all", Mean(s.tracked), Mean(r.tracked));
  add("tracked_min", "all", Percentile(ToD(s.tracked), 0), Percentile(ToD(r.tracked), 0));
  add("tracked_p50", "all", Percentile(ToD(s.tracked), 50), Percentile(ToD(r.tracked), 50));
  add("tracked_max", "all", Percentile(ToD(s.tracked), 100), Percentile(ToD(r.tracked), 100));
  add("tracked_mean", "G", Mean(s.tracked_gps), Mean(r.tracked_gps));
  add("tracked_mean", "C", Mean(s.tracked_bds), Mean(r.tracked_bds));
  add("lli_slips", "", s.lli_slips, r.lli_slips);
  add("lli_slips_per_min", "", s.lli_per_min, r.lli_per_min);
  add("loss_of_lock", "", s.loss_of_lock, r.loss_of_lock);
  add("loss_of_lock_per_min", "", s.lol_per_min, r.lol_per_min);
  add("spp_availability", "", s.epochs ? double(s.spp_solved) / s.epochs : NAN,
      r.epochs ? double(r.spp_solved) / r.epochs : NAN);
  for (double p : {50.0, 90.0, 95.0}) {
    add("spp_residual_rms_m", std::string("p").append(F(p, 0)), Percentile(s.residual_rms_m, p),
        Percentile(r.residual_rms_m, p));
  }
  add("spp_used_mean", "", Mean(s.used), Mean(r.used));
  add("spp_excluded_mean", "", Mean(s.excluded), Mean(r.excluded));
  // Carrier arcs: their number, mean length and the share of all carrier time in arcs of at
  // least 10 / 30 / 60 s.
  auto share = [](const std::vector<double>& a, double min_s) {
    double all = 0, in = 0;
    for (double x : a) {
      all += x;
      in += x >= min_s - 1e-6 ? x : 0.0;
    }
    return all > 0 ? in / all : NAN;
  };
  add("carrier_arcs", "", static_cast<double>(s.carrier_arcs_s.size()),
      static_cast<double>(r.carrier_arcs_s.size()));
  add("carrier_arc_mean_s", "", Mean(s.carrier_arcs_s), Mean(r.carrier_arcs_s));
  for (double m : {10.0, 30.0, 60.0}) {
    add("carrier_time_in_arcs", ">=" + F(m, 0) + "s", share(s.carrier_arcs_s, m), share(r.carrier_arcs_s, m));
  }
  for (double p : {50.0, 95.0}) {
    add("spp_err2d_m", std::string("p").append(F(p, 0)), Percentile(s.err2d_m, p), Percentile(r.err2d_m, p));
  }
  return rows;
}

// The written list of what differs (thresholds: 3 dB, 15 % of tracked, factor 2 in rates,
// factor 1.5 in residuals and errors, 5 points of availability).
std::vector<std::string> Differences(const std::vector<Row>& rows) {
  std::vector<std::string> d;
  auto ratio_note = [&](const Row& r, double factor, const std::string& what) {
    if (!(r.sim > 0) || !(r.real > 0)) return;
    const double q = r.sim / r.real;
    if (q > factor || q < 1.0 / factor) {
      d.push_back(what + ": sim " + F(r.sim) + " vs real " + F(r.real) + " (sim x" + F(q) + ")");
    }
  };
  for (const Row& r : rows) {
    if (r.metric == "cn0_mean_dbhz" && std::isfinite(r.sim) && std::isfinite(r.real) &&
        std::abs(r.sim - r.real) > 3.0) {
      d.push_back("C/N0 at " + r.bin + " deg elevation: sim " + F(r.sim, 1) + " vs real " +
                  F(r.real, 1) + " dB-Hz (sim " + (r.sim > r.real ? "+" : "") +
                  F(r.sim - r.real, 1) + " dB)");
    } else if (r.metric == "cn0_count" && r.sim > 0 && r.real == 0) {
      d.push_back("sim has C/N0 samples at " + r.bin + " deg, real has none");
    } else if (r.metric == "tracked_mean" && r.real > 0 &&
               std::abs(r.sim - r.real) > 0.15 * r.real) {
      d.push_back("satellites tracked per epoch (" + r.bin + "): sim " + F(r.sim, 1) +
                  " vs real " + F(r.real, 1));
    } else if (r.metric == "lli_slips_per_min" || r.metric == "loss_of_lock_per_min") {
      if (r.sim == 0 && r.real > 0) {
        d.push_back(r.metric + ": sim 0 vs real " + F(r.real));
      } else {
        ratio_note(r, 2.0, r.metric);
      }
    } else if (r.metric == "carrier_arc_mean_s") {
      ratio_note(r, 1.5, "mean carrier arc (s)");
    } else if (r.metric == "spp_residual_rms_m" || r.metric == "spp_err2d_m") {
      ratio_note(r, 1.5, r.metric + " " + r.bin);
    } else if (r.metric == "spp_availability" && std::abs(r.sim - r.real) > 0.05) {
      d.push_back("SPP availability: sim " + F(r.sim, 3) + " vs real " + F(r.real, 3));
    }
  }
  if (d.empty()) d.push_back("no difference beyond the thresholds");
  return d;
}

std::string Markdown(const std::vector<Row>& rows, const std::vector<std::string>& diffs,
                     const CompareRealOptions& o) {
  std::ostringstream m;
  m << "# Simulation beside real data\n\n"
    << "sim: `" << o.sim_dataset << "`; real: `" << o.real_obs << "`"
    << (o.real_truth.empty() ? "" : " (truth `" + o.real_truth + "`)") << "; analysed at "
    << F(o.rate_hz, 1) << " Hz, elevation bins of " << F(o.elevation_bin_deg, 0) << " deg.\n\n"
    << "| metric | bin | sim | real |\n|---|---|---:|---:|\n";
  for (const Row& r : rows) {
    const bool count = r.metric.find("count") != std::string::npos || r.metric == "lli_slips" ||
                       r.metric == "carrier_arcs" ||
                       r.metric == "loss_of_lock" || r.metric == "epochs_analysed";
    m << "| " << r.metric << " | " << r.bin << " | " << F(r.sim, count ? 0 : 2) << " | "
      << F(r.real, count ? 0 : 2) << " |\n";
  }
  m << "\n## What differs\n\n";
  for (const std::string& s : diffs) m << "- " << s << "\n";
  return m.str();
}

std::string SeriesCsv(const ReceiverStats& s) {
  std::ostringstream o;
  for (size_t k = 0; k < s.t_s.size(); ++k) {
    o << s.label << "," << F(s.t_s[k], 3) << "," << s.tracked[k] << "," << s.tracked_gps[k] << ","
      << s.tracked_bds[k] << "," << F(s.residual_rms_m[k], 4) << "," << s.used[k] << ","
      << s.excluded[k] << "," << F(s.err2d_m[k], 4) << "\n";
  }
  return o.str();
}

}  // namespace

bool CompareRealOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (sim_dataset.empty()) return fail("--sim DATASET is required");
  if (real_obs.empty()) return fail("--real R.obs is required");
  if (real_navs.empty()) return fail("--nav is required");
  if (out_dir.empty()) return fail("-o DIR is required");
  if (!(rate_hz > 0 && rate_hz <= 100)) return fail("--rate must be in (0, 100] Hz");
  if (!(elevation_bin_deg >= 1 && elevation_bin_deg <= 45)) return fail("--bin must be 1..45 deg");
  return true;
}

Result<CompareRealResult> CompareReal(const CompareRealOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) return BadInput(why);
  const fs::path ds(o.sim_dataset);
  for (const char* f : {"gnss/rover.obs", "gnss/nav.rnx"}) {
    if (!fs::exists(ds / f)) return NotFound("simulated dataset lacks " + std::string(f), o.sim_dataset);
  }
  for (const std::string& f : o.real_navs) {
    if (!fs::exists(f)) return NotFound("navigation file not found", f);
  }
  if (!fs::exists(o.real_obs)) return NotFound("real observation file not found", o.real_obs);
  if (!o.real_truth.empty() && !fs::exists(o.real_truth)) return NotFound("truth not found", o.real_truth);
  CompareRealResult res;
  const std::string sim_truth = fs::exists(ds / "truth/trajectory.csv") ? o.sim_dataset : "";
  Result<ReceiverStats> sim = AnalyseReceiver("sim", (ds / "gnss/rover.obs").string(),
                                              {(ds / "gnss/nav.rnx").string()}, sim_truth, o);
  if (!sim) return sim.error();
  Result<ReceiverStats> real = AnalyseReceiver("real", o.real_obs, o.real_navs, o.real_truth, o);
  if (!real) return real.error();
  res.sim = std::move(sim).value();
  res.real = std::move(real).value();
  const std::vector<Row> rows = Rows(res.sim, res.real);
  res.differences = Differences(rows);
  res.markdown = Markdown(rows, res.differences, o);

  std::ostringstream csv, cn0;
  csv << "metric,bin,sim,real\n";
  for (const Row& r : rows) csv << r.metric << "," << r.bin << "," << F(r.sim, 4) << "," << F(r.real, 4) << "\n";
  cn0 << "lo_deg,hi_deg,sim_count,sim_mean,sim_p10,sim_p50,sim_p90,real_count,real_mean,real_p10,"
         "real_p50,real_p90\n";
  for (size_t b = 0; b < res.sim.cn0.size(); ++b) {
    const CnrBin& s = res.sim.cn0[b];
    const CnrBin& r = res.real.cn0[b];
    auto v = [](const CnrBin& c, double x) { return c.count ? F(x, 3) : std::string("-"); };
    cn0 << F(s.lo_deg, 0) << "," << F(s.hi_deg, 0) << "," << s.count << "," << v(s, s.mean) << ","
        << v(s, s.p10) << "," << v(s, s.p50) << "," << v(s, s.p90) << "," << r.count << ","
        << v(r, r.mean) << "," << v(r, r.p10) << "," << v(r, r.p50) << "," << v(r, r.p90) << "\n";
  }
  const std::string series = "receiver,t_s,tracked,tracked_gps,tracked_bds,residual_rms_m,used,"
                             "excluded,err2d_m\n" + SeriesCsv(res.sim) + SeriesCsv(res.real);

  Result<StagedOutput> out = StagedOutput::Begin(o.out_dir);
  if (!out) return out.error();
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"compare.md", res.markdown},
                                   {"compare.csv", csv.str()},
                                   {"cn0_elevation.csv", cn0.str()},
                                   {"epochs.csv", series}}) {
    std::ofstream f(out->Path(name), std::ios::binary);
    f << text;
    if (!f) return Failure("cannot write " + out->Path(name).string());
  }
  if (Status s = out->Commit(); !s) return s.error();
  if (!o.plot_script.empty()) {
    const std::string cmd = "'" + o.python + "' '" + o.plot_script + "' '" + o.out_dir + "' 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string text;
    if (p != nullptr) {
      char buf[256];
      while (fgets(buf, sizeof(buf), p) != nullptr) text += buf;
      const int rc = pclose(p);
      res.plotted = rc == 0 && fs::exists(fs::path(o.out_dir) / "compare.png");
    }
    res.plot_message = res.plotted ? "" : "plot not made (" + cmd + "): " + text;
  }
  return res;
}

}  // namespace canyon::cli
