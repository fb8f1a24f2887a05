import os
import shutil
import subprocess

import pytest


def cli_path():
    """The quatviz executable of the same build (ctest says where), to compare messages with."""
    path = os.environ.get("QUATVIZ_CLI") or shutil.which("quatviz")
    if not path or not os.path.exists(path):
        pytest.skip("the quatviz CLI is not built here")
    return path


@pytest.fixture
def cli():
    path = cli_path()

    def run(*args):
        return subprocess.run([path, *args], capture_output=True, text=True)

    return run


@pytest.fixture
def display():
    if not os.environ.get("DISPLAY"):
        pytest.skip("PNG needs an X display (run under xvfb-run -a)")
