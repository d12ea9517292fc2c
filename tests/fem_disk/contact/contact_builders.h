#pragma once
/// @file
/// Surfaces built in code for the contact tests: a closed spherical-cap shell (a curved cartilage
/// layer with its two faces and rim), a flat grid, and a polar (ring) grid for axisymmetric
/// closed-form studies.

#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::test {

/// A closed shell between the spheres of radius `inner_radius` and `inner_radius + thickness`
/// about the origin, over the polar cap θ ≤ half_angle (about +z), with `rings` rings of
/// `sectors` vertices on each face, closed by one band of rim quads. Outward oriented.
inline fem::TriMesh makeSphericalCapShell(double inner_radius, double thickness, double half_angle, int rings,
                                          int sectors) {
  const int per_face = 1 + rings * sectors;
  fem::TriMesh m;
  m.vertices.resize(3, 2 * per_face);
  for (int face = 0; face < 2; ++face) {
    const double radius = face == 0 ? inner_radius + thickness : inner_radius;
    const int base = face * per_face;
    m.vertices.col(base) = Eigen::Vector3d(0, 0, radius);
    for (int k = 1; k <= rings; ++k) {
      const double theta = half_angle * k / rings;
      for (int j = 0; j < sectors; ++j) {
        const double phi = 2 * M_PI * j / sectors;
        m.vertices.col(base + 1 + (k - 1) * sectors + j) =
            radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      }
    }
  }
  std::vector<Eigen::Vector3i> tris;
  auto id = [&](int face, int k, int j) { return face * per_face + (k == 0 ? 0 : 1 + (k - 1) * sectors + (j % sectors)); };
  for (int face = 0; face < 2; ++face) {
    auto add = [&](int a, int b, int c) {
      if (face == 0) tris.push_back({a, b, c});
      else tris.push_back({a, c, b});
    };
    for (int j = 0; j < sectors; ++j) add(id(face, 0, 0), id(face, 1, j), id(face, 1, j + 1));
    for (int k = 1; k < rings; ++k) {
      for (int j = 0; j < sectors; ++j) {
        add(id(face, k, j), id(face, k + 1, j), id(face, k + 1, j + 1));
        add(id(face, k, j), id(face, k + 1, j + 1), id(face, k, j + 1));
      }
    }
  }
  for (int j = 0; j < sectors; ++j) {
    const int o0 = id(0, rings, j), o1 = id(0, rings, j + 1), i0 = id(1, rings, j), i1 = id(1, rings, j + 1);
    tris.push_back({o1, o0, i0});
    tris.push_back({o1, i0, i1});
  }
  m.triangles.resize(3, static_cast<Eigen::Index>(tris.size()));
  for (size_t t = 0; t < tris.size(); ++t) m.triangles.col(static_cast<Eigen::Index>(t)) = tris[t];
  return m;
}

/// The plane z = height over [−half, half]² as an nx × nx grid, normals +z.
inline fem::TriMesh makeSquareGrid(int nx, double half, double height) {
  fem::TriMesh m;
  m.vertices.resize(3, (nx + 1) * (nx + 1));
  for (int j = 0; j <= nx; ++j) {
    for (int i = 0; i <= nx; ++i) {
      m.vertices.col(j * (nx + 1) + i) = Eigen::Vector3d(-half + 2 * half * i / nx, -half + 2 * half * j / nx, height);
    }
  }
  m.triangles.resize(3, 2 * nx * nx);
  int t = 0;
  for (int j = 0; j < nx; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      m.triangles.col(t++) = Eigen::Vector3i(a, b, c);
      m.triangles.col(t++) = Eigen::Vector3i(a, c, d);
    }
  }
  return m;
}

/// A disk of radius `radius` in the plane z = 0 meshed by `rings` uniform rings with 6k vertices
/// on ring k (near-equilateral triangles), and a centre vertex; then z = height(r) for each vertex.
inline fem::TriMesh makePolarGrid(double radius, int rings, const std::function<double(double)>& height) {
  std::vector<Eigen::Vector3d> v{{0, 0, height(0)}};
  std::vector<int> first{0};
  for (int k = 1; k <= rings; ++k) {
    first.push_back(static_cast<int>(v.size()));
    const double r = radius * k / rings;
    for (int j = 0; j < 6 * k; ++j) {
      const double phi = 2 * M_PI * j / (6 * k);
      v.push_back({r * std::cos(phi), r * std::sin(phi), height(r)});
    }
  }
  std::vector<Eigen::Vector3i> tris;
  for (int k = 0; k < rings; ++k) {
    const int m_in = k == 0 ? 1 : 6 * k, m_out = 6 * (k + 1);
    int a = k == 0 ? 1 : 0, b = 0;  // march both rings by angle (the centre has no "next")
    while (a < m_in || b < m_out) {
      const double angle_a = k == 0 ? 1e9 : 2 * M_PI * (a + 1) / m_in;
      const double angle_b = 2 * M_PI * (b + 1) / m_out;
      const int ia = first[static_cast<size_t>(k)] + (k == 0 ? 0 : a % m_in);
      const int ib = first[static_cast<size_t>(k + 1)] + b % m_out;
      if (b < m_out && (angle_b <= angle_a || a >= m_in)) {
        tris.push_back({ia, ib, first[static_cast<size_t>(k + 1)] + (b + 1) % m_out});
        ++b;
      } else {
        tris.push_back({ia, ib, first[static_cast<size_t>(k)] + (a + 1) % m_in});
        ++a;
      }
    }
  }
  fem::TriMesh m;
  m.vertices.resize(3, static_cast<Eigen::Index>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) m.vertices.col(static_cast<Eigen::Index>(i)) = v[i];
  m.triangles.resize(3, static_cast<Eigen::Index>(tris.size()));
  for (size_t t = 0; t < tris.size(); ++t) m.triangles.col(static_cast<Eigen::Index>(t)) = tris[t];
  return m;
}

}  // namespace jawsim::test
