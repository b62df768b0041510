"""scipy's Wilson, Fisher and bootstrap reproduce the hand-written statistics the tools used
before the package (their code is kept here as the reference), and the package's readings of
a sweep reproduce the committed per-run table of plug_events.py."""
import math
import os
import random

import pytest

from abrods.analysis import stats, thetac
from abrods.analysis.tables import read_rows

from conftest import ROOT


def wilson_by_hand(k, n, z):
    """abrods-thetac's Wilson score interval before the package."""
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * ((p * (1 - p) / n + z * z / (4 * n * n)) ** 0.5) / d
    return max(0.0, c - h), min(1.0, c + h)


def fisher_by_hand(k1, n1, k2, n2):
    """plug_events.py's two-sided Fisher test before the package."""
    total, filled = n1 + n2, k1 + k2

    def prob(x):
        return math.comb(n1, x) * math.comb(n2, filled - x) / math.comb(total, filled)

    seen = prob(k1)
    xs = range(max(0, filled - n2), min(n1, filled) + 1)
    return min(1.0, sum(prob(x) for x in xs if prob(x) <= seen * (1 + 1e-9)))


def bootstrap_by_hand(curve, boot, level, rng):
    """abrods-thetac's percentile bootstrap of the plateau crossing before the package."""
    thetas = sorted(curve)
    reps = []
    for _ in range(boot):
        e = [sum(s) / len(s) for s in ([rng.choice(curve[t]) for _ in curve[t]] for t in thetas)]
        c = thetac.crossing(thetas, e, 0.1)
        if c is not None:
            reps.append(c)
    reps.sort()
    q = lambda f: reps[min(len(reps) - 1, max(0, int(round(f * (len(reps) - 1)))))]  # noqa: E731
    return q(0.5 * (1 - level)), q(1 - 0.5 * (1 - level))


@pytest.mark.parametrize("n", [1, 4, 8, 16, 40])
def test_wilson_matches_the_hand_written_interval(n):
    for k in range(n + 1):
        # The hand-written one took z = 1.96 for 95 %; scipy the exact quantile 1.95996...
        lo, hi = stats.wilson(k, n, 0.95)
        ref = wilson_by_hand(k, n, 1.96)
        assert lo == pytest.approx(ref[0], abs=2e-5)
        assert hi == pytest.approx(ref[1], abs=2e-5)
        exact = wilson_by_hand(k, n, stats.normal_quantile(0.95))
        assert (lo, hi) == pytest.approx(exact, abs=1e-12)


def test_fisher_matches_the_hand_written_test():
    for k1, n1, k2, n2 in [(9, 16, 4, 16), (8, 8, 0, 8), (3, 8, 6, 8), (0, 5, 0, 7), (7, 8, 6, 8),
                           (1, 10, 9, 10), (5, 16, 5, 16)]:
        assert stats.fisher_exact(k1, n1, k2, n2) == pytest.approx(fisher_by_hand(k1, n1, k2, n2),
                                                                   rel=1e-9)
    # The committed comparison at 130 deg with 16 seeds: 9/16 against 4/16, p 0.15.
    assert round(stats.fisher_exact(9, 16, 4, 16), 2) == 0.15


def test_the_seed_bootstrap_matches_the_hand_written_one_within_its_resampling_error():
    # A noisy step at 125-130 deg; each percentile's resampling error over 4000 draws is a
    # fraction of the spread of the replicates' crossings.
    rng = random.Random(3)
    curve = {float(t): [(0.85 if t < 127 else 0.02) + rng.gauss(0, 0.3 if t in (125, 130) else 0.05)
                        for _ in range(8)] for t in range(110, 150, 5)}
    ref = bootstrap_by_hand(curve, 4000, 0.95, random.Random(12345))
    r = thetac.plateau_reading(curve, n_resamples=4000, seed=1)
    width = ref[1] - ref[0]
    assert r.seeds_lo == pytest.approx(ref[0], abs=0.1 * width)
    assert r.seeds_hi == pytest.approx(ref[1], abs=0.1 * width)


def test_the_events_of_the_committed_runs_are_the_committed_table():
    # plug_events.py's per-run table of the convergence sweeps (docs/data), read again.
    table = os.path.join(ROOT, "docs", "data", "sweeps", "conv_events.csv")
    workdir = os.path.join(ROOT, "docs", "data", "sweeps", "conv_default.d")
    if not (os.path.exists(table) and os.path.isdir(workdir)):
        pytest.skip("the committed runs are not in this tree")
    from abrods.analysis import events, runs as R
    committed = [r for r in read_rows(table) if r["workdir"] == "conv_default.d"]
    assert committed
    for r in committed:
        cols = list(r)
        params = {k: r[k] for k in cols[1:cols.index("seed")]}
        path = R.summary_path(workdir, params, r["seed"])[:-len(R.SUMMARY)] + R.SERIES
        e = events.series_events(path)
        assert str(e.filled_end).lower() == r["filled_end"]
        assert e.fills == int(r["fills"]) and e.escapes == int(r["escapes"])
        assert f"{e.filled_fraction_last_two_thirds:.3g}" == r["filled_fraction_last_two_thirds"]
        assert f"{e.eta_end:.4g}" == r["eta_end"]
