name: px4 cascade
sample_time_s: 0.004
integration_step_s: 0.0005
duration_s: 0.4
reference: {phi: {step: {time_s: 0.1, value: 0.2}}, psi: {sine: {amplitude: 0.1, frequency_hz: 1}}}
px4:
  roll_p: 6.5
  yaw_weight: 0.4
  yaw_rate_max_rad_s: 3.49
  roll_rate: {p: 0.15, i: 0.2, d: 0.003, ff: 0, k: 1, integrator_limit: 0.3}
  d_term_cutoff_hz: 20
controllers:
  - pid
  - {type: px4-cascade, label: px4-ff, px4: {yaw_rate_feedforward: true, pitch_rate: {k: 1.1}, d_term_cutoff_hz: off, integrator_attenuation_rate_rad_s: off}}
  - {type: px4-cascade, label: px4-b, px4: {roll_rate: {i: 0.25}}}
  - {type: mpc, mpc: {horizon: {initial: 4}}}
