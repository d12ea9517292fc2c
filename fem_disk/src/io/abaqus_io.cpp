#include "jawsim/fem_disk/io/abaqus_io.h"

#include <iomanip>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "text_input.h"

namespace jawsim::fem {

using io_detail::LineCursor;
using io_detail::parseInteger;
using io_detail::parseReal;

namespace {

constexpr int kNodesPerTet = 4;

enum class Block { kNone, kNode, kTetElement, kSkipped };

bool endsWithComma(std::string_view line) {
  const std::string_view trimmed = io_detail::trim(line);
  return !trimmed.empty() && trimmed.back() == ',';
}

// One keyword line, e.g. "*Element, type=C3D4, elset=Disk": the upper-case keyword and its
// parameters (upper-case name → value as written).
struct KeywordLine {
  std::string keyword;
  std::vector<std::pair<std::string, std::string>> parameters;

  const std::string* parameter(const std::string& upper_name) const {
    for (const auto& [name, value] : parameters) {
      if (name == upper_name) return &value;
    }
    return nullptr;
  }
};

std::string toUpper(std::string_view text) {
  std::string upper(text);
  for (char& c : upper) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return upper;
}

KeywordLine parseKeywordLine(std::string_view text) {
  KeywordLine result;
  const std::vector<std::string_view> fields = io_detail::splitFields(text.substr(1), ',');
  result.keyword = toUpper(fields[0]);
  for (std::size_t i = 1; i < fields.size(); ++i) {
    if (fields[i].empty()) continue;
    const std::size_t equals = fields[i].find('=');
    if (equals == std::string_view::npos) {
      result.parameters.emplace_back(toUpper(fields[i]), "");
    } else {
      result.parameters.emplace_back(toUpper(io_detail::trim(fields[i].substr(0, equals))),
                                     std::string(io_detail::trim(fields[i].substr(equals + 1))));
    }
  }
  return result;
}

struct PendingTet {
  long long element_id;
  long long node_ids[kNodesPerTet];
  int line;
};

}  // namespace

TetMesh readAbaqusInp(const std::string& path) {
  const std::string text = io_detail::readWholeFile(path);
  LineCursor cursor(path, text);
  std::vector<double> coordinates;
  std::unordered_map<long long, int> node_index_of_id;
  std::unordered_map<long long, int> line_of_element_id;
  std::vector<PendingTet> tets;
  Block block = Block::kNone;
  bool element_continues = false;  // the last element data line ended with ','
  std::string pending_text;        // the element's data lines so far, joined
  int pending_line = 0;

  std::string_view line;
  while (cursor.next(line)) {
    const std::string_view trimmed = io_detail::trim(line);
    if (trimmed.empty() || trimmed.substr(0, 2) == "**") continue;
    if (trimmed.front() == '*') {
      JAWSIM_THROW_UNLESS(!element_continues, path + ":" + std::to_string(pending_line),
                          "element data end with ',' but are not continued",
                          "complete the element's node list or remove the trailing comma");
      const int keyword_line_number = cursor.lineNumber();
      std::string keyword_text(trimmed);
      while (endsWithComma(keyword_text) && cursor.next(line)) {
        keyword_text.append(io_detail::trim(line));
      }
      const std::string where = path + ":" + std::to_string(keyword_line_number);
      const KeywordLine keyword = parseKeywordLine(keyword_text);
      if (keyword.keyword == "NODE") {
        block = Block::kNode;
      } else if (keyword.keyword == "ELEMENT") {
        const std::string* type = keyword.parameter("TYPE");
        JAWSIM_THROW_UNLESS(type != nullptr, where, "*ELEMENT without TYPE=",
                            "write '*ELEMENT, TYPE=C3D4'");
        const std::string upper_type = toUpper(*type);
        JAWSIM_THROW_UNLESS(upper_type == "C3D4" || upper_type == "C3D4H", where,
                            "element type " + *type +
                                " is not supported (only linear tetrahedra C3D4)",
                            "export the mesh with linear tetrahedra (C3D4) only");
        block = Block::kTetElement;
      } else if (keyword.keyword == "INCLUDE") {
        throw InputError(where, "*INCLUDE is not supported",
                         "paste the included file's nodes and elements into this file");
      } else {
        block = Block::kSkipped;
      }
      continue;
    }

    const std::string where = cursor.where();
    if (block == Block::kNode) {
      const std::vector<std::string_view> fields = io_detail::splitFields(trimmed, ',');
      JAWSIM_THROW_UNLESS(fields.size() >= 4 && !fields[3].empty(), where,
                          "node line has " + std::to_string(fields.size()) +
                              " fields, expected 'id, x, y, z'",
                          "give every node 3 coordinates");
      const long long id = parseInteger(fields[0], where, "node id");
      const bool inserted =
          node_index_of_id.emplace(id, static_cast<int>(coordinates.size() / 3)).second;
      JAWSIM_THROW_UNLESS(inserted, where, "node id " + std::to_string(id) + " is defined twice",
                          "give every node a unique id (merge parts into one mesh first)");
      for (int axis = 0; axis < 3; ++axis) {
        coordinates.push_back(parseReal(fields[1 + axis], where, "coordinate"));
      }
    } else if (block == Block::kTetElement) {
      if (!element_continues) {
        pending_text.clear();
        pending_line = cursor.lineNumber();
      }
      pending_text.append(trimmed).push_back(' ');
      std::vector<std::string_view> fields;
      for (std::string_view field : io_detail::splitFields(pending_text, ',')) {
        if (!field.empty()) fields.push_back(field);
      }
      // A trailing comma continues the element on the next line while its nodes are incomplete.
      element_continues = endsWithComma(trimmed) && fields.size() < 1 + kNodesPerTet;
      if (element_continues) continue;
      const std::string element_where = path + ":" + std::to_string(pending_line);
      JAWSIM_THROW_UNLESS(fields.size() == 1 + kNodesPerTet, element_where,
                          "C3D4 element has " + std::to_string(fields.size()) +
                              " fields, expected 'id, n1, n2, n3, n4'",
                          "give every C3D4 element its id and 4 node ids");
      PendingTet tet{};
      tet.element_id = parseInteger(fields[0], element_where, "element id");
      for (int corner = 0; corner < kNodesPerTet; ++corner) {
        tet.node_ids[corner] = parseInteger(fields[1 + corner], element_where, "node id");
      }
      tet.line = pending_line;
      const auto [it, inserted] = line_of_element_id.emplace(tet.element_id, pending_line);
      JAWSIM_THROW_UNLESS(inserted, element_where,
                          "element id " + std::to_string(tet.element_id) +
                              " is already defined at line " + std::to_string(it->second),
                          "give every element a unique id");
      tets.push_back(tet);
    } else if (block == Block::kNone) {
      throw InputError(where, "data line before any keyword",
                       "start the file with a keyword line such as *HEADING or *NODE");
    }
  }
  JAWSIM_THROW_UNLESS(!element_continues, path + ":" + std::to_string(pending_line),
                      "the file ends inside an element's data (truncated?)",
                      "complete the element's node list");
  JAWSIM_THROW_UNLESS(!tets.empty(), path, "the file has no C3D4 elements",
                      "export the mesh's tetrahedra under '*ELEMENT, TYPE=C3D4'");

  TetMesh mesh;
  mesh.nodes = Eigen::Map<const Eigen::Matrix3Xd>(coordinates.data(), 3,
                                                  static_cast<Eigen::Index>(coordinates.size() / 3));
  mesh.tets.resize(kNodesPerTet, static_cast<Eigen::Index>(tets.size()));
  for (std::size_t e = 0; e < tets.size(); ++e) {
    for (int corner = 0; corner < kNodesPerTet; ++corner) {
      const auto found = node_index_of_id.find(tets[e].node_ids[corner]);
      if (found == node_index_of_id.end()) {
        throw InputError(path + ":" + std::to_string(tets[e].line),
                         "element " + std::to_string(tets[e].element_id) + " refers to node " +
                             std::to_string(tets[e].node_ids[corner]) +
                             ", which no *NODE block defines",
                         "define the node or correct the element");
      }
      mesh.tets(corner, static_cast<Eigen::Index>(e)) = found->second;
    }
  }
  return mesh;
}

void writeAbaqusInp(const TetMesh& mesh, const std::string& path) {
  AtomicFileWriter writer(path);
  std::ostream& out = writer.stream();
  out << "*HEADING\njawsim tet mesh: " << mesh.numNodes() << " nodes, " << mesh.numTets()
      << " C3D4 elements\n*NODE\n"
      << std::setprecision(17);
  for (int k = 0; k < mesh.numNodes(); ++k) {
    out << k + 1 << ", " << mesh.nodes(0, k) << ", " << mesh.nodes(1, k) << ", "
        << mesh.nodes(2, k) << '\n';
  }
  out << "*ELEMENT, TYPE=C3D4, ELSET=EALL\n";
  for (int e = 0; e < mesh.numTets(); ++e) {
    out << e + 1 << ", " << mesh.tets(0, e) + 1 << ", " << mesh.tets(1, e) + 1 << ", "
        << mesh.tets(2, e) + 1 << ", " << mesh.tets(3, e) + 1 << '\n';
  }
  writer.commit();
}

}  // namespace jawsim::fem
