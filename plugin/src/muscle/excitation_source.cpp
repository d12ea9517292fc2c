#include "jawsim/plugin/muscle/excitation_source.h"

#include <utility>

namespace jawsim::plugin::muscle {

ExcitationSource::~ExcitationSource() = default;

ConstantExcitation::ConstantExcitation(std::vector<double> excitations)
    : excitations_(std::move(excitations)) {}

void ConstantExcitation::calcExcitations(double /*time_s*/,
                                         std::vector<double>* excitations) const {
  *excitations = excitations_;
}

}  // namespace jawsim::plugin::muscle
