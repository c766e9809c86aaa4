"""Shared fixtures: the vendored robots and the `faultline` command line as the oracle.

The CLI binary is `$FAULTLINE_BIN`, else the workspace's `target/{debug,release}/faultline`
(whichever is newer), else it is built here with `cargo build -p faultline-examples`.
"""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import faultline

REPO = pathlib.Path(__file__).resolve().parents[2]
PANDA = REPO / "fixtures/robots/panda/example-robot-data/robots/panda_description/urdf/panda.urdf"
PLANAR3 = REPO / "fixtures/robots/planar3.toml"
K1207I = REPO / "fixtures/robots/k1207i.toml"
PANDA_Q = [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]


def _binary():
    if os.environ.get("FAULTLINE_BIN"):
        return os.environ["FAULTLINE_BIN"]
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    found = [p for p in (target / "debug/faultline", target / "release/faultline") if p.exists()]
    if not found:
        subprocess.run(["cargo", "build", "-q", "-p", "faultline-examples"], cwd=REPO, check=True)
        found = [target / "debug/faultline"]
    return str(max(found, key=lambda p: p.stat().st_mtime))


@pytest.fixture(scope="session")
def cli():
    """Runs `faultline ARGS... --json` and returns the parsed JSON."""
    binary = _binary()

    def run(*args):
        out = subprocess.run([binary, *map(str, args), "--json"], capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        return json.loads(out.stdout)

    return run


@pytest.fixture(scope="session")
def cli_binary():
    return _binary()


@pytest.fixture(scope="session")
def panda():
    return faultline.Robot.load(PANDA, tip="panda_hand")


@pytest.fixture(scope="session")
def planar3():
    return faultline.Robot.load(PLANAR3)


@pytest.fixture(scope="session")
def k1207i():
    return faultline.Robot.load(K1207I)


def qtext(q):
    """A configuration as the CLI's --q takes it (repr round-trips every double)."""
    return ",".join(repr(float(x)) for x in q)


def close(a, b, rel=1e-12):
    """Every entry of a within rel of b's largest magnitude (or of 1e-300)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert a.shape == b.shape, (a.shape, b.shape)
    scale = max(np.max(np.abs(b), initial=0.0), 1e-300)
    err = np.max(np.abs(a - b), initial=0.0)
    assert err <= rel * scale, f"max difference {err:e} > {rel:e} x {scale:e}"
