# The sailing catamaran on a beam reach: true wind 5 m/s from the west (from port when heading
# north), wing trimmed 1.2 rad (trailing edge to starboard), rudders centred, 120 s.
vessel: catamaran.yaml
step: 0.01
duration: 120.0
output_every: 10
commands: {rudder_angle: 0.0, sail_angle: 1.2}
environment:
  wind: {speed: 5.0, direction_from_deg: 270, reference_height: 1.55}  # 5 m/s at the sail's centre
