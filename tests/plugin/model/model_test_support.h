#pragma once
// Shared by the model tests (and the command-line tests): a scratch folder per process, running
// the jawsim executable, a handcrafted model written in m or mm, and the example model of
// docs/model-format.md.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <initializer_list>
#include <string>

namespace jawsim::plugin::model::test {

/// This process's scratch folder (ctest runs test processes in parallel).
inline std::filesystem::path scratchFolder() {
  static const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("jawsim_model_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  return folder;
}

/// What a `jawsim` command printed and how it ended.
struct JawsimCommand {
  int exit_code = -1;     ///< −1 when it did not exit normally
  std::string out, err;   ///< stdout, stderr
  std::string output() const { return out + err; }
};

/// Runs the jawsim executable (JAWSIM_EXECUTABLE) with `arguments` through the shell, capturing
/// stdout and stderr into this process's scratch folder.
inline JawsimCommand runJawsimCommand(const std::string& arguments) {
  const std::filesystem::path out = scratchFolder() / "jawsim_stdout.txt";
  const std::filesystem::path err = scratchFolder() / "jawsim_stderr.txt";
  const std::string command = std::string("\"") + JAWSIM_EXECUTABLE + "\" " + arguments + " >\"" + out.string() +
                              "\" 2>\"" + err.string() + "\"";
  const int status = std::system(command.c_str());
  JawsimCommand result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream out_in(out), err_in(err);
  std::stringstream out_text, err_text;
  out_text << out_in.rdbuf();
  err_text << err_in.rdbuf();
  result.out = out_text.str();
  result.err = err_text.str();
  return result;
}

/// Removes the scratch folder after the last test of the executable.
class RemoveScratchFolder : public ::testing::Environment {
 public:
  void TearDown() override { std::filesystem::remove_all(scratchFolder()); }
};

inline std::filesystem::path writeText(const std::string& name, const std::string& text) {
  const std::filesystem::path path = scratchFolder() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The 1-based line of the first occurrence of `needle` in `text` (0 when absent).
inline int lineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  if (at == std::string::npos) return 0;
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n';
  return line;
}

/// Expects `message` to contain each of `parts`.
inline void expectContains(const std::string& message, std::initializer_list<std::string> parts) {
  for (const std::string& part : parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
  }
}

/// "file:line " of the first line of `text` that contains `needle` (a message's location).
inline std::string at(const std::string& file, const std::string& text, const std::string& needle) {
  return file + ":" + std::to_string(lineOf(text, needle)) + " ";
}

/// Replaces the first occurrence of `from` (which must occur) by `to`.
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in the model text");
  return text.replace(at, from.size(), to);
}

/// A length in metres written in the file's unit.
inline std::string len(double metres, double unit_per_m) {
  std::ostringstream os;
  os.precision(17);
  os << metres * unit_per_m;
  return os.str();
}

inline std::string lens(double x, double y, double z, double unit_per_m) {
  return len(x, unit_per_m) + " " + len(y, unit_per_m) + " " + len(z, unit_per_m);
}

/// The articular surface of the handcrafted model: a 20 mm square at z = 0.004 m of the skull,
/// normals −z (towards the condyle below it), written in the file's unit.
inline std::string fossaObj(double unit_per_m) {
  std::string obj;
  for (const auto& [x, y] : {std::pair{0.035, -0.01}, {0.055, -0.01}, {0.055, 0.01}, {0.035, 0.01}}) {
    obj += "v " + lens(x, y, 0.004, unit_per_m) + "\n";
  }
  return obj + "f 1 3 2\nf 1 4 3\n";
}

/// A handcrafted model with every extension element, identical in SI whatever the unit:
/// `unit` is "m" or "mm"; the mesh file `mesh_name` must be written beside it with fossaObj.
/// The mandible's joint is rotated (rpy 0.1 0 0.2) and offset, the hyoid's rotated about z.
inline std::string handcraftedModel(const std::string& unit, const std::string& mesh_name) {
  const double u = unit == "mm" ? 1000.0 : 1.0;
  return R"(<?xml version="1.0"?>
<robot name="handcrafted">
  <link name="skull"/>
  <link name="mandible">
    <inertial>
      <origin xyz="0.001 -0.05 -0.03" rpy="0 0 0"/>
      <mass value="0.2"/>
      <inertia ixx="2e-4" ixy="1e-6" ixz="0" iyy="1.5e-4" iyz="2e-6" izz="1.2e-4"/>
    </inertial>
  </link>
  <link name="hyoid">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/>
    </inertial>
  </link>
  <joint name="mandible_joint" type="floating">
    <parent link="skull"/>
    <child link="mandible"/>
    <origin xyz="0.001 -0.002 -0.01" rpy="0.1 0 0.2"/>
  </joint>
  <joint name="hyoid_joint" type="fixed">
    <parent link="skull"/>
    <child link="hyoid"/>
    <origin xyz="0 -0.02 -0.08" rpy="0 0 0.3"/>
  </joint>
  <jawsim version="1" length_unit=")" +
         unit + R"(">
    <gravity acceleration_m_per_s2="0 -1 -9.8"/>
    <body_damping body="mandible" linear_Ns_per_m="50" angular_Nms_per_rad="1e-4"/>
    <marker name="upper" body="skull" point=")" +
         lens(0, -0.09, -0.004, u) + R"("/>
    <marker name="lower" body="mandible" point=")" +
         lens(0, -0.09, 0.005, u) + R"("/>
    <interincisal upper="upper" lower="lower"/>
    <muscle name="m1" law="peck" max_force_N="190.4" optimal_length="initial" tendon_ratio="0.5"
            max_length_ratio="1.5" passive_fraction="0.02">
      <origin body="skull" point=")" +
         lens(0.05, -0.04, 0.02, u) + R"("/>
      <insertion body="mandible" point=")" +
         lens(0.045, -0.035, -0.04, u) + R"("/>
    </muscle>
    <muscle name="m2" law="thelen" max_force_N="40" optimal_length=")" +
         len(0.06, u) + R"(" tendon_ratio="0.1" fl_shape="0.5">
      <origin body="hyoid" point=")" +
         lens(0.01, 0, 0, u) + R"("/>
      <insertion body="mandible" point=")" +
         lens(0.01, -0.06, -0.02, u) + R"("/>
    </muscle>
    <muscle name="m3" law="peck" max_force_N="100" optimal_length=")" +
         len(0.05, u) + R"(" tendon_ratio="0" max_length=")" + len(0.08, u) + R"(">
      <origin body="skull" point=")" +
         lens(-0.05, -0.04, 0.02, u) + R"("/>
      <insertion body="mandible" point=")" +
         lens(-0.045, -0.035, -0.04, u) + R"("/>
    </muscle>
    <muscle_group name="g1" members="m3 m1"/>
    <muscle_group name="g2" members="g1 m2 m1"/>
    <ligament name="lig" stiffness_N_per_m="1000" rest_length="initial" slack=")" +
         len(0.001, u) + R"(" toe_strain="0.03">
      <point body="skull" point=")" +
         lens(0.04, -0.01, 0, u) + R"("/>
      <point body="mandible" point=")" +
         lens(0.042, -0.012, -0.01, u) + R"("/>
      <point body="mandible" point=")" +
         lens(0.04, -0.01, -0.02, u) + R"("/>
      <wrap_cylinder body="mandible" center=")" +
         lens(0.045, 0, 0, u) + R"(" axis="0 0 2" radius=")" + len(0.003, u) + R"("/>
    </ligament>
    <ligament name="lig_given" stiffness_N_per_m="500" rest_length=")" +
         len(0.02, u) + R"(">
      <point body="skull" point=")" +
         lens(-0.04, -0.01, 0, u) + R"("/>
      <point body="mandible" point=")" +
         lens(-0.04, -0.01, -0.02, u) + R"("/>
    </ligament>
    <tmj_contact name="tmj_left" side="left" stiffness="1e6" exponent="1.5" dissipation_s_per_m="0.2">
      <condyle body="mandible" center=")" +
         lens(0.045, 0, 0, u) + R"(" radius=")" + len(0.005, u) + R"("/>
      <articular_surface body="skull" mesh=")" +
         mesh_name + R"("/>
    </tmj_contact>
    <bite_plane name="incisors" stiffness="1e5">
      <point body="mandible" point=")" +
         lens(0, -0.09, 0.005, u) + R"("/>
      <plane body="skull" point=")" +
         lens(0, -0.09, -0.004, u) + R"(" normal="0 0 -3"/>
    </bite_plane>
  </jawsim>
</robot>
)";
}

/// Writes the handcrafted model (and its mesh) as `name` in `unit`; returns the URDF path.
inline std::filesystem::path writeHandcraftedModel(const std::string& name, const std::string& unit) {
  const std::string mesh = name + "_fossa.obj";
  writeText(mesh, fossaObj(unit == "mm" ? 1000.0 : 1.0));
  return writeText(name + ".urdf", handcraftedModel(unit, mesh));
}

/// The content of the fenced block whose info string is exactly `info` (e.g. "xml model-example").
inline std::string extractFencedBlock(const std::string& markdown, const std::string& info) {
  const std::string open = "```" + info + "\n";
  const std::size_t begin = markdown.find(open);
  if (begin == std::string::npos) return "";
  const std::size_t body = begin + open.size();
  const std::size_t end = markdown.find("\n```", body);
  if (end == std::string::npos) return "";
  return markdown.substr(body, end - body + 1);
}

}  // namespace jawsim::plugin::model::test
