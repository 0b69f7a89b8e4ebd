"""The ``hoverlta reproduce`` report: HTML page, figures and comparison data."""
