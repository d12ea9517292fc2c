// The fem_jaw conversion: the generated URDFs (parsed here with TinyXML2, independently of the
// model loader) against model.yaml, the TMJ articular surfaces against the condyles, the disk
// model (also loaded through the model loader: disks meshed by TetGen, layers, ligaments), the
// atomic write, and `jawsim convert` end to end. Skipped without the shared data.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <tinyxml2.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/geometry/triangle_bvh.h"
#include "jawsim/fem_disk/io/obj_io.h"
#include "jawsim/fem_disk/mesh/mass_properties.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"
#include "jawsim/plugin/convert/fem_jaw_converter.h"
#include "jawsim/plugin/convert/yaml_subset.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/model/model_summary.h"

namespace jawsim::plugin::convert {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

/// The right condyle centre the converter places: the left one's offset (ltmj from the left
/// condylar cartilage's vertex centroid) mirrored in x and added to the right centroid; the
/// centroids are model.yaml's frame origins of the cartilage bodies.
Vector3d expectedRightCondyle(const jawsim::plugin::convert::YamlNode& yaml) {
  const auto& origins = yaml.at("load_transforms").at("translate_frame").at("frame_origins_world");
  const Vector3d left = origins.at("mandible_cartilage_left").at("origin").asVector3();
  const Vector3d right = origins.at("mandible_cartilage_right").at("origin").asVector3();
  Vector3d offset = yaml.at("markers").at("jaw_fixed_markers").at("ltmj_world").asVector3() - left;
  offset.x() = -offset.x();
  return right + offset;
}

const fs::path kData = fs::path(JAWSIM_SHARED_DIR) / "anatomy/fem_jaw";
const fs::path kScratch = fs::temp_directory_path() / ("jawsim_convert_test_" + std::to_string(::getpid()));

class RemoveScratch : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(kScratch); }
};
[[maybe_unused]] ::testing::Environment* const kCleanup = ::testing::AddGlobalTestEnvironment(new RemoveScratch);

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Vector3d parseVector(const char* text) {
  std::istringstream in(text ? text : "");
  Vector3d v;
  in >> v.x() >> v.y() >> v.z();
  EXPECT_TRUE(in && (in >> std::ws).eof()) << "not 3 numbers: '" << (text ? text : "(null)") << "'";
  return v;
}

double attributeDouble(const tinyxml2::XMLElement* e, const char* name) {
  double value = NAN;
  EXPECT_EQ(e->QueryDoubleAttribute(name, &value), tinyxml2::XML_SUCCESS) << e->Name() << " " << name;
  return value;
}

/// The conversion of the shared data set, done once per process into a scratch folder.
struct Converted {
  fs::path out_dir;
  FemJawConversionReport report;
  tinyxml2::XMLDocument urdf;       // fem_jaw_rigid.urdf (the rigid TMJ)
  tinyxml2::XMLDocument disk_urdf;  // fem_jaw.urdf (the FEM disks)
  YamlNode yaml;
  std::map<std::string, Vector3d> body_origin_mm;  // link → origin in the world frame

  const tinyxml2::XMLElement* jawsim() const { return urdf.RootElement()->FirstChildElement("jawsim"); }
  const tinyxml2::XMLElement* diskJawsim() const { return disk_urdf.RootElement()->FirstChildElement("jawsim"); }
  Vector3d toWorld(const tinyxml2::XMLElement* e, const char* point_attribute = "point") const {
    return body_origin_mm.at(e->Attribute("body")) + parseVector(e->Attribute(point_attribute));
  }
};

const Converted& converted() {
  static Converted* result = [] {
    auto* c = new Converted;
    c->out_dir = kScratch / "model";
    c->report = convertFemJaw(kData, c->out_dir);
    EXPECT_EQ(c->urdf.LoadFile(c->report.rigid_urdf_path.c_str()), tinyxml2::XML_SUCCESS);
    EXPECT_EQ(c->disk_urdf.LoadFile(c->report.urdf_path.c_str()), tinyxml2::XML_SUCCESS);
    c->yaml = readYamlFile(kData / "model.yaml");
    c->body_origin_mm["skull"] = Vector3d::Zero();
    for (const tinyxml2::XMLElement* joint = c->urdf.RootElement()->FirstChildElement("joint"); joint;
         joint = joint->NextSiblingElement("joint")) {
      c->body_origin_mm[joint->FirstChildElement("child")->Attribute("link")] =
          1000.0 * parseVector(joint->FirstChildElement("origin")->Attribute("xyz"));
    }
    return c;
  }();
  return *result;
}

#define SKIP_WITHOUT_DATA()                                                             \
  if (!fs::exists(kData / "model.yaml")) GTEST_SKIP() << "shared data absent: " << kData

int countChildren(const tinyxml2::XMLElement* parent, const char* name) {
  int n = 0;
  for (const tinyxml2::XMLElement* e = parent->FirstChildElement(name); e; e = e->NextSiblingElement(name)) ++n;
  return n;
}

