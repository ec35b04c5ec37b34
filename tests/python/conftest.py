"""What the viznav tests share: the source tree, vnhost, and a vnhost run made once."""
import csv
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]
VNHOST = os.environ.get("VNHOST", str(SOURCE / "build" / "bin" / "vnhost"))


def vnhost(*args, cwd=None):
    """Runs vnhost; its output on failure."""
    done = subprocess.run([VNHOST, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return done


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_json(path):
    with open(path) as f:
        return json.load(f)


@pytest.fixture(scope="session")
def source():
    return SOURCE
