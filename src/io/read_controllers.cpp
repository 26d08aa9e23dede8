// The `controllers` list and the shared `pid` and `mpc` blocks its entries start from.
#include <algorithm>
#include <cctype>
#include <string>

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

/// The entry's type and label; `entry_pid` and `entry_mpc` become its settings blocks
/// (undefined for a bare type name, `- pid`).
ControllerSpec read_entry_head(const Field& entry, Field& entry_pid, Field& entry_mpc) {
  ControllerSpec spec;
  if (entry.is_scalar()) {
    spec.kind = entry.as_enum(kControllerKindNames);
    spec.label = controller_kind_name(spec.kind);
    entry_pid = entry.child("__none__");
    entry_mpc = entry.child("__none__");
    return spec;
  }
  entry.expect_map({"type", "label", "pid", "mpc"});
  spec.kind =
      entry.required("type", "one of pid, mpc, fuzzy-mpc, afmpc, do-afmpc").as_enum(kControllerKindNames);
  const Field label = entry.child("label");
  spec.label = label.defined() ? label.as_string() : controller_kind_name(spec.kind);
  if (label.defined() && !is_file_name_label(spec.label)) {
    label.fail(
        "a label names the run's files: 1 to 64 of the characters A-Z a-z 0-9 . _ + -, not starting "
        "with '.'");
  }
  entry_pid = entry.child("pid");
  entry_mpc = entry.child("mpc");
  return spec;
}

/// One entry: its type's preset, then the shared block, then the entry's own block on top.
/// Appends the entry's layered settings (entry over shared) to `layered_out`.
ControllerSpec read_controller(const Field& entry, const Field& shared_pid, const Field& shared_mpc,
                               std::vector<Field>& layered_out) {
  Field entry_pid(entry), entry_mpc(entry);
  ControllerSpec spec = read_entry_head(entry, entry_pid, entry_mpc);
  if (spec.kind == ControllerKind::pid) {
    if (entry_mpc.defined()) entry_mpc.fail("mpc settings do not apply to a pid controller");
    read_pid(shared_pid, spec.pid);
    read_pid(entry_pid, spec.pid);
    layered_out.push_back(Field::over(entry_pid, shared_pid));
  } else {
    if (entry_pid.defined()) entry_pid.fail("pid settings do not apply to an MPC controller");
    spec.mpc = mpc_preset(spec.kind);
    if (shared_mpc.defined()) read_mpc(shared_mpc, spec.mpc, spec.kind, false);
    if (entry_mpc.defined()) read_mpc(entry_mpc, spec.mpc, spec.kind, true);
    layered_out.push_back(Field::over(entry_mpc, shared_mpc));
  }
  return spec;
}

}  // namespace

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
  const Field controllers = root.required("controllers", "a list of pid, mpc, fuzzy-mpc, afmpc, do-afmpc");
  for (std::size_t i = 0; i < controllers.sequence_size(); ++i) {
    draft.scenario.controllers.push_back(
        read_controller(controllers.element(i), shared_pid, shared_mpc, draft.controller_fields));
  }
}

}  // namespace afmpc::io::detail
