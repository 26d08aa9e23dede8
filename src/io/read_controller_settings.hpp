#pragma once
// Internal to io: the `pid`, `mpc` and `px4` settings blocks, shared at the top level or overridden in
// a controller entry (read_controller_settings.cpp).
#include "afmpc/cascade/px4_cascade_config.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/pid/pid_config.hpp"
#include "afmpc/sim/scenario.hpp"
#include "yaml_field.hpp"

namespace afmpc::io::detail {

/// `closed_loop_pole`, `anti_windup`: only the keys set change `pid`.
void read_pid(const Field& f, PidConfig& pid);

/// A px4-cascade block (the keys of Px4CascadeConfig; `d_term_cutoff_hz` and
/// `integrator_attenuation_rate_rad_s` also `off`, infinity): only the keys set change `px4`.
void read_px4(const Field& f, Px4CascadeConfig& px4);

/// An MPC block `f` (the shared one, or an entry's) over `m`, the preset of the entry's type: only
/// the keys set change `m`. The horizon `rule` is accepted only in an entry (`is_entry_layered`);
/// `observer` only when the preset has an observer (do-afmpc; the other types ignore the shared
/// block's and refuse the entry's).
/// `horizon` takes the shared keys and the own keys of every registered rule
/// (horizon_parameter_keys()); their ranges are the rule's, checked when the controller is built.
void read_mpc(const Field& f, MpcConfig& m, bool is_entry_layered);

/// Once an entry's rule is known: drops the own settings of other rules that came from the shared
/// block (they configure the entries whose rule has them). A setting of another rule in the
/// entry's own block is a ConfigError at its key naming the rule in force and its key path.
void keep_own_horizon_parameters(const Field& entry_mpc, HorizonConfig& h);

}  // namespace afmpc::io::detail
