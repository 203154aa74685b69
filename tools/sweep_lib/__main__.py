"""Entry point of tools/sweep (run through tools/gs_python, which finds a
Python with h5py and numpy)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from sweep_lib.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