TEST(FemJawConverter, LinksJointsAndCounts) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  const tinyxml2::XMLElement* robot = c.urdf.RootElement();
  EXPECT_STREQ(robot->Name(), "robot");
  EXPECT_EQ(countChildren(robot, "link"), 3);
  std::map<std::string, std::string> joint_type;
  for (const tinyxml2::XMLElement* joint = robot->FirstChildElement("joint"); joint;
       joint = joint->NextSiblingElement("joint")) {
    EXPECT_STREQ(joint->FirstChildElement("parent")->Attribute("link"), "skull");
    EXPECT_STREQ(joint->FirstChildElement("origin")->Attribute("rpy"), "0 0 0");
    joint_type[joint->FirstChildElement("child")->Attribute("link")] = joint->Attribute("type");
  }
  EXPECT_EQ(joint_type.at("mandible"), "floating");
  EXPECT_EQ(joint_type.at("hyoid"), "fixed");
  EXPECT_LT((c.body_origin_mm.at("mandible") - Vector3d(4.49293, -49.2765, -46.699)).norm(), 1e-9);
  // The hyoid frame is the shifted one: vertex centroid + (0, 7, −7).
  EXPECT_LT((c.body_origin_mm.at("hyoid") - (Vector3d(6.292288, -36.315105, -86.141151) + Vector3d(0, 7, -7))).norm(),
            1e-9);

  const tinyxml2::XMLElement* ext = c.jawsim();
  ASSERT_NE(ext, nullptr);
  EXPECT_STREQ(ext->Attribute("length_unit"), "mm");
  EXPECT_STREQ(ext->Attribute("version"), "1");
  EXPECT_EQ(countChildren(ext, "muscle"), 24);
  EXPECT_EQ(countChildren(ext, "tmj_contact"), 2);
  EXPECT_EQ(countChildren(ext, "bite_plane"), 9);
  EXPECT_EQ(countChildren(ext, "ligament"), 2);
  EXPECT_EQ(countChildren(ext, "muscle_group"), 8 * 3 + 2);
  EXPECT_EQ(c.report.num_muscles, 24);
  EXPECT_LT((parseVector(ext->FirstChildElement("gravity")->Attribute("acceleration_m_per_s2")) - Vector3d(0, 0, -9.8))
                .norm(),
            1e-12);
  const tinyxml2::XMLElement* damping = ext->FirstChildElement("body_damping");
  EXPECT_STREQ(damping->Attribute("body"), "mandible");
  EXPECT_DOUBLE_EQ(attributeDouble(damping, "linear_Ns_per_m"), 50.0);
  EXPECT_DOUBLE_EQ(attributeDouble(damping, "angular_Nms_per_rad"), 1e-4);
  // Every mesh the URDF names exists.
  for (const std::string name : {"mandible_anterior_body", "hyoid", "cartilage_mandible_left", "cartilage_skull_right",
                                  "tmj_articular_left", "tmj_articular_right"}) {
    EXPECT_TRUE(fs::exists(c.out_dir / "meshes" / (name + ".obj"))) << name;
  }
}

TEST(FemJawConverter, HeaderNamesSourceAndLicense) {
  SKIP_WITHOUT_DATA();
  const std::string text = readText(converted().report.urdf_path);
  const std::string header = text.substr(0, text.find("<robot"));
  for (const char* needle : {"amir-abdi/artisynth-rl", "Sagl", "Hannam", "MIT", "estimate"}) {
    EXPECT_NE(header.find(needle), std::string::npos) << needle;
  }
}

TEST(FemJawConverter, MusclePointsAndLengthsMatchModelYaml) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  const YamlNode& list = c.yaml.at("muscles").at("list");
  int checked = 0;
  for (const tinyxml2::XMLElement* m = c.jawsim()->FirstChildElement("muscle"); m; m = m->NextSiblingElement("muscle")) {
    const YamlNode& data = list.findItemWith("name", m->Attribute("name"));
    EXPECT_STREQ(m->Attribute("law"), "peck");
    EXPECT_STREQ(m->Attribute("optimal_length"), "initial");
    EXPECT_DOUBLE_EQ(attributeDouble(m, "passive_fraction"), 0.015);
    EXPECT_NEAR(attributeDouble(m, "max_force_N"), data.at("fmax_N").asDouble(), 1e-9);
    EXPECT_NEAR(attributeDouble(m, "tendon_ratio"), data.at("tendon_ratio").asDouble(), 1e-12);
    const tinyxml2::XMLElement* origin = m->FirstChildElement("origin");
    const tinyxml2::XMLElement* insertion = m->FirstChildElement("insertion");
    const std::map<std::string, std::string> link_of = {{"skull", "skull"}, {"jaw", "mandible"}, {"hyoid", "hyoid"}};
    EXPECT_EQ(std::string(origin->Attribute("body")), link_of.at(data.at("origin_body").asString()));
    EXPECT_EQ(std::string(insertion->Attribute("body")), link_of.at(data.at("insertion_body").asString()));
    const Vector3d p_origin = c.toWorld(origin), p_insertion = c.toWorld(insertion);
    EXPECT_LT((p_origin - data.at("origin_world").asVector3()).norm(), 1e-6) << m->Attribute("name");
    EXPECT_LT((p_insertion - data.at("insertion_world").asVector3()).norm(), 1e-6) << m->Attribute("name");
    // optimal_length="initial" resolves to the initial length: the lineage's lopt.
    const double lopt = (p_origin - p_insertion).norm();
    EXPECT_NEAR(lopt, data.at("lopt").asDouble(), 1e-3) << m->Attribute("name");
    EXPECT_NEAR(lopt * attributeDouble(m, "max_length_ratio"), data.at("lmax").asDouble(), 1e-3) << m->Attribute("name");
    if (data.has("insertion_jaw_local")) {
      EXPECT_LT((parseVector(insertion->Attribute("point")) - data.at("insertion_jaw_local").asVector3()).norm(), 1e-4);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 24);
}

