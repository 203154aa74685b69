"""What the Python test harnesses (tests/fuzz, tests/faults) check in a run
of the binary, in one place: a snapshot that must open with finite fields,
and the few helpers both use to run and describe a child process."""
import os
import shutil
import signal
import tempfile
from pathlib import Path

import h5py
import numpy as np


def read_snapshot(path):
    """(problem or None, set of dataset paths) of the HDF5 snapshot at PATH (a pathlib.Path)."""
    names = set()
    try:
        with h5py.File(path, "r") as f:
            f.visititems(lambda name, obj: names.add("/" + name) if isinstance(obj, h5py.Dataset) else None)
            fields = f.get("fields")
            if not isinstance(fields, h5py.Group):
                return f"{path.name}: no /fields group", names
            for name, data in fields.items():
                if isinstance(data, h5py.Dataset) and not np.isfinite(data[()]).all():
                    return f"{path.name}: non-finite values in /fields/{name}", names
    except Exception as e:  # h5py raises many kinds on a damaged file; any of them is the finding
        return f"{path.name}: cannot be read with h5py ({e})", names
    return None, names


def child_environment():
    """One OpenMP thread per run unless the caller chose: the harnesses run several at once, and
    threads spinning at barriers on a shared core make each tiny run many times slower."""
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    return env


def signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


def first_line(text):
    lines = text.strip().splitlines()
    return lines[0][:200] if lines else ""


class FailureKeeper:
    """Moves failing cases' folders to the keep directory (made on the first failure, named PREFIX...)."""

    def __init__(self, keep_dir, prefix):
        self.keep_dir = Path(keep_dir) if keep_dir else None
        self.prefix = prefix

    def keep(self, folder):
        if self.keep_dir is None:
            self.keep_dir = Path(tempfile.mkdtemp(prefix=self.prefix))
        self.keep_dir.mkdir(parents=True, exist_ok=True)
        target = self.keep_dir / folder.name
        shutil.rmtree(target, ignore_errors=True)
        shutil.move(str(folder), str(target))
        return target
