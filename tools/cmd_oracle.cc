// `canyon oracle`: a simulated dataset with its rover RINEX edited by the truth
// (tools/oracle_dataset.h).
//
//   canyon oracle DATASET -o OUT [--keep-nlos] [--clean-codes] [--clean-phases]
// Exit codes: 0 done, 1 writing failed, 2 bad input (no truth, unreadable files).
#include <iostream>
#include <memory>

#include "tools/command_registry.h"
#include "tools/oracle_dataset.h"

namespace canyon::cli {
namespace {

int RunOracle(const OracleOptions& o, bool keep_nlos) {
  OracleOptions opt = o;
  opt.drop_nlos = !keep_nlos;
  Result<OracleCounts> n = MakeOracleDataset(opt);
  if (!n) return ReportError(n.error());
  std::cout << "canyon oracle: " << n->epochs << " epochs, " << n->signals_in << " signals in, "
            << n->signals_out << " out (" << n->nlos_dropped << " NLOS dropped, "
            << n->codes_cleaned << " codes and " << n->phases_cleaned
            << " carriers cleaned of multipath, " << n->without_truth << " without truth) -> "
            << opt.out << "\n";
  return 0;
}

}  // namespace

void RegisterOracleCommand(CommandRegistry& r) {
  auto a = std::make_shared<OracleOptions>();
  auto keep_nlos = std::make_shared<bool>(false);
  CLI::App* app = r.Add("oracle",
                        "Copy a simulated dataset with its rover RINEX edited by the truth "
                        "(NLOS dropped, multipath removed): upper bounds for an estimator",
                        [a, keep_nlos] { return RunOracle(*a, *keep_nlos); });
  app->add_option("dataset", a->dataset, "Simulated dataset folder (with truth/gnss.csv)")->required();
  app->add_option("-o,--out", a->out, "Output dataset folder (links to the source's other files)")->required();
  app->add_flag("--keep-nlos", *keep_nlos, "Keep the NLOS signals (default: dropped)");
  app->add_flag("--clean-codes", a->clean_codes,
                "Remove the truth code multipath from the line-of-sight pseudoranges");
  app->add_flag("--clean-phases", a->clean_phases,
                "Remove the truth carrier multipath from the line-of-sight carriers");
}

}  // namespace canyon::cli
