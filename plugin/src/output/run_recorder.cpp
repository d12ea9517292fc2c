#include "jawsim/plugin/output/run_recorder.h"

#include <algorithm>

#include <Simbody.h>

#include "jawsim/plugin/system/jaw_system.h"

namespace jawsim::plugin::output {
namespace {

void appendXyz(const std::string& prefix, const std::string& unit, std::vector<std::string>* labels) {
  for (const char* axis : {"x", "y", "z"}) labels->push_back(prefix + "_" + axis + "_" + unit);
}

void appendVec3(const SimTK::Vec3& v, std::vector<double>* row) {
  for (int i = 0; i < 3; ++i) row->push_back(v[i]);
}

}  // namespace

RunRecorder::RunRecorder(const system::JawSystem& system, RecordedTables tables)
    : system_(system), tables_(tables) {
  const model::JawModel& model = system.getModel();
  states_.name = "states";
  appendXyz("mandible", "m", &states_.column_labels);
  for (const char* q : {"mandible_qw", "mandible_qx", "mandible_qy", "mandible_qz"}) {
    states_.column_labels.push_back(q);
  }
  if (model.lower_incisor_marker >= 0) {
    appendXyz("incisor", "m", &states_.column_labels);
    states_.column_labels.push_back("interincisal_gap_m");
  }
  has_condyles_ = model.condyle_marker_left >= 0 && model.condyle_marker_right >= 0;
  if (has_condyles_) {
    appendXyz("condyle_left", "m", &states_.column_labels);
    appendXyz("condyle_right", "m", &states_.column_labels);
  }

  muscles_.name = "muscles";
  for (const model::Muscle& m : model.muscles) {
    for (const char* q : {"_excitation", "_activation", "_length_m", "_speed_m_per_s", "_force_N"}) {
      muscles_.column_labels.push_back(m.name + q);
    }
  }
  ligaments_.name = "ligaments";
  for (const model::Ligament& l : model.ligaments) {
    for (const char* q : {"_length_m", "_speed_m_per_s", "_force_N"}) {
      ligaments_.column_labels.push_back(l.name + q);
    }
  }
  for (const model::DiskLigament& l : model.disk_ligaments) {
    for (const char* q : {"_length_m", "_speed_m_per_s", "_force_N"}) {
      ligaments_.column_labels.push_back(l.name + q);
    }
  }
  contact_.name = "contact";
  for (const model::TmjContact& c : model.tmj_contacts) {
    appendXyz(c.name + "_F", "N", &contact_.column_labels);
    contact_.column_labels.push_back(c.name + "_force_N");
    contact_.column_labels.push_back(c.name + "_penetration_m");
    contact_.column_labels.push_back(c.name + "_area_m2");
  }
  for (const model::DiskContact& c : model.disk_contacts) {
    appendXyz(c.name + "_F", "N", &contact_.column_labels);  // on the layer's body, from the disk
    contact_.column_labels.push_back(c.name + "_peak_pressure_pa");
    contact_.column_labels.push_back(c.name + "_area_m2");
    contact_.column_labels.push_back(c.name + "_max_penetration_m");
    contact_.column_labels.push_back(c.name + "_nodes");
  }
  if (!model.disks.empty()) {
    for (const model::Disk& d : model.disks) appendXyz("tmj_" + d.side + "_reaction", "N", &contact_.column_labels);
  }
  for (const model::BitePlane& b : model.bite_planes) {
    contact_.column_labels.push_back(b.name + "_force_N");
  }
  for (const model::ToothContact& t : model.tooth_contacts) {
    contact_.column_labels.push_back(t.name + "_force_N");
  }
  contact_.column_labels.push_back("bite_force_N");
}

void RunRecorder::record(const SimTK::State& state, double time_s) {
  const model::JawModel& model = system_.getModel();
  const double t = time_s;

  std::vector<double> row;
  const SimTK::Transform& X_GM = system_.getMobilizedBody(model.mandible).getBodyTransform(state);
  appendVec3(X_GM.p(), &row);
  const SimTK::Quaternion q_GM = X_GM.R().convertRotationToQuaternion();
  for (int i = 0; i < 4; ++i) row.push_back(q_GM[i]);
  if (model.lower_incisor_marker >= 0) {
    appendVec3(system_.findMarkerLocationInGround(state, model.lower_incisor_marker), &row);
    const double gap = system_.calcInterincisalGap(state);
    row.push_back(gap);
    max_gap_m_ = std::max(max_gap_m_, gap);
    final_gap_m_ = gap;
  }
  if (has_condyles_) {
    const int markers[2] = {model.condyle_marker_left, model.condyle_marker_right};
    for (int side = 0; side < 2; ++side) {
      const SimTK::Vec3 p = system_.findMarkerLocationInGround(state, markers[side]);
      appendVec3(p, &row);
      for (int i = 0; i < 3; ++i) {
        if (!recorded_any_) condyle_start_[side][i] = p[i];
        condyle_last_[side][i] = p[i];
      }
    }
  }
  if (tables_.states) states_.appendRow(t, std::move(row));

  if (tables_.muscles) {
    row.clear();
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
      const system::MuscleSample s = system_.calcMuscleSample(state, m);
      row.insert(row.end(), {s.excitation, s.activation, s.length_m,
                             s.lengthening_speed_m_per_s, s.tension_N});
    }
    muscles_.appendRow(t, std::move(row));
  }
  if (tables_.ligaments) {
    row.clear();
    for (int l = 0; l < static_cast<int>(model.ligaments.size()); ++l) {
      const system::LigamentSample s = system_.calcLigamentSample(state, l);
      row.insert(row.end(), {s.length_m, s.lengthening_speed_m_per_s, s.tension_N});
    }
    if (const disk::DiskForces* disks = system_.getDiskForces()) {
      for (const fem::NodeLigamentData& l : disks->getEvaluation(state).ligaments) {
        row.insert(row.end(), {l.length_m, l.lengthening_speed_m_per_s, l.tension.tension_n});
      }
    }
    ligaments_.appendRow(t, std::move(row));
  }

