"""Python callbacks on triggers of simulated time (Simulation.add_callback): each
on its own whole-step interval, on the step grid the time series samples;
removable; an exception leaves run() at its step; callbacks that only read
leave the run bit-identical; the GIL is free while the simulator steps; at_end
hooks run at finish(); and the docs' observer example runs as printed."""
import os
import sys
import threading

import numpy as np
import pytest

import abrods

DOCS = os.path.join(os.environ.get("ABRODS_SOURCE", "."), "docs", "python.md")


def small(**keys):
    """A quick scene at dt 0.01 s: 120 rods unless the keys say how many."""
    count = {} if "species" in keys else {"count": 120}
    return abrods.Simulation(abrods.Scene(**{"trap_theta": 90, "seed": 5, "dt": 0.01, **count, **keys}))


def test_each_callback_on_its_own_interval():
    sim = small()
    calls = []
    a = sim.add_callback(lambda s: calls.append(("a", s.step_count)), every=0.3)
    b = sim.add_callback(lambda s: calls.append(("b", s.step_count)), every=0.5)
    assert (a.every, a.every_steps, b.every_steps) == (pytest.approx(0.3), 30, 50)
    assert sim.callbacks == [a, b]
    sim.run(1.05)
    sim.run(1.95)  # the grid is the step count since time 0, not the start of a run
    assert [k for n, k in calls if n == "a"] == list(range(30, 301, 30))
    assert [k for n, k in calls if n == "b"] == list(range(50, 301, 50))
    assert calls.index(("a", 150)) + 1 == calls.index(("b", 150))  # in the order added
    late = []
    sim.add_callback(lambda s: late.append(s.step_count), every=0.3)
    sim.run(0.9)  # added at step 300: first due at 330
    assert late == [330, 360, 390]


def test_a_resumed_run_has_no_callbacks_and_keeps_the_grid(tmp_path):
    sim = small()
    sim.add_callback(lambda s: None, every=1)
    sim.run(1.5)
    sim.checkpoint(str(tmp_path / "c.ckpt"))
    resumed = abrods.resume(str(tmp_path / "c.ckpt"))
    assert resumed.callbacks == []
    calls = []
    resumed.add_callback(lambda s: calls.append(s.step_count), every=0.4)
    resumed.run(1)
    assert calls == [160, 200, 240]


def test_a_callback_removed_is_not_called_again():
    sim = small()
    calls = []

    def a(s):
        calls.append(("a", s.step_count))
        if s.step_count == 100:
            s.remove_callback(b)  # from a callback, for the calls that follow

    a_cb = sim.add_callback(a, every=0.5)
    b = sim.add_callback(lambda s: calls.append(("b", s.step_count)), every=0.25)
    sim.run(2)
    assert [k for n, k in calls if n == "b"] == [25, 50, 75]  # 100 comes after a at 100
    assert [k for n, k in calls if n == "a"] == [50, 100, 150, 200]
    assert not b.attached and a_cb.attached and sim.callbacks == [a_cb]
    with pytest.raises(ValueError, match="not attached to this simulation"):
        sim.remove_callback(b)


def test_intervals_are_whole_steps_and_bad_ones_are_refused():
    sim = small()
    with pytest.warns(UserWarning, match=r"every = 0.014 s is 1.4 steps of dt 0.01 s: calling every 1 steps"):
        c = sim.add_callback(print, every=0.014)
    assert c.every_steps == 1 and c.every == pytest.approx(0.01)
    for bad in (0.005, 0, -1, float("inf"), float("nan"), 2e6):
        with pytest.raises(ValueError, match=r"add_callback: every = .* is out of range: dt \(0.01 s\) to 1e6 s"):
            sim.add_callback(print, every=bad)
    with pytest.raises(TypeError, match="fn must be callable"):
        sim.add_callback(3, every=1)
    with pytest.raises(TypeError, match="at_end must be None or callable"):
        sim.add_callback(print, every=1, at_end="x")
    with pytest.raises(TypeError):
        sim.add_callback(print, 1)  # every is a keyword


class Stop(Exception):
    pass


def test_an_exception_leaves_the_run_at_its_step():
    sim = small()

    def third(s):
        if s.step_count == 150:
            raise Stop("at 1.5 s")

    sim.add_callback(third, every=0.5)
    with pytest.raises(Stop, match="at 1.5 s"):
        sim.run(5)
    assert sim.step_count == 150 and sim.time == pytest.approx(1.5)
    sim.run(0.5)  # usable; it goes on from that step
    plain = small()
    plain.run(2)
    assert np.array_equal(sim.positions, plain.positions)
    assert np.array_equal(sim.angles, plain.angles)
    assert np.array_equal(sim.eta, plain.eta)


def test_a_checkpoint_from_a_callback_resumes_exactly(tmp_path):
    path = str(tmp_path / "c.ckpt")
    sim = small()
    sim.add_callback(lambda s: s.checkpoint(path) if s.step_count == 100 else None, every=0.5)
    sim.run(2)
    resumed = abrods.resume(path)
    assert resumed.step_count == 100
    resumed.run(1)
    assert np.array_equal(sim.positions, resumed.positions)
    assert np.array_equal(sim.eta, resumed.eta)


def read_everything(log):
    def look(s):
        log.append((s.time, s.positions, s.unwrapped_positions, s.angles.copy(), s.velocities,
                    s.species.copy(), s.timeseries, s.overlap, s.trap.contains(s.positions),
                    s.trap.distance_outside(s.positions), s.eta))
    return look


