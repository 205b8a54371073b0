// `canyon evaluate`: judges a solution against truth and writes metrics.json (docs/evaluation.md).
//
//   canyon evaluate OUT --truth DATASET            OUT/solution.pos (+ OUT/satellites.csv)
//   canyon evaluate --solution FILE.pos --truth T -o DIR     any RTKLIB .pos file
//   canyon evaluate --table RUN... --truth T [--rtklib F.pos] [-o DIR]   the paper's Table 1
// --truth: a DATASET folder, a truth/trajectory.csv, a week,tow,lat,lon,h CSV or SPAN text.
// --rover R.obs sets the rover epochs (default DATASET/gnss/rover.obs, else the truth epochs).
// Exit codes: 0 done, 1 writing failed, 2 bad input.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/evaluation/comparison_table.h"
#include "core/evaluation/evaluate.h"
#include "core/staged_output.h"
#include "tools/command_registry.h"

namespace canyon::cli {
namespace {

namespace fs = std::filesystem;

struct EvaluateArgs {
  std::string run_dir;
  std::string solution;
  std::string truth;
  std::string out;
  std::string rover;
  double wrong_fix_error_m = 0.10;
  std::vector<std::string> table_runs;  // --table RUN...
  std::string rtklib_pos;               // --rtklib FILE.pos: an RTKLIB column in the table
  bool epochs = false;                  // --epochs: also judged_epochs.csv
};

// The epochs CSV of a run folder that carries adop_cycles.
fs::path EpochsCsvOf(const fs::path& run) {
  for (const char* name : {"tdla_epochs.csv", "rtk_epochs.csv"}) {
    if (fs::exists(run / name)) return run / name;
  }
  return {};
}

// Method name of a run: run.json "method", else the folder name.
std::string MethodOf(const fs::path& run) {
  std::ifstream in(run / "run.json");
  if (in) {
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_discarded() && j.contains("method") && j["method"].is_string()) {
      return j["method"].get<std::string>();
    }
  }
  return run.filename().string();
}

// `--table RUN...`: the paper's Table 1 for the runs (and RTKLIB), printed as Markdown.
int RunTable(const EvaluateArgs& a) {
  if (!fs::exists(a.truth)) return ReportError(NotFound("truth not found", a.truth));
  std::vector<TableColumn> cols;
  auto add = [&](const std::string& name, EvaluateRequest req) -> int {
    req.truth = a.truth;
    req.rover_obs = a.rover;
    req.options.wrong_fix_error_m = a.wrong_fix_error_m;
    Result<EvaluateResult> res = Evaluate(req);
    if (!res) return ReportError(res.error());
    cols.push_back({name, res->metrics});
    return 0;
  };
  for (const std::string& run : a.table_runs) {
    const fs::path dir(run);
    if (!fs::exists(dir / "solution.pos")) {
      return ReportError(NotFound("solution file not found", (dir / "solution.pos").string()));
    }
    EvaluateRequest req;
    req.solution_pos = dir / "solution.pos";
    req.satellites_csv = dir / "satellites.csv";
    req.epochs_csv = EpochsCsvOf(dir);
    if (int rc = add(MethodOf(dir), req); rc != 0) return rc;
  }
  if (!a.rtklib_pos.empty()) {
    if (!fs::exists(a.rtklib_pos)) return ReportError(NotFound("RTKLIB .pos not found", a.rtklib_pos));
    EvaluateRequest req;
    req.solution_pos = a.rtklib_pos;
    if (int rc = add("RTKLIB", req); rc != 0) return rc;
  }
  const std::string table = FormatComparisonTable(cols, "rtk");
  std::cout << table;
  if (!a.out.empty()) {
    std::error_code ec;
    fs::create_directories(a.out, ec);
    Status w = WriteFileAtomic(fs::path(a.out) / "table.md", table);
    if (!w) return ReportError(w.error());
  }
  return 0;
}

int RunEvaluate(const EvaluateArgs& a) {
  if (!a.table_runs.empty()) return RunTable(a);
  EvaluateRequest req;
  std::string out_dir = a.out;
  if (!a.solution.empty()) {
    req.solution_pos = a.solution;
    if (out_dir.empty()) out_dir = a.run_dir;
    if (out_dir.empty()) return ReportError(BadInput("--solution needs -o DIR for metrics.json"));
    if (!a.run_dir.empty()) req.satellites_csv = fs::path(a.run_dir) / "satellites.csv";
  } else {
    if (a.run_dir.empty()) return ReportError(BadInput("give a run folder OUT or --solution FILE.pos"));
    if (!fs::is_directory(a.run_dir)) return ReportError(NotFound("run folder not found", a.run_dir));
    req.solution_pos = fs::path(a.run_dir) / "solution.pos";
    req.satellites_csv = fs::path(a.run_dir) / "satellites.csv";
    req.epochs_csv = EpochsCsvOf(a.run_dir);
    if (out_dir.empty()) out_dir = a.run_dir;
  }
  if (!fs::exists(req.solution_pos)) {
    return ReportError(NotFound("solution file not found", req.solution_pos.string()));
  }
  if (!fs::exists(a.truth)) return ReportError(NotFound("truth not found", a.truth));
  req.truth = a.truth;
  req.rover_obs = a.rover;
  req.options.wrong_fix_error_m = a.wrong_fix_error_m;
  if (!(req.options.wrong_fix_error_m > 0)) {
    return ReportError(BadInput("--wrong-fix-error must be > 0 (m)"));
  }
  Result<EvaluateResult> res = Evaluate(req);
  if (!res) return ReportError(res.error());
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) return ReportError(Failure("cannot create " + out_dir + ": " + ec.message()));
  Status w = WriteFileAtomic(fs::path(out_dir) / "metrics.json",
                             EvaluationToJson(req, *res).dump(2) + "\n");
  if (!w) return ReportError(w.error());
  if (a.epochs) {
    w = WriteFileAtomic(fs::path(out_dir) / "judged_epochs.csv", JudgedEpochsCsv(res->epochs));
    if (!w) return ReportError(w.error());
  }
  const Metrics& m = res->metrics;
  std::printf("canyon evaluate: epochs %d, fix rate %.4f, wrong fixes %.4f, availability %.4f, "
              "3D error mean %.3f m (max %.3f m) -> %s\n",
              m.epochs, m.fix_rate, m.wrong_fix_rate, m.availability, m.err3d.mean, m.err3d.max,
              (fs::path(out_dir) / "metrics.json").string().c_str());
  return 0;
}

}  // namespace

