# do-afmpc-plus (settings of scenarios/e4_uncertainty.yaml) against the same controller with a fixed Np of
# 3 .. 20 (docs/horizon-policies.md "do-afmpc-plus"): evaluation only, nothing here was tuned.
name: E4-plus-fixed-Np
description: do-afmpc-plus against the same controller with a fixed Np in 3..20.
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
plant:               # the "true" inertias; every other value copies the nominal (paper) table
  inertia_xx: 0.0319   # 1.1 x 0.029
  inertia_yy: 0.0261   # 0.9 x 0.029
  inertia_zz: 0.0605   # 1.1 x 0.055
reference:
  phi:   {sine: {amplitude: 0.3, frequency_hz: 0.1}}                              # 0.3 sin(0.2 pi t)
  theta: {sine: {amplitude: 0.3, frequency_hz: 0.1, phase_rad: 1.5707963267948966}}  # 0.3 cos(0.2 pi t)
  psi:   {sine: {amplitude: 0.3, frequency_hz: 0.05}}                             # 0.3 sin(0.1 pi t)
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
