"""The CLI the package is compared with: HYPOID_BIN, or the workspace's
release build."""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli():
    exe = pathlib.Path(os.environ.get("HYPOID_BIN", ROOT / "target" / "release" / "hypoid"))
    if not exe.is_file():
        pytest.fail(f"{exe}: no hypoid binary (cargo build --release, or set HYPOID_BIN)")

    def run(*args, check=True):
        return subprocess.run(
            [str(exe), *args], capture_output=True, text=True, check=check
        )

    return run
