"""tools/sweep: deck matrices for grainshock (see cli.py, matrix.py,
collectors.py, runner.py, summary.py, slurm.py)."""
