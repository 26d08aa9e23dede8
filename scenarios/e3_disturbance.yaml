# E3 - rejection of external disturbances (paper 5.3; docs/experiments.md "E3").
name: E3-disturbance
paper_experiment: E3   # judged against the paper's E3 table and claims
description: Hover (r = 0) under a 0.1 N m, 0.0318 Hz sinusoidal torque on every axis.
sample_time_s: 0.2
duration_s: 60
integration_step_s: 0.001
initial_state: [0, 0, 0, 0, 0, 0]
# No start-up transient to cut: hover from rest and d(0) = 0 (the RMSE from 2 s is within 2 % of the
# whole-run RMSE for every comparator), so the after-transient RMSE is the whole-run one.
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 0}
reference:
  phi: 0
  theta: 0
  psi: 0
disturbance:
  all: {sine: {amplitude: 0.1, frequency_hz: 0.0318}}   # d_i(t) = 0.1 sin(2 pi 0.0318 t) N m
controllers:
  - pid
  - mpc
  - afmpc
  - do-afmpc
  # Variants (not tuned; docs/paper-notes.md): both compensation modes and Lambda in {0.2, 0.5, 0.8}.
  - {type: do-afmpc, label: do-afmpc-integrated, mpc: {observer: {compensation: integrated}}}
  - {type: do-afmpc, label: do-afmpc-lambda0.2, mpc: {observer: {lambda: 0.2}}}
  - {type: do-afmpc, label: do-afmpc-lambda0.8, mpc: {observer: {lambda: 0.8}}}
  - {type: do-afmpc, label: do-afmpc-literal-observer, mpc: {observer: {form: literal}}}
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