/// The muscles a group expands to (groups nest).
std::set<std::string> expand(const std::map<std::string, std::vector<std::string>>& groups, const std::string& name) {
  const auto found = groups.find(name);
  if (found == groups.end()) return {name};
  std::set<std::string> muscles;
  for (const std::string& member : found->second) {
    const std::set<std::string> sub = expand(groups, member);
    muscles.insert(sub.begin(), sub.end());
  }
  return muscles;
}

TEST(FemJawConverter, MuscleGroupsResolveInOrder) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  std::set<std::string> muscles;
  for (const tinyxml2::XMLElement* m = c.jawsim()->FirstChildElement("muscle"); m; m = m->NextSiblingElement("muscle")) {
    muscles.insert(m->Attribute("name"));
  }
  std::map<std::string, std::vector<std::string>> groups;
  for (const tinyxml2::XMLElement* g = c.jawsim()->FirstChildElement("muscle_group"); g;
       g = g->NextSiblingElement("muscle_group")) {
    std::istringstream members(g->Attribute("members"));
    std::vector<std::string>& list = groups[g->Attribute("name")];
    for (std::string member; members >> member;) {
      EXPECT_TRUE(muscles.count(member) || groups.count(member)) << g->Attribute("name") << ": " << member;
      list.push_back(member);
    }
  }
  const auto sided = [](const std::vector<std::string>& suffixes) {
    std::set<std::string> names;
    for (const std::string& s : suffixes) names.insert({"l" + s, "r" + s});
    return names;
  };
  EXPECT_EQ(expand(groups, "closers"), sided({"at", "mt", "pt", "dm", "sm", "mp"}));
  EXPECT_EQ(expand(groups, "openers"), sided({"ad", "am", "pm", "gh", "ip", "sp"}));
  EXPECT_EQ(expand(groups, "lopen"), (std::set<std::string>{"lad", "lam", "lpm", "lgh", "lip", "lsp"}));
  EXPECT_EQ(expand(groups, "bi_t"), sided({"at", "mt", "pt"}));
}

TEST(FemJawConverter, MarkersSitAtTheirWorldPoints) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  std::map<std::string, const tinyxml2::XMLElement*> markers;
  for (const tinyxml2::XMLElement* m = c.jawsim()->FirstChildElement("marker"); m; m = m->NextSiblingElement("marker")) {
    EXPECT_TRUE(markers.emplace(m->Attribute("name"), m).second) << "duplicate " << m->Attribute("name");
  }
  const YamlNode& data = c.yaml.at("markers");
  const auto expectAt = [&](const std::string& name, const std::string& body, const Vector3d& world) {
    ASSERT_TRUE(markers.count(name)) << name;
    EXPECT_EQ(std::string(markers.at(name)->Attribute("body")), body) << name;
    EXPECT_LT((c.toWorld(markers.at(name)) - world).norm(), 1e-6) << name;
  };
  const Vector3d lower = data.at("jaw_points").at("points").findItemWith("name", "lowerincisor").at("world").asVector3();
  expectAt("lower_incisor", "mandible", lower);
  expectAt("upper_incisor", "skull", lower);  // the gap is measured from the closed pose
  for (const char* tooth : {"c_r", "m6_r", "pm5_r", "pm4_r"}) {
    expectAt(tooth, "mandible", data.at("jaw_points").at("points").findItemWith("name", tooth).at("world").asVector3());
  }
  expectAt("condyle_left", "mandible", data.at("jaw_fixed_markers").at("ltmj_world").asVector3());
  expectAt("condyle_right", "mandible", expectedRightCondyle(c.yaml));
  for (const YamlNode& ligament : c.yaml.at("ligaments").at("list").getItems()) {
    const YamlNode& marker = ligament.at("bone_marker");
    expectAt(marker.at("name").asString(), marker.at("bone").asString() == "jaw" ? "mandible" : "skull",
             marker.at("world").asVector3());
  }
  for (const char* name : {"jaw_ligament_l", "skull_ligament_l", "lat_caps_l", "med_caps_l", "jaw_ligament_r",
                           "skull_ligament_r", "lat_caps_r", "med_caps_r"}) {
    EXPECT_TRUE(markers.count(name)) << name;
  }
  const tinyxml2::XMLElement* incisal = c.jawsim()->FirstChildElement("interincisal");
  EXPECT_STREQ(incisal->Attribute("upper"), "upper_incisor");
  EXPECT_STREQ(incisal->Attribute("lower"), "lower_incisor");
  const tinyxml2::XMLElement* condyles = c.jawsim()->FirstChildElement("condyle_markers");
  EXPECT_STREQ(condyles->Attribute("left"), "condyle_left");
  EXPECT_STREQ(condyles->Attribute("right"), "condyle_right");
}

