"""Drawings of vehicles to scale: the three views (Fig. 1) and the centers (Fig. 2).

The vehicle drawings of a
:class:`~hoverlta.drawing.layout.VehicleLayout` (the geometry, strut ends
and rotor pairs included, is computed in :mod:`hoverlta.drawing.layout`,
never here). Every panel has equal aspect and all panels of a figure share
one scale [inch per metre]; ticks and dimensions are in the display unit
(ft or m). The modules, one reason each (import each name from its module):

- :mod:`.views`: the side/top/front projections of body axes, page scale;
- :mod:`.parts`: hull, fins, rotor disks with spin arrows, struts;
- :mod:`.labels`: point markers and label placement;
- :mod:`.dimensions`: dimension lines (lengths, stations, spacings, heights);
- :mod:`.sheet`: panel sizes of the three-view figure, to one scale;
- :mod:`.legend`: the legend and the notes under it;
- :mod:`.three_views`: the three-view figure (Fig. 1);
- :mod:`.centers`: the centers close-up (Fig. 2).
"""
