"""``hoverlta explore``: a local web app that edits a vehicle and shows its hover dynamics live.

One reason: turn the page's knobs (payload, CB, rotors, tail arm, models) into a
vehicle and its analysis as JSON for the page's views, and serve the page.
Everything physical is the public API's (:func:`hoverlta.load_vehicle`,
:func:`hoverlta.analyze`, the sweep variant rules
:func:`hoverlta.model.parameters.apply_parameters`, the vehicle file reader and
writer); this package only maps controls to those and results to views.

Modules:

``controls``
    The page's controls: names, units, ranges; a query string -> the edited vehicle,
    validated like a vehicle file (errors carry the field path and the control).
``views``
    One analysed vehicle -> the JSON of every view (drawing geometry, roots in the
    s-plane, modes, Table 2, thrust margins, step responses), in display units.
``store``
    Uploaded vehicle files held in memory, keyed by their content's digest.
``app``
    The Starlette application (routes, JSON errors, the static page).
``server``
    Running it with uvicorn on a bound socket.

The page itself is ``static/`` (HTML, CSS and JavaScript, with plotly.js served
from the ``plotly`` package; nothing is fetched from the internet).
"""
