#include "jawsim/plugin/fem_problem/problem_setup.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/mesh_files.h"
#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/material/neo_hookean.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"
#include "jawsim/fem_disk/mesh/tetgen_mesher.h"

namespace jawsim::plugin::fem_problem {

using fem::InputError;

namespace {

std::string describeBounds(const fem::TetMesh& mesh) {
  std::ostringstream os;
  os.precision(6);
  const Eigen::Vector3d lower = mesh.nodes.rowwise().minCoeff();
  const Eigen::Vector3d upper = mesh.nodes.rowwise().maxCoeff();
  os << mesh.numNodes() << " nodes within [" << lower.transpose() << "] .. [" << upper.transpose()
     << "] m";
  return os.str();
}

}  // namespace

fem::TetMesh buildProblemMesh(const MeshSpec& spec) {
  fem::TetMesh mesh;
  if (const auto* box = std::get_if<BoxMeshSource>(&spec.source)) {
    mesh = fem::makeBoxTetMesh(box->lower_m, box->upper_m, box->divisions);
    return mesh;  // generated directly in m
  }
  if (const auto* inline_mesh = std::get_if<InlineMeshSource>(&spec.source)) {
    mesh = inline_mesh->mesh;  // already in m; the reader checked the ids
  } else if (const auto* file = std::get_if<TetMeshFileSource>(&spec.source)) {
    mesh = fem::readTetMesh(file->path.string());
    if (spec.file_length_unit_m != 1.0) fem::scaleInPlace(mesh, spec.file_length_unit_m);
  } else {
    const auto& surface_source = std::get<SurfaceMeshSource>(spec.source);
    const fem::TriMesh surface = fem::readSurfaceMesh(surface_source.path.string());
    fem::requireClosedManifold(surface, spec.where + " (" + surface_source.path.string() + ")");
    // Mesh in the file's own unit so that tetgen sees well-scaled numbers, then convert.
    fem::TetgenOptions options;
    const double unit3 = spec.file_length_unit_m * spec.file_length_unit_m * spec.file_length_unit_m;
    options.max_volume = surface_source.max_volume_m3 / unit3;
    options.min_radius_edge_ratio = surface_source.min_radius_edge_ratio;
    options.preserve_surface = surface_source.preserve_surface;
    if (!surface_source.tetgen_executable.empty()) options.executable = surface_source.tetgen_executable;
    mesh = fem::meshWithTetgen(surface, options, spec.where);
    if (spec.file_length_unit_m != 1.0) fem::scaleInPlace(mesh, spec.file_length_unit_m);
  }
  fem::requireValidTets(mesh, spec.where);
  return mesh;
}

std::shared_ptr<const fem::Material> makeProblemMaterial(const MaterialSpec& spec) {
  switch (spec.type) {
    case MaterialType::kLinearElastic:
      return std::make_shared<fem::LinearElasticMaterial>(spec.youngs_modulus_pa, spec.poissons_ratio);
    case MaterialType::kNeoHookean:
      return std::make_shared<fem::NeoHookeanMaterial>(spec.youngs_modulus_pa, spec.poissons_ratio);
    case MaterialType::kMooneyRivlin:
      return std::make_shared<fem::MooneyRivlinMaterial>(
          spec.c1_pa, spec.c2_pa, fem::VolumetricEnergy(spec.volumetric_law, spec.bulk_modulus_pa));
  }
  throw std::logic_error("makeProblemMaterial: unknown material type");
}

fem::FemModelOptions makeModelOptions(const MaterialSpec& spec) {
  fem::FemModelOptions options;
  options.density_kg_per_m3 = spec.density_kg_per_m3;
  options.volumetric = spec.formulation;
  options.rayleigh_mass_per_s = spec.rayleigh_mass_per_s;
  options.rayleigh_stiffness_s = spec.rayleigh_stiffness_s;
  return options;
}

std::vector<int> selectNodes(const NodeSetSpec& set, const fem::TetMesh& mesh) {
  std::vector<char> selected(static_cast<std::size_t>(mesh.numNodes()), 0);
  for (const NodeSelector& selector : set.selectors) {
    if (const auto* indices = std::get_if<IndexSelector>(&selector)) {
      for (int index : indices->node_indices) {
        JAWSIM_THROW_UNLESS(index >= 0 && index < mesh.numNodes(), set.where,
                            "node set '" + set.name + "' lists node " + std::to_string(index) +
                                " but the mesh has nodes 0.." + std::to_string(mesh.numNodes() - 1),
                            "use 0-based indices below " + std::to_string(mesh.numNodes()));
        selected[static_cast<std::size_t>(index)] = 1;
      }
    } else if (const auto* box = std::get_if<BoxSelector>(&selector)) {
      for (int n = 0; n < mesh.numNodes(); ++n) {
        const Eigen::Vector3d X = mesh.nodes.col(n);
        if ((X.array() >= box->lower_m.array()).all() && (X.array() <= box->upper_m.array()).all()) {
          selected[static_cast<std::size_t>(n)] = 1;
        }
      }
    } else if (const auto* plane = std::get_if<PlaneSelector>(&selector)) {
      for (int n = 0; n < mesh.numNodes(); ++n) {
        const double distance = plane->unit_normal.dot(mesh.nodes.col(n)) - plane->offset_m;
        if (std::abs(distance) <= plane->tolerance_m) selected[static_cast<std::size_t>(n)] = 1;
      }
    } else {
      const fem::ExtractedSurface surface = fem::extractSurface(mesh);
      for (int node : surface.surface_to_node) selected[static_cast<std::size_t>(node)] = 1;
    }
  }
  std::vector<int> nodes;
  for (int n = 0; n < mesh.numNodes(); ++n) {
    if (selected[static_cast<std::size_t>(n)]) nodes.push_back(n);
  }
  JAWSIM_THROW_UNLESS(!nodes.empty(), set.where,
                      "node set '" + set.name + "' selects no node (the mesh has " +
                          describeBounds(mesh) + ")",
                      "move the box or plane onto the mesh (lengths are in the mesh's length_unit), "
                      "or widen the plane's tolerance");
  return nodes;
}

PreparedFemProblem prepareFemProblem(const FemProblem& problem, int num_threads) {
  PreparedFemProblem prepared;
  fem::TetMesh mesh = buildProblemMesh(problem.mesh);
  for (const NodeSetSpec& set : problem.node_sets) {
    prepared.node_set_nodes.push_back(selectNodes(set, mesh));
  }
  auto nodesOf = [&](const std::string& name) -> const std::vector<int>& {
    for (std::size_t i = 0; i < problem.node_sets.size(); ++i) {
      if (problem.node_sets[i].name == name) return prepared.node_set_nodes[i];
    }
    throw std::logic_error("node set '" + name + "' not found after validation");
  };

  // Each DOF constrained once. Fixing a DOF twice is harmless; prescribing one that is also
  // fixed or prescribed elsewhere is ambiguous, so it is an error naming both lines.
  std::map<int, std::pair<int, std::string>> owner;  // dof → (prescribed index or −1, where)
  auto constrain = [&](int dof, int prescribed_index, const std::string& where) {
    const auto [it, inserted] = owner.emplace(dof, std::make_pair(prescribed_index, where));
    if (inserted) return;
    if (prescribed_index < 0 && it->second.first < 0) return;
    if (prescribed_index >= 0 && it->second.first == prescribed_index) return;
    throw InputError(where,
                     "node " + std::to_string(dof / 3) + " component " +
                         std::string(1, "xyz"[dof % 3]) + " is also constrained at " + it->second.second,
                     "constrain each displacement component of a node by one condition only");
  };
  std::vector<std::string> reaction_sets;
  auto noteReactionSet = [&](const std::string& name) {
    if (std::find(reaction_sets.begin(), reaction_sets.end(), name) == reaction_sets.end()) {
      reaction_sets.push_back(name);
    }
  };
  for (const FixedConstraint& fixed : problem.fixed) {
    for (int node : nodesOf(fixed.node_set)) {
      for (int i = 0; i < 3; ++i) {
        if (fixed.components[static_cast<std::size_t>(i)]) constrain(3 * node + i, -1, fixed.where);
      }
    }
    noteReactionSet(fixed.node_set);
  }
  for (std::size_t p = 0; p < problem.prescribed.size(); ++p) {
    const PrescribedDisplacement& prescribed = problem.prescribed[p];
    for (int node : nodesOf(prescribed.node_set)) {
      constrain(3 * node + prescribed.component, static_cast<int>(p), prescribed.where);
    }
    noteReactionSet(prescribed.node_set);
  }
  for (const auto& [dof, info] : owner) prepared.constraints.push_back({dof, info.first});
  for (const std::string& name : reaction_sets) {
    ReactionGroup group;
    group.node_set = name;
    for (int node : nodesOf(name)) {
      for (int i = 0; i < 3; ++i) {
        if (owner.count(3 * node + i)) group.dofs[static_cast<std::size_t>(i)].push_back(3 * node + i);
      }
    }
    prepared.reaction_groups.push_back(std::move(group));
  }

  fem::FemModelOptions options = makeModelOptions(problem.material);
  options.num_threads = num_threads;
  prepared.model = std::make_unique<fem::FemModel>(std::move(mesh), makeProblemMaterial(problem.material),
                                                   options, problem.mesh.where);
  return prepared;
}

double evaluateLoadFactor(const FemProblem& problem, const std::string& curve, double t) {
  if (curve.empty()) return t / problem.endTime();
  const LoadCurve* found = problem.findLoadCurve(curve);
  JAWSIM_ASSERT(found != nullptr);
  return found->evaluate(t);
}

fem::StaticLoad evaluateLoad(const FemProblem& problem, const PreparedFemProblem& prepared,
                             double t) {
  const fem::FemModel& model = *prepared.model;
  fem::StaticLoad load;
  const Eigen::VectorXd rest = model.getRestPositions();
  load.fixed_dofs.reserve(prepared.constraints.size());
  load.fixed_positions_m.reserve(prepared.constraints.size());
  std::vector<double> factors(problem.prescribed.size());
  for (std::size_t p = 0; p < problem.prescribed.size(); ++p) {
    factors[p] = problem.prescribed[p].displacement_m *
                 evaluateLoadFactor(problem, problem.prescribed[p].curve, t);
  }
  for (const ConstrainedDof& constrained : prepared.constraints) {
    load.fixed_dofs.push_back(constrained.dof);
    const double displacement =
        constrained.prescribed_index < 0 ? 0.0 : factors[static_cast<std::size_t>(constrained.prescribed_index)];
    load.fixed_positions_m.push_back(rest[constrained.dof] + displacement);
  }
  load.external_force_n = Eigen::VectorXd::Zero(model.numDofs());
  for (const NodalForce& force : problem.forces) {
    const NodeSetSpec* set = problem.findNodeSet(force.node_set);
    const std::vector<int>& nodes =
        prepared.node_set_nodes[static_cast<std::size_t>(set - problem.node_sets.data())];
    const double per_node_share =
        force.distribution == ForceDistribution::kTotal ? 1.0 / static_cast<double>(nodes.size()) : 1.0;
    const Eigen::Vector3d nodal = force.force_n * per_node_share * evaluateLoadFactor(problem, force.curve, t);
    for (int node : nodes) load.external_force_n.segment<3>(3 * node) += nodal;
  }
  return load;
}

std::vector<Eigen::Vector3d> calcReactions(const PreparedFemProblem& prepared,
                                           const Eigen::VectorXd& residual) {
  std::vector<Eigen::Vector3d> reactions;
  for (const ReactionGroup& group : prepared.reaction_groups) {
    Eigen::Vector3d reaction = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      for (int dof : group.dofs[static_cast<std::size_t>(i)]) reaction[i] -= residual[dof];
    }
    reactions.push_back(reaction);
  }
  return reactions;
}

}  // namespace jawsim::plugin::fem_problem
