// The information matrix H = J^T J of a Ceres problem (its residuals are already whitened, so
// W is in J), over chosen parameter blocks in their tangent spaces, from chosen residual
// blocks: the input of window_ambiguity.h. Ceres stays in window_information.cc.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/error.h"

namespace ceres {
class Problem;
namespace internal {
class ResidualBlock;
}
}  // namespace ceres

namespace canyon::tdla {

struct WindowInformation {
  Eigen::MatrixXd H;
  std::vector<int> block_offset;  // first column of each requested block
  std::vector<int> block_size;    // its tangent size
};

// `residual_blocks` empty: all residual blocks of the problem. The blocks not listed in
// `parameter_blocks` are held at their values (they must be in the problem).
Result<WindowInformation> ComputeInformation(
    ceres::Problem* problem, const std::vector<double*>& parameter_blocks,
    const std::vector<ceres::internal::ResidualBlock*>& residual_blocks);

// The problem's parameter blocks that residuals use, in the order the residual blocks (as
// added) first use them. Problem::GetParameterBlocks lists them by pointer value, so H's
// columns, and with them LDLT's rounding, would follow the heap layout: the same run gave
// other LAMBDA ratios and, after minutes, other positions with its standard output going to a
// file instead of /dev/null (docs/tdla.md "Status (session 15)").
std::vector<double*> ParameterBlocksInResidualOrder(ceres::Problem* problem);

}  // namespace canyon::tdla
