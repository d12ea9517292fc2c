#pragma once
// Formats and writes a generated jaw model (its meshes and its FEM-disk and rigid-TMJ URDFs) into a folder
// as a whole or not at all: every file goes to a temporary name first, and the URDFs, renamed
// last, appear only once the meshes they name are complete. Shared by `jawsim convert fem-jaw`
// and `jawsim make-model parametric`.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::plugin::model {

/// An OBJ file's text: the comment `header`, one `v` line per vertex (its position minus
/// `origin`, in the mesh's unit, mm here, 12 significant digits) and 1-based `f` lines.
std::string formatObj(const fem::TriMesh& mesh, const std::string& header,
                      const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

/// One generated file, `relative_path` under the output folder.
struct GeneratedFile {
  std::string relative_path;
  std::string text;
};

/// Creates `out_dir/meshes`, writes `meshes`, then `rigid_urdf` and `disk_urdf` (relative paths
/// under out_dir). Returns the meshes' full paths. Throws fem::InputError naming the folder
/// when it cannot be created, and the error of fem::AtomicFileWriter when a file cannot be written
/// (nothing of the model is then left behind under its final names).
std::vector<std::filesystem::path> writeModelFiles(const std::filesystem::path& out_dir,
                                                   const std::vector<GeneratedFile>& meshes,
                                                   const GeneratedFile& rigid_urdf, const GeneratedFile& disk_urdf);

}  // namespace jawsim::plugin::model
