#pragma once
/// @file
/// Test helpers for the mesh and mesh I/O tests: scratch directories, small hand-made meshes,
/// InputError assertions and order-independent triangle comparison.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::test {

/// A fresh directory under the system temp directory, removed with its content afterwards.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "jawsim-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  /// The path of `name` inside the directory.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }
  /// The names of the files in the directory, sorted.
  std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

/// Writes `content` byte for byte.
inline void writeFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// Reads a whole file byte for byte.
inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Expects `action` to throw jawsim::fem::InputError whose message contains every one of
/// `fragments`; returns the message (empty when it did not throw).
inline std::string expectInputError(const std::function<void()>& action,
                                    std::initializer_list<std::string> fragments) {
  try {
    action();
  } catch (const fem::InputError& error) {
    const std::string message = error.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "the message lacks '" << fragment << "':\n"
          << message;
    }
    return message;
  } catch (const std::exception& other) {
    ADD_FAILURE() << "expected InputError, got another exception: " << other.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

/// The unit cube [0,1]³ as 8 vertices and 12 outward triangles.
inline fem::TriMesh makeUnitCubeSurface() {
  fem::TriMesh cube;
  cube.vertices.resize(3, 8);
  for (int v = 0; v < 8; ++v) cube.vertices.col(v) << (v & 1), (v >> 1) & 1, (v >> 2) & 1;
  // Each face counter-clockwise seen from outside.
  const int triangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // z = 0, z = 1
                                {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // y = 0, y = 1
                                {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // x = 0, x = 1
  cube.triangles.resize(3, 12);
  for (int t = 0; t < 12; ++t)
    cube.triangles.col(t) << triangles[t][0], triangles[t][1], triangles[t][2];
  return cube;
}

/// Two tets sharing the face (1, 2, 3): nodes 0..4, both positively oriented.
inline fem::TetMesh makeTwoTets() {
  fem::TetMesh mesh;
  mesh.nodes.resize(3, 5);
  mesh.nodes << 0, 1, 0, 0, 1,  //
      0, 0, 1, 0, 1,            //
      0, 0, 0, 1, 1;
  mesh.tets.resize(4, 2);
  mesh.tets.col(0) << 0, 1, 2, 3;
  mesh.tets.col(1) << 1, 4, 2, 3;
  return mesh;
}

/// The triangles as a sorted list of index triples, each rotated to start at its smallest
/// index (keeping its orientation), for order-independent comparison of topology.
inline std::vector<std::array<int, 3>> canonicalTriangles(const Eigen::Matrix3Xi& triangles) {
  std::vector<std::array<int, 3>> result;
  for (Eigen::Index t = 0; t < triangles.cols(); ++t) {
    std::array<int, 3> tri = {triangles(0, t), triangles(1, t), triangles(2, t)};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    result.push_back(tri);
  }
  std::sort(result.begin(), result.end());
  return result;
}

}  // namespace jawsim::test
