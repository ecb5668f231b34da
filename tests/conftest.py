"""pytest configuration of tests/: the shared helpers of ``_shared.py`` get pytest's assertion messages."""
import pytest

pytest.register_assert_rewrite("_shared")

