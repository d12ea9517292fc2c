#pragma once
/// @file
/// The boundary surface of a tet mesh, with the map back to the mesh's nodes.

#include <vector>

#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// A tet mesh's boundary as a triangle surface.
struct ExtractedSurface {
  TriMesh surface;
  /// surface vertex k is tet node surface_to_node[k]; strictly increasing.
  std::vector<int> surface_to_node;
};

/// Extracts the boundary faces (those used by exactly one tet), oriented outward for positively
/// oriented tets (see TetMesh), in tet order. The surface's vertices are the nodes on the
/// boundary in ascending node order, so when nodes 0..S−1 are the vertices of the surface the
/// mesh was made from (TetGen -p), surface vertex k == node k == input vertex k: ligament
/// attachments given as surface-vertex indices stay valid.
/// O(E) expected time (hash on sorted face keys).
/// Throws InputError("tet mesh: tet t", ...) for node indices out of range and
/// InputError("tet mesh: face (a, b, c)", ...) for a face shared by three or more tets
/// (a non-conforming mesh).
ExtractedSurface extractSurface(const TetMesh& mesh);

}  // namespace jawsim::fem
