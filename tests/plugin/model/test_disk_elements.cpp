// The FEM-disk elements of the model format: <disk>, <cartilage>, <disk_contact> and
// <disk_ligament> on a small synthetic model (a box disk between an articular surface on the
// skull and a closed cartilage shell on a rotated, offset mandible), written in mm: SI
// conversion, frames, rest lengths against hand computations, attachment weights, TetGen
// meshing at load, and every bad input the loader refuses.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <sys/wait.h>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/mesh_files.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/model/model_summary.h"
#include "model_test_support.h"

namespace jawsim::plugin::model {
namespace {

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;
/// The mandible's joint: rotated 0.5 rad about z and 10 mm down (URDF origin, in m).
const Matrix3d kR_GM = Eigen::AngleAxisd(0.5, Vector3d::UnitZ()).toRotationMatrix();
const Vector3d kP_GM_mm(0, 0, -10);

/// A world point [mm] in the mandible's frame [mm].
Vector3d inMandible(const Vector3d& p_G_mm) { return kR_GM.transpose() * (p_G_mm - kP_GM_mm); }

std::string mm(const Vector3d& v) { return test::lens(v.x(), v.y(), v.z(), 1.0); }

/// The disk: the box [−2, 2]² × [0, 1] mm, 4 × 4 × 2 hexes (node (i, j, k) = i + 5 (j + 5 k) at
/// (−2 + i, −2 + j, k/2) mm).
fem::TetMesh boxDisk() { return fem::makeBoxTetMesh(Vector3d(-2, -2, 0), Vector3d(2, 2, 1), Eigen::Vector3i(4, 4, 2)); }
Vector3d boxNode_mm(int i, int j, int k) { return Vector3d(-2 + i, -2 + j, 0.5 * k); }

/// A closed box surface [lower, upper], outward (12 triangles).
fem::TriMesh boxSurface(const Vector3d& lower, const Vector3d& upper) {
  fem::TriMesh mesh;
  mesh.vertices.resize(3, 8);
  for (int v = 0; v < 8; ++v) {
    mesh.vertices.col(v) = Vector3d(v & 1 ? upper.x() : lower.x(), v & 2 ? upper.y() : lower.y(), v & 4 ? upper.z() : lower.z());
  }
  mesh.triangles.resize(3, 12);
  mesh.triangles << 0, 0, 4, 4, 0, 0, 2, 2, 0, 0, 1, 1,  //
      2, 3, 5, 7, 1, 5, 6, 7, 4, 6, 3, 7,                //
      3, 1, 7, 6, 5, 4, 7, 3, 6, 2, 7, 5;
  return mesh;
}

/// The skull's articular surface: a 10 mm square at z = `z_mm`, normals −z (into the joint below).
std::string skullArticularObj(double z_mm) {
  std::string obj;
  for (const auto& [x, y] : {std::pair{-5.0, -5.0}, {5.0, -5.0}, {5.0, 5.0}, {-5.0, 5.0}}) {
    obj += "v " + mm(Vector3d(x, y, z_mm)) + "\n";
  }
  return obj + "f 1 3 2\nf 1 4 3\n";
}

/// Writes the meshes of the synthetic model (the shell top at `shell_top_mm` in the world).
void writeMeshes(double skull_z_mm = 1.1, double shell_top_mm = -0.1) {
  fem::writeTetMesh(boxDisk(), (test::scratchFolder() / "disk_box.vtu").string());
  test::writeText("skull_articular.obj", skullArticularObj(skull_z_mm));
  fem::TriMesh shell = boxSurface(Vector3d(-5, -5, shell_top_mm - 0.3), Vector3d(5, 5, shell_top_mm));
  for (int v = 0; v < shell.numVertices(); ++v) shell.vertices.col(v) = inMandible(shell.vertices.col(v));
  fem::writeSurfaceMesh(shell, (test::scratchFolder() / "mandible_shell.obj").string());
  test::writeText("attach_top.txt", "20\n21\n\n22\n");
}

const Vector3d kAnchorStraight_G_mm(-0.7, -6, -1);  // P = 0.2 x0 + 0.3 x1 + 0.5 x2 = (−0.7, −2, 0)
const Vector3d kAnchorWrap_G_mm(-6, 0, 0);          // P = node 10 = (−2, 0, 0)
const Vector3d kCylinder_G_mm(-4, 0, 0);            // axis z, radius 1 mm: halfway between P and Q

std::string diskModel() {
  return R"(<?xml version="1.0"?>
<robot name="disk_model">
  <link name="skull"/>
  <link name="mandible">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="2e-4" ixy="0" ixz="0" iyy="2e-4" iyz="0" izz="2e-4"/>
    </inertial>
  </link>
  <joint name="mandible_joint" type="floating">
    <parent link="skull"/>
    <child link="mandible"/>
    <origin xyz="0 0 -0.01" rpy="0 0 0.5"/>
  </joint>
  <jawsim version="1" length_unit="mm">
    <disk name="disk_left" side="left" mass_kg="0.6e-3" rayleigh_mass_per_s="40" mesh="disk_box.vtu">
      <mooney_rivlin c1_pa="9e5" c2_pa="9e2" bulk_modulus_pa="9e7" volumetric="nodal"/>
    </disk>
    <cartilage name="fossa" body="skull" mesh="skull_articular.obj" kind="articular" thickness="0.45"
               youngs_modulus_pa="2.7e6" poissons_ratio="0.49" damping_n_s_per_m="175"/>
    <cartilage name="condyle" body="mandible" mesh="mandible_shell.obj" kind="shell"
               youngs_modulus_pa="2.7e6" poissons_ratio="0.49"/>
    <disk_contact name="disk_fossa" disk="disk_left" cartilage="fossa"/>
    <disk_contact name="disk_condyle" disk="disk_left" cartilage="condyle" area="shared"/>
    <disk_ligament name="straight" disk="disk_left" slack="1">
      <attachment nodes="0 1 2" weights="0.2 0.3 0.5"/>
      <anchor body="mandible" point=")" +
         mm(inMandible(kAnchorStraight_G_mm)) + R"("/>
    </disk_ligament>
    <disk_ligament name="from_file" disk="disk_left" stiffness_N_per_m="1e5" damping_Ns_per_m="20" rest_length="5"
                   blend_fraction="0.02">
      <attachment nodes_file="attach_top.txt"/>
      <anchor body="skull" point="0 0 5"/>
    </disk_ligament>
    <disk_ligament name="wrapped" disk="disk_left" slack="0.5">
      <attachment nodes="10"/>
      <anchor body="mandible" point=")" +
         mm(inMandible(kAnchorWrap_G_mm)) + R"("/>
      <wrap_cylinder center=")" +
         mm(inMandible(kCylinder_G_mm)) + R"(" axis="0 0 1" radius="1"/>
    </disk_ligament>
    <disk_ligament name="wrapped_straight" disk="disk_left" slack="0.5" initial_length="straight">
      <attachment nodes="10"/>
      <anchor body="mandible" point=")" +
         mm(inMandible(kAnchorWrap_G_mm)) + R"("/>
      <wrap_cylinder body="mandible" center=")" +
         mm(inMandible(kCylinder_G_mm)) + R"(" axis="0 0 1" radius="1"/>
    </disk_ligament>
  </jawsim>
</robot>
)";
}

std::shared_ptr<const JawModel> loadText(const std::string& text, const std::string& name = "disk.urdf",
                                         LoadReport* report = nullptr) {
  return loadJawModel(test::writeText(name, text), {}, report);
}

/// Loads `text` and returns the InputError's message ("" and a failure when it loads).
std::string loadError(const std::string& text) {
  try {
    loadText(text, "bad_disk.urdf");
  } catch (const fem::InputError& error) {
    EXPECT_FALSE(error.fix().empty()) << error.what();
    return error.what();
  }
  ADD_FAILURE() << "the model loaded";
  return "";
}


std::string at(const std::string& text, const std::string& needle) { return test::at("bad_disk.urdf", text, needle); }

class DiskElements : public ::testing::Test {
 protected:
  void SetUp() override { writeMeshes(); }
};

TEST_F(DiskElements, LoadsInSiWithoutWarnings) {
  LoadReport report;
  const auto model = loadText(diskModel(), "disk.urdf", &report);
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  ASSERT_EQ(model->disks.size(), 1u);
  const Disk& disk = model->disks[0];
  EXPECT_EQ(disk.side, "left");
  EXPECT_EQ(disk.rest_mesh_G_m.numNodes(), 75);
  EXPECT_EQ(disk.rest_mesh_G_m.numTets(), 6 * 32);
  EXPECT_LT((disk.rest_mesh_G_m.nodes.col(1 + 5 * (2 + 5 * 2)) - boxNode_mm(1, 2, 2) * 1e-3).norm(), 1e-15);
  EXPECT_NEAR(fem::calcTetMeshVolume(disk.rest_mesh_G_m), 16e-9, 1e-20);  // 4 × 4 × 1 mm³
  EXPECT_DOUBLE_EQ(disk.mass_kg, 0.6e-3);
  EXPECT_DOUBLE_EQ(disk.rayleigh_mass_per_s, 40);
  EXPECT_DOUBLE_EQ(disk.rayleigh_stiffness_s, 0);
  EXPECT_DOUBLE_EQ(disk.material.c1_pa, 9e5);
  EXPECT_DOUBLE_EQ(disk.material.c2_pa, 9e2);
  EXPECT_DOUBLE_EQ(disk.material.bulk_modulus_pa, 9e7);
  EXPECT_TRUE(disk.material.nodal_volumetric);

  ASSERT_EQ(model->cartilages.size(), 2u);
  const Cartilage& fossa = model->cartilages[0];
  EXPECT_EQ(fossa.body, model->findBody("skull"));
  EXPECT_FALSE(fossa.closed_shell);
  EXPECT_DOUBLE_EQ(fossa.law.thickness_m, 0.45e-3);
  EXPECT_DOUBLE_EQ(fossa.law.youngs_modulus_pa, 2.7e6);
  EXPECT_DOUBLE_EQ(fossa.law.poissons_ratio, 0.49);
  EXPECT_DOUBLE_EQ(fossa.law.damping_n_s_per_m, 175);
  ASSERT_NE(fossa.layer, nullptr);
  EXPECT_NEAR(fossa.layer->getArticularArea(), 100e-6, 1e-15);
  EXPECT_NEAR(fossa.surface_B_m.vertices(2, 0), 1.1e-3, 1e-15);

  const Cartilage& condyle = model->cartilages[1];
  EXPECT_EQ(condyle.body, model->findBody("mandible"));
  EXPECT_TRUE(condyle.closed_shell);
  EXPECT_DOUBLE_EQ(condyle.law.thickness_m, 0.4e-3);  // the default h, not the shell's 0.28 mm
  ASSERT_NE(condyle.layer, nullptr);
  // The articular face is the shell's top (10 × 10 mm), voted by the disk's nodes above it; its
  // normals point +z in the world, R_GM⁻¹ ẑ = ẑ in the mandible frame.
  EXPECT_NEAR(condyle.layer->getArticularArea(), 100e-6, 1e-15);
  EXPECT_NEAR(condyle.layer->getTriangleNormals()(2, 0), 1.0, 1e-12);
  EXPECT_NEAR(condyle.layer->getMeasuredThickness(), 2 * 30e-9 / (200e-6 + 40 * 0.3e-6), 1e-12);
  const Eigen::Matrix3Xd& shell = condyle.surface_B_m.vertices;
  EXPECT_LT((shell.col(7) - inMandible(Vector3d(5, 5, -0.1)) * 1e-3).norm(), 1e-15);

  ASSERT_EQ(model->disk_contacts.size(), 2u);
  EXPECT_EQ(model->disk_contacts[0].disk, 0);
  EXPECT_EQ(model->disk_contacts[0].cartilage, 0);
  EXPECT_EQ(model->disk_contacts[0].area_mode, fem::EfAreaMode::kTributary);
  EXPECT_EQ(model->disk_contacts[1].cartilage, 1);
  EXPECT_EQ(model->disk_contacts[1].area_mode, fem::EfAreaMode::kSharedPenetrating);
}

TEST_F(DiskElements, TetgenAndAbaqusMeshFilesLoadAlike) {
  const auto reference = loadText(diskModel());
  for (const char* file : {"disk_box.node", "disk_box.inp"}) {
    fem::writeTetMesh(boxDisk(), (test::scratchFolder() / file).string());
    const auto model = loadText(test::replaced(diskModel(), "mesh=\"disk_box.vtu\"", std::string("mesh=\"") + file + "\""));
    const fem::TetMesh& mesh = model->disks[0].rest_mesh_G_m;
    EXPECT_EQ(mesh.tets, reference->disks[0].rest_mesh_G_m.tets) << file;
    EXPECT_LT((mesh.nodes - reference->disks[0].rest_mesh_G_m.nodes).norm(), 1e-15) << file;
    EXPECT_NE(model->disks[0].mesh_file.string().find(file), std::string::npos);
  }
}

TEST_F(DiskElements, RestLengthsAndWeightsMatchHandComputations) {
  const auto model = loadText(diskModel());
  ASSERT_EQ(model->disk_ligaments.size(), 4u);
  const DiskLigament& straight = model->disk_ligaments[0];
  EXPECT_EQ(straight.nodes, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(straight.weights.size(), 3u);
  EXPECT_NEAR(straight.weights[0], 0.2, 1e-15);
  EXPECT_NEAR(straight.weights[1], 0.3, 1e-15);
  EXPECT_NEAR(straight.weights[2], 0.5, 1e-15);
  EXPECT_EQ(straight.anchor.body, model->findBody("mandible"));
  EXPECT_LT((straight.anchor.p_B_m - inMandible(kAnchorStraight_G_mm) * 1e-3).norm(), 1e-15);
  EXPECT_LT((calcInitialPointInWorld(*model, straight.anchor) - kAnchorStraight_G_mm * 1e-3).norm(), 1e-15);
  // P = (−0.7, −2, 0) mm, Q = (−0.7, −6, −1) mm: √17 mm, + 1 mm slack.
  EXPECT_NEAR(straight.rest_length_m, (std::sqrt(17.0) + 1) * 1e-3, 1e-14);
  EXPECT_DOUBLE_EQ(straight.stiffness_N_per_m, 2.5e5);  // the defaults
  EXPECT_DOUBLE_EQ(straight.damping_Ns_per_m, 50);
  EXPECT_DOUBLE_EQ(straight.blend_fraction, 0.01);
  EXPECT_FALSE(straight.has_wrap_cylinder);

  const DiskLigament& from_file = model->disk_ligaments[1];
  EXPECT_EQ(from_file.nodes, (std::vector<int>{20, 21, 22}));
  EXPECT_TRUE(from_file.weights.empty());  // uniform
  EXPECT_EQ(from_file.anchor.body, model->findBody("skull"));
  EXPECT_DOUBLE_EQ(from_file.rest_length_m, 5e-3);
  EXPECT_DOUBLE_EQ(from_file.stiffness_N_per_m, 1e5);
  EXPECT_DOUBLE_EQ(from_file.damping_Ns_per_m, 20);
  EXPECT_DOUBLE_EQ(from_file.blend_fraction, 0.02);

  // P = (−2, 0, 0), Q = (−6, 0, 0) mm, a cylinder of radius ρ = 1 mm about z through (−4, 0, 0):
  // two tangents √(a² − ρ²) (a = 2 mm) and the arc ρ (π − 2 acos(ρ/a)).
  const DiskLigament& wrapped = model->disk_ligaments[2];
  ASSERT_TRUE(wrapped.has_wrap_cylinder);
  EXPECT_EQ(wrapped.wrap_cylinder.body, model->findBody("mandible"));
  EXPECT_DOUBLE_EQ(wrapped.wrap_cylinder.radius_m, 1e-3);
  EXPECT_LT((wrapped.wrap_cylinder.axis_B - Vector3d::UnitZ()).norm(), 1e-15);
  const double wrapped_mm = 2 * std::sqrt(3.0) + (kPi - 2 * std::acos(0.5));
  EXPECT_NEAR(wrapped.rest_length_m, (wrapped_mm + 0.5) * 1e-3, 1e-12);
  // The lineage's rule for its wrapped ligaments: the straight initial length.
  EXPECT_NEAR(model->disk_ligaments[3].rest_length_m, (4 + 0.5) * 1e-3, 1e-14);
}

TEST_F(DiskElements, TheBulkPotentialIsQuadraticUnlessLogarithmicIsAsked) {
  EXPECT_FALSE(loadText(diskModel())->disks[0].material.logarithmic_bulk_potential);
  const std::string text = test::replaced(diskModel(), "volumetric=\"nodal\"", "bulk_potential=\"logarithmic\"");
  const auto model = loadText(text);
  EXPECT_TRUE(model->disks[0].material.logarithmic_bulk_potential);
  EXPECT_NE(formatModelSummary(*model).find("(ln J)^2"), std::string::npos);
  const std::string bad = test::replaced(diskModel(), "volumetric=\"nodal\"", "bulk_potential=\"cubic\"");
  test::expectContains(loadError(bad), {"bulk_potential", "cubic", "quadratic", "logarithmic"});
}

TEST_F(DiskElements, StiffnessDampingIsCorotatedUnlessTangentIsAsked) {
  const std::string damped =
      test::replaced(diskModel(), "rayleigh_mass_per_s=\"40\"", "rayleigh_mass_per_s=\"40\" rayleigh_stiffness_s=\"10\"");
  const auto corotated = loadText(damped);
  EXPECT_DOUBLE_EQ(corotated->disks[0].rayleigh_stiffness_s, 10);
  EXPECT_EQ(corotated->disks[0].stiffness_damping, fem::StiffnessDamping::kCorotatedLinear);
  EXPECT_NE(formatModelSummary(*corotated).find("40, 10 (corotated)"), std::string::npos);
  const auto tangent = loadText(test::replaced(damped, "rayleigh_stiffness_s", "stiffness_damping=\"tangent\" rayleigh_stiffness_s"));
  EXPECT_EQ(tangent->disks[0].stiffness_damping, fem::StiffnessDamping::kTangent);
  EXPECT_NE(formatModelSummary(*tangent).find("40, 10 (tangent)"), std::string::npos);
  const std::string bad = test::replaced(damped, "rayleigh_stiffness_s", "stiffness_damping=\"rest\" rayleigh_stiffness_s");
  test::expectContains(loadError(bad), {"stiffness_damping", "rest", "corotated", "tangent"});
  test::expectContains(loadError(test::replaced(damped, "rayleigh_stiffness_s=\"10\"", "rayleigh_stiffness_s=\"-10\"")),
                       {"rayleigh_stiffness_s"});
}

TEST_F(DiskElements, SummaryListsDisksLayersContactsAndLigaments) {
  const std::string summary = formatModelSummary(*loadText(diskModel()));
  for (const char* part : {"disks: 1", "cartilages: 2", "disk contacts: 2", "disk ligaments: 4", "disk_left", "fossa",
                           "condyle", "shell", "articular", "nodal", "disk_condyle", "shared", "from_file", "uniform",
                           "measured thickness"}) {
    EXPECT_NE(summary.find(part), std::string::npos) << part << " missing in:\n" << summary;
  }
}

TEST_F(DiskElements, AShallowInitialOverlapLoadsAndTheSummaryReportsIt) {
  writeMeshes(1.1, 0.2);  // the shell's top 0.2 mm above the disk's bottom (h = 0.4 mm)
  const auto model = loadText(diskModel());
  const std::string summary = formatModelSummary(*model);
  EXPECT_NE(summary.find("0.0002"), std::string::npos) << summary;
}

TEST_F(DiskElements, ASurfaceIsMeshedByTetgenKeepingItsVertices) {
  const fem::TriMesh sphere = fem::makeIcosphere(2.0, 2, Vector3d(0, 0, 0.5));
  fem::writeSurfaceMesh(sphere, (test::scratchFolder() / "sphere.obj").string());
  std::string text = test::replaced(diskModel(), "mesh=\"disk_box.vtu\"", "surface=\"sphere.obj\"");
  // Only the disk: the sphere would overlap the layers.
  text = text.substr(0, text.find("    <cartilage")) + "  </jawsim>\n</robot>\n";
  const auto coarse = loadText(text);
  const fem::TetMesh& mesh = coarse->disks[0].rest_mesh_G_m;
  ASSERT_GE(mesh.numNodes(), sphere.numVertices());
  const fem::TriMesh reread = fem::readSurfaceMesh((test::scratchFolder() / "sphere.obj").string());
  EXPECT_LT((mesh.nodes.leftCols(sphere.numVertices()) - reread.vertices * 1e-3).norm(), 1e-15);
  EXPECT_NEAR(fem::calcTetMeshVolume(mesh), fem::calcSignedVolume(reread) * 1e-9, 1e-6 * 1e-9 * 30);
  const auto fine =
      loadText(test::replaced(text, "surface=\"sphere.obj\"", "surface=\"sphere.obj\" max_edge_length=\"0.5\""));
  EXPECT_GT(fine->disks[0].rest_mesh_G_m.numTets(), 4 * mesh.numTets());
  const auto quality = loadText(test::replaced(
      text, "surface=\"sphere.obj\"", "surface=\"sphere.obj\" radius_edge_ratio=\"1.5\" preserve_surface=\"true\""));
  EXPECT_GE(quality->disks[0].rest_mesh_G_m.numNodes(), sphere.numVertices());
}

// --- bad input ------------------------------------------------------------------------------

TEST_F(DiskElements, AnAttachmentIndexOutsideTheDiskMesh) {
  const std::string text = test::replaced(diskModel(), "nodes=\"0 1 2\"", "nodes=\"0 1 75\"");
  test::expectContains(loadError(text), {at(text, "nodes=\"0 1 75\"") + "<attachment>", "node index 75 is outside the disk mesh",
                                   "75 nodes", "Fix: give 0-based indices"});
  test::writeText("attach_top.txt", "20\n-1\n");
  test::expectContains(loadError(diskModel()),
                 {"attach_top.txt:2", "node index -1 is outside the disk mesh", "<attachment>"});
}

TEST_F(DiskElements, AttachmentWeightsThatDoNotSumToOne) {
  const std::string text = test::replaced(diskModel(), "weights=\"0.2 0.3 0.5\"", "weights=\"0.2 0.3 0.6\"");
  test::expectContains(loadError(text), {at(text, "weights=\"0.2 0.3 0.6\"") + "<attachment>"});
  const std::string short_list = test::replaced(diskModel(), "weights=\"0.2 0.3 0.5\"", "weights=\"0.5 0.5\"");
  test::expectContains(loadError(short_list), {at(short_list, "weights=\"0.5 0.5\"") + "<attachment>"});
}

TEST_F(DiskElements, AShellCartilageThatIsNotClosed) {
  fem::TriMesh shell = fem::readSurfaceMesh((test::scratchFolder() / "mandible_shell.obj").string());
  shell.triangles.conservativeResize(3, 11);
  fem::writeSurfaceMesh(shell, (test::scratchFolder() / "mandible_shell.obj").string());
  const std::string text = diskModel();
  test::expectContains(loadError(text), {at(text, "<cartilage name=\"condyle\"") + "<cartilage name='condyle'>",
                                   "mandible_shell.obj", "kind=\"shell\" needs a closed layer"});
}

TEST_F(DiskElements, ADiskStartingDeeperThanTheLayerThickness) {
  writeMeshes(0.5, -0.1);  // the fossa's surface 0.5 mm below the disk's top: d = 0.5 mm ≥ h = 0.45 mm
  const std::string text = diskModel();
  test::expectContains(loadError(text), {at(text, "<disk_contact name=\"disk_fossa\"") + "<disk_contact name='disk_fossa'>",
                                   "<cartilage name='fossa'>", "h = 0.45 mm", "Fix: move the disk or the layer apart"});
}

TEST_F(DiskElements, NonPositiveAndNonFiniteParameters) {
  const std::string good = diskModel();
  const std::string fossa = "<cartilage name=\"fossa\"", from_file = "<disk_ligament name=\"from_file\"";
  const struct {
    std::string from, to, attribute, element = "";  // element: where the element starts (default: `to`)
  } cases[] = {
      {"c1_pa=\"9e5\"", "c1_pa=\"0\"", "c1_pa"},
      {"c1_pa=\"9e5\"", "c1_pa=\"inf\"", "c1_pa"},
      {"c2_pa=\"9e2\"", "c2_pa=\"-1\"", "c2_pa"},
      {"bulk_modulus_pa=\"9e7\"", "bulk_modulus_pa=\"nan\"", "bulk_modulus_pa"},
      {"mass_kg=\"0.6e-3\"", "mass_kg=\"-0.6e-3\"", "mass_kg"},
      {"rayleigh_mass_per_s=\"40\"", "rayleigh_mass_per_s=\"-40\"", "rayleigh_mass_per_s"},
      {"youngs_modulus_pa=\"2.7e6\" poissons_ratio=\"0.49\" damping", "youngs_modulus_pa=\"0\" poissons_ratio=\"0.49\" damping",
       "youngs_modulus_pa", fossa},
      {"poissons_ratio=\"0.49\" damping", "poissons_ratio=\"0.5\" damping", "poissons_ratio", fossa},
      {"thickness=\"0.45\"", "thickness=\"0\"", "thickness"},
      {"damping_n_s_per_m=\"175\"", "damping_n_s_per_m=\"-1\"", "damping_n_s_per_m", fossa},
      {"stiffness_N_per_m=\"1e5\"", "stiffness_N_per_m=\"0\"", "stiffness_N_per_m"},
      {"damping_Ns_per_m=\"20\"", "damping_Ns_per_m=\"-20\"", "damping_Ns_per_m"},
      {"blend_fraction=\"0.02\"", "blend_fraction=\"1\"", "blend_fraction", from_file},
      {"radius=\"1\"", "radius=\"0\"", "radius"},
      {"rest_length=\"5\"", "rest_length=\"-5\"", "rest length"},
  };
  for (const auto& c : cases) {
    const std::string text = test::replaced(good, c.from, c.to);
    test::expectContains(loadError(text), {at(text, c.element.empty() ? c.to : c.element), c.attribute});
  }
}

TEST_F(DiskElements, MissingMeshesAndFiles) {
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"mesh=\"disk_box.vtu\"", "mesh=\"no_disk.vtu\""},
                                 {"mesh=\"skull_articular.obj\"", "mesh=\"no_fossa.obj\""},
                                 {"nodes_file=\"attach_top.txt\"", "nodes_file=\"no_attach.txt\""}}) {
    const std::string text = test::replaced(diskModel(), from, to);
    test::expectContains(loadError(text), {at(text, to), "which is not found", "relative to the URDF file's folder"});
  }
  const std::string both = test::replaced(diskModel(), "mesh=\"disk_box.vtu\"", "mesh=\"disk_box.vtu\" surface=\"x.obj\"");
  test::expectContains(loadError(both), {"gives both mesh and surface"});
  const std::string neither = test::replaced(diskModel(), "mesh=\"disk_box.vtu\"", "");
  test::expectContains(loadError(neither), {"gives neither mesh nor surface"});
  const std::string meshing =
      test::replaced(diskModel(), "mesh=\"disk_box.vtu\"", "mesh=\"disk_box.vtu\" max_edge_length=\"1\"");
  test::expectContains(loadError(meshing), {"'max_edge_length' is a meshing option"});
}

