#include "jawsim/plugin/output/disk_field_recorder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/fem_disk/post/nodal_average.h"
#include "jawsim/fem_disk/post/stress_measures.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace jawsim::plugin::output {
namespace {

fem::FieldData makeField(const std::string& name, int components, const Eigen::VectorXd& values) {
  return {name, components, std::vector<double>(values.data(), values.data() + values.size())};
}

std::string frameName(const std::string& base, int index) {
  char number[16];
  std::snprintf(number, sizeof number, "%05d", index);
  return base + "_frames/" + base + "_" + number + ".vtu";
}

}  // namespace

DiskFieldRecorder::DiskFieldRecorder(const system::JawSystem& system, std::filesystem::path out_dir,
                                     bool write_files, double frame_interval_s)
    : system_(system), out_dir_(std::move(out_dir)), write_files_(write_files), frame_interval_s_(frame_interval_s) {
  const disk::DiskForces* disks = system.getDiskForces();
  const int n = disks ? disks->getDiskSet().numDisks() : 0;
  peak_von_mises_pa_.assign(n, 0.0);
  peak_max_principal_pa_.assign(n, 0.0);
  peak_nodal_von_mises_pa_.assign(n, 0.0);
  peak_nodal_max_principal_pa_.assign(n, 0.0);
  peak_max_abs_principal_pa_.assign(n, 0.0);
  peak_nodal_max_abs_principal_pa_.assign(n, 0.0);
  disk_frames_.resize(n);
  element_von_mises_.resize(n);
  element_max_principal_.resize(n);
  element_max_abs_principal_.resize(n);
  nodal_von_mises_.resize(n);
  nodal_max_principal_.resize(n);
  nodal_max_abs_principal_.resize(n);
  if (disks) cartilage_frames_.resize(disks->getDiskSet().getContacts().size());
}

void DiskFieldRecorder::record(const SimTK::State& state, double time_s, bool last) {
  const disk::DiskForces* disks = system_.getDiskForces();
  if (disks == nullptr) return;
  const disk::DiskSet& set = disks->getDiskSet();
  for (int d = 0; d < set.numDisks(); ++d) {
    const fem::FemModel& fem = *set.getDisks()[d].fem;
    const std::vector<Eigen::Matrix3d> sigma = fem::calcElementCauchyStress(fem, disks->getNodePositions(state, d));
    Eigen::VectorXd& von_mises = element_von_mises_[d];
    Eigen::VectorXd& max_principal = element_max_principal_[d];
    Eigen::VectorXd& max_abs_principal = element_max_abs_principal_[d];
    von_mises.resize(fem.numElements());
    max_principal.resize(fem.numElements());
    max_abs_principal.resize(fem.numElements());
    for (int e = 0; e < fem.numElements(); ++e) {
      von_mises[e] = fem::calcVonMisesStress(sigma[e]);
      const Eigen::Vector3d principal = fem::calcPrincipalStresses(sigma[e]);
      max_principal[e] = principal[0];
      max_abs_principal[e] = fem::calcMaxAbsOfPrincipalStresses(principal);
    }
    const std::vector<Eigen::Matrix3d> nodal_sigma = fem::averageStressesToNodes(fem.getRestMesh(), sigma);
    Eigen::VectorXd& nodal_max_abs_principal = nodal_max_abs_principal_[d];
    nodal_max_abs_principal.resize(fem.numNodes());
    for (int n = 0; n < fem.numNodes(); ++n) {
      nodal_max_abs_principal[n] = fem::calcMaxAbsPrincipalStress(nodal_sigma[n]);
    }
    peak_max_abs_principal_pa_[d] = std::max(peak_max_abs_principal_pa_[d], max_abs_principal.cwiseAbs().maxCoeff());
    peak_nodal_max_abs_principal_pa_[d] =
        std::max(peak_nodal_max_abs_principal_pa_[d], nodal_max_abs_principal.cwiseAbs().maxCoeff());
    peak_von_mises_pa_[d] = std::max(peak_von_mises_pa_[d], von_mises.maxCoeff());
    peak_max_principal_pa_[d] = std::max(peak_max_principal_pa_[d], max_principal.maxCoeff());
    nodal_von_mises_[d] = fem::averageElementsToNodes(fem.getRestMesh(), von_mises, fem.getRestVolumes());
    nodal_max_principal_[d] = fem::averageElementsToNodes(fem.getRestMesh(), max_principal, fem.getRestVolumes());
    peak_nodal_von_mises_pa_[d] = std::max(peak_nodal_von_mises_pa_[d], nodal_von_mises_[d].maxCoeff());
    peak_nodal_max_principal_pa_[d] = std::max(peak_nodal_max_principal_pa_[d], nodal_max_principal_[d].maxCoeff());
  }
  if (write_files_ && (last || time_s >= next_frame_s_ - 1e-12)) {
    writeFrames(state, time_s);
    while (next_frame_s_ <= time_s + 1e-12) next_frame_s_ += frame_interval_s_;
  }
}

