"""pytest configuration for the whole repository: the doctests of src/prp3lib and tests/."""
import pytest


@pytest.fixture(autouse=True)
def _close_figures():
    """No figure outlives its test (a test that opens one and fails still closes it)."""
    yield
    import sys
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")