TEST(FemJawConverter, BitePlanesStartAtTheirToothPointsAndMirror) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  std::map<std::string, std::pair<Vector3d, Vector3d>> plane_of;  // name → (jaw point in G, normal)
  for (const tinyxml2::XMLElement* b = c.jawsim()->FirstChildElement("bite_plane"); b;
       b = b->NextSiblingElement("bite_plane")) {
    EXPECT_DOUBLE_EQ(attributeDouble(b, "stiffness"), 2e6);
    EXPECT_DOUBLE_EQ(attributeDouble(b, "exponent"), 1.0);
    EXPECT_DOUBLE_EQ(attributeDouble(b, "dissipation_s_per_m"), 2.0);
    const tinyxml2::XMLElement* point = b->FirstChildElement("point");
    const tinyxml2::XMLElement* plane = b->FirstChildElement("plane");
    EXPECT_STREQ(point->Attribute("body"), "mandible");
    EXPECT_STREQ(plane->Attribute("body"), "skull");
    const Vector3d p_jaw_G = c.toWorld(point);
    const Vector3d normal = parseVector(plane->Attribute("normal"));
    EXPECT_NEAR(normal.norm(), 1.0, 1e-8);
    EXPECT_LT(normal.z(), 0) << "normals point down: the jaw may open, not close through the plane";
    // At the initial pose the jaw point lies on its plane (the lineage builds them so).
    EXPECT_NEAR((p_jaw_G - c.toWorld(plane)).dot(normal), 0.0, 1e-4) << b->Attribute("name");
    plane_of[b->Attribute("name")] = {p_jaw_G, normal};
  }
  for (const YamlNode& plane : c.yaml.at("constraints").at("bite_planes").at("planes").getItems()) {
    const std::string name = plane.at("name").asString();
    ASSERT_TRUE(plane_of.count(name)) << name;
    EXPECT_LT((plane_of.at(name).first - plane.at("point_world").asVector3()).norm(), 1e-6);
    EXPECT_LT((plane_of.at(name).second - plane.at("normal_world").asVector3()).norm(), 1e-9);
  }
  // Mirrors about the midsagittal plane x = 4.49293 mm.
  const double midline = 4.49293;
  for (const char* name : {"Brux_M6", "Brux_C", "Brux_PM5", "Brux_PM4"}) {
    const std::string right = std::string(name) + "_right";
    ASSERT_TRUE(plane_of.count(right)) << right;
    const Vector3d& p = plane_of.at(name).first;
    const Vector3d& q = plane_of.at(right).first;
    EXPECT_NEAR(q.x(), 2 * midline - p.x(), 1e-6);
    EXPECT_NEAR(q.y(), p.y(), 1e-9);
    EXPECT_LT(q.x(), midline) << "the mirror is on the subject's right";
    const Vector3d& n = plane_of.at(name).second;
    EXPECT_LT((plane_of.at(right).second - Vector3d(-n.x(), n.y(), n.z())).norm(), 1e-12);
  }
}

TEST(FemJawConverter, CapsuleLigamentsLoopFromTheSkull) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  const YamlNode& capsule_points = c.yaml.at("markers").at("capsule_points").at("points");
  for (const tinyxml2::XMLElement* l = c.jawsim()->FirstChildElement("ligament"); l; l = l->NextSiblingElement("ligament")) {
    EXPECT_DOUBLE_EQ(attributeDouble(l, "stiffness_N_per_m"), 2450.0);
    EXPECT_STREQ(l->Attribute("rest_length"), "initial");
    EXPECT_DOUBLE_EQ(attributeDouble(l, "slack"), 7.5);
    const char p = std::string(l->Attribute("name")) == "capsule_left" ? 'l' : 'r';
    const char* order[] = {"CapsulePosterior", "TmjOuterPosterior", "TmjOuterAnterior", "TmjInnerAnterior",
                           "TmjInnerPosterior", "CapsulePosterior"};
    int k = 0;
    for (const tinyxml2::XMLElement* point = l->FirstChildElement("point"); point;
         point = point->NextSiblingElement("point"), ++k) {
      ASSERT_LT(k, 6);
      const YamlNode& data = capsule_points.findItemWith("name", std::string(1, p) + order[k]);
      EXPECT_EQ(std::string(point->Attribute("body")), data.at("body").asString() == "jaw" ? "mandible" : "skull");
      EXPECT_LT((c.toWorld(point) - data.at("world").asVector3()).norm(), 1e-6);
    }
    EXPECT_EQ(k, 6);
  }
}

/// The generalised winding number of a closed surface about `p` (1 inside, 0 outside): the sum
/// of the triangles' solid angles (Van Oosterom & Strackee 1983) over 4π.
double windingNumber(const fem::TriMesh& surface, const Vector3d& p) {
  double total = 0;
  for (int t = 0; t < surface.numTriangles(); ++t) {
    const Vector3d a = surface.vertices.col(surface.triangles(0, t)) - p;
    const Vector3d b = surface.vertices.col(surface.triangles(1, t)) - p;
    const Vector3d d = surface.vertices.col(surface.triangles(2, t)) - p;
    const double la = a.norm(), lb = b.norm(), ld = d.norm();
    total += 2 * std::atan2(a.dot(b.cross(d)), la * lb * ld + a.dot(b) * ld + a.dot(d) * lb + b.dot(d) * la);
  }
  return total / (4 * M_PI);
}

