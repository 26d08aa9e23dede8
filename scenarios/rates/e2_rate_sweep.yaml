# E2 at loop rates from the paper's 5 Hz to 1 kHz (docs/flight-rates.md "Rate sweep"): the E2
# experiment unchanged, its MPC family once as the E-suite configures it (counts of samples) and
# once with the same settings in seconds (Tp = 0.2 s, the E-suite's ts; horizons and the observer in
# physical units), so that the two are the same controller at 5 Hz. Nothing is tuned here.
# `afmpc sweep scenarios/rates/e2_rate_sweep.yaml --draws 1` runs every rate.
name: E2-rate-sweep
description: E2's references and plant at 5, 50, 100, 250 and 1000 Hz.
sample_time_s: 0.2
duration_s: 40
integration_step_s: 0.001
initial_state: [0, 0, 0, 0, 0, 0]
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 2}
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 0.1}}
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.1, phase_rad: 1.5707963267948966}}
  psi:   {sine: {amplitude: 0.3, frequency_hz: 0.05}}
controllers:
  - pid
  - mpc
  - afmpc
  - do-afmpc
  # The same in seconds: Np(0) = 10, Np in [3, 20] and Nc = 3 steps of Tp = 0.2 s, and the
  # observer's lambda 0.5 per 0.2 s as its time constant 0.2 s / ln 2.
  - type: mpc
    label: mpc-seconds
    mpc:
      timing: {prediction_step_s: 0.2, prediction_horizon_s: 2, control_horizon_s: 0.6}
  - type: afmpc
    label: afmpc-seconds
    mpc:
      timing: {prediction_step_s: 0.2, prediction_horizon_s: 2, horizon_min_s: 0.6, horizon_max_s: 4,
               control_horizon_s: 0.6}
  - type: do-afmpc
    label: do-afmpc-seconds
    mpc:
      timing: {prediction_step_s: 0.2, prediction_horizon_s: 2, horizon_min_s: 0.6, horizon_max_s: 4,
               control_horizon_s: 0.6}
      observer: {time_constant_s: 0.28853900817779266}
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
sweep:
  grid:
    - {key: sample_time_s, values: [0.2, 0.02, 0.01, 0.004, 0.001]}
