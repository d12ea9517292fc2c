#include "jawsim/fem_disk/mesh/tetgen_mesher.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <vector>

#include "child_process.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/fem_disk/io/tetgen_io.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"

namespace jawsim::fem {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kOutputTailBytes = 2000;
// TetGen prints 16 significant digits; a preserved input point comes back within rounding.
constexpr double kPreservedPointRelativeTolerance = 1e-10;

// A private temporary directory, removed with everything in it when this goes out of scope.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& where) {
    std::error_code error;
    const fs::path base = fs::temp_directory_path(error);
    std::string pattern = (error ? fs::path("/tmp") : base) / "jawsim-tetgen-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw InputError(where, "cannot create a temporary directory " + pattern + ": " +
                                  std::strerror(errno),
                       "set TMPDIR to a writable directory");
    }
    path_ = pattern;
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// A switch number as a plain decimal with 17 significant digits: TetGen parses switch numbers
// itself, and plain digits are what every version accepts.
std::string formatSwitchNumber(double value) {
  const int magnitude = static_cast<int>(std::floor(std::log10(value)));
  const int decimals = std::clamp(16 - magnitude, 0, 60);
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  std::string digits = text.str();
  if (digits.find('.') != std::string::npos) {
    while (digits.back() == '0') digits.pop_back();
    if (digits.back() == '.') digits.pop_back();
  }
  return digits;
}

std::string tetgenSwitches(const TetgenOptions& options) {
  std::string switches = "-p";
  if (options.min_radius_edge_ratio > 0) switches += "q" + formatSwitchNumber(options.min_radius_edge_ratio);
  if (options.max_volume > 0) switches += "a" + formatSwitchNumber(options.max_volume);
  if (options.preserve_surface) switches += "Y";
  return switches + "zFQ";
}

std::string resolveExecutable(const TetgenOptions& options) {
  if (!options.executable.empty()) return options.executable;
#ifdef JAWSIM_DEFAULT_TETGEN
  if (::access(JAWSIM_DEFAULT_TETGEN, X_OK) == 0) return JAWSIM_DEFAULT_TETGEN;
#endif
  return "tetgen";
}

std::string tail(const std::string& text) {
  return text.size() <= kOutputTailBytes ? text : "…" + text.substr(text.size() - kOutputTailBytes);
}

void requireValidOptions(const TetgenOptions& options, const std::string& where) {
  JAWSIM_THROW_UNLESS(std::isfinite(options.max_volume), where + ": max_volume",
                      "is not finite", "give a volume bound > 0, or ≤ 0 for none");
  JAWSIM_THROW_UNLESS(std::isfinite(options.min_radius_edge_ratio) &&
                          (options.min_radius_edge_ratio <= 0 || options.min_radius_edge_ratio >= 1.0),
                      where + ": min_radius_edge_ratio",
                      "is " + std::to_string(options.min_radius_edge_ratio) +
                          "; TetGen may not terminate for a radius-edge bound below 1",
                      "give a ratio ≥ 1 (TetGen's default 2.0; 1.2–1.5 for fine meshes), or ≤ 0 for "
                      "no quality refinement");
}

void requireAllVerticesUsed(const TriMesh& surface, const std::string& where) {
  std::vector<char> used(static_cast<std::size_t>(surface.numVertices()), 0);
  for (int t = 0; t < surface.numTriangles(); ++t) {
    for (int c = 0; c < 3; ++c) used[static_cast<std::size_t>(surface.triangles(c, t))] = 1;
  }
  for (int v = 0; v < surface.numVertices(); ++v) {
    JAWSIM_THROW_UNLESS(used[static_cast<std::size_t>(v)] != 0, where,
                        "surface vertex " + std::to_string(v) +
                            " is used by no triangle; TetGen could drop it and shift the node "
                            "numbering",
                        "remove the unused vertices (and renumber anything that refers to them)");
  }
}

