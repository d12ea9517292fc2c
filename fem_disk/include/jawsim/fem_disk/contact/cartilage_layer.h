#pragma once
/// @file
/// An elastic-foundation cartilage layer on a rigid body: its articular (contact) surface, the
/// BVH over it, the pseudo-normals that sign a penetration, and its thickness.
///
/// The layer is immutable (MuJoCo-like model/data split): it is built once, in the body's frame,
/// and every contact evaluation reads it (see ef_contact.h). Two ways to build it:
///  - from a closed thin shell (the ArtiSynth-lineage `cartilage_*.obj`, which ARE the 0.4 mm
///    layer: 2·volume/area ≈ 0.39–0.40 mm): the shell's triangles are classified into the
///    articular face, the bone-side face and the rim between them (method below), and only the
///    articular face becomes the contact surface;
///  - from an open surface that is the articular face itself, with a given thickness (tests,
///    parametric models).
///
/// Face classification of a shell (documented in docs/contact.md, "Face classification"):
///  1. The nominal thickness is h₀ = 2V/A (a thin shell of thickness h has V ≈ h·A/2).
///  2. Through-thickness rays: from each triangle's centroid a ray is cast into the material
///     (along −n, n the outward normal) by sphere tracing on a BVH of the whole shell. A triangle
///     is a face triangle when the ray meets the shell again within 4 h₀ on a triangle whose
///     normal is roughly opposite (n_i·n_j ≤ −0.5): the two are opposite sides of the layer.
///     Rim triangles (the 0.4 mm band around the layer's edge, whose normals are tangent to the
///     mid-surface) fail this test.
///  3. The face triangles fall into components connected through edges whose two normals differ
///     by less than 90°: a rounded rim (step 2) or the crease of a tapered, knife-like margin (the
///     lineage's shells) separates the two faces. Components are 2-coloured through the ray pairs
///     (a component's partners lie on the other face). If a component pairs with itself (the faces
///     are connected) the build fails rather than guess.
///  4. Points known to lie on the joint side (e.g. the surface nodes of the disk that touches the
///     layer) vote: each for the colour of the shell triangle nearest to it, provided it lies on
///     that triangle's outer side. The majority colour is the articular face, the other the bone
///     side; the shell's outward normal on the articular face points into the joint. (A single
///     point such as the disk's centroid is not enough in general: a cap-shaped disk's centroid
///     can lie under the condyle's surface — the lineage's left disk's does.)
/// Components that no ray pairs with are rim. Verified on the four lineage shells (tests): the two
/// faces have nearly equal areas and the disk nodes lie 0.02–0.03 mm off the articular face.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// Which side of a cartilage shell a triangle belongs to.
enum class CartilageFace : signed char {
  kArticular = 0,  ///< the contact surface, facing the joint space
  kBoneSide = 1,   ///< the inner face, bonded to the bone
  kRim = 2,        ///< the band around the layer's edge, neither face
};

/// An EF layer (see the file comment). Copyable; all data in the body's frame, in the units of the
/// mesh it was built from (jawsim: m).
class CartilageLayer {
 public:
  /// Builds a layer from a closed, thin-shell cartilage mesh (outward oriented, in the body frame).
  /// @param shell the closed shell, e.g. `cartilage_mandible_left.obj` after mm → m and the file →
  ///        body transform.
  /// @param joint_side_points 3×P points on the joint side of the layer (e.g. the surface nodes of
  ///        the disk that contacts it), same frame and units; they decide which face is articular.
  /// @param source names the mesh (its file) in error messages.
  /// @throws InputError(source, ...) if the shell is not a closed, consistently oriented
  ///         edge-manifold surface (requireClosedManifold), is inward oriented (volume ≤ 0), or its
  ///         two faces cannot be separated (see the file comment), or the joint-space point is on
  ///         the bone side of both faces.
  static CartilageLayer fromClosedShell(const TriMesh& shell, const Eigen::Matrix3Xd& joint_side_points,
                                        const std::string& source);

  /// Builds a layer whose articular face is `surface` (open or closed), of thickness `thickness`
  /// (mesh units). The triangles must be oriented so that their normals (counter-clockwise
  /// winding) point into the joint space, away from the bone.
  /// @throws InputError(source, ...) for no triangles, an index out of range, a non-finite vertex,
  ///         a non-manifold or inconsistently oriented edge, a degenerate triangle, or a thickness
  ///         that is not positive and finite.
  static CartilageLayer fromArticularSurface(const TriMesh& surface, double thickness,
                                             const std::string& source);

  /// The articular face as its own mesh (compact vertex numbering), oriented into the joint.
  const TriMesh& getArticularSurface() const { return articular_; }
  /// The BVH over the articular face only: a query can never return a bone-side or rim triangle.
  const TriangleBvh& getBvh() const { return bvh_; }
  /// The layer's measured thickness [mesh units]: 2V/A for a shell, the given value otherwise.
  double getMeasuredThickness() const { return thickness_; }
  /// The median through-thickness ray length of the articular triangles (a second thickness
  /// measure); equals getMeasuredThickness() for a layer built from an open surface.
  double getRayThickness() const { return ray_thickness_; }

  /// Unit normal of articular triangle t (into the joint): column t of a 3×T matrix.
  const Eigen::Matrix3Xd& getTriangleNormals() const { return triangle_normals_; }
  /// Angle-weighted pseudo-normal of articular vertex v (Bærentzen & Aanæs 2005), 3×V: signs a
  /// query whose closest point is that vertex.
  const Eigen::Matrix3Xd& getVertexNormals() const { return vertex_normals_; }
  /// Pseudo-normal of edge k of articular triangle t (k = 0: v0v1, 1: v1v2, 2: v2v0), column 3t+k
  /// of a 3×3T matrix: the normalised sum of the two triangles' normals, or the triangle's own on
  /// the face's boundary.
  const Eigen::Matrix3Xd& getEdgeNormals() const { return edge_normals_; }
  /// Whether edge k of articular triangle t lies on the articular face's boundary (3T flags).
  const std::vector<unsigned char>& getBoundaryEdges() const { return boundary_edge_; }
  /// Whether articular vertex v lies on the face's boundary (V flags).
  const std::vector<unsigned char>& getBoundaryVertices() const { return boundary_vertex_; }

  /// Per shell triangle, its face (empty for a layer built from an open surface).
  const std::vector<CartilageFace>& getShellFaces() const { return shell_faces_; }
  /// Articular triangle t is shell triangle getArticularToShellTriangle()[t] (identity for an open surface).
  const std::vector<int>& getArticularToShellTriangle() const { return articular_to_shell_; }
  double getArticularArea() const { return articular_area_; }  ///< [units²]
  double getBoneSideArea() const { return bone_side_area_; }   ///< [units²] (0 for an open surface)
  double getRimArea() const { return rim_area_; }              ///< [units²] (0 for an open surface)
  const std::string& getSource() const { return source_; }

 private:
  CartilageLayer(TriMesh articular, std::string source);
  void computeNormals();

  std::string source_;
  TriMesh articular_;
  TriangleBvh bvh_;
  double thickness_ = 0;
  double ray_thickness_ = 0;
  Eigen::Matrix3Xd triangle_normals_, vertex_normals_, edge_normals_;
  std::vector<unsigned char> boundary_edge_, boundary_vertex_;
  std::vector<CartilageFace> shell_faces_;
  std::vector<int> articular_to_shell_;
  double articular_area_ = 0, bone_side_area_ = 0, rim_area_ = 0;
};

}  // namespace jawsim::fem