  row.clear();
  for (int c = 0; c < static_cast<int>(model.tmj_contacts.size()); ++c) {
    const system::TmjSample s = system_.calcTmjSample(state, c);
    appendVec3(s.force_on_mandible_G_N, &row);
    const double magnitude = s.force_on_mandible_G_N.norm();
    row.push_back(magnitude);
    row.push_back(s.penetration_m);
    row.push_back(s.contact_area_m2);
    double& side_max = model.tmj_contacts[c].side == "left" ? max_tmj_left_N_ : max_tmj_right_N_;
    side_max = std::max(side_max, magnitude);
  }
  if (const disk::DiskForces* disks = system_.getDiskForces()) {
    // The TMJ reaction of a side: what its disk applies to the skull's layers (the joint load).
    const disk::DiskEvaluation& evaluation = disks->getEvaluation(state);
    const disk::DiskSet& set = disks->getDiskSet();
    std::vector<SimTK::Vec3> reaction(set.numDisks(), SimTK::Vec3(0));
    for (size_t c = 0; c < set.getContacts().size(); ++c) {
      const fem::EfContactData& data = evaluation.contacts[c];
      appendVec3(evaluation.contact_body_force_G[c][1], &row);
      row.insert(row.end(), {data.max_pressure_pa, data.contact_area_m2, data.max_penetration_m,
                             static_cast<double>(data.num_contacts)});
      if (set.getContacts()[c].body == 0) reaction[set.getContacts()[c].disk] += evaluation.contact_body_force_G[c][1];
      max_disk_pressure_pa_ = std::max(max_disk_pressure_pa_, data.max_pressure_pa);
      max_disk_penetration_m_ = std::max(max_disk_penetration_m_, data.max_penetration_m);
    }
    for (int d = 0; d < set.numDisks(); ++d) {
      appendVec3(reaction[d], &row);
      double& side_max = set.getDisks()[d].side == "left" ? max_tmj_left_N_ : max_tmj_right_N_;
      side_max = std::max(side_max, reaction[d].norm());
    }
  }
  double bite_total_N = 0;
  for (int b = 0; b < static_cast<int>(model.bite_planes.size()); ++b) {
    const double f = system_.calcBiteForce(state, b);
    row.push_back(f);
    bite_total_N += f;
  }
  for (int c = 0; c < static_cast<int>(model.tooth_contacts.size()); ++c) {
    const double f = system_.calcToothForce(state, c);
    row.push_back(f);
    bite_total_N += f;
  }
  row.push_back(bite_total_N);
  max_bite_force_N_ = std::max(max_bite_force_N_, bite_total_N);
  if (tables_.contact) contact_.appendRow(t, std::move(row));
  recorded_any_ = true;
  ++num_samples_;
  last_time_s_ = t;
}

void RunRecorder::writeTables(const std::filesystem::path& dir) const {
  if (tables_.states) writeStoFile(dir / "states.sto", states_);
  if (tables_.muscles) writeStoFile(dir / "muscles.sto", muscles_);
  if (tables_.ligaments) writeStoFile(dir / "ligaments.sto", ligaments_);
  if (tables_.contact) writeStoFile(dir / "contact.sto", contact_);
}

void RunRecorder::addSummaryKeys(JsonValue* summary) const {
  summary->set("max_interincisal_gap_m", max_gap_m_);
  summary->set("final_interincisal_gap_m", final_gap_m_);
  summary->set("max_bite_force_n", max_bite_force_N_);
  if (system_.getDiskForces() != nullptr) {
    summary->set("peak_contact_pressure_pa", max_disk_pressure_pa_);
    summary->set("max_disk_penetration_m", max_disk_penetration_m_);
  }
  summary->set("max_tmj_reaction_n",
               JsonValue::object().set("left", max_tmj_left_N_).set("right", max_tmj_right_N_));
  if (has_condyles_) {
    JsonValue displacement = JsonValue::object();
    const char* sides[2] = {"left", "right"};
    for (int side = 0; side < 2; ++side) {
      JsonValue xyz = JsonValue::array();
      for (int i = 0; i < 3; ++i) xyz.push(condyle_last_[side][i] - condyle_start_[side][i]);
      displacement.set(sides[side], xyz);
    }
    summary->set("final_condyle_displacement_m", displacement);
  }
}

}  // namespace jawsim::plugin::output
