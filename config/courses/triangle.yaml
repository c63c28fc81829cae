# The default course of the example autopilot (rosparam-loaded into autopilot_node's private
# namespace by boat.launch, arg `course`). World ENU [m] (x east, y north), from the start at the
# origin. With the wind from the north (config/environment/steady_breeze.yaml) the first leg is a
# beat 60 m dead to windward (the mark lies in the no-go zone: at least one tack), the second a
# beam reach 50 m to the west, the third a broad reach (true wind angle 140 deg) of 78 m back to
# the start.
marks: [0.0, 60.0, -50.0, 60.0, 0.0, 0.0]   # [x1, y1, x2, y2, x3, y3] [m]
mark_radius: 5.0                            # a mark is rounded within this distance [m]