TEST(FemJawConverter, ArticularSurfacesFaceTheCondylesWhichJustTouchThem) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  for (const tinyxml2::XMLElement* t = c.jawsim()->FirstChildElement("tmj_contact"); t;
       t = t->NextSiblingElement("tmj_contact")) {
    const std::string side = t->Attribute("side");
    const tinyxml2::XMLElement* condyle = t->FirstChildElement("condyle");
    const tinyxml2::XMLElement* surface = t->FirstChildElement("articular_surface");
    EXPECT_STREQ(condyle->Attribute("body"), "mandible");
    EXPECT_STREQ(surface->Attribute("body"), "skull");
    // A pressure law for the distributed TMJ contact (Pa/m), not the bite planes' N/m.
    EXPECT_DOUBLE_EQ(attributeDouble(t, "stiffness"), 2e10);
    EXPECT_DOUBLE_EQ(attributeDouble(t, "exponent"), 1.0);
    EXPECT_DOUBLE_EQ(attributeDouble(t, "dissipation_s_per_m"), 2.0);
    const Vector3d center = c.toWorld(condyle, "center");
    const Vector3d expected = side == "left"
                                  ? c.yaml.at("markers").at("jaw_fixed_markers").at("ltmj_world").asVector3()
                                  : expectedRightCondyle(c.yaml);
    EXPECT_LT((center - expected).norm(), 1e-5);
    const double radius = attributeDouble(condyle, "radius");
    EXPECT_GT(radius, 2.0) << side;
    EXPECT_LT(radius, 10.0) << side;

    // The articular face as written: skull frame = world, mm.
    const fem::TriMesh face = fem::readObj((c.out_dir / surface->Attribute("mesh")).string());
    const fem::TriangleBvh bvh(face);
    const fem::TriangleBvh::ClosestPoint closest = bvh.findClosestPoint(center);
    // radius = the distance at the initial pose: the condyle starts just touching.
    EXPECT_NEAR(closest.distance, radius, 1e-6) << side;
    // Normals toward the condyle: at the contact point, and over the surface (area-weighted).
    const auto normalOf = [&](int tri) {
      const Vector3d a = face.vertices.col(face.triangles(0, tri)), b = face.vertices.col(face.triangles(1, tri)),
                     d = face.vertices.col(face.triangles(2, tri));
      return Vector3d((b - a).cross(d - a));
    };
    EXPECT_GT((center - closest.point).dot(normalOf(closest.triangle).normalized()), 0.99 * radius) << side;
    // Over the whole face: the area-weighted mean normal points toward the condyle, and most of
    // the area faces it (measured: 95 % left, 86 % right, whose condyle centre sits closer).
    double facing_area = 0, total_area = 0;
    Vector3d mean_normal = Vector3d::Zero(), mean_point = Vector3d::Zero();
    for (int tri = 0; tri < face.numTriangles(); ++tri) {
      const Vector3d n2a = normalOf(tri);
      const Vector3d centroid = (face.vertices.col(face.triangles(0, tri)) + face.vertices.col(face.triangles(1, tri)) +
                                 face.vertices.col(face.triangles(2, tri))) / 3;
      total_area += 0.5 * n2a.norm();
      mean_normal += 0.5 * n2a;
      mean_point += 0.5 * n2a.norm() * centroid;
      if ((center - centroid).dot(n2a) > 0) facing_area += 0.5 * n2a.norm();
    }
    mean_point /= total_area;
    std::printf("%s: radius %.4f mm, articular area %.1f mm^2, %.1f %% facing the condyle centre\n", side.c_str(), radius,
                total_area, 100 * facing_area / total_area);
    EXPECT_GT(facing_area, 0.8 * total_area) << side;
    EXPECT_GT((center - mean_point).normalized().dot(mean_normal.normalized()), 0.5) << side;
    // Independently of the condyle: the normals point out of the cartilage layer. Just behind a
    // triangle (−0.1 mm, a quarter of the 0.4 mm layer) lies inside the shell, just in front
    // (+0.1 mm) outside: generalised winding numbers against the rotated shell.
    fem::TriMesh shell_G = fem::readObj((kData / ("cartilage_skull_" + side + ".obj")).string());
    shell_G.vertices = c.yaml.at("load_transforms").at("amira_rotation").at("matrix_row_major").asMatrix3() *
                       shell_G.vertices;
    int samples = 0, behind_inside = 0, front_outside = 0;
    for (int tri = 0; tri < face.numTriangles(); tri += 37) {
      const Vector3d n = normalOf(tri).normalized();
      const Vector3d centroid = (face.vertices.col(face.triangles(0, tri)) + face.vertices.col(face.triangles(1, tri)) +
                                 face.vertices.col(face.triangles(2, tri))) / 3;
      ++samples;
      behind_inside += windingNumber(shell_G, centroid - 0.1 * n) > 0.5;
      front_outside += windingNumber(shell_G, centroid + 0.1 * n) < 0.5;
    }
    std::printf("%s: %d samples, %.1f %% inside behind, %.1f %% outside in front\n", side.c_str(), samples,
                100.0 * behind_inside / samples, 100.0 * front_outside / samples);
    EXPECT_GT(behind_inside, 0.95 * samples) << side;
    EXPECT_GT(front_outside, 0.95 * samples) << side;
    // The face is one of the shell's two sides: about half its area (the rest is the bone side and rim).
    const fem::TriMesh shell = fem::readObj((kData / ("cartilage_skull_" + side + ".obj")).string());
    const double shell_area = fem::calcSurfaceArea(shell);
    EXPECT_GT(total_area, 0.35 * shell_area) << side;
    EXPECT_LT(total_area, 0.55 * shell_area) << side;
  }
}

