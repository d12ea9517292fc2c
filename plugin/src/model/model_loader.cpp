#include "jawsim/plugin/model/model_loader.h"

#include <tinyxml2.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/xml/strict_xml.h"
#include "jawsim_extension.h"
#include "model_override.h"
#include "urdf_bodies.h"

namespace jawsim::plugin::model {

std::shared_ptr<const JawModel> loadJawModel(const std::filesystem::path& urdf, const LoadOptions& options,
                                             LoadReport* report) {
  const std::string file = urdf.string();
  const std::string text = xml::readTextFile(urdf);
  tinyxml2::XMLDocument document;
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    const char* detail = document.ErrorStr();
    throw fem::InputError(file + ":" + std::to_string(document.ErrorLineNum()),
                          std::string("XML syntax error: ") + (detail ? detail : "unknown"),
                          "correct the XML at that line (matching tags, quoted attributes)");
  }
  const tinyxml2::XMLElement* root = document.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot") {
    throw fem::InputError(file + (root ? ":" + std::to_string(root->GetLineNum()) : std::string()),
                          std::string("the root element is <") + (root ? root->Name() : "") + ">, expected <robot>",
                          "a jaw model is a URDF file whose root element is <robot> (docs/model-format.md)");
  }
  for (const ModelOverride& change : options.overrides) internal::applyModelOverride(document, change, file);

  LoadReport local_report;
  LoadReport* sink = report != nullptr ? report : &local_report;
  auto model = std::make_shared<JawModel>();
  model->source_file = std::filesystem::absolute(urdf);
  internal::readUrdfBodies(document, urdf, sink, model.get());
  internal::readJawsimExtension(document, urdf, options, sink, model.get());
  return model;
}

}  // namespace jawsim::plugin::model
