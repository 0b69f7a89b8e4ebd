"""Shared fixtures."""

import zlib

import numpy as np
import pytest


@pytest.fixture
def rng(request) -> np.random.Generator:
    """A random generator seeded by the test's node id: the inputs of a test never depend on
    which other tests ran before it, or in which order."""
    return np.random.default_rng(zlib.crc32(request.node.nodeid.encode()))
