#pragma once
// Helpers for the .feb tests: writing FEBio 4.0 problem text from a tet mesh, finding the line
// of a piece of text, and the uncoupled Mooney-Rivlin closed form (independent of the library).

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tet_mesh.h"

namespace feb_test {

/// One tet with FEBio node ids 7, 3, 12, 5 (out of order, with gaps) and element id 42.
inline constexpr const char* kSingleTetMesh =
    "    <Nodes name=\"tet\">\n"
    "      <node id=\"7\">0,0,0</node>\n      <node id=\"3\">1,0,0</node>\n"
    "      <node id=\"12\">0,1,0</node>\n      <node id=\"5\">0,0,1</node>\n"
    "    </Nodes>\n"
    "    <Elements type=\"tet4\" name=\"part\">\n      <elem id=\"42\">7,3,12,5</elem>\n    </Elements>\n";

inline std::filesystem::path freshFolder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("jawsim_feb_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

/// The 1-based line on which `needle` first occurs in `text` (throws when absent).
inline int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) throw std::runtime_error("'" + needle + "' is not in the text");
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

/// The pieces of a .feb file; each is the inner XML of its section ("" leaves it out).
struct FebSections {
  std::string control = "    <analysis>STATIC</analysis>\n    <time_steps>5</time_steps>\n"
                        "    <step_size>0.2</step_size>\n"
                        "    <solver type=\"solid\">\n      <dtol>1e-9</dtol>\n      <etol>1e-12</etol>\n"
                        "      <rtol>0</rtol>\n      <max_refs>25</max_refs>\n    </solver>\n";
  std::string material =
      "    <material id=\"1\" name=\"rubber\" type=\"Mooney-Rivlin\">\n      <c1>1</c1>\n      <c2>0.5</c2>\n"
      "      <k>1000</k>\n    </material>\n";
  std::string mesh;  ///< <Nodes>, <Elements>, <NodeSet>, <Surface>
  std::string domains = "    <SolidDomain name=\"part\" mat=\"rubber\"/>\n";
  std::string boundary;
  std::string loads;
  std::string load_data =
      "    <load_controller id=\"1\" type=\"loadcurve\">\n      <interpolate>LINEAR</interpolate>\n"
      "      <points>\n        <pt>0,0</pt>\n        <pt>1,1</pt>\n      </points>\n    </load_controller>\n";
  std::string output;
};

inline std::string febText(const FebSections& s) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<febio_spec version=\"4.0\">\n"
     << "  <Module type=\"solid\"/>\n  <Control>\n" << s.control << "  </Control>\n"
     << "  <Material>\n" << s.material << "  </Material>\n  <Mesh>\n" << s.mesh << "  </Mesh>\n"
     << "  <MeshDomains>\n" << s.domains << "  </MeshDomains>\n";
  if (!s.boundary.empty()) os << "  <Boundary>\n" << s.boundary << "  </Boundary>\n";
  if (!s.loads.empty()) os << "  <Loads>\n" << s.loads << "  </Loads>\n";
  if (!s.load_data.empty()) os << "  <LoadData>\n" << s.load_data << "  </LoadData>\n";
  if (!s.output.empty()) os << "  <Output>\n" << s.output << "  </Output>\n";
  os << "</febio_spec>\n";
  return os.str();
}

/// <Nodes> and <Elements type="tet4" name="part"> of `mesh`, ids n + 1 and e + 1.
inline std::string meshXml(const jawsim::fem::TetMesh& mesh) {
  std::ostringstream os;
  os.precision(17);
  os << "    <Nodes name=\"all\">\n";
  for (int n = 0; n < mesh.numNodes(); ++n) {
    os << "      <node id=\"" << n + 1 << "\">" << mesh.nodes(0, n) << "," << mesh.nodes(1, n) << ","
       << mesh.nodes(2, n) << "</node>\n";
  }
  os << "    </Nodes>\n    <Elements type=\"tet4\" name=\"part\">\n";
  for (int e = 0; e < mesh.numTets(); ++e) {
    os << "      <elem id=\"" << e + 1 << "\">" << mesh.tets(0, e) + 1 << "," << mesh.tets(1, e) + 1 << ","
       << mesh.tets(2, e) + 1 << "," << mesh.tets(3, e) + 1 << "</elem>\n";
  }
  os << "    </Elements>\n";
  return os.str();
}

