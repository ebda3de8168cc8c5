"""Shared fixtures: the `softgrasp` command the bindings are compared with.

The command is built from this checkout (`cargo build --bin softgrasp`, a
no-op when it is up to date) unless SOFTGRASP_BIN names a binary.
"""

import csv
import io
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[3]
CORPUS = REPO / "crates" / "softgrasp-model" / "tests" / "fuzz_corpus"


def _binary():
    given = os.environ.get("SOFTGRASP_BIN")
    if given:
        return Path(given)
    subprocess.run(
        ["cargo", "build", "--quiet", "--bin", "softgrasp"], cwd=REPO, check=True
    )
    target = Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    if not target.is_absolute():
        target = REPO / target
    return target / "debug" / "softgrasp"


class Cli:
    """Runs the command and reads its outputs."""

    def __init__(self, binary):
        self.binary = binary

    def run(self, *args):
        return subprocess.run(
            [str(self.binary), *map(str, args)], capture_output=True, text=True
        )

    def ok(self, *args):
        p = self.run(*args)
        assert p.returncode == 0, p.stderr
        return p.stdout

    def error_line(self, *args):
        """The one-line message of a rejected input, without `error: `."""
        p = self.run(*args)
        assert p.returncode == 2, (p.returncode, p.stdout, p.stderr)
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), p.stderr
        return lines[0][len("error: ") :]

    def json(self, *args):
        return json.loads(self.ok(*args))

    def csv(self, *args):
        """A CSV table as {column: array}; empty cells are NaN, and the
        column `valid` is bool."""
        return read_csv(self.ok(*args))


def read_csv(text):
    rows = list(csv.DictReader(io.StringIO(text)))
    assert rows, "the table has no rows"
    out = {}
    for key in rows[0]:
        cells = [r[key] for r in rows]
        if key == "valid":
            out[key] = np.array([c == "true" for c in cells])
        else:
            out[key] = np.array([float(c) if c else np.nan for c in cells])
    return out


@pytest.fixture(scope="session")
def cli():
    return Cli(_binary())


def assert_same(ours, theirs, rtol=1e-12, what=""):
    """Equal to `rtol` relative, NaN exactly where the other is NaN."""
    ours = np.asarray(ours, dtype=float)
    theirs = np.asarray(theirs, dtype=float)
    assert ours.shape == theirs.shape, what
    assert np.array_equal(np.isnan(ours), np.isnan(theirs)), what
    both = ~np.isnan(theirs)
    err = np.abs(ours[both] - theirs[both])
    bound = rtol * np.abs(theirs[both])
    bad = err > bound
    assert not bad.any(), f"{what}: {ours[both][bad][:5]} against {theirs[both][bad][:5]}"