def test_callbacks_that_only_read_leave_the_run_bit_identical(tmp_path):
    keys = dict(species=["A", "B"], A_count=60, B_count=60, B_run_time=1, B_shuffle=0.05,
                output_sample_every=0.5)
    plain = small(output_timeseries=str(tmp_path / "plain.csv"), **keys)
    watched = small(output_timeseries=str(tmp_path / "watched.csv"), **keys)
    log = []
    watched.add_callback(read_everything(log), every=0.07)  # not a divisor of the 64-step chunk
    watched.add_callback(read_everything(log), every=0.5, at_end=read_everything(log))
    for sim in (plain, watched):
        sim.run(3.3)
        sim.run(2.7)
        sim.finish()
    assert len(log) == 85 + 12 + 1
    for name in ("positions", "unwrapped_positions", "angles", "velocities"):
        assert np.array_equal(getattr(plain, name), getattr(watched, name)), name
    assert (tmp_path / "plain.csv").read_bytes() == (tmp_path / "watched.csv").read_bytes()


def test_the_gil_is_free_while_stepping():
    # With a switch interval longer than the run, the main thread gives the GIL
    # up only where it releases it itself: a thread woken by the first call can
    # run before the next only if run() steps without the GIL.
    sim = small()
    go, ran = threading.Event(), threading.Event()
    seen = []

    def watch(s):
        if go.is_set():
            seen.append(ran.is_set())
        go.set()

    worker = threading.Thread(target=lambda: (go.wait(), ran.set()))
    before = sys.getswitchinterval()
    sys.setswitchinterval(1000.0)
    try:
        worker.start()
        sim.add_callback(watch, every=1)
        sim.run(5)
    finally:
        sys.setswitchinterval(before)
        go.set()
        worker.join()
    assert len(seen) == 4 and seen[-1]


def test_a_callback_cannot_run_or_finish():
    for what in ("run", "finish"):
        sim = small()
        sim.add_callback(lambda s: s.run(1) if what == "run" else s.finish(), every=0.5)
        with pytest.raises(ValueError, match=fr"{what}: called during run\(\) \(from a callback"):
            sim.run(1)
        assert sim.step_count == 50


def test_another_thread_cannot_touch_it_while_it_steps():
    # The GIL is free while run() steps in a worker thread: the main thread
    # gets a ValueError, not a view of a state that is changing under it.
    sim = small()
    started, stop = threading.Event(), threading.Event()
    ended = []

    def pace(s):
        started.set()
        if stop.is_set():
            raise Stop()

    def work():
        try:
            sim.run(1000)
        except Stop:
            ended.append(sim.step_count)

    sim.add_callback(pace, every=1)
    worker = threading.Thread(target=work)
    worker.start()
    refused = []
    try:
        started.wait()
        for _ in range(1000):  # the first try refuses unless it meets the worker in a callback
            try:
                sim.positions
            except ValueError as e:
                refused.append(str(e))
                break
    finally:
        stop.set()
        worker.join()
    assert refused and "run() is stepping it in another thread" in refused[0]
    assert ended and sim.positions.shape == (120, 2)  # usable once run() has returned


def test_at_end_runs_at_finish_after_the_outputs(tmp_path):
    out = tmp_path / "ts.csv"
    ends = []

    def at_end(s):
        ends.append((s.step_count, out.exists()))

    sim = small(output_timeseries=str(out))
    sim.add_callback(lambda s: None, every=1, at_end=at_end)
    gone = sim.add_callback(lambda s: None, every=1, at_end=lambda s: ends.append("removed"))
    sim.remove_callback(gone)
    with sim:
        sim.run(2)
    sim.finish()  # a second finish does nothing
    assert ends == [(200, True)]
    with pytest.raises(ValueError, match="add_callback: the simulation is finished"):
        sim.add_callback(print, every=1)
    # Leaving a with block by an exception finishes nothing: no at_end.
    sim = small()
    sim.add_callback(lambda s: None, every=1, at_end=at_end)
    with pytest.raises(Stop):
        with sim:
            sim.run(1)
            raise Stop()
    assert ends == [(200, True)]


def docs_block(heading):
    """The first indented code block after `heading` in docs/python.md, dedented."""
    with open(DOCS) as f:
        lines = f.read().split(heading, 1)[1].splitlines()
    block = []
    for ln in lines:
        if ln.startswith("    ") or (block and not ln.strip()):
            block.append(ln[4:])
        elif block:
            break
    return "\n".join(block)


def test_the_docs_observer_example_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code = docs_block("## Python observers: callbacks")
    assert "add_callback" in code and "sim.trap.contains" in code
    ns = {"__name__": "docs_python_md"}
    exec(compile(code, DOCS, "exec"), ns)
    sim = ns["sim"]
    table = np.genfromtxt(tmp_path / "census.csv", delimiter=",", names=True)
    assert table["time_s"] == pytest.approx(np.arange(5, sim.time + 1e-9, 5))
    # Its count of rods inside the trap is the time series' n_trap_A at the same steps.
    ts = sim.timeseries
    at = np.isin(np.round(ts["time"] / sim.dt), np.round(table["time_s"] / sim.dt))
    assert np.array_equal(table["inside_rods"], ts["n_trap_A"][at])
    assert table["inside_rods"][-1] > 10 and table["near_rods"].max() > 0
