#pragma once
/// @file
/// Private to the model loader: the FEM-disk elements of the `<jawsim>` extension — `<disk>`,
/// `<cartilage>`, `<disk_contact>` and `<disk_ligament>` (docs/model-format.md, "FEM disks").

#include <filesystem>

#include "extension_element.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::model::internal {

/// Reads every disk element child of `jawsim` into `model`, whose bodies are already read:
///  - `<disk>`: a tet mesh read from `mesh` (TetGen .node/.ele, .vtu, .inp) or meshed at load time
///    from the closed `surface` (.obj/.stl) by fem::meshWithTetgen; world frame G, length_unit → m;
///    its Mooney-Rivlin material, mass and Rayleigh damping;
///  - `<cartilage>`: a triangle mesh in its body's frame (length_unit → m), a closed shell or the
///    articular surface itself, with its elastic-foundation law; its fem::CartilageLayer is built
///    here (a shell's articular face is voted by the rest surface nodes of the disks it contacts);
///  - `<disk_contact>`: a disk against a cartilage; the disk must not start deeper than the layer's
///    thickness inside it (fem::requireNoDeepPenetration);
///  - `<disk_ligament>`: a distributed attachment on a disk to a point of a body, straight or over a
///    wrap cylinder on that body; rest length = initial length + slack, or given.
/// Every check of docs/model-format.md for these elements is made here (InputError naming the file,
/// line, element and the fix); unknown attributes are warnings, or errors when strict.
/// @param urdf the model file; relative mesh and attachment file names are relative to its folder.
void readDiskElements(const ExtensionElement& jawsim, const std::filesystem::path& urdf, JawModel* model);

}  // namespace jawsim::plugin::model::internal
