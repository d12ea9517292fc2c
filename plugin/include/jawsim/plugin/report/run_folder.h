#pragma once
/// @file
/// A run folder as `jawsim run` writes it (docs/scenario-format.md, "Outputs"), read back for
/// `jawsim report`: summary.json, the .sto tables and, for FEM-disk runs, the first and last
/// frames of every disk's series (`<disk>.pvd`, point fields displacement_m, von_mises_pa,
/// max_principal_pa, contact_pressure_pa; cell fields von_mises_pa, max_principal_pa) and the
/// last frame of every cartilage layer's pressure series (`<disk>_<body>.pvd`).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"
#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/output/sto_writer.h"

namespace jawsim::plugin::report {

/// One frame of a disk's series: the tet mesh at its current positions in G [m] and its fields.
struct DiskFrame {
  double time_s = 0;
  std::filesystem::path file;
  fem::TetMesh mesh_m;
  fem::VtuFields fields;
};

/// One frame of a cartilage layer's series: its articular surface in G [m] and its fields.
struct SurfaceFrame {
  double time_s = 0;
  std::filesystem::path file;
  fem::TriMesh surface_m;
  fem::VtuFields fields;
};

/// A disk of the run, from the summary's `disks.<side>` and its series.
struct RunDisk {
  std::string side;  ///< the key under `disks` ("left", "right")
  std::string name;  ///< the disk's name (its series is <name>.pvd)
  int num_frames = 0;
  DiskFrame first, last;
};

/// A cartilage layer's pressure series `<disk name>_<body>.pvd`.
struct RunCartilage {
  std::string disk_side, disk_name, body;
  int num_frames = 0;
  SurfaceFrame last;
};

struct RunFolder {
  std::filesystem::path dir;
  std::string label;  ///< how the report names the run (the folder's name unless set otherwise)
  output::JsonValue summary;
  std::string status;    ///< "completed" or "failed" (summary's "status")
  std::string scenario;  ///< the scenario's name: the task (rest, open, protrude, clench, ...)
  std::string model;     ///< the model's name
  std::string error;     ///< the summary's "error" of a failed run, else empty
  output::StoTable states;
  std::optional<output::StoTable> muscles, ligaments, contact, steps;
  std::vector<RunDisk> disks;
  std::vector<RunCartilage> cartilages;
};

/// Whether `dir` holds a run's summary.json (a file with a "scenario" key is checked by
/// readRunFolder; this only looks for the file).
bool looksLikeRunFolder(const std::filesystem::path& dir);

/// Reads the run in `dir`. With `read_fields` false the disk and cartilage series are left
/// out (a sweep's variants). Throws fem::InputError naming the file (and line) for a missing
/// summary.json or states.sto, a summary without "scenario" (e.g. a `jawsim fem` result) and
/// malformed tables, series or frames; the optional tables may be absent.
RunFolder readRunFolder(const std::filesystem::path& dir, bool read_fields = true);

/// The values of `column` of `table` (empty when the column is absent).
std::vector<double> getColumn(const output::StoTable& table, const std::string& column);

/// A number of the summary at a dotted path (output::findJsonPath), NaN when absent or null.
double getSummaryNumber(const RunFolder& run, const std::string& dotted_path);

/// A point or cell field of a frame by name, nullptr when absent.
const fem::FieldData* findField(const std::vector<fem::FieldData>& fields, const std::string& name);

}  // namespace jawsim::plugin::report
