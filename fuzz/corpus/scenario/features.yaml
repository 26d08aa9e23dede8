name: t
duration_s: 0.4
nominal: {mass_kg: 1.2}
plant: {inertia_xx: 0.03}
initial_state: [0.1, 0, 0, 0, 0, 0]
reference: {phi: [{sine: {amplitude: 0.3, frequency_hz: 0.1}}, 0.1]}
disturbance: {all: {step: {time_s: 0.2, value: 0.05}}}
seed: 7
controllers:
  - {type: do-afmpc, label: a, mpc: {observer: {compensation: integrated}, horizon: {initial: 5}}}
  - {type: pid, pid: {anti_windup: false}}
