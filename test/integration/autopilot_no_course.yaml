# No marks: the autopilot holds the heading it starts with (or ~heading_setpoint).
marks: []
mark_radius: 5.0
