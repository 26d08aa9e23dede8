#include "located_validation.hpp"

#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/controller_factory.hpp"
#include "scenario_override.hpp"

namespace afmpc::io::detail {
namespace {

/// Finds the deepest defined field along a dotted path starting at `start` and raises the
/// ParameterError there, naming the key as written.
[[noreturn]] void raise_at(const Field& start, const std::vector<std::string>& parts, std::size_t first,
                           const ParameterError& error, const std::string& suffix) {
  Field deepest = start;
  std::string written = start.path();
  bool complete = true;
  for (std::size_t i = first; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.front() == '[') {
      const std::size_t index = std::stoul(part.substr(1, part.size() - 2));
      if (deepest.is_sequence() && index < deepest.sequence_size()) {
        deepest = deepest.element(index);
        written = deepest.path();
        continue;
      }
      if (!deepest.is_sequence() && index == 0) continue;  // a single signal term written without a list
    } else {
      const Field next = deepest.child(part);
      if (next.defined()) {
        deepest = next;
        written = next.path();
        continue;
      }
    }
    complete = false;
    for (std::size_t j = i; j < parts.size(); ++j) {
      written += parts[j].front() == '[' ? parts[j] : (written.empty() ? "" : ".") + parts[j];
    }
    break;
  }
  const std::string problem =
      error.detail() + " (allowed: " + error.allowed() + ")" + (complete ? "" : " [default value]") + suffix;
  throw ConfigError(deepest.location() + ": " + written + ": " + problem);
}

}  // namespace

void validate_with_locations(const ScenarioDraft& draft, const Field& root) {
  try {
    draft.scenario.validate();
    check_buildable(draft.scenario);  // a design that fails numerically fails here, at its key
  } catch (const ParameterError& e) {
    std::vector<std::string> parts = split_key(e.field());
    // reference.theta... of a signal written as `all:` is at reference.all.
    if (parts.size() >= 2 && (parts[0] == "reference" || parts[0] == "disturbance") &&
        root.child(parts[0]).child("all").defined()) {
      parts[1] = "all";
    }
    // controllers[i].{pid,mpc}.rest: look the rest up in that controller's layered settings.
    if (parts.size() >= 3 && parts[0] == "controllers" && parts[1].front() == '[') {
      const std::size_t index = std::stoul(parts[1].substr(1, parts[1].size() - 2));
      const std::string suffix = " (controller '" + draft.scenario.controllers[index].label + "')";
      if (parts[2] == "label") raise_at(root, parts, 0, e, "");
      // Settings all defaults (no pid/mpc block anywhere): at the entry, as a default value.
      if (!draft.controller_fields[index].defined()) raise_at(root, parts, 0, e, suffix);
      raise_at(draft.controller_fields[index], parts, 3, e, suffix);
    }
    // plant.* falls back to nominal.* when the plant block does not set the value.
    if (!parts.empty() && parts[0] == "plant" && !root.child("plant").defined()) {
      raise_at(root, parts, 0, e, " (the plant copies the nominal parameters)");
    }
    raise_at(root, parts, 0, e, "");
  }
}

}  // namespace afmpc::io::detail
