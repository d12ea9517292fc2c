#include "jawsim/plugin/sweep/variant_expansion.h"

#include <map>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::sweep {

std::string makeParameterFragment(const std::string& parameter, const std::string& value) {
  return parameter + "_" + value;
}

std::vector<Variant> expandVariants(const Sweep& sweep) {
  std::vector<Variant> variants;
  const std::size_t num_parameters = sweep.parameters.size();
  if (num_parameters > 0) {
    // An odometer over the value indices, the last parameter turning fastest.
    std::vector<std::size_t> index(num_parameters, 0);
    while (true) {
      Variant variant;
      for (std::size_t p = 0; p < num_parameters; ++p) {
        const SweepParameter& parameter = sweep.parameters[p];
        const std::string& value = parameter.values[index[p]];
        if (p > 0) variant.name += "__";
        variant.name += makeParameterFragment(parameter.name, value);
        variant.parameter_values.emplace_back(value);
        for (const ParameterTarget& target : parameter.targets) {
          variant.overrides.push_back(scenario::ScenarioOverride{target.path, target.attribute, value});
        }
      }
      variant.source = sweep.parameters.front().source;
      variants.push_back(std::move(variant));
      std::size_t p = num_parameters;
      while (p > 0 && ++index[p - 1] == sweep.parameters[p - 1].values.size()) index[--p] = 0;
      if (p == 0) break;
    }
  }
  for (const ExplicitVariant& listed : sweep.variants) {
    Variant variant;
    variant.name = listed.name;
    variant.parameter_values.assign(num_parameters, std::nullopt);
    variant.overrides = listed.overrides;
    variant.source = listed.source;
    variants.push_back(std::move(variant));
  }

  std::map<std::string, std::string> first_source;
  for (const Variant& variant : variants) {
    const auto [at, inserted] = first_source.emplace(variant.name, variant.source);
    if (!inserted) {
      throw fem::InputError(variant.source,
                            "the variant name '" + variant.name + "' is taken already (by the variant of " +
                                at->second + ")",
                            "give every variant its own name");
    }
  }
  return variants;
}

int findVariant(const std::vector<Variant>& variants, const std::string& name) {
  for (std::size_t i = 0; i < variants.size(); ++i) {
    if (variants[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace jawsim::plugin::sweep
