"""Fixtures of the bad-input tests: the seed lab loaded once (skeleton files are read against it)."""

from __future__ import annotations

import pytest
from badinput_helpers import MODELS

import lgp


@pytest.fixture(scope="module")
def lab_problem() -> lgp.Problem:
    return lgp.load(MODELS / "seed_lab")
