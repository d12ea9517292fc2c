#pragma once
/// @file
/// Sampled distances between two triangle surfaces, as Metro (Cignoni, Rocchini, Scopigno,
/// "Metro: measuring error on simplified surfaces", Computer Graphics Forum 17(2), 1998) and
/// MeshLab's "Hausdorff Distance" filter compute them: points are sampled on one surface and
/// the exact distance from each to the other surface is found with a TriangleBvh.
///
/// Sampling of the `from` surface (each kind can be switched off):
///  - vertices: every vertex used by a triangle, once (unused vertices are not on the surface);
///  - edges: every distinct edge is split into n = ⌈length / spacing⌉ equal parts and its n − 1
///    interior points are sampled (the end points are the vertex samples);
///  - faces: every triangle is split into n² congruent sub-triangles by the regular grid with
///    n = ⌈longest edge / spacing⌉ divisions per edge, and each sub-triangle's centroid is a
///    sample of weight area / n² (a stratified barycentric grid: every face sample stands for the
///    same share of its triangle's area).
///
/// Statistics of the distances d_i at the samples:
///  - min and max over ALL samples (vertices, edges and faces): the extremes of a piecewise
///    linear surface pair are most often at vertices and edges, which is why Metro samples them;
///  - mean = Σ w_i d_i / Σ w_i and rms = √(Σ w_i d_i² / Σ w_i) over the FACE samples only, with
///    the area weights w_i above: midpoint-rule estimates of the surface means
///    ∫ d dA / A and √(∫ d² dA / A), independent of how the mesh is graded. When face sampling
///    is off (or the surface has zero area), mean and rms are the plain averages over all samples.
/// Units are those of the meshes. Cost: one BVH query (~1 µs) per sample; the default spacing
/// gives about 16 face samples per triangle. Each sample warm-starts its query from the previous
/// sample's closest triangle.

#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// Distance statistics of one sampled direction (see the file comment for what is averaged).
struct DistanceStats {
  double min;   ///< smallest distance at any sample.
  double max;   ///< largest distance at any sample: the one-sided Hausdorff distance.
  double mean;  ///< area-weighted mean over the face samples.
  double rms;   ///< area-weighted root mean square over the face samples.
  int samples;  ///< samples taken (vertices + edge points + face points).
};

/// What to sample on the `from` surface, and how densely.
struct SurfaceSamplingOptions {
  bool vertices = true;
  bool edges = true;
  bool faces = true;
  /// Target distance between samples along edges and across faces, in mesh units. ≤ 0: a
  /// quarter of the mean (distinct) edge length of the sampled surface.
  double target_spacing = 0;
};

/// One-sided distance from the surface `from` to the surface `to`: the statistics of the
/// distance from each sample on `from` to the closest point of `to`.
/// @throws InputError if either mesh has no triangles, bad vertex indices or non-finite
///         vertices, if no kind of sample is enabled, if target_spacing is NaN, or if the
///         spacing would need more than 1e9 samples.
DistanceStats calcOneSidedDistance(const TriMesh& from, const TriMesh& to,
                                   const SurfaceSamplingOptions& options = {});

/// The same against a BVH already built over `to` (reuse it when measuring many surfaces
/// against one).
DistanceStats calcOneSidedDistance(const TriMesh& from, const TriangleBvh& to,
                                   const SurfaceSamplingOptions& options = {});

/// Both one-sided distances between surfaces a and b, and the symmetric Hausdorff distance.
struct HausdorffReport {
  DistanceStats a_to_b;  ///< samples on a, distances to b.
  DistanceStats b_to_a;  ///< samples on b, distances to a.
  double hausdorff;      ///< max(a_to_b.max, b_to_a.max).
};

/// Symmetric sampled Hausdorff distance (Metro). With target_spacing ≤ 0, each direction
/// derives its spacing from the surface it samples. @throws InputError as calcOneSidedDistance.
HausdorffReport calcHausdorffDistance(const TriMesh& a, const TriMesh& b,
                                      const SurfaceSamplingOptions& options = {});

}  // namespace jawsim::fem
