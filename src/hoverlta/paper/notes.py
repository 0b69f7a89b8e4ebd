"""Why hoverlta's value differs from the paper's, per published-value id.

Shown only for rows whose difference exceeds the printed precision. The
explanations follow the project's model notes (the paper's own inconsistencies)
and hoverlta's measurements; they are text, not numbers used in any computation.
"""

_LAMB = (
    "hoverlta computes Lamb's exact spheroid coefficient with the displaced air's mass "
    "(rho V); the Appendix value is within about 2 % and is the bundled vehicles' input "
    "(model-notes). The paper's method (Ref. 9) is not stated."
)
_T1 = (
    "momentum theory with FM = 0.65 and eta = 0.92 gives 0.6-0.9 % less than Table 1 for all "
    "three configurations alike; the paper's constants (hp, density) or rounding are not stated"
)
_T1_TRIM = (
    "model-notes: no simple power-sharing model reproduces the trimmed column with the inferred "
    "geometry; hoverlta shows the cross-shafted (shared) pool here and the independent-engine "
    "value beside it (14,829 / 15,071 lb); the paper's value lies between the two"
)

REASONS: dict[str, str] = {
    "app_MAx": _LAMB,
    "app_MAy": _LAMB,
    "app_IA": _LAMB,
    "t1_untrimmed_bi": _T1,
    "t1_untrimmed_tri": _T1,
    "t1_untrimmed_quad": _T1,
    "t1_trimmed_bi": _T1 + "; trimmed equals untrimmed for the birotor as in the paper",
    "t1_trimmed_tri": _T1_TRIM,
    "t1_trimmed_quad": _T1_TRIM,
    "t2_col_qdot_tri": (
        "the inferred tail-rotor position (Fig. 1 is missing; model-notes) does not give all "
        "trirotor entries at once: -0.0430 with Eq. 10, -0.0413/-0.0429 with annular inflow"
    ),
    "t2_latc_pdot_tri": (
        "model-notes: the printed -0.07 conflicts with the trirotor's own longitudinal-cyclic "
        "q_dot 0.001 (the front rotors have the height of the birotor's)"
    ),
    "t2_latc_pdot_quad": "model-notes: -0.017 is probably a misprint of -0.17 (birotor: -0.17)",
    "t2_dlatc_pdot_bi": (
        "Eq. 10 derivatives give 1.752; the annular derivatives give 1.763, within the printed "
        "precision: the paper's differential-collective entries follow the annular model"
    ),
    "t2_dlatc_pdot_tri": "as t2_dlatc_pdot_bi: Eq. 10 gives 1.335, annular inflow 1.340",
    "t2_gearing_tri": (
        "0.73 is the geometric arm ratio (model-notes); it ignores that the tail rotor, at a "
        "lower trim thrust, has a smaller dT/dtheta0: zero q_dot needs 0.79 at full payload "
        "(0.74 at zero payload)"
    ),
    "t2_zero_thrust_factor": (
        "'approximately 50 %': the rotor's own dC_T/dtheta0 falls to 0.54 of its full-payload "
        "value; the vehicle's w_dot falls less (0.59) because the empty vehicle is lighter"
    ),
    "txt_twist_factor": "see t2_zero_thrust_factor: a factor of 1.7 to 1.8",
    "txt_heave_tau_quad": (
        "model-notes: the paper's own Table 2 w_dot and its 14 ft/s climb imply about 38 s; "
        "'30 s' contradicts them"
    ),
    "txt_heave_tau_bi": (
        "model-notes: the paper's own Table 2 w_dot and its 14 ft/s climb imply about 67 s; "
        "'60 s' contradicts them"
    ),
    "txt_ZIC": (
        "the closed form -Z_A/(M'_x omega_theta^2) with the Appendix inputs gives 62.2 ft "
        "(62.1 ft with the empty-vehicle DC); 62.7 ft needs the tail inertia also in pitch"
    ),
    "txt_ZIC_envelope": (
        "3.75 ft needs Z_DC = 1.85 ft (empty-vehicle DC) together with Z_IC = 62.7 ft; with "
        "hoverlta's Z_IC (see txt_ZIC) the instant center is 3.1 ft above the envelope"
    ),
    "txt_ZICstar_axis": (
        "9.4 ft with Z*_IC = 1.97 ft needs Z*_DC = 12.63 ft; the empty-vehicle DC (12.75 ft, IC "
        "1.96 ft) gives 9.28 ft, the loaded DC 10.22 ft: the paper's two lateral numbers "
        "disagree slightly"
    ),
    "txt_yaw_accel": (
        "model-notes: must read 0.02 deg/s^2/deg (Table 2); only that gives the paper's "
        "'about 30 s to rotate 90 deg' with 10 deg of cyclic"
    ),
    "txt_quad_yaw_point": "model-notes: the rotation point does not follow from Table 2's entries",
    "txt_tri_yaw_point": "model-notes: the rotation point does not follow from Table 2's entries",
    "txt_tri_yaw_gain": (
        "'about 25 %': adding main-rotor lateral cyclic for zero side force raises the yaw "
        "acceleration about the DC by 23.5 % in hoverlta (read at the printed precision, "
        "0.25 +- 0.005, this is outside)"
    ),
    "txt_quad_yaw_eff": "model-notes: 'reduced by about 85 %' is read as reduced to 85 %",
}

#: claims the paper states as bounds: hoverlta agrees when its value is within the bound
UPPER_BOUNDS = {"txt_long_damping"}
