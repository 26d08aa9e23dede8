# F2 at loop rates from 5 Hz to 1 kHz (docs/flight-rates.md "Rate sweep"): F2's vehicle, sensors and
# references unchanged, DO-AFMPC once as the E-suite configures it (counts of samples) and once with
# the same settings in seconds (Tp = 0.2 s), beside px4-cascade, PID and do-afmpc-plus (in seconds
# too). The flight preset (Tp = 0.04 s) is not a multiple of 5 Hz's ts and is left out: its rates are
# F2's 250 Hz, 500 Hz and 1 kHz files. Nothing is tuned here.
# `afmpc sweep scenarios/rates/f2_rate_sweep.yaml --draws 1` runs every rate.
name: F2-rate-sweep
description: Attitude sines of 1, 0.75 and 0.5 Hz on roll, pitch and yaw from rest; rotors with lag, X frame, gyro noise.
sample_time_s: 0.004
duration_s: 10
integration_step_s: 0.0005
nominal:
  omega_min: 300   # a realistic idle; the paper's 805 rad/s is its hover speed (docs/experiments.md)
vehicle:
  frame: x
  airmode: false
  motor: {spin_up_time_constant_s: 0.0125, spin_down_time_constant_s: 0.025}
sensors:
  gyro: {noise_density: 8.7266e-4, bias: [0.003, -0.002, 0.001], bias_random_walk: 0}
  attitude_noise_rad: 0.001
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 1}
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 1.0}}    # 0.3 sin(2 pi 1.0 t)
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.75}}   # 0.3 sin(2 pi 0.75 t)
  psi:   {sine: {amplitude: 0.2, frequency_hz: 0.5}}    # 0.2 sin(2 pi 0.5 t)
controllers:
  - pid
  - px4-cascade
  - do-afmpc
  - type: do-afmpc
    label: do-afmpc-seconds
    mpc:
      timing: {prediction_step_s: 0.2, prediction_horizon_s: 2, horizon_min_s: 0.6, horizon_max_s: 4,
               control_horizon_s: 0.6}
      observer: {time_constant_s: 0.28853900817779266}
  - type: do-afmpc
    label: do-afmpc-plus
    mpc:
      input_weight: 0.03
      timing: {prediction_step_s: 0.2}
      horizon: {rule: scheduled, initial: 3, minimum: 3, maximum: 10, calm_horizon: 3, transient_horizon: 10,
                full_error_rad: 0.03, rate_weight_s: 0, max_step: 3}
      observer: {time_constant_s: 0.28853900817779266}
# The shared settings of E1-E4 (docs/experiments.md "Controllers"), unchanged: nothing is tuned here.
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
    - {key: sample_time_s, values: [0.2, 0.02, 0.004, 0.001]}
