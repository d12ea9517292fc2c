#include "jawsim/plugin/fem_problem/data_log_writer.h"

#include <cstdio>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/fem_disk/post/stress_measures.h"

namespace jawsim::plugin::fem_problem {

namespace {

double nodeValue(LogQuantity quantity, int node, const fem::TetMesh& rest, const DataLogSample& sample) {
  const Eigen::VectorXd& x = *sample.positions;
  const auto component = [&](int i) { return x[3 * node + i]; };
  switch (quantity) {
    case LogQuantity::kUx: return component(0) - rest.nodes(0, node);
    case LogQuantity::kUy: return component(1) - rest.nodes(1, node);
    case LogQuantity::kUz: return component(2) - rest.nodes(2, node);
    case LogQuantity::kX: return component(0);
    case LogQuantity::kY: return component(1);
    case LogQuantity::kZ: return component(2);
    case LogQuantity::kRx: return (*sample.reactions)[3 * node + 0];
    case LogQuantity::kRy: return (*sample.reactions)[3 * node + 1];
    case LogQuantity::kRz: return (*sample.reactions)[3 * node + 2];
    default: break;
  }
  throw std::logic_error("nodeValue: not a node quantity");
}

double elementValue(LogQuantity quantity, int element, const DataLogSample& sample) {
  const Eigen::Matrix3d& s = (*sample.cauchy_stress)[static_cast<std::size_t>(element)];
  switch (quantity) {
    case LogQuantity::kSx: return s(0, 0);
    case LogQuantity::kSy: return s(1, 1);
    case LogQuantity::kSz: return s(2, 2);
    case LogQuantity::kSxy: return s(0, 1);
    case LogQuantity::kSyz: return s(1, 2);
    case LogQuantity::kSxz: return s(0, 2);
    case LogQuantity::kJ: return (*sample.element_J)[element];
    case LogQuantity::kEffectiveStress: return fem::calcVonMisesStress(s);
    case LogQuantity::kS1:
    case LogQuantity::kS2:
    case LogQuantity::kS3: {
      // Eigen sorts the eigenvalues increasingly; FEBio's s1 is the largest.
      const Eigen::Vector3d values = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s, Eigen::EigenvaluesOnly).eigenvalues();
      if (quantity == LogQuantity::kS1) return values[2];
      if (quantity == LogQuantity::kS2) return values[1];
      return values[0];
    }
    default: break;
  }
  throw std::logic_error("elementValue: not an element quantity");
}

}  // namespace

std::string formatDataLogBlock(const DataLogRequest& log, const fem::TetMesh& rest_mesh,
                               const std::vector<int>& items, const std::vector<int>& ids,
                               const DataLogSample& sample) {
  JAWSIM_ASSERT(items.size() == ids.size());
  std::ostringstream os;
  if (log.comments) {
    char time[64];
    std::snprintf(time, sizeof(time), "%.9g", sample.time_s);  // FEBio: "*Time  = %.9lg"
    os << "*Step  = " << sample.step << "\n*Time  = " << time << "\n*Data  = " << log.data_label << "\n";
  }
  os.precision(12);  // FEBio's DataRecord::printToString
  for (std::size_t i = 0; i < items.size(); ++i) {
    os << ids[i] << log.delimiter;
    for (std::size_t q = 0; q < log.quantities.size(); ++q) {
      const double value = log.node_data ? nodeValue(log.quantities[q], items[i], rest_mesh, sample)
                                         : elementValue(log.quantities[q], items[i], sample);
      os << value << (q + 1 < log.quantities.size() ? log.delimiter : "\n");
    }
  }
  return os.str();
}

DataLogWriter::DataLogWriter(const FemProblem& problem, const PreparedFemProblem& prepared,
                             std::filesystem::path output_dir)
    : rest_mesh_(prepared.model->getRestMesh()) {
  std::vector<int> node_ids;
  std::vector<int> element_ids;
  if (const auto* inline_mesh = std::get_if<InlineMeshSource>(&problem.mesh.source)) {
    node_ids = inline_mesh->node_ids;
    element_ids = inline_mesh->element_ids;
  }
  const int num_nodes = rest_mesh_.numNodes();
  const int num_tets = rest_mesh_.numTets();
  if (static_cast<int>(node_ids.size()) != num_nodes) {
    node_ids.resize(static_cast<std::size_t>(num_nodes));
    for (int n = 0; n < num_nodes; ++n) node_ids[static_cast<std::size_t>(n)] = n + 1;
  }
  if (static_cast<int>(element_ids.size()) != num_tets) {
    element_ids.resize(static_cast<std::size_t>(num_tets));
    for (int e = 0; e < num_tets; ++e) element_ids[static_cast<std::size_t>(e)] = e + 1;
  }
  for (const DataLogRequest& request : problem.data_logs) {
    Log log;
    log.request = request;
    log.path = output_dir / request.file;
    if (request.node_data) {
      if (request.node_set.empty()) {
        for (int n = 0; n < num_nodes; ++n) log.items.push_back(n);
      } else {
        const NodeSetSpec* set = problem.findNodeSet(request.node_set);
        JAWSIM_ASSERT(set != nullptr);
        log.items = prepared.node_set_nodes[static_cast<std::size_t>(set - problem.node_sets.data())];
      }
      for (int n : log.items) log.ids.push_back(node_ids[static_cast<std::size_t>(n)]);
    } else {
      for (int e = 0; e < num_tets; ++e) {
        log.items.push_back(e);
        log.ids.push_back(element_ids[static_cast<std::size_t>(e)]);
      }
    }
    logs_.push_back(std::move(log));
  }
}

void DataLogWriter::record(const DataLogSample& sample) {
  for (Log& log : logs_) {
    log.text += formatDataLogBlock(log.request, rest_mesh_, log.items, log.ids, sample);
    std::filesystem::create_directories(log.path.parent_path());
    fem::AtomicFileWriter out(log.path.string());
    out.stream() << log.text;
    out.commit();
  }
}

std::vector<std::filesystem::path> DataLogWriter::files() const {
  std::vector<std::filesystem::path> paths;
  for (const Log& log : logs_) paths.push_back(log.path);
  return paths;
}

bool DataLogWriter::needsElementData() const {
  for (const Log& log : logs_) {
    if (!log.request.node_data) return true;
  }
  return false;
}

}  // namespace jawsim::plugin::fem_problem
