"""Test-wide settings: property tests are derandomized under CI (CI=true), so a landing never
depends on the examples one run happened to draw; locally they explore as usual."""

import os

from hypothesis import settings

settings.register_profile("ci", derandomize=True, database=None, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")