TEST_F(DiskElements, UnknownDiskCartilageAndBodyNames) {
  const struct {
    std::string from, to, message;
  } cases[] = {
      {"disk=\"disk_left\" cartilage=\"fossa\"", "disk=\"disk_right\" cartilage=\"fossa\"",
       "unknown disk 'disk_right'. Fix: name one of the <disk> elements: disk_left"},
      {"cartilage=\"fossa\"", "cartilage=\"eminence\"",
       "unknown cartilage 'eminence'. Fix: name one of the <cartilage> elements: fossa, condyle"},
      {"name=\"fossa\" body=\"skull\"", "name=\"fossa\" body=\"temporal\"", "unknown body 'temporal'"},
      {"<anchor body=\"skull\"", "<anchor body=\"maxilla\"", "unknown body 'maxilla'"},
      {"<disk_ligament name=\"straight\" disk=\"disk_left\"", "<disk_ligament name=\"straight\" disk=\"disk\"",
       "unknown disk 'disk'"},
      {"<wrap_cylinder body=\"mandible\"", "<wrap_cylinder body=\"skull\"", "is not the anchor's body 'mandible'"},
  };
  for (const auto& c : cases) {
    const std::string text = test::replaced(diskModel(), c.from, c.to);
    test::expectContains(loadError(text), {at(text, c.to), c.message});
  }
}

