// Maximal clenching in rigid-TMJ mode on the anatomical model (issue 3): the mandible stops at
// occlusion, and at steady state the bite force balances the muscle and joint forces:
// Newton–Euler on the mandible, ΣF = 0 and ΣM = 0, with every term computed from the force
// elements' own outputs (muscle tensions along their lines, bite-plane normal forces, TMJ
// contact forces, gravity).

#include <gtest/gtest.h>

#include <filesystem>

#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/model/model_loader.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/run/scenario_run.h"
#include "jawsim/plugin/scenario/scenario_reader.h"
#include "jawsim/plugin/simbody_conversions.h"
#include "jawsim/plugin/system/jaw_system.h"
#include "scenario_test_support.h"

namespace {

using jawsim::plugin::system::JawSystem;
using jawsim::plugin::toVec3;

TEST(ClenchRigid, StopsAtOcclusionAndTheBiteForceBalancesMusclesAndJoints) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  const auto model = jawsim::plugin::model::loadJawModel(scenario_test::convertedModel(), {});
  const int closers = model->findMuscleGroup("closers");
  ASSERT_GE(closers, 0);
  std::vector<double> u(model->muscles.size(), 0.0);
  for (int m : model->muscle_groups[closers].muscles) u[m] = 1.0;
  JawSystem jaw(model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(u));
  SimTK::State state = jaw.makeInitialState();
  for (int m : model->muscle_groups[closers].muscles) jaw.getActivations().setActivation(state, m, 1.0);
  jawsim::plugin::integrate::BackwardEulerStepper stepper(jaw.getSystem(), {});
  stepper.initialize(state);
  stepper.stepTo(0.4);
  const SimTK::State& s = stepper.getState();
  jaw.getSystem().realize(s, SimTK::Stage::Acceleration);

  const SimTK::MobilizedBody& mandible = jaw.getMobilizedBody(model->mandible);
  // At rest at occlusion: no velocity left, and the teeth stopped on their bite planes: the
  // posterior planes of both sides carry the bite, each pressed in by no more than its
  // penalty's compliance, and the incisor within a millimetre of its own plane.
  EXPECT_LT(mandible.getBodyOriginVelocity(s).norm(), 1e-4);
  int left_contacts = 0, right_contacts = 0;
  for (int b = 0; b < static_cast<int>(model->bite_planes.size()); ++b) {
    const auto& plane = model->bite_planes[b];
    const SimTK::Vec3 p = mandible.findStationLocationInGround(s, toVec3(plane.point.p_B_m));
    const double penetration_m = -~(p - toVec3(plane.p_B_plane_m)) * toVec3(plane.normal_B);
    const double force_N = jaw.calcBiteForce(s, b);
    EXPECT_LT(penetration_m, 1.1 * force_N / plane.law.stiffness + 1e-6) << plane.name;
    if (plane.name == "BiteICP") {
      EXPECT_GT(penetration_m, -1e-3) << "the incisor is far from occlusion";
    }
    if (force_N > 1.0) ++(plane.name.find("_right") != std::string::npos ? right_contacts : left_contacts);
  }
  EXPECT_GE(left_contacts, 1);
  EXPECT_GE(right_contacts, 1);

