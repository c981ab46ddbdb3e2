"""Parameter studies over the project's FMUs on Dask distributed (``scripts/sweep``).

- :mod:`sweeplib.study`: study files (TOML) and their designs (grid, Latin hypercube,
  Monte Carlo);
- :mod:`sweeplib.expr`: the safe expressions study files are written in;
- :mod:`sweeplib.cosim`: one case, an fmpy co-simulation of the study's FMU instances;
- :mod:`sweeplib.runner`: serial, LocalCluster and remote-cluster runs, the results table;
- :mod:`sweeplib.reports`: summaries, tables and plots of finished studies;
- :mod:`sweeplib.bench`: cases per second for 1 and 2 workers.

``docs/sweep.md`` is the user's guide.
"""
