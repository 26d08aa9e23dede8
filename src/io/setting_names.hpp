#pragma once
// Internal to io: the names a scenario file gives the values of the settings' enums, one table
// per enum for the readers (Field::as_enum) and the writer (name_of) alike. The order of a table
// is the order an error lists the names in.
#include <cstddef>

#include "afmpc/sim/scenario.hpp"
#include "yaml_field.hpp"

namespace afmpc::io::detail {

inline constexpr NamedValue<PredictionModel> kPredictionModelNames[] = {{"hover", PredictionModel::hover},
                                                                        {"fuzzy", PredictionModel::fuzzy}};
inline constexpr NamedValue<Discretisation> kDiscretisationNames[] = {{"zoh", Discretisation::zoh},
                                                                      {"euler", Discretisation::euler}};
inline constexpr NamedValue<Compensation> kCompensationNames[] = {{"paper", Compensation::paper},
                                                                  {"integrated", Compensation::integrated}};
inline constexpr NamedValue<ObserverForm> kObserverFormNames[] = {{"increment", ObserverForm::increment},
                                                                  {"literal", ObserverForm::literal}};

/// The name of `value` in `names` ("?" for a value the table lacks).
template <typename Value, std::size_t N>
constexpr const char* name_of(const NamedValue<Value> (&names)[N], Value value) {
  for (const auto& [name, named] : names) {
    if (named == value) return name;
  }
  return "?";
}

}  // namespace afmpc::io::detail
