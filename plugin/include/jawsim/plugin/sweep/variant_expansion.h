#pragma once
/// @file
/// The variants of a sweep: the Cartesian product of its parameters' values, then its
/// explicitly listed variants (docs/sweep-format.md#variants).

#include <optional>
#include <string>
#include <vector>

#include "jawsim/plugin/scenario/scenario.h"
#include "jawsim/plugin/sweep/sweep.h"

namespace jawsim::plugin::sweep {

/// One run of a sweep.
struct Variant {
  /// From the product: "<parameter>_<value>" per parameter joined by "__" (c1_9e4__c2_9e2);
  /// an explicit variant: its own name. Also the variant's folder name.
  std::string name;
  /// One per sweep parameter, in the sweep's order: the value's text, or nullopt for an
  /// explicit variant.
  std::vector<std::optional<std::string>> parameter_values;
  /// The model overrides of the variant, applied after the base scenario's own: per parameter
  /// one per target (value = the parameter's value), or the explicit variant's list.
  std::vector<scenario::ScenarioOverride> overrides;
  std::string source;  ///< "file:line <parameter>" of the product's first parameter, or of the <variant>
};

/// The product's name fragment of one parameter value: "<parameter>_<value>".
std::string makeParameterFragment(const std::string& parameter, const std::string& value);

/// Expands `sweep` into its variants: the product of the parameters' values first (the first
/// parameter varies slowest, each parameter's values in file order; none when the sweep has no
/// parameters), then the explicit variants in file order.
/// @throws fem::InputError naming the second of two variants that share a name.
std::vector<Variant> expandVariants(const Sweep& sweep);

/// The index of the variant named `name` in `variants`, −1 when none is.
int findVariant(const std::vector<Variant>& variants, const std::string& name);

}  // namespace jawsim::plugin::sweep
