#include "tools/estimate_lio.h"

#include <filesystem>
#include <iostream>
#include <optional>

#include "estimator/lio/lio_run.h"
#include "tools/command_registry.h"

namespace canyon::cli {

int RunLioEstimate(const LioEstimateInputs& in) {
  const std::optional<lio::RobustLoss> loss = lio::RobustLossFromName(in.lidar_loss);
  if (!loss) return ReportError(BadInput("--lidar-loss must be 'huber' or 'cauchy'"));
  auto r = lio::RunLioOnDataset(
      {in.dataset, in.out, in.init_pose, in.window_keyframes, in.max_duration_s, *loss,
       in.ground_patch_window, in.map_keyframes});
  if (!r.ok()) return ReportError(r.error());
  for (const std::string& w : r->warnings) Warn(w);
  std::cout << "canyon estimate -m lio: " << r->frames << " of " << r->sweep_files << " sweeps, "
            << r->keyframes << " keyframes, " << r->estimate_cpu_s << " s CPU ("
            << r->realtime_factor_cpu << "x real time; wall " << r->estimate_s << " s) -> "
            << (std::filesystem::path(in.out) / "solution.pos").string() << "\n";
  return 0;
}

}  // namespace canyon::cli