  const SimTK::Vec3 com = mandible.findMassCenterLocationInGround(s);
  SimTK::Vec3 force(0), moment(0), muscle_force(0);
  auto add = [&](const SimTK::Vec3& f, const SimTK::Vec3& at) {
    force += f;
    moment += (at - com) % f;
  };
  for (int m = 0; m < static_cast<int>(model->muscles.size()); ++m) {
    const auto& spec = model->muscles[m];
    const SimTK::Vec3 p_o = jaw.getMobilizedBody(spec.origin.body).findStationLocationInGround(s, toVec3(spec.origin.p_B_m));
    const SimTK::Vec3 p_i = jaw.getMobilizedBody(spec.insertion.body).findStationLocationInGround(s, toVec3(spec.insertion.p_B_m));
    const double tension = jaw.calcMuscleSample(s, m).tension_N;
    // The tension pulls the mandible's end of the line toward the other end.
    const SimTK::Vec3 on_insertion = tension * (p_o - p_i) / (p_o - p_i).norm();
    if (spec.insertion.body == model->mandible) {
      add(on_insertion, p_i);
      muscle_force += on_insertion;
    }
    if (spec.origin.body == model->mandible) {
      add(-on_insertion, p_o);
      muscle_force -= on_insertion;
    }
  }
  SimTK::Vec3 bite(0);
  double bite_total = 0;
  for (int b = 0; b < static_cast<int>(model->bite_planes.size()); ++b) {
    const auto& plane = model->bite_planes[b];
    const double f = jaw.calcBiteForce(s, b);
    const SimTK::Vec3 n = toVec3(plane.normal_B);  // the planes are on the skull, i.e. in G
    add(f * n, mandible.findStationLocationInGround(s, toVec3(plane.point.p_B_m)));
    bite += f * n;
    bite_total += f;
  }
  SimTK::Vec3 tmj(0);
  for (int c = 0; c < static_cast<int>(model->tmj_contacts.size()); ++c) {
    const auto sample = jaw.calcTmjSample(s, c);
    add(sample.force_on_mandible_G_N, sample.contact_point_G_m);
    tmj += sample.force_on_mandible_G_N;
  }
  add(model->bodies[model->mandible].mass_kg * toVec3(model->gravity_G_m_per_s2), com);
  for (int l = 0; l < static_cast<int>(model->ligaments.size()); ++l) {
    EXPECT_EQ(jaw.calcLigamentSample(s, l).tension_N, 0.0) << "ligament taut: add it to the balance";
  }

  EXPECT_GT(bite_total, 100.0) << "a maximal clench should bite with more than 100 N";
  EXPECT_GT(tmj.norm(), 10.0);
  EXPECT_LT(force.norm(), 1e-3 * muscle_force.norm())
      << "sum of forces " << force << " (muscles " << muscle_force << ", bite " << bite << ", TMJ " << tmj << ")";
  EXPECT_LT(moment.norm(), 1e-3 * muscle_force.norm() * 0.05) << "sum of moments about the COM " << moment;
}

// The linearised step (one coupled update per step, as for the disk models) must meet the teeth
// as the full Newton does: without its corrections the mandible bounced on its bite planes with
// growing amplitude (measured: 9 kN at t = 0.07 s against a steady 907 N). clench.xml ramps the
// closers to their maximum over 0.2 s and holds them.
TEST(ClenchRigid, TheLinearizedStepMeetsTheTeethWithoutBouncing) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  auto clench = [](jawsim::plugin::scenario::NewtonChoice newton, const std::string& name) {
    jawsim::plugin::scenario::Scenario scenario =
        jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("clench"));
    scenario.duration_s = 0.35;
    scenario.integrator.newton = newton;
    jawsim::plugin::run::RunOptions options;
    options.model_file = scenario_test::convertedModel();
    options.out_dir = std::filesystem::path(JAWSIM_BINARY_DIR) / "test-output/scenarios" / name;
    std::filesystem::remove_all(options.out_dir);
    const jawsim::plugin::run::RunResult result = jawsim::plugin::run::runScenario(scenario, options);
    EXPECT_TRUE(result.completed);
    EXPECT_EQ(scenario_test::number(result.summary, "step_cuts"), 0);
    return jawsim::plugin::output::readStoFile(options.out_dir / "contact.sto");
  };
  const auto full = clench(jawsim::plugin::scenario::NewtonChoice::kFull, "clench_full");
  const auto linearized = clench(jawsim::plugin::scenario::NewtonChoice::kLinearized, "clench_linearized");
  const int column = full.findColumn("bite_force_N");
  ASSERT_GE(column, 0);
  ASSERT_EQ(linearized.rows.size(), full.rows.size());
  const double steady_N = full.rows.back()[column];
  ASSERT_GT(steady_N, 100.0);
  // Both first order in h: the same history to within a few per cent of the steady bite.
  double max_difference_N = 0;
  for (size_t r = 0; r < full.rows.size(); ++r) {
    max_difference_N = std::max(max_difference_N, std::abs(linearized.rows[r][column] - full.rows[r][column]));
  }
  EXPECT_LT(max_difference_N, 0.03 * steady_N) << "the bite force of the linearised step departs from Newton's";
}

}  // namespace
