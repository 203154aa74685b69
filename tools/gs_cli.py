"""Command-line conventions shared by the grainshock tools: a usage error
prints one line naming the tool and exits with status 2; a tool started
directly by a Python without numpy and h5py hands itself to tools/gs_python,
which finds one that has them."""
import argparse
import os
import sys


def use_scientific_python():
    """Re-executes the calling tool under tools/gs_python unless numpy and h5py import here."""
    try:
        import h5py  # noqa: F401
        import numpy  # noqa: F401
        return
    except ImportError:
        pass
    if os.environ.get("GRAINSHOCK_TOOL_REEXEC"):
        return  # gs_python chose this interpreter; let the tool report what is missing
    os.environ["GRAINSHOCK_TOOL_REEXEC"] = "1"
    launcher = os.path.join(os.path.dirname(os.path.abspath(__file__)), "gs_python")
    os.execv(launcher, [launcher, os.path.abspath(sys.argv[0])] + sys.argv[1:])


class ToolArgumentParser(argparse.ArgumentParser):
    def error(self, message):
        sys.stderr.write("%s: error: %s (see --help)\n" % (self.prog, message))
        sys.exit(2)
