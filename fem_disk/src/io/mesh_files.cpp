#include "jawsim/fem_disk/io/mesh_files.h"

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/abaqus_io.h"
#include "jawsim/fem_disk/io/obj_io.h"
#include "jawsim/fem_disk/io/stl_io.h"
#include "jawsim/fem_disk/io/tetgen_io.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "text_input.h"

namespace jawsim::fem {

namespace {

// The lower-case extension with its dot (".vtu"), or "" when the file name has none.
std::string extensionOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return io_detail::toLower(std::string_view(path).substr(dot));
}

std::string withoutExtension(const std::string& path) { return path.substr(0, path.find_last_of('.')); }

[[noreturn]] void throwUnknownExtension(const std::string& path, const std::string& kind,
                                        const std::string& supported) {
  const std::string extension = extensionOf(path);
  throw InputError(path,
                   (extension.empty() ? std::string("the file name has no extension")
                                      : "unknown " + kind + " extension '" + extension + "'"),
                   "use one of " + supported);
}

const char* kTetFormats = ".vtu, .inp (Abaqus C3D4), .node/.ele (TetGen)";

}  // namespace

TetMesh readTetMesh(const std::string& path) {
  const std::string extension = extensionOf(path);
  if (extension == ".vtu") return readVtu(path);
  if (extension == ".inp") return readAbaqusInp(path);
  if (extension == ".node" || extension == ".ele") return readTetgen(withoutExtension(path));
  throwUnknownExtension(path, "tet mesh", kTetFormats);
}

void writeTetMesh(const TetMesh& mesh, const std::string& path) {
  const std::string extension = extensionOf(path);
  if (extension == ".vtu") return writeVtu(path, mesh);
  if (extension == ".inp") return writeAbaqusInp(mesh, path);
  if (extension == ".node" || extension == ".ele") return writeTetgen(mesh, withoutExtension(path));
  throwUnknownExtension(path, "tet mesh", kTetFormats);
}

TriMesh readSurfaceMesh(const std::string& path) {
  const std::string extension = extensionOf(path);
  if (extension == ".obj") return readObj(path);
  if (extension == ".stl") return readStl(path);
  throwUnknownExtension(path, "surface mesh", ".obj, .stl");
}

void writeSurfaceMesh(const TriMesh& mesh, const std::string& path) {
  const std::string extension = extensionOf(path);
  if (extension == ".obj") return writeObj(mesh, path);
  if (extension == ".stl") return writeStl(mesh, path, StlEncoding::kBinary);
  if (extension == ".vtu") return writeVtu(path, mesh);
  throwUnknownExtension(path, "surface mesh", ".obj, .stl, .vtu");
}

}  // namespace jawsim::fem