TEST_F(DiskElements, AnInvertedTetIsNamedWithTheFileAndElement) {
  fem::TetMesh mesh = boxDisk();
  std::swap(mesh.tets(0, 7), mesh.tets(1, 7));
  fem::writeTetMesh(mesh, (test::scratchFolder() / "disk_box.vtu").string());
  const std::string text = diskModel();
  test::expectContains(loadError(text),
                 {at(text, "<disk name=\"disk_left\"") + "<disk name='disk_left'>", "disk_box.vtu", "tet 7", "inverted"});
}

TEST_F(DiskElements, AShellThatNoContactUsesAndDuplicateContacts) {
  const std::string unused =
      test::replaced(diskModel(), "<disk_contact name=\"disk_condyle\" disk=\"disk_left\" cartilage=\"condyle\" area=\"shared\"/>", "");
  test::expectContains(loadError(unused), {"<cartilage name='condyle'>", "no <disk_contact> uses"});
  const std::string twice = test::replaced(diskModel(), "cartilage=\"condyle\" area=\"shared\"", "cartilage=\"fossa\"");
  test::expectContains(loadError(twice), {"<disk_contact name='disk_condyle'>", "already in contact ('disk_fossa')"});
}

TEST_F(DiskElements, SlackAndRestLengthAreExclusive) {
  const std::string both = test::replaced(diskModel(), "disk=\"disk_left\" slack=\"1\"", "disk=\"disk_left\" slack=\"1\" rest_length=\"3\"");
  test::expectContains(loadError(both), {"gives both slack and rest_length"});
  const std::string neither = test::replaced(diskModel(), "disk=\"disk_left\" slack=\"1\"", "disk=\"disk_left\"");
  test::expectContains(loadError(neither), {"gives neither slack nor rest_length"});
  const std::string straight_unwrapped =
      test::replaced(diskModel(), "disk=\"disk_left\" slack=\"1\"", "disk=\"disk_left\" slack=\"1\" initial_length=\"straight\"");
  test::expectContains(loadError(straight_unwrapped), {"no wrap cylinder"});
}

TEST_F(DiskElements, TheValidateCommandNamesABadAttachment) {
  const std::string text = test::replaced(diskModel(), "nodes=\"0 1 2\"", "nodes=\"0 1 500\"");
  const auto path = test::writeText("cli_bad_disk.urdf", text);
  const auto output = test::scratchFolder() / "cli_bad_disk.txt";
  const std::string command = std::string("\"") + JAWSIM_EXECUTABLE + "\" validate \"" + path.string() + "\" >\"" +
                              output.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string message = test::readText(output);
  test::expectContains(message, {"cli_bad_disk.urdf:" + std::to_string(test::lineOf(text, "nodes=\"0 1 500\"")),
                           "node index 500 is outside the disk mesh"});
}

}  // namespace
}  // namespace jawsim::plugin::model
