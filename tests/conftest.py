"""pytest configuration of tests/: the shared helpers of ``_shared.py`` get pytest's assertion messages."""
import pytest

pytest.register_assert_rewrite("_shared")


@pytest.fixture(autouse=True)
def _close_figures():
    """No figure outlives its test (a test that opens one and fails still closes it)."""
    yield
    import sys
    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")
