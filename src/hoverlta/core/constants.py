"""Physical constants used by the numeric core (SI)."""

#: Standard acceleration of gravity [m/s^2] (equals the paper's 32.174 ft/s^2).
G0 = 9.80665

#: One international foot [m] (exact).
FT = 0.3048
#: One pound-force [N] (0.45359237 kg x G0, exact).
LBF = 4.4482216152605
#: One knot [m/s] (1852 m per hour, exact).
KNOT = 1852.0 / 3600.0

#: Default axial drag coefficient of an airship hull on ``V^(2/3)`` [-] (a typical figure
#: for streamlined hulls; the paper gives none).
AXIAL_DRAG_COEFFICIENT = 0.025