void DiskFieldRecorder::writeFrames(const SimTK::State& state, double time_s) {
  const disk::DiskForces& disks = *system_.getDiskForces();
  const disk::DiskSet& set = disks.getDiskSet();
  const disk::DiskEvaluation& evaluation = disks.getEvaluation(state);
  for (int d = 0; d < set.numDisks(); ++d) {
    const disk::DiskBody& body = set.getDisks()[d];
    const fem::FemModel& fem = *body.fem;
    fem::TetMesh mesh = fem.getRestMesh();
    const Eigen::VectorXd& x = disks.getNodePositions(state, d);
    mesh.nodes = Eigen::Map<const Eigen::Matrix3Xd>(x.data(), 3, fem.numNodes());
    Eigen::VectorXd pressure = Eigen::VectorXd::Zero(fem.numNodes());
    for (size_t c = 0; c < set.getContacts().size(); ++c) {
      if (set.getContacts()[c].disk != d) continue;
      const fem::EfContactData& data = evaluation.contacts[c];
      for (size_t k = 0; k < body.surface_to_node.size(); ++k) {
        const int node = body.surface_to_node[k];
        pressure[node] = std::max(pressure[node], data.pressure_pa[k]);
      }
    }
    fem::VtuFields fields;
    fields.point_data.push_back(makeField("displacement_m", 3, x - fem.getRestPositions()));
    fields.point_data.push_back(makeField("von_mises_pa", 1, nodal_von_mises_[d]));
    fields.point_data.push_back(makeField("max_principal_pa", 1, nodal_max_principal_[d]));
    fields.point_data.push_back(makeField("max_abs_principal_pa", 1, nodal_max_abs_principal_[d]));
    fields.point_data.push_back(makeField("contact_pressure_pa", 1, pressure));
    fields.cell_data.push_back(makeField("von_mises_pa", 1, element_von_mises_[d]));
    fields.cell_data.push_back(makeField("max_principal_pa", 1, element_max_principal_[d]));
    fields.cell_data.push_back(makeField("max_abs_principal_pa", 1, element_max_abs_principal_[d]));
    const std::string file = frameName(body.name, static_cast<int>(disk_frames_[d].size()));
    std::filesystem::create_directories(out_dir_ / (body.name + "_frames"));
    fem::writeVtu((out_dir_ / file).string(), mesh, fields);
    disk_frames_[d].push_back({time_s, file});
    fem::writePvd((out_dir_ / (body.name + ".pvd")).string(), disk_frames_[d]);
  }
  for (size_t c = 0; c < set.getContacts().size(); ++c) {
    const disk::DiskContactPair& pair = set.getContacts()[c];
    const fem::EfContactData& data = evaluation.contacts[c];
    const fem::RigidPose pose = disks.getBodyPose(state, pair.body);
    fem::TriMesh surface = pair.layer->getArticularSurface();
    surface.vertices = (pose.rotation * surface.vertices).colwise() + pose.translation;
    Eigen::VectorXd pressure = Eigen::VectorXd::Zero(surface.vertices.cols());
    for (size_t k = 0; k < data.in_contact.size(); ++k) {
      if (!data.in_contact[k] || data.triangle[k] < 0) continue;
      for (int corner = 0; corner < 3; ++corner) {
        const int v = surface.triangles(corner, data.triangle[k]);
        pressure[v] = std::max(pressure[v], data.pressure_pa[k]);
      }
    }
    fem::VtuFields fields;
    fields.point_data.push_back(makeField("contact_pressure_pa", 1, pressure));
    const std::string base = pair.name;
    const std::string file = frameName(base, static_cast<int>(cartilage_frames_[c].size()));
    std::filesystem::create_directories(out_dir_ / (base + "_frames"));
    fem::writeVtu((out_dir_ / file).string(), surface, fields);
    cartilage_frames_[c].push_back({time_s, file});
    fem::writePvd((out_dir_ / (base + ".pvd")).string(), cartilage_frames_[c]);
  }
}

void DiskFieldRecorder::addSummaryKeys(JsonValue* summary) const {
  const disk::DiskForces* disks = system_.getDiskForces();
  if (disks == nullptr) return;
  JsonValue per_side = JsonValue::object();
  for (int d = 0; d < disks->getDiskSet().numDisks(); ++d) {
    const disk::DiskBody& body = disks->getDiskSet().getDisks()[d];
    per_side.set(body.side, JsonValue::object()
                                .set("name", body.name)
                                .set("peak_von_mises_pa", peak_von_mises_pa_[d])
                                .set("peak_max_principal_pa", peak_max_principal_pa_[d])
                                .set("peak_nodal_von_mises_pa", peak_nodal_von_mises_pa_[d])
                                .set("peak_nodal_max_principal_pa", peak_nodal_max_principal_pa_[d])
                                .set("peak_max_abs_principal_pa", peak_max_abs_principal_pa_[d])
                                .set("peak_nodal_max_abs_principal_pa", peak_nodal_max_abs_principal_pa_[d])
                                .set("tets", static_cast<long long>(body.fem->numElements()))
                                .set("nodes", static_cast<long long>(body.fem->numNodes())));
  }
  summary->set("disks", std::move(per_side));
}

}  // namespace jawsim::plugin::output
