#pragma once
/// @file
/// Tetrahedral meshing of a closed surface by the `tetgen` program (TetGen 1.5, H. Si,
/// https://wias-berlin.de/software/tetgen/). TetGen is AGPL-3, so jawsim never links it: it
/// writes the surface to a file, runs the program as a separate process and reads its output.

#include <string>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// TetGen switches used by meshWithTetgen.
struct TetgenOptions {
  double max_volume = 0;  ///< `a<vol>`: largest tet volume, in the surface's units³; ≤ 0: no bound
  /// `q<ratio>`: largest circumradius / shortest edge of a tet (≥ 1; TetGen may not terminate
  /// below); ≤ 0: no quality refinement. TetGen's default is 2.0.
  double min_radius_edge_ratio = 2.0;
  /// `Y`: keep the input triangles exactly (no Steiner points on the boundary), so the tet mesh's
  /// boundary is the input surface and its volume equals the surface's.
  bool preserve_surface = true;
  /// The program to run; empty: the `tetgen` found at configure time (JAWSIM_DEFAULT_TETGEN),
  /// else `tetgen` on PATH.
  std::string executable;
};

/// What one TetGen run did, for logs and reports.
struct TetgenRun {
  std::string command_line;    ///< the program and its arguments, as run
  std::string output_tail;     ///< the end of TetGen's stdout and stderr
  int num_surface_vertices = 0;  ///< S: nodes 0..S−1 are the input vertices
  int num_added_nodes = 0;       ///< Steiner points TetGen added (nodes S..N−1)
};

/// Meshes the volume inside `surface` with `tetgen -p` (plus `q<ratio>`, `a<volume>`, `Y`, and
/// `z`, `F`, `Q`: 0-based output, no .face/.edge files, quiet).
///  - Refuses (InputError naming `where`) a surface that is not closed and manifold
///    (requireClosedManifold) or has vertices no triangle uses, and invalid options.
///  - Works in a private temporary directory, removed afterwards.
///  - Guarantees that node k of the result IS input vertex k for k < S (TetGen keeps the input
///    points first; this is checked against the coordinates, and those nodes then get the input's
///    exact coordinates, because TetGen prints only 16 significant digits); an InputError if TetGen
///    reordered or moved them.
///  - Checks the result with requireValidTets.
/// Throws InputError(where, ...) if the program cannot be run or fails, with the end of its
/// output. Fills `run` when given.
TetMesh meshWithTetgen(const TriMesh& surface, const TetgenOptions& options,
                       const std::string& where, TetgenRun* run = nullptr);

}  // namespace jawsim::fem
