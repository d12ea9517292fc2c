// Uses both libraries through their installed headers: compresses a Mooney-Rivlin block by
// 1% with a static solve and writes the reaction as a .sto table.
#include <cmath>
#include <cstdio>
#include <memory>

#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"
#include "jawsim/plugin/output/sto_writer.h"

int main(int argc, char** argv) {
  using namespace jawsim::fem;
  const TetMesh mesh = makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 1e-3, 1e-3), Eigen::Vector3i(2, 2, 2));
  const FemModel model(mesh, std::make_shared<MooneyRivlinMaterial>(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7)),
                       {}, "consumer block");
  StaticLoad load;
  for (int n = 0; n < mesh.numNodes(); ++n) {
    const double z = mesh.nodes(2, n);
    if (z < 1e-12 || z > 1e-3 - 1e-12) {
      load.fixed_dofs.push_back(3 * n + 2);
      load.fixed_positions_m.push_back(z > 1e-12 ? 0.99e-3 : 0.0);
    }
  }
  load.fixed_dofs.insert(load.fixed_dofs.end(), {0, 1});
  load.fixed_positions_m.insert(load.fixed_positions_m.end(), {0.0, 0.0});
  Eigen::VectorXd x = model.getRestPositions();
  const NewtonReport report = solveStaticEquilibrium(model, load, {}, &x);
  jawsim::plugin::output::StoTable table;
  table.name = "consumer";
  table.column_labels = {"newton_iterations"};
  table.appendRow(0.0, {static_cast<double>(report.iterations)});
  if (argc > 1) jawsim::plugin::output::writeStoFile(argv[1], table);
  std::printf("converged %d after %d iterations\n", report.converged, report.iterations);
  return report.converged ? 0 : 1;
}
