"""abrods.analysis: the readings of abrods-sweep's runs, as a library.

    runs          a run's name, parameters, summary and time series on disk (shared with
                  abrods-sweep; standard library only)
    sweep         a sweep's runs as pandas tables (summaries, per-run events)
    stats         Wilson, Fisher, bootstrap and mean +- SE (scipy.stats)
    stationarity  the last third against the middle third, per run and per point
    events        plug events: fills, escapes, the end state, the time filled
    thetac        theta_c readings: plateau, end-filled, time-filled
    relaxation    the exponential approach to the stationary state
    compare       two sweeps, or two windows of one, point by point
    overlaps      contact depths (overlap tails)
    sorting       a mixture's purity in the trap
    tables        CSV (atomic) and Markdown tables
    figures       matplotlib figures saved atomically
    manifest      an experiment's TOML manifest

Modules are imported on demand (`from abrods.analysis import thetac`): importing the package
loads neither pandas nor matplotlib.
"""
