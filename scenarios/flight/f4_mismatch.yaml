# F4 - model mismatch (docs/experiments.md "The flight suite F1-F4").
name: F4-mismatch
description: F2's references at 250 Hz with the true inertia off by 20 %, motors twice as slow, k_T 10 % low, a random-walking gyro bias and 8 ms (2 samples) of latency.
sample_time_s: 0.004
duration_s: 10
integration_step_s: 0.0005
nominal:
  omega_min: 300   # a realistic idle; the paper's 805 rad/s is its hover speed (docs/experiments.md)
plant:             # the true vehicle; the controllers and the allocation keep the nominal one
  omega_min: 300
  inertia_xx: 0.0348   # 1.2 x 0.029
  inertia_yy: 0.0232   # 0.8 x 0.029
  inertia_zz: 0.066    # 1.2 x 0.055
  thrust_coefficient: 5.256e-6   # 0.9 x 5.84e-6
vehicle:
  frame: x
  airmode: false
  motor: {spin_up_time_constant_s: 0.025, spin_down_time_constant_s: 0.05}   # the true motors: 2 x the nominal lag
sensors:
  gyro: {noise_density: 8.7266e-4, bias: [0.003, -0.002, 0.001], bias_random_walk: 3.88e-5}
  attitude_noise_rad: 0.001
  latency_s: 0.008   # 2 samples
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 1}
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 1.0}}    # 0.3 sin(2 pi 1.0 t)
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.75}}   # 0.3 sin(2 pi 0.75 t)
  psi:   {sine: {amplitude: 0.2, frequency_hz: 0.5}}    # 0.2 sin(2 pi 0.5 t)
controllers:
  - pid
  - px4-cascade
  - mpc
  - afmpc
  - do-afmpc
  # DO-AFMPC's flight preset (docs/flight-rates.md): settings in seconds, chosen on F1 at 250 Hz only.
  - type: do-afmpc
    label: do-afmpc-flight
    mpc:
      timing: {prediction_step_s: 0.04, prediction_horizon_s: 0.8, horizon_min_s: 0.4, horizon_max_s: 0.8, control_horizon_s: 0.12}
      move_weight: [1, 1, 1]
      observer: {time_constant_s: 0.2}
  # The improved preset (issue 16; docs/horizon-policies.md "do-afmpc-plus"), chosen on E2 only and
  # unchanged here in physical units: Tp = 0.2 s (E2's ts), Np in prediction steps of Tp, and the
  # observer's lambda 0.5 per 0.2 s as its time constant 0.2 s / ln 2.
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
