"""The fuzz suite's guard (conftest): a numpy RuntimeWarning fails a fuzz test."""
import numpy as np
import pytest


def test_a_runtime_warning_is_an_error_in_the_fuzz_suite():
    with pytest.raises(RuntimeWarning, match="divide by zero"):
        np.divide(np.ones(2), np.zeros(2))
