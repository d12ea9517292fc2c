// DiskSet builds each disk's finite-element model from the jaw model's disk: the material's
// bulk potential U(J) is the one the model names.
#include <gtest/gtest.h>

#include "../../support/disk_test_models.h"
#include "jawsim/fem_disk/material/uncoupled_material.h"
#include "jawsim/plugin/disk/disk_set.h"

namespace {

TEST(DiskSetMaterial, TheModelsBulkPotentialIsTheDisksVolumetricEnergy) {
  for (bool logarithmic : {false, true}) {
    jawsim::plugin::model::JawModel model = jaw_test::makeDiskBetweenPlates();
    model.disks[0].material.logarithmic_bulk_potential = logarithmic;
    const jawsim::plugin::disk::DiskSet set(model);
    const auto* material =
        dynamic_cast<const jawsim::fem::UncoupledMaterial*>(&set.getDisks()[0].fem->getMaterial());
    ASSERT_NE(material, nullptr);
    EXPECT_EQ(material->getVolumetricEnergy().getLaw(),
              logarithmic ? jawsim::fem::VolumetricLaw::kLogarithmic : jawsim::fem::VolumetricLaw::kQuadratic);
  }
}

}  // namespace
