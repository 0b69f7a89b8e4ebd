"""hoverlta.core.rotor."""
