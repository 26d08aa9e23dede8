# E2 - tracking under ideal conditions (paper 5.2; docs/experiments.md "E2").
name: E2-tracking
paper_experiment: E2   # judged against the paper's E2 table and claims
description: Sinusoidal attitude references from rest, nominal plant, no disturbance.
sample_time_s: 0.2
duration_s: 40
integration_step_s: 0.001
initial_state: [0, 0, 0, 0, 0, 0]
# RMSE also from t = 2 s: theta's reference starts at 0.3 rad with the vehicle at rest, and that jump
# dominates theta's whole-run RMSE (E2 do-afmpc: 0.0246 whole run, 0.0066 from 2 s). Every comparator's
# start-up error has decayed by 2 s (the MPCs' within 0.4 s, PID's within 3 s): moving the cut to 4 s
# or 10 s changes no comparator's RMSE by more than 5 %. The paper's figures are whole-run, and so is
# the report's comparison with them.
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 2}
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 0.1}}                              # 0.3 sin(0.2 pi t)
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.1, phase_rad: 1.5707963267948966}}  # 0.3 cos(0.2 pi t)
  psi:   {sine: {amplitude: 0.3, frequency_hz: 0.05}}                             # 0.3 sin(0.1 pi t)
controllers:
  - pid
  - mpc
  - afmpc
  - do-afmpc
  # Variants (not tuned; docs/paper-notes.md): fixed-Np fuzzy MPC, Euler models, literal horizon.
  - {type: fuzzy-mpc, label: fuzzy-mpc-Np10, mpc: {horizon: {initial: 10}}}
  - {type: afmpc, label: afmpc-euler, mpc: {fuzzy: {discretisation: euler}}}
  - {type: afmpc, label: afmpc-literal-horizon, mpc: {horizon: {rule: adaptive_unbounded}}}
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
