"""hoverlta.analysis."""
