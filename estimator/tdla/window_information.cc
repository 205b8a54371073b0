#include "estimator/tdla/window_information.h"

#include <set>

#include <ceres/crs_matrix.h>
#include <ceres/problem.h>

namespace canyon::tdla {

Result<WindowInformation> ComputeInformation(
    ceres::Problem* problem, const std::vector<double*>& parameter_blocks,
    const std::vector<ceres::internal::ResidualBlock*>& residual_blocks) {
  WindowInformation out;
  int offset = 0;
  for (double* b : parameter_blocks) {
    if (!problem->HasParameterBlock(b)) return BadInput("parameter block not in the problem");
    out.block_offset.push_back(offset);
    const int size = problem->ParameterBlockTangentSize(b);
    out.block_size.push_back(size);
    offset += size;
  }
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = parameter_blocks;
  eo.residual_blocks = residual_blocks;
  eo.apply_loss_function = true;
  eo.num_threads = 1;
  ceres::CRSMatrix J;
  double cost = 0.0;
  if (!problem->Evaluate(eo, &cost, nullptr, nullptr, &J)) {
    return Failure("evaluating the window's Jacobian failed");
  }
  if (J.num_cols != offset) return Failure("Jacobian columns do not match the blocks");
  // H = sum over rows of j_r^T j_r, accumulated from the sparse rows (a window row touches
  // at most a few blocks, so this is far cheaper than the dense product).
  out.H = Eigen::MatrixXd::Zero(J.num_cols, J.num_cols);
  for (int r = 0; r < J.num_rows; ++r) {
    for (int a = J.rows[r]; a < J.rows[r + 1]; ++a) {
      const double va = J.values[a];
      if (va == 0.0) continue;
      for (int b = a; b < J.rows[r + 1]; ++b) out.H(J.cols[a], J.cols[b]) += va * J.values[b];
    }
  }
  for (int c = 0; c < J.num_cols; ++c) {
    for (int d = c + 1; d < J.num_cols; ++d) {
      const double v = out.H(c, d) + out.H(d, c);
      out.H(c, d) = out.H(d, c) = v;
    }
  }
  return out;
}

std::vector<double*> ParameterBlocksInResidualOrder(ceres::Problem* problem) {
  std::vector<ceres::ResidualBlockId> rows;
  problem->GetResidualBlocks(&rows);  // in the order they were added
  std::vector<double*> blocks, of_row;
  std::set<const double*> seen;
  for (ceres::ResidualBlockId id : rows) {
    problem->GetParameterBlocksForResidualBlock(id, &of_row);
    for (double* b : of_row) {
      if (seen.insert(b).second) blocks.push_back(b);
    }
  }
  return blocks;
}

}  // namespace canyon::tdla