/// A <NodeSet> of the nodes (ids n + 1) whose rest position satisfies `select`.
inline std::string nodeSetXml(const std::string& name, const jawsim::fem::TetMesh& mesh,
                              const std::function<bool(const Eigen::Vector3d&)>& select,
                              bool as_children = true) {
  std::ostringstream os;
  os << "    <NodeSet name=\"" << name << "\">";
  std::string list;
  for (int n = 0; n < mesh.numNodes(); ++n) {
    if (!select(mesh.nodes.col(n))) continue;
    if (as_children) {
      os << "<n id=\"" << n + 1 << "\"/>";
    } else {
      list += (list.empty() ? "" : ",") + std::to_string(n + 1);
    }
  }
  os << list << "</NodeSet>\n";
  return os.str();
}

/// The 0-based indices of the nodes satisfying `select`, space-separated (jawsim XML <nodes>).
inline std::string indexList(const jawsim::fem::TetMesh& mesh, const std::function<bool(const Eigen::Vector3d&)>& select) {
  std::string list;
  for (int n = 0; n < mesh.numNodes(); ++n) {
    if (select(mesh.nodes.col(n))) list += (list.empty() ? "" : " ") + std::to_string(n);
  }
  return list;
}

/// Cauchy stress of the uncoupled Mooney-Rivlin solid, U = k/2 (ln J)², for the principal
/// stretches (a, a, lambda): returns (σ_lateral, σ_axial).
inline Eigen::Vector2d mooneyRivlinPrincipalStress(double c1, double c2, double k, double a, double lambda) {
  const double J = a * a * lambda;
  const double s = std::pow(J, -2.0 / 3.0);
  const Eigen::Vector3d b(s * a * a, s * a * a, s * lambda * lambda);  // eigenvalues of B̃
  const double I1 = b.sum();
  Eigen::Vector3d t;
  for (int i = 0; i < 3; ++i) t[i] = (c1 + c2 * I1) * b[i] - c2 * b[i] * b[i];
  const Eigen::Vector3d dev = (2.0 / J) * (t.array() - t.sum() / 3.0).matrix();
  const double p = k * std::log(J) / J;
  return Eigen::Vector2d(dev[0] + p, dev[2] + p);
}

/// Uniaxial stress along z at stretch lambda: the lateral stretch from σ_lateral = 0 (bisection),
/// then σ_axial. Returns (lateral stretch, σzz).
inline Eigen::Vector2d mooneyRivlinUniaxial(double c1, double c2, double k, double lambda) {
  double lo = 0.3, hi = 1.0;  // σ_lateral(lo) < 0 < σ_lateral(hi) for lambda > 1
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mooneyRivlinPrincipalStress(c1, c2, k, mid, lambda)[0] < 0 ? lo : hi) = mid;
  }
  const double a = 0.5 * (lo + hi);
  return Eigen::Vector2d(a, mooneyRivlinPrincipalStress(c1, c2, k, a, lambda)[1]);
}

/// One block of an FEBio logfile.
struct LogBlock {
  int step = -1;
  double time = 0;
  std::string data;
  std::vector<int> ids;
  std::vector<std::vector<double>> values;
};

/// Parses FEBio's logfile layout strictly (as an FEBio post-processing script would): header
/// lines "*Step  = n", "*Time  = t", "*Data  = label", then "id<delim>v<delim>v..." rows.
inline std::vector<LogBlock> parseFebioLog(const std::string& text, char delimiter) {
  std::vector<LogBlock> blocks;
  std::istringstream in(text);
  std::string line;
  auto header = [&](const std::string& key) {
    const std::string prefix = "*" + key + "  = ";
    if (!std::getline(in, line) || line.rfind(prefix, 0) != 0) {
      throw std::runtime_error("expected '" + prefix + "...', got '" + line + "'");
    }
    return line.substr(prefix.size());
  };
  while (in.peek() != EOF) {
    if (in.peek() == '*') {
      LogBlock block;
      block.step = std::stoi(header("Step"));
      block.time = std::stod(header("Time"));
      block.data = header("Data");
      blocks.push_back(block);
      continue;
    }
    if (!std::getline(in, line)) break;
    if (blocks.empty()) throw std::runtime_error("data before the first *Step header: " + line);
    std::vector<std::string> fields;
    std::string field;
    std::istringstream row(line);
    while (std::getline(row, field, delimiter)) fields.push_back(field);
    if (fields.size() < 2) throw std::runtime_error("row without values: '" + line + "'");
    blocks.back().ids.push_back(std::stoi(fields[0]));
    std::vector<double> values;
    for (std::size_t i = 1; i < fields.size(); ++i) {
      std::size_t used = 0;
      values.push_back(std::stod(fields[i], &used));
      if (used != fields[i].size()) throw std::runtime_error("bad number '" + fields[i] + "'");
    }
    blocks.back().values.push_back(values);
  }
  return blocks;
}

}  // namespace feb_test
