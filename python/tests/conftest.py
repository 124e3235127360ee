# The module under test comes from PYTHONPATH (ctest: build/python); the
# command line it is compared with from UBOT_CLI (ctest: build/tools/ubot).
import json
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def cli():
    path = os.environ.get("UBOT_CLI", str(REPO / "build" / "tools" / "ubot"))
    if not os.access(path, os.X_OK):
        pytest.skip(f"no ubot command line at {path} (set UBOT_CLI)")

    def run(*args, json_output=False):
        out = subprocess.run([path, *map(str, args)], check=True, capture_output=True, text=True).stdout
        return json.loads(out) if json_output else out

    return run


def gene_text(row):
    # repr() is the shortest text that reads back as the same double.
    return ",".join(repr(float(x)) for x in row)
