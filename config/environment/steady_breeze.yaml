# A steady breeze from the north for the default demo (launch/demo.launch): no gusts, no current,
# a calm sea. Same keys as calm.yaml (a scenario's `environment:` block); degrees only in `_deg` keys.
wind:
  speed: 5.0                 # mean true wind at reference_height [m/s]
  direction_from_deg: 0.0    # from the north, clockwise from north [deg]
  reference_height: 10.0     # [m]
  roughness_length: 0.0002   # open sea [m]
  gusts: false
  seed: 1
current:
  speed: 0.0                 # [m/s]
  direction_to_deg: 0.0      # [deg]
  speed_std: 0.0
  direction_std_deg: 0.0
  time_constant: 300.0
  seed: 1
waves:
  significant_height: 0.0    # calm [m]
  peak_period: 3.0           # [s]
  direction_from_deg: 0.0    # [deg]
  spectrum: jonswap
  gamma: 3.3
  spreading_exponent: 0.0
  components: 100
  seed: 1
