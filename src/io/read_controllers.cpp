// The `controllers` list and the shared `pid`, `mpc` and `px4` blocks its entries start from; the
// entry types are the registered ones (afmpc/sim/controller_registry.hpp).
#include <algorithm>
#include <cctype>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "afmpc/sim/controller_registry.hpp"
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
  Field own;  ///< `settings`: the declared keys of a type of SettingsBlock::own
};

/// "pid, mpc, fuzzy-mpc, afmpc, do-afmpc, px4-cascade, ...": the registered type names, for messages.
std::string type_names() { return join(controller_type_names()); }

/// The entry's type and label; `blocks` become its settings blocks.
std::pair<ControllerSpec, std::shared_ptr<const ControllerTypeDefinition>> read_entry_head(
    const Field& entry, EntryBlocks& blocks) {
  ControllerSpec spec;
  if (entry.is_scalar()) {
    spec.type = entry.as_choice(controller_type_names());
    spec.label = spec.type;
    const Field none = entry.child("__none__");
    blocks = {none, none, none, none};
    return {spec, find_controller_type(spec.type)};
  }
  entry.expect_map({"type", "label", "pid", "mpc", "px4", "settings"});
  spec.type = entry.required("type", "one of " + type_names()).as_choice(controller_type_names());
  const Field label = entry.child("label");
  spec.label = label.defined() ? label.as_string() : spec.type;
  if (label.defined() && !is_file_name_label(spec.label)) {
    label.fail(
        "a label names the run's files: 1 to 64 of the characters A-Z a-z 0-9 . _ + -, not starting "
        "with '.'");
  }
  blocks = {entry.child("pid"), entry.child("mpc"), entry.child("px4"), entry.child("settings")};
  return {spec, find_controller_type(spec.type)};
}

/// "pid", "mpc", "px4" or "own": a block's settings, as a message names them.
const char* settings_kind(SettingsBlock block) {
  return block == SettingsBlock::own ? "own" : settings_block_name(block);
}

/// Error at the first block the entry sets that its type does not read.
void refuse_other_blocks(const EntryBlocks& blocks, SettingsBlock read, const std::string& type) {
  const std::pair<const Field*, SettingsBlock> all[] = {{&blocks.pid, SettingsBlock::pid},
                                                        {&blocks.mpc, SettingsBlock::mpc},
                                                        {&blocks.px4, SettingsBlock::px4},
                                                        {&blocks.own, SettingsBlock::own}};
  const std::string reads = read == SettingsBlock::own ? "its own settings" : settings_block_name(read);
  for (const auto& [block, which] : all) {
    if (which == read || !block->defined()) continue;
    std::string problem = settings_kind(which);
    problem += " settings do not apply to a controller of type ";
    problem += type;
    problem += " (it reads " + reads + ")";
    block->fail(problem);
  }
}

/// The settings of a px4-cascade entry: the defaults, then the shared block, then the entry's.
void read_px4_entry(const Field& entry_px4, const std::optional<Field>& shared_px4, ControllerSpec& spec,
                    std::vector<Field>& layered_out) {
  if (shared_px4) read_px4(*shared_px4, spec.px4);
  read_px4(entry_px4, spec.px4);
  layered_out.push_back(shared_px4 ? Field::over(entry_px4, *shared_px4) : entry_px4);
}

/// The `settings` block of a type with its own settings: its declared keys, each a number (the
/// ranges are checked with the scenario, at the key's line).
void read_own_settings(const Field& f, const ControllerTypeDefinition& type, ControllerSpec& spec) {
  if (!f.defined()) return;
  std::vector<std::string> keys;
  for (const ParameterSpec& p : type.parameters) keys.push_back(p.key);
  f.expect_map(keys);
  for (const std::string& key : f.keys()) set_named_value(spec.settings, key, f.child(key).as_number());
}

/// One entry: its type's preset, then the shared block, then the entry's own block on top.
/// Appends the entry's layered settings (entry over shared) to `layered_out`.
ControllerSpec read_controller(const Field& entry, const Field& shared_pid, const Field& shared_mpc,
                               const std::optional<Field>& shared_px4, std::vector<Field>& layered_out) {
  EntryBlocks blocks{entry, entry, entry, entry};
  auto [spec, type] = read_entry_head(entry, blocks);
  refuse_other_blocks(blocks, type->block, spec.type);
  switch (type->block) {
    case SettingsBlock::pid:
      read_pid(shared_pid, spec.pid);
      read_pid(blocks.pid, spec.pid);
      layered_out.push_back(Field::over(blocks.pid, shared_pid));
      break;
    case SettingsBlock::px4:
      read_px4_entry(blocks.px4, shared_px4, spec, layered_out);
      break;
    case SettingsBlock::mpc:
      spec.mpc = type->mpc_preset();
      if (shared_mpc.defined()) read_mpc(shared_mpc, spec.mpc, false);
      if (blocks.mpc.defined()) read_mpc(blocks.mpc, spec.mpc, true);
      keep_own_horizon_parameters(blocks.mpc, spec.mpc.horizon);
      layered_out.push_back(Field::over(blocks.mpc, shared_mpc));
      break;
    case SettingsBlock::own:
      read_own_settings(blocks.own, *type, spec);
      layered_out.push_back(blocks.own);
      break;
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
    MpcConfig unused = mpc_preset("do-afmpc");  // a preset with an observer: every key is read
    read_mpc(shared_mpc, unused, false);
  }
  const Field controllers = root.required("controllers", "a list of " + type_names());
  for (std::size_t i = 0; i < controllers.sequence_size(); ++i) {
    draft.scenario.controllers.push_back(read_controller(controllers.element(i), shared_pid, shared_mpc,
                                                         draft.shared_px4, draft.controller_fields));
  }
}

}  // namespace afmpc::io::detail