void RegisterEvaluateCommand(CommandRegistry& r) {
  auto a = std::make_shared<EvaluateArgs>();
  CLI::App* app = r.Add("evaluate", "Judge a solution against truth (writes metrics.json)",
                        [a] { return RunEvaluate(*a); });
  app->add_option("run", a->run_dir, "Run folder OUT of `canyon estimate`");
  app->add_option("--solution", a->solution, "Any RTKLIB .pos file");
  app->add_option("--truth", a->truth, "DATASET folder or truth file")->required();
  app->add_option("-o,--out", a->out, "Folder for metrics.json (default: the run folder)");
  app->add_option("--rover", a->rover, "Rover RINEX giving the epochs");
  app->add_option("--wrong-fix-error", a->wrong_fix_error_m,
                  "3D error (m) above which a fix without integers counts as wrong")
      ->capture_default_str();
  app->add_option("--table", a->table_runs,
                  "Run folders: print the paper's Table 1 for them (method from run.json)")
      ->expected(1, -1);
  app->add_option("--rtklib", a->rtklib_pos, "With --table: an RTKLIB .pos as one more column");
  app->add_flag("--epochs", a->epochs,
                "Also write judged_epochs.csv: each solution epoch's errors and integer verdict");
}

}  // namespace canyon::cli
