# E1 - effect of the prediction horizon (paper 5.1; docs/experiments.md "E1").
name: E1-horizon
paper_experiment: E1   # judged against the paper's E1 table and claims (docs/scenario-format.md)
description: Step to 0.5 rad on every axis at t = 0; fuzzy MPC with fixed Np in {6, 10, 20} and the adaptive horizon.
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
  - {type: fuzzy-mpc, label: fuzzy-mpc-Np6, mpc: {horizon: {initial: 6}}}
  - {type: fuzzy-mpc, label: fuzzy-mpc-Np10, mpc: {horizon: {initial: 10}}}
  - {type: fuzzy-mpc, label: fuzzy-mpc-Np20, mpc: {horizon: {initial: 20}}}
  - afmpc
  # Variants (not tuned; they show what the paper's literal choices do, docs/paper-notes.md):
  - {type: afmpc, label: afmpc-literal-horizon, mpc: {horizon: {rule: adaptive_unbounded}}}
  - {type: fuzzy-mpc, label: fuzzy-mpc-Np10-euler, mpc: {horizon: {initial: 10}, fuzzy: {discretisation: euler}}}
  # The improved preset (issue 16; docs/horizon-policies.md "do-afmpc-plus"): settings chosen on E2 only.
  - type: do-afmpc
    label: do-afmpc-plus
    mpc:
      input_weight: 0.03
      horizon: {rule: scheduled, initial: 3, minimum: 3, maximum: 10, calm_horizon: 3, transient_horizon: 10,
                full_error_rad: 0.03, rate_weight_s: 0, max_step: 3}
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
