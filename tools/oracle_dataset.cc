#include "tools/oracle_dataset.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>

#include "core/evaluation/gnss_truth_key.h"
#include "core/rinex/rinex_obs.h"
#include "core/signals.h"
#include "core/staged_output.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;

struct TruthSignal {
  std::string cls;
  double code_mp_m = 0.0, phase_mp_m = 0.0;
};
// (epoch time in ms, satellite index, band)
using TruthKey = std::tuple<int64_t, int, char>;

int64_t Ms(GpsTime t) { return static_cast<int64_t>(std::llround(static_cast<double>(t.ns()) / 1e6)); }

Result<std::map<TruthKey, TruthSignal>> ReadTruth(const fs::path& csv) {
  Result<CsvTable> t = CsvTable::Read(csv);
  if (!t) return t.error();
  const GnssTruthColumns cols = GnssTruthColumns::Of(*t);
  std::map<std::string, int> col;
  for (const char* name : {"class", "code_mp_m", "phase_mp_m"}) col[name] = t->Column(name);
  if (!cols.ok() || col["class"] < 0 || col["code_mp_m"] < 0 || col["phase_mp_m"] < 0) {
    return BadInput("needs the columns week, tow, sat, class, code_mp_m, phase_mp_m", csv.string(), 1);
  }
  std::map<TruthKey, TruthSignal> out;
  for (size_t r = 0; r < t->rows().size(); ++r) {
    Result<GnssTruthKey> key = ReadGnssTruthKey(*t, r, cols);
    if (!key) return key.error();
    Result<double> cmp = t->Number(r, col["code_mp_m"]);
    if (!cmp) return cmp.error();
    Result<double> pmp = t->Number(r, col["phase_mp_m"]);
    if (!pmp) return pmp.error();
    out[{Ms(key->time), key->sat.Index(), key->band}] = {t->rows()[r][col["class"]], *cmp, *pmp};
  }
  return out;
}

// Links every file under `src` into the same place under `dst` (folders are made), except
// `skip`. Files, not folders: StagedOutput::Commit moves files one by one.
Status LinkAllBut(const fs::path& src, const fs::path& dst, const fs::path& skip) {
  std::error_code ec;
  fs::create_directories(dst, ec);
  if (ec) return Failure("cannot make " + dst.string() + ": " + ec.message());
  for (const fs::directory_entry& e : fs::directory_iterator(src, ec)) {
    const fs::path target = dst / e.path().filename();
    if (e.path() == skip) continue;
    if (e.is_directory()) {
      Status s = LinkAllBut(e.path(), target, skip);
      if (!s) return s;
      continue;
    }
    fs::create_symlink(fs::absolute(e.path()), target, ec);
    if (ec) return Failure("cannot link " + e.path().string() + " to " + target.string() + ": " + ec.message());
  }
  if (ec) return Failure("cannot list " + src.string() + ": " + ec.message());
  return Status::Ok();
}

}  // namespace

Result<OracleCounts> MakeOracleDataset(const OracleOptions& o) {
  const fs::path ds(o.dataset);
  const fs::path rover_path = ds / "gnss" / "rover.obs";
  const fs::path truth_path = ds / "truth" / "gnss.csv";
  if (!fs::exists(rover_path)) return NotFound("no rover RINEX", rover_path.string());
  if (!fs::exists(truth_path)) {
    return NotFound("no simulator truth (an oracle needs a simulated dataset)", truth_path.string());
  }
  // Not the dataset itself nor inside it (the links would take in the output).
  const fs::path rel = fs::weakly_canonical(o.out).lexically_relative(fs::weakly_canonical(ds));
  if (!rel.empty() && *rel.begin() != "..") {
    return BadInput("the output folder is the dataset or inside it", o.out);
  }
  Result<std::map<TruthKey, TruthSignal>> truth = ReadTruth(truth_path);
  if (!truth) return truth.error();
  Result<ObsData> obs = ReadRinexObs(rover_path.string());
  if (!obs) return obs.error();
  OracleCounts n;
  for (ObsEpoch& e : obs->epochs) {
    ++n.epochs;
    const int64_t ms = Ms(e.time);
    for (SatObservation& s : e.sats) {
      std::vector<SignalObservation> kept;
      for (SignalObservation& sg : s.signals) {
        ++n.signals_in;
        auto it = truth->find({ms, s.sat.Index(), sg.signal.band});
        if (it == truth->end()) {
          ++n.without_truth;
          kept.push_back(sg);
          continue;
        }
        const TruthSignal& ts = it->second;
        if (o.drop_nlos && ts.cls == "nlos") {
          ++n.nlos_dropped;
          continue;
        }
        if (ts.cls == "los" || ts.cls == "multipath") {
          if (o.clean_codes && sg.has_code()) {
            sg.pseudorange_m -= ts.code_mp_m;
            ++n.codes_cleaned;
          }
          const std::optional<double> lambda = WavelengthM(s.sat.system, sg.signal.band);
          if (o.clean_phases && sg.has_carrier() && lambda) {
            sg.carrier_cycles -= ts.phase_mp_m / *lambda;
            ++n.phases_cleaned;
          }
        }
        kept.push_back(sg);
      }
      s.signals = std::move(kept);
      n.signals_out += static_cast<int>(s.signals.size());
    }
    std::erase_if(e.sats, [](const SatObservation& s) { return s.signals.empty(); });
  }
  Result<StagedOutput> out = StagedOutput::Begin(o.out);
  if (!out) return out.error();
  Status st = WriteRinexObs304(*obs, out->Path("gnss/rover.obs").string());
  if (!st) return st.error();
  st = LinkAllBut(ds, out->staging_dir(), rover_path);
  if (!st) return st.error();
  nlohmann::json j;
  j["source_dataset"] = fs::absolute(ds).string();
  j["options"] = {{"drop_nlos", o.drop_nlos}, {"clean_codes", o.clean_codes}, {"clean_phases", o.clean_phases}};
  j["counts"] = {{"epochs", n.epochs},           {"signals_in", n.signals_in},
                 {"signals_out", n.signals_out}, {"nlos_dropped", n.nlos_dropped},
                 {"codes_cleaned", n.codes_cleaned}, {"phases_cleaned", n.phases_cleaned},
                 {"without_truth", n.without_truth}};
  st = WriteFileAtomic(out->Path("oracle.json"), j.dump(2) + "\n");
  if (!st) return st.error();
  st = out->Commit();
  if (!st) return st.error();
  return n;
}

}  // namespace canyon::cli
