# Calm: no wind, no current, no waves. An environment file holds what a scenario's
# `environment:` block holds (config/scenarios/*.yaml, README "simulate"); the launch files load
# it into environment_node's private parameters (~wind/speed, ...). Degrees only in `_deg` keys.
wind:
  speed: 0.0                 # mean true wind at reference_height [m/s], [0, 60]
  direction_from_deg: 0.0    # where it blows FROM, clockwise from north [deg], [-360, 360]
  reference_height: 10.0     # height of `speed` above the water [m], [0.5, 100]
  roughness_length: 0.0002   # z0 of the logarithmic profile, open sea [m], [1e-6, 0.1]
  gusts: false               # NORSOK gusts and a slow variation of direction (needs speed > 0)
  seed: 1                    # gusts: same seed, same wind at any step and real-time factor
current:
  speed: 0.0                 # [m/s], [0, 10]
  direction_to_deg: 0.0      # where it sets TO, clockwise from north [deg], [-360, 360]
  speed_std: 0.0             # slow Gauss-Markov variation of the speed, sigma [m/s], [0, 5]
  direction_std_deg: 0.0     # ... of the direction, sigma [deg], [0, 90]
  time_constant: 300.0       # of the variation [s], [1, 1e6]
  seed: 1
waves:
  significant_height: 0.0    # Hs [m], [0, 20]; 0 = calm
  peak_period: 3.0           # Tp [s], (0, 30]
  direction_from_deg: 0.0    # mean direction the waves come FROM, clockwise from north [deg]
  spectrum: jonswap          # jonswap | pierson_moskowitz
  gamma: 3.3                 # JONSWAP peak enhancement [-], [1, 10]
  spreading_exponent: 0.0    # cos^n short-crested spreading [-]; 0 = long-crested, else [1, 100]
  components: 100            # regular components summed [-], [1, 4096]
  seed: 1                    # wave phases (and directions when short-crested)
