# do-afmpc-plus (settings of scenarios/e1_horizon.yaml) against the same controller with a fixed Np of
# 3 .. 20 (docs/horizon-policies.md "do-afmpc-plus"): evaluation only, nothing here was tuned.
name: E1-plus-fixed-Np
description: do-afmpc-plus against the same controller with a fixed Np in 3..20.
sample_time_s: 0.2
duration_s: 12
integration_step_s: 0.001
initial_state: [0, 0, 0, 0, 0, 0]
# The paper's E1 measures roll settling into a 0.05 rad band. No transient is cut from the RMSE:
# the step response is what E1 is about.
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 0}
reference:
  all: {step: {time_s: 0, value: 0.5}}
controllers:
  - {type: do-afmpc, label: do-afmpc-plus, mpc: {input_weight: 0.03, horizon: {rule: scheduled, initial: 3, minimum: 3, maximum: 10, calm_horizon: 3, transient_horizon: 10, full_error_rad: 0.03, rate_weight_s: 0, max_step: 3}}}
  - {type: do-afmpc, label: plus-fixed-Np3, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 3}}}
  - {type: do-afmpc, label: plus-fixed-Np4, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 4}}}
  - {type: do-afmpc, label: plus-fixed-Np5, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 5}}}
  - {type: do-afmpc, label: plus-fixed-Np6, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 6}}}
  - {type: do-afmpc, label: plus-fixed-Np7, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 7}}}
  - {type: do-afmpc, label: plus-fixed-Np8, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 8}}}
  - {type: do-afmpc, label: plus-fixed-Np9, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 9}}}
  - {type: do-afmpc, label: plus-fixed-Np10, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 10}}}
  - {type: do-afmpc, label: plus-fixed-Np11, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 11}}}
  - {type: do-afmpc, label: plus-fixed-Np12, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 12}}}
  - {type: do-afmpc, label: plus-fixed-Np13, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 13}}}
  - {type: do-afmpc, label: plus-fixed-Np14, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 14}}}
  - {type: do-afmpc, label: plus-fixed-Np15, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 15}}}
  - {type: do-afmpc, label: plus-fixed-Np16, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 16}}}
  - {type: do-afmpc, label: plus-fixed-Np17, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 17}}}
  - {type: do-afmpc, label: plus-fixed-Np18, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 18}}}
  - {type: do-afmpc, label: plus-fixed-Np19, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 19}}}
  - {type: do-afmpc, label: plus-fixed-Np20, mpc: {input_weight: 0.03, horizon: {rule: fixed, initial: 20}}}
# Shared settings of docs/experiments.md "Controllers (shared settings)".
pid:
  closed_loop_pole: 0.6
mpc:
  output_weight: [1, 1, 1]
  input_weight: [0.1, 0.1, 0.1]
  control_horizon: 3
  rate_limit_fraction: 0.5
  fuzzy:
    phi_points_rad: [-0.5, 0, 0.5]
    theta_points_rad: [-0.5, 0, 0.5]
    sigma_rad: 0.25
    discretisation: zoh
  horizon: {initial: 10, minimum: 3, maximum: 20, threshold_rad: 0.01, alpha: 1}
  observer: {lambda: [0.5, 0.5, 0.5], compensation: paper}