void writeSmesh(const TriMesh& surface, const std::string& path) {
  AtomicFileWriter writer(path);
  std::ostream& out = writer.stream();
  out << "# part 1: points (0-based)\n" << surface.numVertices() << " 3 0 0\n" << std::setprecision(17);
  for (int v = 0; v < surface.numVertices(); ++v) {
    out << v << ' ' << surface.vertices(0, v) << ' ' << surface.vertices(1, v) << ' '
        << surface.vertices(2, v) << '\n';
  }
  out << "# part 2: facets\n" << surface.numTriangles() << " 0\n";
  for (int t = 0; t < surface.numTriangles(); ++t) {
    out << "3 " << surface.triangles(0, t) << ' ' << surface.triangles(1, t) << ' '
        << surface.triangles(2, t) << '\n';
  }
  out << "# part 3: holes\n0\n# part 4: regions\n0\n";
  writer.commit();
}

}  // namespace

TetMesh meshWithTetgen(const TriMesh& surface, const TetgenOptions& options,
                       const std::string& where, TetgenRun* run) {
  requireValidOptions(options, where);
  requireClosedManifold(surface, where);
  requireAllVerticesUsed(surface, where);
  JAWSIM_THROW_UNLESS(surface.vertices.allFinite(), where, "a surface coordinate is not finite",
                      "repair the surface");

  const TemporaryDirectory directory(where);
  const std::string input = (directory.path() / "surface.smesh").string();
  writeSmesh(surface, input);

  const std::vector<std::string> arguments = {resolveExecutable(options), tetgenSwitches(options), input};
  std::string command_line;
  for (const std::string& argument : arguments) command_line += (command_line.empty() ? "" : " ") + argument;
  const mesh_detail::ChildProcessResult result =
      mesh_detail::runChildProcess(arguments, (directory.path() / "tetgen.log").string());
  const std::string output_tail = tail(result.output);
  if (run != nullptr) {
    run->command_line = command_line;
    run->output_tail = output_tail;
  }
  if (result.spawn_errno != 0 || (result.exited && result.exit_code == 127)) {
    throw InputError(where,
                     "cannot run the TetGen program '" + arguments[0] + "': " +
                         std::strerror(result.spawn_errno != 0 ? result.spawn_errno : ENOENT),
                     "install it (Debian: apt-get install tetgen) or set TetgenOptions::executable "
                     "to its path");
  }
  const std::string base = (directory.path() / "surface.1").string();
  if (!result.exited || result.exit_code != 0 || !fs::exists(base + ".node") || !fs::exists(base + ".ele")) {
    std::string how = !result.exited ? "was killed by signal " + std::to_string(result.signal) +
                                           (result.signal == 6 ? " (aborted)" : "")
                      : result.exit_code != 0 ? "exited with status " + std::to_string(result.exit_code)
                                              : "wrote no .node/.ele result";
    throw InputError(where, "TetGen failed: '" + command_line + "' " + how + "; its output ends:\n" + output_tail,
                     "check the surface for self-intersections (run 'tetgen -d' on it), or relax the "
                     "options (preserve_surface = false, a larger radius-edge ratio)");
  }

  TetMesh mesh = readTetgen(base);
  const int num_surface = surface.numVertices();
  JAWSIM_THROW_UNLESS(mesh.numNodes() >= num_surface, where,
                      "TetGen returned " + std::to_string(mesh.numNodes()) + " nodes for " +
                          std::to_string(num_surface) + " input vertices (it dropped some)",
                      "remove duplicate vertices from the surface");
  const double scale = std::max(1.0, surface.vertices.cwiseAbs().maxCoeff());
  for (int k = 0; k < num_surface; ++k) {
    const double deviation = (mesh.nodes.col(k) - surface.vertices.col(k)).cwiseAbs().maxCoeff();
    if (deviation > kPreservedPointRelativeTolerance * scale) {
      std::ostringstream problem;
      problem << std::setprecision(17) << "TetGen reordered or moved the input vertices: node " << k
              << " is at (" << mesh.nodes.col(k).transpose() << "), input vertex " << k << " at ("
              << surface.vertices.col(k).transpose() << ")";
      throw InputError(where, problem.str(),
                       "use the TetGen 1.5 program, which keeps input points first; remove "
                       "duplicate vertices from the surface");
    }
    mesh.nodes.col(k) = surface.vertices.col(k);  // exact input coordinates (TetGen rounds)
  }
  requireValidTets(mesh, where + " (TetGen result)");
  if (run != nullptr) {
    run->num_surface_vertices = num_surface;
    run->num_added_nodes = mesh.numNodes() - num_surface;
  }
  return mesh;
}

}  // namespace jawsim::fem
