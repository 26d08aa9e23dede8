#pragma once
// Internal to io: validating a read scenario, with each problem reported at its key in the file.
#include "block_readers.hpp"

namespace afmpc::io::detail {

/// Validates the scenario and builds its plant and controllers once (check_buildable); a
/// ParameterError becomes a ConfigError at the deepest key of its field path that the file (or a
/// --set) wrote, "[default value]" when the value is a default, with the controller's label for a
/// controller's setting.
void validate_with_locations(const ScenarioDraft& draft, const Field& root);

}  // namespace afmpc::io::detail
