"""Physical constants used by the numeric core (SI)."""

#: Standard acceleration of gravity [m/s^2] (equals the paper's 32.174 ft/s^2).
G0 = 9.80665
