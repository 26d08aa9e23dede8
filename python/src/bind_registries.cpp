// What the registries hold (docs/extending.md): the controller types, horizon rules and observer
// laws a scenario may name, with their own settings, as lists of dicts.
#include "afmpc/mpc/horizon_registry.hpp"
#include "afmpc/observer/observer_registry.hpp"
#include "afmpc/sim/controller_registry.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

py::list settings_of(const std::vector<ParameterSpec>& declared) {
  py::list out;
  for (const ParameterSpec& p : declared) {
    py::dict d;
    d["key"] = p.key;
    d["default"] = p.default_value;
    d["lowest"] = p.lowest;
    d["highest"] = p.highest;
    d["integer"] = p.integer;
    d["description"] = p.description;
    out.append(d);
  }
  return out;
}

/// name, summary and settings of a definition.
template <class Definition>
py::dict definition_dict(const Definition& definition) {
  py::dict d;
  d["name"] = definition.name;
  d["summary"] = definition.summary;
  d["settings"] = settings_of(definition.parameters);
  return d;
}

/// The dicts of each definition a registry lists, in its order.
template <class Find>
py::list listing(const std::vector<std::string>& names, Find find) {
  py::list out;
  for (const std::string& name : names) out.append(definition_dict(*find(name)));
  return out;
}

py::list controller_types() {
  py::list out;
  for (const std::string& name : controller_type_names()) {
    const auto type = find_controller_type(name);
    py::dict d = definition_dict(*type);
    d["block"] = std::string(settings_block_name(type->block));
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_registries(py::module_& m) {
  m.def("controller_types", &controller_types,
        "The controller types a scenario entry may name (`type:`), built-in ones first: dicts of name, "
        "summary, block (the settings block it reads: pid, mpc, px4, or settings for its own) and "
        "settings (its own declared keys: key, default, lowest, highest, integer, description).");
  m.def(
      "horizon_rules", [] { return listing(horizon_rule_names(), find_horizon_rule); },
      "The horizon rules `mpc.horizon.rule` may name: dicts of name, summary and settings (its own "
      "keys beyond the shared ones).");
  m.def(
      "observer_laws", [] { return listing(observer_law_names(), find_observer_law); },
      "The observer laws `mpc.observer.law` may name: dicts of name, summary and settings.");
}

}  // namespace afmpc::python