TEST(FemJawConverter, MandibleInertiaIsTheEstimate) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  const tinyxml2::XMLElement* inertial = nullptr;
  for (const tinyxml2::XMLElement* link = c.urdf.RootElement()->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    if (std::string(link->Attribute("name")) == "mandible") inertial = link->FirstChildElement("inertial");
  }
  ASSERT_NE(inertial, nullptr);
  EXPECT_DOUBLE_EQ(attributeDouble(inertial->FirstChildElement("mass"), "value"), 0.2);
  EXPECT_STREQ(inertial->FirstChildElement("origin")->Attribute("rpy"), "0 0 0");
  const MandibleInertiaEstimate expected = estimateMandibleInertia(readFemJawMandibleGeometry(kData), {});
  const Vector3d com_m = parseVector(inertial->FirstChildElement("origin")->Attribute("xyz"));
  EXPECT_LT((1000 * com_m + c.body_origin_mm.at("mandible") - expected.total.com).norm(), 1e-6);
  const tinyxml2::XMLElement* I = inertial->FirstChildElement("inertia");
  Eigen::Matrix3d inertia;
  inertia << attributeDouble(I, "ixx"), attributeDouble(I, "ixy"), attributeDouble(I, "ixz"),  //
      attributeDouble(I, "ixy"), attributeDouble(I, "iyy"), attributeDouble(I, "iyz"),          //
      attributeDouble(I, "ixz"), attributeDouble(I, "iyz"), attributeDouble(I, "izz");
  EXPECT_LT((inertia * 1e6 - expected.total.inertia_about_com).norm(), 1e-6 * expected.total.inertia_about_com.norm());
  const Vector3d moments = fem::calcPrincipalMoments(inertia);
  EXPECT_GT(moments(0), 0);
  EXPECT_LE(moments(2), moments(0) + moments(1));
}

TEST(FemJawConverter, TheDiskModelHasDisksLayersAndLigamentsAndNoRigidTmj) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  const tinyxml2::XMLElement* disk_ext = c.diskJawsim();
  ASSERT_NE(disk_ext, nullptr);
  EXPECT_EQ(countChildren(disk_ext, "tmj_contact"), 0);
  EXPECT_EQ(countChildren(disk_ext, "disk"), 2);
  EXPECT_EQ(countChildren(disk_ext, "cartilage"), 4);
  EXPECT_EQ(countChildren(disk_ext, "disk_contact"), 4);
  EXPECT_EQ(countChildren(disk_ext, "disk_ligament"), 8);
  // Everything else is the rigid model's.
  for (const char* same : {"muscle", "muscle_group", "marker", "ligament", "bite_plane"}) {
    EXPECT_EQ(countChildren(disk_ext, same), countChildren(c.jawsim(), same)) << same;
  }
  EXPECT_EQ(countChildren(c.jawsim(), "disk"), 0);
  EXPECT_EQ(countChildren(c.jawsim(), "disk_ligament"), 0);
  EXPECT_EQ(c.report.num_disks, 2);
  EXPECT_EQ(c.report.num_cartilages, 4);
  EXPECT_EQ(c.report.num_disk_contacts, 4);
  EXPECT_EQ(c.report.num_disk_ligaments, 8);
  for (const tinyxml2::XMLElement* d = disk_ext->FirstChildElement("disk"); d; d = d->NextSiblingElement("disk")) {
    EXPECT_DOUBLE_EQ(attributeDouble(d, "mass_kg"), 0.6e-3);
    EXPECT_DOUBLE_EQ(attributeDouble(d, "rayleigh_mass_per_s"), 40);
    EXPECT_DOUBLE_EQ(attributeDouble(d, "rayleigh_stiffness_s"), 10) << "the lineage's stiffness damping";
    EXPECT_EQ(d->Attribute("stiffness_damping"), nullptr) << "corotated, the default";
    EXPECT_EQ(d->Attribute("max_edge_length"), nullptr) << "the lineage's tetgen -pQ: no refinement";
    EXPECT_TRUE(fs::exists(c.out_dir / d->Attribute("surface"))) << d->Attribute("surface");
    const tinyxml2::XMLElement* mr = d->FirstChildElement("mooney_rivlin");
    EXPECT_DOUBLE_EQ(attributeDouble(mr, "c1_pa"), 9e5);
    EXPECT_DOUBLE_EQ(attributeDouble(mr, "c2_pa"), 9e2);
    EXPECT_DOUBLE_EQ(attributeDouble(mr, "bulk_modulus_pa"), 9e7);
  }
  for (const tinyxml2::XMLElement* k = disk_ext->FirstChildElement("cartilage"); k; k = k->NextSiblingElement("cartilage")) {
    EXPECT_STREQ(k->Attribute("kind"), "shell");
    EXPECT_DOUBLE_EQ(attributeDouble(k, "thickness"), 0.4);
    EXPECT_DOUBLE_EQ(attributeDouble(k, "youngs_modulus_pa"), 2.7e6);
    EXPECT_DOUBLE_EQ(attributeDouble(k, "poissons_ratio"), 0.49);
    EXPECT_DOUBLE_EQ(attributeDouble(k, "damping_n_s_per_m"), 175);
  }
  int wrapped = 0;
  for (const tinyxml2::XMLElement* l = disk_ext->FirstChildElement("disk_ligament"); l;
       l = l->NextSiblingElement("disk_ligament")) {
    EXPECT_DOUBLE_EQ(attributeDouble(l, "stiffness_N_per_m"), 2.5e5);
    EXPECT_DOUBLE_EQ(attributeDouble(l, "damping_Ns_per_m"), 50);
    const tinyxml2::XMLElement* cylinder = l->FirstChildElement("wrap_cylinder");
    if (cylinder != nullptr) {
      ++wrapped;
      EXPECT_EQ(std::string(l->Attribute("name")).rfind("anterior_", 0), 0u) << l->Attribute("name");
      EXPECT_STREQ(l->FirstChildElement("anchor")->Attribute("body"), "mandible");
      EXPECT_STREQ(l->Attribute("initial_length"), "straight");
      EXPECT_DOUBLE_EQ(attributeDouble(cylinder, "radius"), 4.0);
    }
  }
  EXPECT_EQ(wrapped, 2);
}

