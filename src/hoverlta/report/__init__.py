"""hoverlta.report."""
