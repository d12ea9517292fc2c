#include "jawsim/plugin/report/run_folder.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/plugin/output/json_reader.h"
#include "jawsim/plugin/output/sto_reader.h"

namespace jawsim::plugin::report {

namespace fs = std::filesystem;

namespace {

const char* kRunFix = "give a folder written by 'jawsim run' (or 'jawsim sweep')";

std::optional<output::StoTable> readOptionalTable(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  return output::readStoFile(path);
}

std::string getString(const output::JsonValue& summary, const std::string& key) {
  const output::JsonValue* value = summary.find(key);
  return value != nullptr && value->kind() == output::JsonValue::Kind::kString ? value->asString() : "";
}

/// The frames of a series, checked to exist, with their paths made absolute.
std::vector<fem::PvdFrame> readSeries(const fs::path& pvd) {
  std::vector<fem::PvdFrame> frames = fem::readPvd(pvd.string());
  JAWSIM_THROW_UNLESS(!frames.empty(), pvd.string(), "the series lists no frames",
                      "run again; a run writes a frame at its start and at its end");
  for (fem::PvdFrame& frame : frames) {
    const fs::path file = pvd.parent_path() / frame.file;
    JAWSIM_THROW_UNLESS(fs::exists(file), pvd.string(), "frame '" + frame.file + "' does not exist",
                        "copy the run folder whole, with its *_frames folders");
    frame.file = file.string();
  }
  return frames;
}

DiskFrame readDiskFrame(const fem::PvdFrame& frame) {
  DiskFrame out;
  out.time_s = frame.time_s;
  out.file = frame.file;
  out.mesh_m = fem::readVtu(frame.file, &out.fields);
  return out;
}

}  // namespace

bool looksLikeRunFolder(const fs::path& dir) { return fs::is_regular_file(dir / "summary.json"); }

RunFolder readRunFolder(const fs::path& dir, bool read_fields) {
  RunFolder run;
  run.dir = dir;
  run.label = fs::absolute(dir).lexically_normal().filename().string();
  if (run.label.empty()) run.label = fs::absolute(dir).lexically_normal().parent_path().filename().string();
  const fs::path summary_path = dir / "summary.json";
  JAWSIM_THROW_UNLESS(fs::is_regular_file(summary_path), dir.string(), "has no summary.json", kRunFix);
  run.summary = output::readJsonFile(summary_path);
  JAWSIM_THROW_UNLESS(run.summary.kind() == output::JsonValue::Kind::kObject, summary_path.string(),
                      "is not a JSON object", kRunFix);
  JAWSIM_THROW_UNLESS(run.summary.find("scenario") != nullptr, summary_path.string(),
                      "has no \"scenario\": it is not the summary of a 'jawsim run' (a 'jawsim fem' result?)",
                      kRunFix);
  run.scenario = getString(run.summary, "scenario");
  run.status = getString(run.summary, "status");
  run.model = getString(run.summary, "model");
  run.error = getString(run.summary, "error");
  const fs::path states_path = dir / "states.sto";
  JAWSIM_THROW_UNLESS(fs::is_regular_file(states_path), dir.string(), "has summary.json but no states.sto", kRunFix);
  run.states = output::readStoFile(states_path);
  run.muscles = readOptionalTable(dir / "muscles.sto");
  run.ligaments = readOptionalTable(dir / "ligaments.sto");
  run.contact = readOptionalTable(dir / "contact.sto");
  run.steps = readOptionalTable(dir / "steps.sto");
  if (!read_fields) return run;

  const output::JsonValue* disks = run.summary.find("disks");
  if (disks == nullptr || disks->kind() != output::JsonValue::Kind::kObject) return run;
  for (const auto& [side, disk] : disks->members()) {
    const std::string name = getString(disk, "name");
    if (name.empty()) continue;
    const fs::path pvd = dir / (name + ".pvd");
    if (!fs::exists(pvd)) continue;  // a run may write no fields
    const std::vector<fem::PvdFrame> frames = readSeries(pvd);
    RunDisk entry;
    entry.side = side;
    entry.name = name;
    entry.num_frames = static_cast<int>(frames.size());
    entry.first = readDiskFrame(frames.front());
    entry.last = frames.size() > 1 ? readDiskFrame(frames.back()) : entry.first;
    run.disks.push_back(std::move(entry));
    // The disk's cartilage layers: <name>_<body>.pvd.
    std::vector<fs::path> layers;
    for (const fs::directory_entry& file : fs::directory_iterator(dir)) {
      const std::string file_name = file.path().filename().string();
      if (file.path().extension() == ".pvd" && file_name.rfind(name + "_", 0) == 0) layers.push_back(file.path());
    }
    std::sort(layers.begin(), layers.end());
    for (const fs::path& layer : layers) {
      const std::vector<fem::PvdFrame> layer_frames = readSeries(layer);
      RunCartilage cartilage;
      cartilage.disk_side = side;
      cartilage.disk_name = name;
      cartilage.body = layer.stem().string().substr(name.size() + 1);
      cartilage.num_frames = static_cast<int>(layer_frames.size());
      cartilage.last.time_s = layer_frames.back().time_s;
      cartilage.last.file = layer_frames.back().file;
      cartilage.last.surface_m = fem::readSurfaceVtu(layer_frames.back().file, &cartilage.last.fields);
      run.cartilages.push_back(std::move(cartilage));
    }
  }
  return run;
}

std::vector<double> getColumn(const output::StoTable& table, const std::string& column) {
  const int index = table.findColumn(column);
  if (index < 0) return {};
  std::vector<double> values;
  values.reserve(table.rows.size());
  for (const std::vector<double>& row : table.rows) values.push_back(row[static_cast<std::size_t>(index)]);
  return values;
}

double getSummaryNumber(const RunFolder& run, const std::string& dotted_path) {
  const output::JsonValue* value = output::findJsonPath(run.summary, dotted_path);
  if (value == nullptr || value->kind() != output::JsonValue::Kind::kNumber) return std::numeric_limits<double>::quiet_NaN();
  return value->asNumber();
}

const fem::FieldData* findField(const std::vector<fem::FieldData>& fields, const std::string& name) {
  for (const fem::FieldData& field : fields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

}  // namespace jawsim::plugin::report
