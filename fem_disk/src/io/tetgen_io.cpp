#include "jawsim/fem_disk/io/tetgen_io.h"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <iomanip>
#include <string_view>
#include <vector>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "text_input.h"

namespace jawsim::fem {

using io_detail::LineCursor;
using io_detail::parseInteger;
using io_detail::parseReal;

namespace {

// The next non-blank, non-comment line's tokens; false at the end of the file.
bool nextDataLine(LineCursor& cursor, std::vector<std::string_view>& tokens) {
  std::string_view line;
  while (cursor.next(line)) {
    tokens = io_detail::splitWhitespace(io_detail::stripComment(line, '#'));
    if (!tokens.empty()) return true;
  }
  return false;
}

void requireTokens(const std::vector<std::string_view>& tokens, std::size_t minimum,
                   const LineCursor& cursor, const std::string& expected) {
  if (tokens.size() < minimum) {
    throw InputError(cursor.where(),
                     "line has " + std::to_string(tokens.size()) + " fields, expected " + expected,
                     "correct or re-export the file");
  }
}

[[noreturn]] void throwTruncated(const LineCursor& cursor, const std::string& what,
                                 long long expected, long long found) {
  throw InputError(cursor.path() + ":" + std::to_string(cursor.lineNumber()),
                   "the header declares " + std::to_string(expected) + " " + what +
                       ", but the file ends after " + std::to_string(found) + " (truncated?)",
                   "re-export the complete file or correct the count in the first line");
}

// Checks the index column of entry k: the first entry sets the numbering (0 or 1), the
// others must follow consecutively.
void requireIndex(long long index, long long k, long long& first_index, const LineCursor& cursor,
                  const std::string& what) {
  if (k == 0) {
    JAWSIM_THROW_UNLESS(
        index == 0 || index == 1, cursor.where(),
        "the first " + what + " index is " + std::to_string(index) + ", expected 0 or 1",
        "number the entries from 0 or from 1");
    first_index = index;
  }
  if (index != first_index + k) {
    throw InputError(cursor.where(),
                     what + " index " + std::to_string(index) + " is out of sequence, expected " +
                         std::to_string(first_index + k),
                     "number the entries consecutively from the first one (0 or 1)");
  }
}

// The number of lines of `text` (a last line without '\n' counts).
long long countLines(const std::string& text) {
  long long lines = static_cast<long long>(std::count(text.begin(), text.end(), '\n'));
  if (!text.empty() && text.back() != '\n') ++lines;
  return lines;
}

// Checks a header count before anything is allocated for it and returns how many entries to
// allocate. The count must fit an int (the mesh's index type), else InputError naming the header
// line. Each entry takes a line, so a count larger than the lines left in the file (a corrupt
// count, a truncated file) cannot be satisfied: only that many entries are allocated, and the
// reading loop reports the truncation at the end of the file (throwTruncated), instead of a
// std::bad_alloc for the whole declared count.
long long allocatableCount(long long count, long long total_lines, const LineCursor& cursor,
                           const std::string& what) {
  JAWSIM_THROW_UNLESS(count <= INT_MAX, cursor.where(),
                      "the header declares " + std::to_string(count) + " " + what +
                          ", more than the " + std::to_string(INT_MAX) + " supported",
                      "correct the count in the first line (is the file corrupt?)");
  const long long remaining = std::max(0LL, total_lines - cursor.lineNumber());
  return std::min(count, remaining);
}

void requireNoMoreData(LineCursor& cursor, const std::string& what, long long declared) {
  std::vector<std::string_view> tokens;
  if (nextDataLine(cursor, tokens)) {
    throw InputError(
        cursor.where(),
        "more " + what + " than the " + std::to_string(declared) + " the header declares",
        "correct the count in the first line or remove the extra lines");
  }
}

}  // namespace

TetMesh readTetgen(const std::string& base_path) {
  TetMesh mesh;
  long long first_index = 0;
  {
    const std::string path = base_path + ".node";
    const std::string text = io_detail::readWholeFile(path);
    LineCursor cursor(path, text);
    std::vector<std::string_view> tokens;
    if (!nextDataLine(cursor, tokens)) {
      throw InputError(path, "the file is empty", "re-export the mesh");
    }
    requireTokens(tokens, 1, cursor, "'<#points> 3 <#attributes> <#markers>'");
    const long long count = parseInteger(tokens[0], cursor.where(), "point count");
    const long long dimension =
        tokens.size() > 1 ? parseInteger(tokens[1], cursor.where(), "dimension") : 3;
    const long long attributes =
        tokens.size() > 2 ? parseInteger(tokens[2], cursor.where(), "attribute count") : 0;
    JAWSIM_THROW_UNLESS(count > 0, cursor.where(),
                        "point count " + std::to_string(count) +
                            " (a .node file of a tet mesh "
                            "needs its points; 0 means they are in a .poly/.smesh file)",
                        "use the .node file TetGen wrote for the tet mesh");
    JAWSIM_THROW_UNLESS(dimension == 3, cursor.where(),
                        "dimension " + std::to_string(dimension) + ", expected 3",
                        "use a 3-D .node file");
    JAWSIM_THROW_UNLESS(attributes >= 0, cursor.where(), "negative attribute count",
                        "correct the header");
    mesh.nodes.resize(3, allocatableCount(count, countLines(text), cursor, "points"));
    for (long long k = 0; k < count; ++k) {
      if (!nextDataLine(cursor, tokens)) throwTruncated(cursor, "points", count, k);
      requireTokens(tokens, 4, cursor, "'<index> x y z'");
      requireIndex(parseInteger(tokens[0], cursor.where(), "point index"), k, first_index, cursor,
                   "point");
      for (int axis = 0; axis < 3; ++axis) {
        mesh.nodes(axis, k) = parseReal(tokens[1 + axis], cursor.where(), "coordinate");
      }
    }
    requireNoMoreData(cursor, "points", count);
  }
  {
    const std::string path = base_path + ".ele";
    const std::string text = io_detail::readWholeFile(path);
    LineCursor cursor(path, text);
    std::vector<std::string_view> tokens;
    if (!nextDataLine(cursor, tokens)) {
      throw InputError(path, "the file is empty", "re-export the mesh");
    }
    requireTokens(tokens, 2, cursor, "'<#tets> <nodes per tet> <#attributes>'");
    const long long count = parseInteger(tokens[0], cursor.where(), "tet count");
    const long long nodes_per_tet = parseInteger(tokens[1], cursor.where(), "nodes per tet");
    JAWSIM_THROW_UNLESS(count > 0, cursor.where(), "tet count " + std::to_string(count),
                        "the mesh needs at least one tet");
    JAWSIM_THROW_UNLESS(nodes_per_tet == 4, cursor.where(),
                        std::to_string(nodes_per_tet) +
                            " nodes per tet; only linear 4-node tets "
                            "are supported",
                        "mesh without TetGen's -o2 switch");
    mesh.tets.resize(4, allocatableCount(count, countLines(text), cursor, "tets"));
    const long long num_nodes = mesh.numNodes();
    long long first_tet_index = 0;
    for (long long e = 0; e < count; ++e) {
      if (!nextDataLine(cursor, tokens)) throwTruncated(cursor, "tets", count, e);
      requireTokens(tokens, 5, cursor, "'<index> n1 n2 n3 n4'");
      requireIndex(parseInteger(tokens[0], cursor.where(), "tet index"), e, first_tet_index, cursor,
                   "tet");
      for (int corner = 0; corner < 4; ++corner) {
        const long long node = parseInteger(tokens[1 + corner], cursor.where(), "node index");
        if (node < first_index || node >= first_index + num_nodes) {
          throw InputError(cursor.where(),
                           "tet " + std::to_string(e) + " refers to node " + std::to_string(node) +
                               ", outside the " + std::to_string(num_nodes) + " nodes of " +
                               base_path + ".node (numbered from " + std::to_string(first_index) +
                               ")",
                           "use the .node and .ele files of the same mesh");
        }
        mesh.tets(corner, e) = static_cast<int>(node - first_index);
      }
    }
    requireNoMoreData(cursor, "tets", count);
  }
  return mesh;
}

TriMesh readTetgenFace(const std::string& face_path, int first_index, long long num_nodes) {
  JAWSIM_THROW_UNLESS(first_index == 0 || first_index == 1, face_path,
                      "first index " + std::to_string(first_index) + ", expected 0 or 1",
                      "pass the first point index of the matching .node file");
  JAWSIM_THROW_UNLESS(num_nodes == kUnknownNodeCount || (num_nodes >= 0 && num_nodes <= INT_MAX),
                      face_path, "node count " + std::to_string(num_nodes),
                      "pass the number of points of the matching .node file, or "
                      "kUnknownNodeCount");
  const std::string text = io_detail::readWholeFile(face_path);
  LineCursor cursor(face_path, text);
  std::vector<std::string_view> tokens;
  if (!nextDataLine(cursor, tokens)) {
    throw InputError(face_path, "the file is empty", "re-export the mesh");
  }
  const long long count = parseInteger(tokens[0], cursor.where(), "face count");
  JAWSIM_THROW_UNLESS(count >= 0, cursor.where(), "negative face count", "correct the header");
  TriMesh faces;
  faces.triangles.resize(3, allocatableCount(count, countLines(text), cursor, "faces"));
  long long first_face_index = 0;
  for (long long f = 0; f < count; ++f) {
    if (!nextDataLine(cursor, tokens)) throwTruncated(cursor, "faces", count, f);
    requireTokens(tokens, 4, cursor, "'<index> a b c [marker]'");
    requireIndex(parseInteger(tokens[0], cursor.where(), "face index"), f, first_face_index, cursor,
                 "face");
    for (int corner = 0; corner < 3; ++corner) {
      const long long node = parseInteger(tokens[1 + corner], cursor.where(), "node index");
      JAWSIM_THROW_UNLESS(node >= first_index, cursor.where(),
                          "node index " + std::to_string(node) + " is below the first index " +
                              std::to_string(first_index),
                          "pass the first point index of the matching .node file");
      if (num_nodes != kUnknownNodeCount && node >= first_index + num_nodes) {
        throw InputError(cursor.where(),
                         "face " + std::to_string(f) + " refers to node " + std::to_string(node) +
                             ", outside the " + std::to_string(num_nodes) +
                             " nodes of the mesh (numbered from " + std::to_string(first_index) +
                             ")",
                         "use the .face file of the same mesh as the .node file");
      }
      // Without a node count, an index must still fit the int the triangles hold.
      JAWSIM_THROW_UNLESS(node - first_index <= INT_MAX, cursor.where(),
                          "node index " + std::to_string(node) + " is too large",
                          "use the .face file of the same mesh as the .node file");
      faces.triangles(corner, f) = static_cast<int>(node - first_index);
    }
  }
  requireNoMoreData(cursor, "faces", count);
  return faces;
}

void writeTetgen(const TetMesh& mesh, const std::string& base_path) {
  // Both files are written and checked as temporaries before either is renamed, so that a
  // failed write of one never leaves a new .node beside a stale .ele (or the reverse).
  AtomicFileWriter node_writer(base_path + ".node");
  {
    std::ostream& out = node_writer.stream();
    out << mesh.numNodes() << " 3 0 0\n" << std::setprecision(17);
    for (int k = 0; k < mesh.numNodes(); ++k) {
      out << k << ' ' << mesh.nodes(0, k) << ' ' << mesh.nodes(1, k) << ' ' << mesh.nodes(2, k)
          << '\n';
    }
    out << "# written by jawsim\n";
  }
  AtomicFileWriter ele_writer(base_path + ".ele");
  {
    std::ostream& out = ele_writer.stream();
    out << mesh.numTets() << " 4 0\n";
    for (int e = 0; e < mesh.numTets(); ++e) {
      out << e << ' ' << mesh.tets(0, e) << ' ' << mesh.tets(1, e) << ' ' << mesh.tets(2, e) << ' '
          << mesh.tets(3, e) << '\n';
    }
    out << "# written by jawsim\n";
  }
  node_writer.finish();
  ele_writer.finish();
  // Only the renames are left, and they can still fail (the .ele target is a directory): then
  // the new .node is removed again, so that no .node is left without its .ele.
  node_writer.commit();
  try {
    ele_writer.commit();
  } catch (const InputError& error) {
    std::remove(node_writer.targetPath().c_str());
    throw InputError(error.where(),
                     error.problem() + " (" + node_writer.targetPath() +
                         " was removed again, so that it is not left without its .ele)",
                     error.fix());
  }
}

}  // namespace jawsim::fem
