# The predicted-cost rule (docs/horizon-policies.md "predicted_cost") on E2, the tuning set, with the
# settings do-afmpc-plus was chosen with (input weight 0.03, the paper's compensation, Lambda 0.5), beside
# the fixed Np 3 .. 20 of the same settings. Not run by afmpc reproduce (it reads scenarios/ only).
name: E2-predicted-cost-candidates
description: The predicted-cost rule against fixed horizons, on E2 (the tuning set) only.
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
  - {type: do-afmpc, label: fixed3, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 3}}}
  - {type: do-afmpc, label: fixed4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 4}}}
  - {type: do-afmpc, label: fixed5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 5}}}
  - {type: do-afmpc, label: fixed6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 6}}}
  - {type: do-afmpc, label: fixed7, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 7}}}
  - {type: do-afmpc, label: fixed8, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 8}}}
  - {type: do-afmpc, label: fixed9, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 9}}}
  - {type: do-afmpc, label: fixed10, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 10}}}
  - {type: do-afmpc, label: fixed11, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 11}}}
  - {type: do-afmpc, label: fixed12, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 12}}}
  - {type: do-afmpc, label: fixed13, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 13}}}
  - {type: do-afmpc, label: fixed14, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 14}}}
  - {type: do-afmpc, label: fixed15, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 15}}}
  - {type: do-afmpc, label: fixed16, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 16}}}
  - {type: do-afmpc, label: fixed17, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 17}}}
  - {type: do-afmpc, label: fixed18, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 18}}}
  - {type: do-afmpc, label: fixed19, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 19}}}
  - {type: do-afmpc, label: fixed20, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: fixed, initial: 20}}}
  - {type: do-afmpc, label: pc3-6_K2_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 2, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-6_K2_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 2, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-6_K2_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 2, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-6_K2_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 2, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-6_K3_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 3, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-6_K3_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 3, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-6_K3_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 3, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-6_K3_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 3, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-6_K4_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 4, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-6_K4_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 4, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-6_K4_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 4, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-6_K4_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 4, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-6_K8_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 8, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-6_K8_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 8, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-6_K8_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 8, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-6_K8_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 6, candidate_count: 8, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-10_K2_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 2, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-10_K2_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 2, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-10_K2_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 2, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-10_K2_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 2, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-10_K3_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 3, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-10_K3_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 3, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-10_K3_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 3, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-10_K3_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 3, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-10_K4_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 4, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-10_K4_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 4, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-10_K4_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 4, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-10_K4_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 4, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-10_K8_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 8, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-10_K8_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 8, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-10_K8_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 8, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-10_K8_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 10, candidate_count: 8, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-20_K2_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 2, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-20_K2_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 2, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-20_K2_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 2, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-20_K2_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 2, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-20_K3_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 3, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-20_K3_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 3, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-20_K3_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 3, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-20_K3_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 3, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-20_K4_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 4, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-20_K4_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 4, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-20_K4_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 4, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-20_K4_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 4, compute_penalty: 1e-4}}}
  - {type: do-afmpc, label: pc3-20_K8_l0, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 8, compute_penalty: 0}}}
  - {type: do-afmpc, label: pc3-20_K8_l1e-6, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 8, compute_penalty: 1e-6}}}
  - {type: do-afmpc, label: pc3-20_K8_l1e-5, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 8, compute_penalty: 1e-5}}}
  - {type: do-afmpc, label: pc3-20_K8_l1e-4, mpc: {input_weight: 0.03, observer: {compensation: paper}, horizon: {rule: predicted_cost, initial: 3, minimum: 3, maximum: 20, candidate_count: 8, compute_penalty: 1e-4}}}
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
