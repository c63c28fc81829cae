# The sailing catamaran on a beam reach in a breeze with gusts, a slowly varying current and a
# short-crested sea (issue 5): wing trimmed 1.2 rad, rudders centred, 300 s.
# scripts/plot_environment.py draws what the boat met (doc/sea_state.png).
vessel: catamaran.yaml
step: 0.01
duration: 300.0
output_every: 10
commands: {rudder_angle: 0.0, sail_angle: 1.2}
environment:
  wind: {speed: 6.0, direction_from_deg: 270, gusts: true, seed: 1}              # at 10 m
  current: {speed: 0.2, direction_to_deg: 180, speed_std: 0.05, direction_std_deg: 10,
            time_constant: 120, seed: 2}
  waves: {significant_height: 0.3, peak_period: 3.0, direction_from_deg: 250,
          spreading_exponent: 2, seed: 3}
