"""bench/experiments/exchange_margin.py: its count at margin 0 is the
output.plug-exchange observable's, sample by sample (the same rule written
twice, in Python and C++, on the same run), and a margin only keeps rods held
longer."""
import os
import subprocess
import sys

import abrods

SOURCE = os.environ.get("ABRODS_SOURCE", ".")
sys.path.insert(0, os.path.join(SOURCE, "bench", "experiments"))
import exchange_margin  # noqa: E402


def test_margin_zero_is_the_observables_count():
    # A narrow trap filling with persistent rods: traffic, and held rods leaving.
    sim = abrods.Simulation(abrods.Scene(trap_theta=60, tau=20, seed=3, output_sample_every=2,
                                         output_plug_exchange=True))
    counts = exchange_margin.exchange(sim, 120.0, 2.0, [0.0, 0.45])
    arrived, escaped, held = sim.arrived_A, sim.escaped_A, sim.held_A
    assert len(held) == 60
    assert counts[0.0] == (int(arrived[1:].sum()), int(escaped[1:].sum()), int(held[-1]))
    assert counts[0.0][0] > 10  # the check saw arrivals
    # Held longer with a margin: never fewer held at the end, never more arrivals or escapes.
    assert counts[0.45][2] >= counts[0.0][2]
    assert counts[0.45][1] <= counts[0.0][1]
    assert counts[0.45][0] <= counts[0.0][0]  # a rod joins only by coming to rest


def test_a_margin_is_the_observables_margin():
    # output.plug-exchange-margin is the same rule in C++ (distance to the triangle's edges).
    sim = abrods.Simulation(abrods.Scene(trap_theta=140, tau=0.5, seed=2, output_sample_every=2,
                                         output_plug_exchange=True, output_plug_exchange_margin=0.45))
    counts = exchange_margin.exchange(sim, 120.0, 2.0, [0.45])
    assert counts[0.45] == (int(sim.arrived_A[1:].sum()), int(sim.escaped_A[1:].sum()),
                            int(sim.held_A[-1]))
    assert counts[0.45][1] > 0  # held rods left beyond the margin


def test_bad_arguments_are_refused():
    script = os.path.join(SOURCE, "bench", "experiments", "exchange_margin.py")
    for args, said in ((["--seeds", "1", "--sample", "0"], "give 0 < sample"),
                       (["--seeds", "0"], "--seeds: give whole numbers"),
                       (["--seeds", "1", "--margins", "-1"], "--margins: give margins >= 0")):
        p = subprocess.run([sys.executable, script, "trap_theta=60", *args], capture_output=True, text=True)
        assert p.returncode != 0
        assert said in p.stderr, p.stderr
