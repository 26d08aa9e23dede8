# E4 - robustness to model uncertainty, Monte Carlo (paper 5.4; docs/experiments.md "E4").
# Each of Jxx, Jyy, Jzz of the plant drawn uniformly in [0.9, 1.1] x nominal, independently,
# 200 draws, fixed seed; every controller keeps the nominal values and sees the same draws.
# Run with `afmpc montecarlo scenarios/e4_uncertainty_montecarlo.yaml` (docs/scaling.md). The name's id
# "E4MC" keeps `afmpc reproduce` (which loads every *.yaml of the folder) from mixing it with the E4 corner.
name: E4MC-uncertainty-montecarlo
paper_experiment: E4   # judged against the paper's E4 table and claims
description: E2 references; plant Jxx, Jyy, Jzz each uniform in [0.9, 1.1] x nominal (200 draws, fixed seed); controllers keep the nominal values.
sample_time_s: 0.2
duration_s: 40
integration_step_s: 0.001
seed: 20240504
initial_state: [0, 0, 0, 0, 0, 0]
# As in e4_uncertainty.yaml (for `afmpc run` of this file; the Monte Carlo tables give whole-run RMSE,
# the paper's definition).
metrics: {settling: {channels: [phi], band_rad: 0.05}, transient_s: 2}
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 0.1}}                              # 0.3 sin(0.2 pi t)
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.1, phase_rad: 1.5707963267948966}}  # 0.3 cos(0.2 pi t)
  psi:   {sine: {amplitude: 0.3, frequency_hz: 0.05}}                             # 0.3 sin(0.1 pi t)
monte_carlo:
  draws: 200
  inertia_scale: {min: 0.9, max: 1.1}
controllers:
  - pid
  - mpc
  - afmpc
  - do-afmpc
  # The improved preset (issue 16; docs/horizon-policies.md "do-afmpc-plus"): settings chosen on E2 only.
  - type: do-afmpc
    label: do-afmpc-plus
    mpc:
      input_weight: 0.03
      horizon: {rule: scheduled, initial: 3, minimum: 3, maximum: 10, calm_horizon: 3, transient_horizon: 10,
                full_error_rad: 0.03, rate_weight_s: 0, max_step: 3}
# Shared settings of docs/experiments.md "Controllers (shared settings)" (as in e2_tracking.yaml).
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
