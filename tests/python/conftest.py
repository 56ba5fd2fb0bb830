"""Shared fixtures of the volfuse Python tests: the data folder and the CLI binary."""
import os
import pathlib

import pytest


@pytest.fixture
def data_dir():
    return pathlib.Path(os.environ.get("VOLFUSE_DATA_DIR", "data"))


@pytest.fixture
def cli():
    path = os.environ.get("VOLFUSE_CLI")
    if not path:
        pytest.fail("VOLFUSE_CLI is not set (ctest sets it to the built volfuse binary)")
    return path