TEST(FemJawConverter, TheDiskModelLoadsWithTheLineagesAttachmentsAndRestLengths) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  model::LoadReport load_report;
  const auto m = model::loadJawModel(c.report.urdf_path, {}, &load_report);
  EXPECT_TRUE(load_report.warnings.empty()) << load_report.warnings.front();
  ASSERT_EQ(m->disks.size(), 2u);
  EXPECT_EQ(m->disks[0].side, "left");
  EXPECT_GE(m->disks[0].rest_mesh_G_m.numNodes(), 2713);
  EXPECT_GE(m->disks[1].rest_mesh_G_m.numNodes(), 1816);
  // Node i < S is OBJ vertex i (in G, m): the data set's first vertex of disc_left, rotated.
  const fem::TriMesh left_obj = fem::readObj((c.out_dir / "meshes/disc_left.obj").string());
  EXPECT_LT((m->disks[0].rest_mesh_G_m.nodes.col(0) - left_obj.vertices.col(0) * 1e-3).norm(), 1e-15);
  // TetGen -pQ: the tet mesh fills the surface (the lineage: 523.1833 and 513.7749 mm³).
  EXPECT_NEAR(fem::calcTetMeshVolume(m->disks[0].rest_mesh_G_m) * 1e9, 523.1833, 1e-3);
  EXPECT_NEAR(fem::calcTetMeshVolume(m->disks[1].rest_mesh_G_m) * 1e9, 513.7749, 1e-3);
  EXPECT_EQ(m->cartilages.size(), 4u);
  EXPECT_EQ(m->disk_contacts.size(), 4u);
  EXPECT_TRUE(m->tmj_contacts.empty());
  for (const model::Cartilage& k : m->cartilages) {
    ASSERT_NE(k.layer, nullptr) << k.name;
    // The shells are the 0.4 mm layers (2V/A ≈ 0.39–0.40 mm).
    EXPECT_NEAR(k.layer->getMeasuredThickness(), 0.4e-3, 0.03e-3) << k.name;
  }
  ASSERT_EQ(m->disk_ligaments.size(), 8u);
  const model::DiskLigament& anterior_left = m->disk_ligaments[0];
  EXPECT_EQ(anterior_left.name, "anterior_left");
  EXPECT_EQ(anterior_left.nodes.size(), 20u);
  Vector3d particle = Vector3d::Zero();
  double weight_sum = 0;
  for (std::size_t k = 0; k < anterior_left.nodes.size(); ++k) {
    particle += anterior_left.weights[k] * m->disks[anterior_left.disk].rest_mesh_G_m.nodes.col(anterior_left.nodes[k]);
    weight_sum += anterior_left.weights[k];
  }
  EXPECT_NEAR(weight_sum, 1.0, 1e-15);
  EXPECT_LT((particle * 1e3 - Vector3d(55.350088, -11.363722, -2.577965)).norm(), 1e-3);
  // The lineage's rest length: the straight initial length 4.9199 mm + the 4 mm slack.
  EXPECT_NEAR(anterior_left.rest_length_m * 1e3, 8.9199, 0.01);
  ASSERT_TRUE(anterior_left.has_wrap_cylinder);
  EXPECT_EQ(anterior_left.wrap_cylinder.body, m->findBody("mandible"));
  // Every ligament's rest length is model.yaml's.
  for (const YamlNode& ligament : c.yaml.at("ligaments").at("list").getItems()) {
    const std::string name = ligament.at("name").asString();
    const auto found = std::find_if(m->disk_ligaments.begin(), m->disk_ligaments.end(),
                                    [&](const model::DiskLigament& l) { return l.name == name; });
    ASSERT_NE(found, m->disk_ligaments.end()) << name;
    EXPECT_NEAR(found->rest_length_m * 1e3, ligament.at("rest_length").asDouble(), 0.01) << name;
  }
  // The right disk starts inside its condylar cartilage by up to 0.17 mm (model.yaml
  // contact.initial_overlap_check), less than h = 0.4 mm: it loads, and the summary says so.
  const model::DiskContact& right_condyle = m->disk_contacts[2];
  ASSERT_EQ(m->cartilages[right_condyle.cartilage].name, "cartilage_mandible_right");
  const model::Cartilage& layer = m->cartilages[right_condyle.cartilage];
  const fem::ExtractedSurface surface = fem::extractSurface(m->disks[right_condyle.disk].rest_mesh_G_m);
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(surface.surface.vertices.data(), surface.surface.vertices.size());
  fem::RigidPose pose;
  model::calcInitialBodyPose(*m, layer.body, &pose.rotation, &pose.translation);
  const double deepest_m = fem::requireNoDeepPenetration(*layer.layer, fem::ElasticFoundationLaw(layer.law), pose, x, "test");
  EXPECT_NEAR(deepest_m * 1e3, 0.168, 0.005);
  const std::string summary = model::formatModelSummary(*m);
  EXPECT_NE(summary.find("disk_right_mandible"), std::string::npos) << summary;
  EXPECT_NE(summary.find("disk ligaments: 8"), std::string::npos) << summary;
}

