#pragma once
/// @file
/// A human-readable summary of a loaded JawModel (what `jawsim validate` prints), for a user
/// to check that the file says what they meant: units converted, names resolved, "initial"
/// lengths computed.

#include <string>

#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::model {

/// Tables, one per kind, with SI units in the column headers:
///  - bodies: joint, parent, mass [kg], centre of mass [m], principal moments of inertia
///    about the centre of mass [kg m^2] (eigenvalues, ascending);
///  - muscles: law, Fmax [N], length at the initial pose [m], lopt [m], tendon ratio, lmax [m]
///    (peck) ;
///  - ligaments: stiffness [N/m], rest length [m], initial length (straight segments) [m]
///    and the initial slack = rest − initial [m] (positive: slack at the initial pose);
///  - TMJ contacts, bite planes, markers (with their initial world positions [m]) and muscle
///    groups (expanded members).
/// Empty kinds are listed with a count of 0. Ends with a newline.
std::string formatModelSummary(const JawModel& model);

}  // namespace jawsim::plugin::model
