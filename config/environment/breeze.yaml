# A gusty breeze from the north-east with a light current setting east and a short wind sea.
# Same keys as calm.yaml (a scenario's `environment:` block); degrees only in `_deg` keys.
wind:
  speed: 5.0                 # mean true wind at reference_height [m/s]
  direction_from_deg: 45.0   # from the north-east, clockwise from north [deg]
  reference_height: 10.0     # [m]
  roughness_length: 0.0002   # open sea [m]
  gusts: true                # NORSOK gusts and a slow variation of direction
  direction_std_deg: 5.0     # sigma of the direction variation [deg]
  direction_time_constant: 60.0  # [s]
  seed: 1
current:
  speed: 0.2                 # [m/s]
  direction_to_deg: 90.0     # sets TO the east [deg]
  seed: 1
waves:
  significant_height: 0.3    # Hs [m]
  peak_period: 3.0           # Tp [s]
  direction_from_deg: 45.0   # from the north-east, with the wind [deg]
  spectrum: jonswap
  gamma: 3.3                 # [-]
  spreading_exponent: 0.0    # long-crested [-]
  components: 100            # [-]
  seed: 1