TEST(FemJawConverter, MissingDataFileLeavesNoModel) {
  SKIP_WITHOUT_DATA();
  // A copy of the data set as links, without one mesh.
  const fs::path data = kScratch / "data_missing", out = kScratch / "out_missing";
  fs::create_directories(data);
  for (const fs::directory_entry& entry : fs::directory_iterator(kData)) {
    if (entry.path().filename() != "cartilage_skull_left.obj") {
      fs::create_symlink(fs::absolute(entry.path()), data / entry.path().filename());
    }
  }
  try {
    convertFemJaw(data, out);
    FAIL() << "a missing mesh must be refused";
  } catch (const fem::InputError& error) {
    EXPECT_NE(std::string(error.what()).find("cartilage_skull_left.obj"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(fs::exists(out / "fem_jaw.urdf"));
  EXPECT_FALSE(fs::exists(out / "fem_jaw_rigid.urdf"));
  EXPECT_FALSE(fs::exists(out)) << "nothing is written before every input has been read";
}

TEST(FemJawConverter, BadYamlValueKeepsThePreviousModel) {
  SKIP_WITHOUT_DATA();
  const fs::path data = kScratch / "data_bad", out = kScratch / "out_bad";
  fs::create_directories(data);
  fs::create_directories(out);
  for (const fs::directory_entry& entry : fs::directory_iterator(kData)) {
    if (entry.path().filename() != "model.yaml") fs::create_symlink(fs::absolute(entry.path()), data / entry.path().filename());
  }
  std::string yaml = readText(kData / "model.yaml");
  const std::size_t at = yaml.find("fmax_N: 158.0");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 13, "fmax_N: lots");
  std::ofstream(data / "model.yaml", std::ios::binary) << yaml;
  std::ofstream(out / "fem_jaw.urdf") << "previous";
  try {
    convertFemJaw(data, out);
    FAIL() << "a non-numeric fmax_N must be refused";
  } catch (const fem::InputError& error) {
    const std::string message = error.what();
    const int line = 1 + static_cast<int>(std::count(yaml.begin(), yaml.begin() + static_cast<long>(at), '\n'));
    EXPECT_NE(message.find("model.yaml:" + std::to_string(line) + " (muscles.list[0].fmax_N)"), std::string::npos)
        << message;
    EXPECT_NE(message.find("'lots'"), std::string::npos) << message;
  }
  EXPECT_EQ(readText(out / "fem_jaw.urdf"), "previous");
  int files = 0;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(out)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1) << "no temporary or mesh files are left";
}

int runJawsim(const std::string& arguments, const fs::path& log) {
  const std::string command = std::string("\"") + JAWSIM_EXECUTABLE + "\" " + arguments + " >\"" + log.string() + "\" 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(FemJawConverter, CommandLineWritesTheSameModel) {
  SKIP_WITHOUT_DATA();
  const Converted& c = converted();
  const fs::path out = kScratch / "cli";
  fs::create_directories(kScratch);
  ASSERT_EQ(runJawsim("convert fem-jaw --data \"" + kData.string() + "\" --out \"" + out.string() + "\"",
                      kScratch / "cli.log"),
            0)
      << readText(kScratch / "cli.log");
  EXPECT_NE(readText(kScratch / "cli.log").find("muscles: 24"), std::string::npos) << readText(kScratch / "cli.log");
  EXPECT_EQ(readText(out / "fem_jaw.urdf"), readText(c.report.urdf_path)) << "the conversion is deterministic";
  EXPECT_EQ(readText(out / "fem_jaw_rigid.urdf"), readText(c.report.rigid_urdf_path));
  EXPECT_EQ(readText(out / "meshes/disc_right_v2.obj"), readText(c.out_dir / "meshes/disc_right_v2.obj"));
  EXPECT_EQ(readText(out / "meshes/tmj_articular_right.obj"), readText(c.out_dir / "meshes/tmj_articular_right.obj"));

  EXPECT_EQ(runJawsim("convert fem-jaw --data /nonexistent/fem_jaw --out \"" + (kScratch / "none").string() + "\"",
                      kScratch / "cli_missing.log"),
            2);
  EXPECT_NE(readText(kScratch / "cli_missing.log").find("/nonexistent/fem_jaw/model.yaml"), std::string::npos);
  EXPECT_EQ(runJawsim("convert other-set", kScratch / "cli_unknown.log"), 2);
  EXPECT_EQ(runJawsim("convert --help", kScratch / "cli_help.log"), 0);
  EXPECT_NE(readText(kScratch / "cli_help.log").find("fem-jaw"), std::string::npos);

  // The model the build generated (models/CMakeLists.txt), when it has been built, is this one.
  const fs::path built = fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw.urdf";
  if (fs::exists(built)) {
    EXPECT_EQ(readText(built), readText(c.report.urdf_path)) << built << " is stale: rebuild target fem_jaw_model";
    const fs::path built_rigid = built.parent_path() / "fem_jaw_rigid.urdf";
    EXPECT_EQ(readText(built_rigid), readText(c.report.rigid_urdf_path)) << built_rigid << " is stale";
  } else {
    std::printf("note: %s not built yet (target fem_jaw_model); not compared\n", built.c_str());
  }
}

}  // namespace
}  // namespace jawsim::plugin::convert
