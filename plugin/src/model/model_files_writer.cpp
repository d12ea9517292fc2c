#include "model_files_writer.h"

#include <cstdio>
#include <memory>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"

namespace jawsim::plugin::model {

namespace fs = std::filesystem;

std::string formatObj(const fem::TriMesh& mesh, const std::string& header, const Eigen::Vector3d& origin) {
  std::string text = "# " + header + "\n";
  text.reserve(text.size() + 48 * static_cast<std::size_t>(mesh.numVertices() + mesh.numTriangles()));
  char line[160];
  for (int v = 0; v < mesh.numVertices(); ++v) {
    const Eigen::Vector3d p = mesh.vertices.col(v) - origin;
    std::snprintf(line, sizeof line, "v %.12g %.12g %.12g\n", p.x() + 0.0, p.y() + 0.0, p.z() + 0.0);
    text += line;
  }
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", mesh.triangles(0, t) + 1, mesh.triangles(1, t) + 1,
                  mesh.triangles(2, t) + 1);
    text += line;
  }
  return text;
}

std::vector<fs::path> writeModelFiles(const fs::path& out_dir, const std::vector<GeneratedFile>& meshes,
                                      const GeneratedFile& rigid_urdf, const GeneratedFile& disk_urdf) {
  try {
    fs::create_directories(out_dir / "meshes");
  } catch (const fs::filesystem_error& error) {
    throw fem::InputError((out_dir / "meshes").string(), std::string("cannot create the folder: ") + error.what(),
                          "choose an output folder that can be created and written");
  }
  std::vector<fs::path> mesh_paths;
  std::vector<std::unique_ptr<fem::AtomicFileWriter>> writers;
  auto add = [&](const GeneratedFile& file) {
    writers.push_back(std::make_unique<fem::AtomicFileWriter>((out_dir / file.relative_path).string()));
    writers.back()->stream() << file.text;
  };
  for (const GeneratedFile& mesh : meshes) {
    add(mesh);
    mesh_paths.push_back(out_dir / mesh.relative_path);
  }
  add(rigid_urdf);
  add(disk_urdf);
  for (auto& writer : writers) writer->finish();
  for (auto& writer : writers) writer->commit();  // the URDFs, last in the list, appear last
  return mesh_paths;
}

}  // namespace jawsim::plugin::model
