# The sea state around one boat (environment_node, topic `waves`), one message per odometry
# message, with its stamp. Directions are REP 103 (world ENU); a calm sea has
# significant_height 0, components 0, elevation 0 and peak_encounter_frequency 0.
Header header                      # stamp: the odometry's; frame_id: the world frame
float64 significant_height         # [m] Hs of the spectrum
float64 peak_period                # [s] Tp of the spectrum
float64 direction                  # [rad] mean direction the waves travel TO, as an ENU yaw angle
                                   #       (counter-clockwise from east), in (-pi, pi]
float64 spreading_exponent         # [-] cos^n spreading about the mean direction; 0 = long-crested
uint32 components                  # number of regular wave components summed
float64 elevation                  # [m] free-surface elevation at the boat's CO, positive up
float64 peak_encounter_frequency   # [rad/s] encounter frequency of the peak component at the
                                   #         boat's speed over ground and heading
