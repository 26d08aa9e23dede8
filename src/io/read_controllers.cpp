// The `controllers` list and the shared `pid`, `mpc` and `px4` blocks its entries start from.
#include <algorithm>
#include <cctype>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "block_readers.hpp"
#include "read_controller_settings.hpp"
#include "setting_names.hpp"

namespace afmpc::io::detail {
namespace {

/// A label becomes `<out>/<label>.csv`: it must be a plain file name, never a path.
bool is_file_name_label(const std::string& label) {
  if (label.empty() || label.size() > 64 || label.front() == '.') return false;
  return std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '_' || c == '+' || c == '-';
  });
}

/// The settings blocks an entry may have; undefined where the entry has none (always for a bare
/// type name, `- pid`).
struct EntryBlocks {
  Field pid;
  Field mpc;
  Field px4;
};

/// "pid, mpc, fuzzy-mpc, afmpc, do-afmpc, px4-cascade": the type names, for messages.
std::string kind_names() {
  std::vector<std::string> names;
  for (const auto& named : kControllerKindNames) names.emplace_back(named.first);
  return join(names);
}

/// The entry's type and label; `blocks` become its settings blocks.
ControllerSpec read_entry_head(const Field& entry, EntryBlocks& blocks) {
  ControllerSpec spec;
  if (entry.is_scalar()) {
    spec.kind = entry.as_enum(kControllerKindNames);
    spec.label = controller_kind_name(spec.kind);
    blocks = {entry.child("__none__"), entry.child("__none__"), entry.child("__none__")};
    return spec;
  }
  entry.expect_map({"type", "label", "pid", "mpc", "px4"});
  spec.kind = entry.required("type", "one of " + kind_names()).as_enum(kControllerKindNames);
  const Field label = entry.child("label");
  spec.label = label.defined() ? label.as_string() : controller_kind_name(spec.kind);
  if (label.defined() && !is_file_name_label(spec.label)) {
    label.fail(
        "a label names the run's files: 1 to 64 of the characters A-Z a-z 0-9 . _ + -, not starting "
        "with '.'");
  }
  blocks = {entry.child("pid"), entry.child("mpc"), entry.child("px4")};
  return spec;
}

/// Error at the first of `blocks` that is set: they do not apply to a controller of `kind_text`.
void refuse(std::initializer_list<std::pair<const Field*, const char*>> blocks,
            const std::string& kind_text) {
  for (const auto& [block, name] : blocks) {
    if (block->defined()) block->fail(std::string(name) + " settings do not apply to " + kind_text);
  }
}

/// The settings of a px4-cascade entry: the defaults, then the shared block, then the entry's.
void read_px4_entry(const Field& entry_px4, const std::optional<Field>& shared_px4, ControllerSpec& spec,
                    std::vector<Field>& layered_out) {
  if (shared_px4) read_px4(*shared_px4, spec.px4);
  read_px4(entry_px4, spec.px4);
  layered_out.push_back(shared_px4 ? Field::over(entry_px4, *shared_px4) : entry_px4);
}

/// One entry: its type's preset, then the shared block, then the entry's own block on top.
/// Appends the entry's layered settings (entry over shared) to `layered_out`.
ControllerSpec read_controller(const Field& entry, const Field& shared_pid, const Field& shared_mpc,
                               const std::optional<Field>& shared_px4, std::vector<Field>& layered_out) {
  EntryBlocks blocks{entry, entry, entry};
  ControllerSpec spec = read_entry_head(entry, blocks);
  if (spec.kind == ControllerKind::pid) {
    refuse({{&blocks.mpc, "mpc"}, {&blocks.px4, "px4"}}, "a pid controller");
    read_pid(shared_pid, spec.pid);
    read_pid(blocks.pid, spec.pid);
    layered_out.push_back(Field::over(blocks.pid, shared_pid));
  } else if (spec.kind == ControllerKind::px4_cascade) {
    refuse({{&blocks.pid, "pid"}, {&blocks.mpc, "mpc"}}, "a px4-cascade controller");
    read_px4_entry(blocks.px4, shared_px4, spec, layered_out);
  } else {
    refuse({{&blocks.pid, "pid"}, {&blocks.px4, "px4"}}, "an MPC controller");
    spec.mpc = mpc_preset(spec.kind);
    if (shared_mpc.defined()) read_mpc(shared_mpc, spec.mpc, spec.kind, false);
    if (blocks.mpc.defined()) read_mpc(blocks.mpc, spec.mpc, spec.kind, true);
    keep_own_horizon_parameters(blocks.mpc, spec.mpc.horizon);
    layered_out.push_back(Field::over(blocks.mpc, shared_mpc));
  }
  return spec;
}

}  // namespace

void read_px4_block(const Field& root, ScenarioDraft& draft) {
  const Field shared_px4 = root.child("px4");
  if (!shared_px4.defined()) return;
  // Check the shared block completely even when no controller of the scenario uses it.
  Px4CascadeConfig unused;
  read_px4(shared_px4, unused);
  draft.shared_px4 = shared_px4;
}

void read_controllers(const Field& root, ScenarioDraft& draft) {
  const Field shared_pid = root.child("pid");
  const Field shared_mpc = root.child("mpc");
  // Check the shared blocks completely even when no controller of the scenario uses them.
  if (shared_pid.defined()) {
    PidConfig unused;
    read_pid(shared_pid, unused);
  }
  if (shared_mpc.defined()) {
    MpcConfig unused = mpc_preset(ControllerKind::do_afmpc);
    read_mpc(shared_mpc, unused, ControllerKind::do_afmpc, false);
  }
  const Field controllers = root.required("controllers", "a list of " + kind_names());
  for (std::size_t i = 0; i < controllers.sequence_size(); ++i) {
    draft.scenario.controllers.push_back(read_controller(controllers.element(i), shared_pid, shared_mpc,
                                                         draft.shared_px4, draft.controller_fields));
  }
}

}  // namespace afmpc::io::detail
