"""hoverlta.paper: the paper's reproduction (docs/reproduction.md).

Every published number beside hoverlta's (:mod:`~hoverlta.paper.reproduction`,
read from ``data/published-values.csv`` only to be compared with), why a value
differs (:mod:`~hoverlta.paper.notes`), the paper's statements about control
mixing regenerated (:mod:`~hoverlta.paper.mixing_statements`) and its response
figures, Figs. 6-9 (:mod:`~hoverlta.paper.figures`). Computed by the analysis
API from the bundled vehicles: above :mod:`hoverlta.analysis`, beside
:mod:`hoverlta.sweeps` and :mod:`hoverlta.drawing`, below
:mod:`hoverlta.plotting` and :mod:`hoverlta.report`.
"""
