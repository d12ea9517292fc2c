#pragma once
/// @file
/// Node and element data tables in FEBio's logfile layout (the `<logfile>` `node_data` and
/// `element_data` outputs of a .feb problem), so that post-processing scripts written for FEBio
/// read jawsim's results unchanged. Each file holds one block per recorded step:
///
///     *Step  = 3
///     *Time  = 0.3
///     *Data  = ux;uy;uz
///     1,0,0,0.015
///     2,...
///
/// as FEBio's DataRecord::Write prints it: the step number, the time with 9 significant digits,
/// the data string as given, then one line per node or element: its id in the file, the
/// delimiter, and the values with 12 significant digits, separated by the delimiter. Every file
/// is rewritten atomically after each step, so it is always complete up to the last step.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/plugin/fem_problem/fem_problem.h"
#include "jawsim/plugin/fem_problem/problem_setup.h"

namespace jawsim::plugin::fem_problem {

/// The state of one recorded step, in the problem's units.
struct DataLogSample {
  int step = 0;                               ///< 0 for the initial state
  double time_s = 0;
  const Eigen::VectorXd* positions = nullptr;  ///< current positions x [3N]
  const Eigen::VectorXd* reactions = nullptr;  ///< nodal reaction forces [3N], 0 on free DOFs
  const std::vector<Eigen::Matrix3d>* cauchy_stress = nullptr;  ///< per element
  const Eigen::VectorXd* element_J = nullptr;                   ///< det F per element
};

/// Formats one logfile block of `log` for `sample` (exactly what is appended to the file).
/// `items` are the 0-based nodes (node_data) or elements (element_data) to list, `ids` their
/// ids in the file, parallel to `items`.
std::string formatDataLogBlock(const DataLogRequest& log, const fem::TetMesh& rest_mesh,
                               const std::vector<int>& items, const std::vector<int>& ids,
                               const DataLogSample& sample);

/// Writes every DataLogRequest of a problem into the output folder.
class DataLogWriter {
 public:
  /// Resolves each log's node set and the file ids of nodes and elements (from an
  /// InlineMeshSource; 1-based indices otherwise). Writes nothing yet.
  DataLogWriter(const FemProblem& problem, const PreparedFemProblem& prepared,
                std::filesystem::path output_dir);

  /// Appends one block per log and rewrites each file atomically. Throws InputError naming the
  /// file if it cannot be written.
  void record(const DataLogSample& sample);

  /// The files written (one per log), in the problem's order.
  std::vector<std::filesystem::path> files() const;

  /// True when some log asks for element stresses or J (they are computed only then).
  bool needsElementData() const;

 private:
  struct Log {
    DataLogRequest request;
    std::vector<int> items;
    std::vector<int> ids;
    std::filesystem::path path;
    std::string text;
  };
  const fem::TetMesh& rest_mesh_;
  std::vector<Log> logs_;
};

}  // namespace jawsim::plugin::fem_problem
