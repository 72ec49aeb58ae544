"""Shared helpers of the Python tests: the C++ reference program (reference.cpp) and exact
comparisons of float64 arrays (bit for bit: -0.0 differs from 0.0, NaN equals the same NaN)."""

import os
import subprocess

import numpy as np
import pytest

SOURCE_DIR = os.environ.get("PROXEMICS_SOURCE_DIR",
                            os.path.join(os.path.dirname(__file__), "..", ".."))


def reference(command, numbers, *args):
    """Runs the C++ reference program on `numbers` (written as hexadecimal floats) and returns its
    output as a list of lines, each a list of tokens."""
    program = os.environ.get("PROXEMICS_REFERENCE")
    if not program:
        pytest.fail("PROXEMICS_REFERENCE (the reference program built by CMake) is not set")
    text = " ".join(float(x).hex() if not isinstance(x, str) else x for x in numbers)
    run = subprocess.run([program, command, *args], input=text, capture_output=True, text=True,
                         check=False)
    assert run.returncode == 0, run.stderr
    return [line.split() for line in run.stdout.splitlines()]


def floats(lines):
    """The hexadecimal floats of `lines` as one float64 array."""
    return np.array([float.fromhex(t) for line in lines for t in line], dtype=np.float64)


def assert_bits_equal(actual, expected):
    """Exact equality of two float64 arrays, bit for bit."""
    actual = np.ascontiguousarray(actual, dtype=np.float64).ravel()
    expected = np.ascontiguousarray(expected, dtype=np.float64).ravel()
    assert actual.shape == expected.shape
    diff = np.flatnonzero(actual.view(np.uint64) != expected.view(np.uint64))
    assert diff.size == 0, (f"{diff.size} of {actual.size} values differ, first at {diff[0]}: "
                            f"{actual[diff[0]]!r} != {expected[diff[0]]!r}")
