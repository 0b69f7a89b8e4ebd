"""The nonlinear 6-DOF hover and low-speed model of a buoyant rotorcraft, batch-first.

One concept per module (``docs/nonlinear.md`` derives them):

- :mod:`.rigid_body`: quaternion kinematics and Kirchhoff's equations of the hull
  with its 6x6 added mass (Munk moments from the velocity relative to the air);
- :mod:`.rotor_forces`: the rotors' thrust, torque and power from the rotor model of
  the linear derivatives (:func:`hoverlta.core.rotor.models.rotor_coefficients`);
- :mod:`.hull_drag`: quadratic cross-flow and axial hull drag;
- :mod:`.slung_load`: a load on an elastic cable (a spherical pendulum);
- :mod:`.vehicle`: :class:`~.vehicle.NonlinearVehicle`, the batched constants, and the
  state layout;
- :mod:`.equations`: the state derivative that assembles them;
- :mod:`.trim`, :mod:`.simulate`, :mod:`.linearize`: hover trim, fixed-step RK4
  simulation, numerical linearization.
"""
