"""Bad input, as a hostile new user gives it: every case exits 2 (or raises
ValueError in Python) with one line that names the flag or file, before any
work starts; it writes no output and leaves every file that was there as it
was. Then the cases that must now work: outputs to devices, FIFOs and
symlinks, frames kept on SIGINT, --area-fraction with a trap."""
import hashlib
import math
import os
import re
import signal
import stat
import subprocess
import time

import pytest

BINARY = os.environ.get("ABRODS_BIN", "abrods")


def run(args, cwd, **kw):
    return subprocess.run([BINARY, *args], capture_output=True, text=True, cwd=cwd, **kw)


def snapshot(d):
    """Every file under d (no dirs), with a hash of its bytes and its mode."""
    out = {}
    for root, _, files in os.walk(d):
        for f in files:
            p = os.path.join(root, f)
            st = os.lstat(p)
            if stat.S_ISLNK(st.st_mode):
                out[p] = ("link", os.readlink(p))
            elif stat.S_ISREG(st.st_mode):
                with open(p, "rb") as fh:
                    out[p] = (hashlib.sha256(fh.read()).hexdigest(), st.st_mode)
            else:
                out[p] = ("special", st.st_mode)
    return out


@pytest.fixture
def work(tmp_path):
    """A directory with a scene, a placement, a checkpoint and a read-only file."""
    (tmp_path / "scene.ini").write_text("duration = 1\n[trap]\ntheta = 90\n")
    (tmp_path / "ro.csv").write_text("keep me\n")
    os.chmod(tmp_path / "ro.csv", 0o444)
    (tmp_path / "rodir").mkdir()
    os.chmod(tmp_path / "rodir", 0o555)
    (tmp_path / "afile").write_text("not a directory\n")
    r = run(["-q", "--duration", "0.2", "--output.checkpoint", "run.ckpt"], tmp_path)
    assert r.returncode == 0, r.stderr
    (tmp_path / "place.csv").write_text("species,x,y,angle\nA,1,1,0\nA,3,3,1\n")
    (tmp_path / "big.ini").write_text("v = 0.3\n" * 300000)
    (tmp_path / "longvalue.ini").write_text("v = " + "9" * 100000 + "\n")
    yield tmp_path
    os.chmod(tmp_path / "rodir", 0o755)


# (arguments, what the one line must contain: the flag or file, then part of
# the range or reason). Each runs with --duration 1e7 unless it gives one, and
# with a time series to out.csv unless it gives one, so that "no output
# written" is checked for every case.
CASES = [
    # Numbers: decimal only, finite, in range.
    (["--v", "0x1p-2"], ["--v", "is not a number"]),
    (["--tau", "0x14"], ["--tau", "is not a number"]),
    (["--v", " 0.3"], ["--v", "is not a number"]),
    (["--v", "0.3 "], ["--v", "is not a number"]),
    (["--v", "nan"], ["--v", "is not a number"]),
    (["--tau", "1e-308"], ["--tau", "out of range"]),
    (["--v", "1e999"], ["--v", "out of range"]),
    (["--seed", "0x10"], ["--seed", "whole number"]),
    # Given twice.
    (["--v", "0.3", "--v", "0.4"], ["--v", "given twice (0.3 and 0.4)"]),
    (["--trap.theta=70", "--trap.theta", "80"], ["--trap.theta", "given twice"]),
    (["--config", "scene.ini", "--config", "scene.ini"], ["--config", "given twice"]),
    (["--config", "dup.ini"], ["dup.ini", "'trap.theta' is given twice"]),
    # Scene files.
    (["--config", "."], ["--config .", "is a directory"]),
    (["--config", "missing.ini"], ["--config missing.ini", "no such file"]),
    (["--config", "big.ini"], ["--config big.ini", "over 1 MiB"]),
    (["--config", "longvalue.ini"], ["--v", "characters)"]),
    # Species.
    (["--species", "A,"], ["--species", "empty species name"]),
    (["--species", ",A"], ["--species", "empty species name"]),
    (["--species", "A,,B"], ["--species", "empty species name"]),
    # At most 1e9 steps.
    (["--dt", "1e-12", "--duration", "1"], ["--dt", "more than 1e9"]),
    # Threads: Box2D keeps at most 64 workers.
    (["--threads", "65"], ["--threads", "0 to 64"]),
    (["--threads", "256"], ["--threads", "0 to 64"]),
    # Clear messages.
    (["--trap.theta", "1e-9"], ["--trap.theta", "<= theta < 180 degrees"]),
    (["--trap.theta", "5"], ["--trap.theta", "<= theta < 180 degrees"]),
    (["--format", "json"], ["--format", "--list-keys"]),
    # Output paths, checked before the first step.
    (["--output.timeseries", "nodir/x.csv"], ["--output.timeseries nodir/x.csv", "does not exist"]),
    (["--output.timeseries", "afile/x.csv"], ["--output.timeseries afile/x.csv", "not a directory"]),
    (["--output.timeseries", "rodir/x.csv"], ["--output.timeseries rodir/x.csv", "not writable"]),
    (["--output.summary", "rodir/x.csv"], ["--output.summary rodir/x.csv", "not writable"]),
    (["--output.checkpoint", "rodir/x.ckpt"], ["--output.checkpoint", "not writable"]),
    (["--output.snapshot", "nodir/x.xyz"], ["--output.snapshot", "does not exist"]),
    (["--output.gsd", "nodir/x.gsd"], ["--output.gsd nodir/x.gsd", "does not exist"]),
    (["--output.gsd", "/dev/null"], ["--output.gsd /dev/null", "not a regular file"]),
    (["--output.png", "nodir/f%03d.png"], ["--output.png", "does not exist"]),
    (["--output.timeseries", "ro.csv"], ["--output.timeseries ro.csv", "read-only"]),
    (["--output.timeseries", "."], ["--output.timeseries .", "is a directory"]),
    (["--output.timeseries", "same.csv", "--output.summary", "./same.csv"],
     ["--output.timeseries same.csv and --output.summary ./same.csv", "same file"]),
    (["--output.timeseries", "t.csv", "--output.checkpoint", "t.csv"], ["same file"]),
    (["--config", "scene.ini", "--output.timeseries", "scene.ini"],
     ["--output.timeseries scene.ini", "scene file"]),
    (["--placement", "file", "--placement-file", "place.csv", "--output.summary", "place.csv"],
     ["--output.summary place.csv", "placement file"]),
    (["--resume", "run.ckpt", "--output.timeseries", "run.ckpt"],
     ["--output.timeseries run.ckpt", "checkpoint being resumed"]),
    # A resumed run only writes checkpoints where it is told.
    (["--resume", "run.ckpt", "--output.checkpoint-every", "0.1"],
     ["--output.checkpoint-every", "needs --output.checkpoint"]),
    # Damaged checkpoints.
    (["--resume", "flipped.ckpt"], ["--resume flipped.ckpt", "checksum does not match"]),
    (["--resume", "cut.ckpt"], ["--resume cut.ckpt", "checksum does not match"]),
    (["--resume", "scene.ini"], ["--resume scene.ini", "does not start as one"]),
]


def prepare(work):
    (work / "dup.ini").write_text("[trap]\ntheta = 70\ntheta = 80\n")
    ck = (work / "run.ckpt").read_bytes()
    flipped = bytearray(ck)
    flipped[len(ck) // 2] ^= 0x04
    (work / "flipped.ckpt").write_bytes(bytes(flipped))
    (work / "cut.ckpt").write_bytes(ck[: len(ck) - 7])


@pytest.mark.parametrize("args,says", CASES, ids=[" ".join(c[0]) for c in CASES])
def test_refused_before_any_work(work, args, says):
    prepare(work)
    args = list(args)
    # A run of 1e7 s could not end within the subprocess' timeout: exit 2
    # shows the case was refused before the first step, not after a run.
    if "--duration" not in args:
        args += ["--duration", "1e7"]
    if not any(a.startswith("--output.timeseries") for a in args):
        args += ["--output.timeseries", "out.csv"]
    before = snapshot(work)
    r = run(["-q", *args], work, timeout=120)
    assert r.returncode == 2, (args, r.returncode, r.stderr)
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, r.stderr
    for s in says:
        assert s in lines[0], (s, lines[0])
    assert len(lines[0]) < 400, lines[0]
    assert "nan" not in lines[0].lower().split(), lines[0]
    # Nothing written, nothing touched.
    assert snapshot(work) == before


@pytest.mark.parametrize("duration,dt,steps", [("0.01", "0.02", 1), ("1.011", "0.02", 51)])
def test_a_duration_between_steps_is_rounded_with_a_note(tmp_path, duration, dt, steps):
    r = run(["-q", "--duration", duration, "--dt", dt, "--output.timeseries", "t.csv",
             "--output.sample-every", dt], tmp_path)
    assert r.returncode == 0, r.stderr
    assert f"--duration = {duration} s is" in r.stderr and f"simulating {steps} steps" in r.stderr
    last = (tmp_path / "t.csv").read_text().strip().splitlines()[-1]
    assert math.isclose(float(last.split(",")[0]), steps * float(dt), rel_tol=1e-9), last


def test_a_byte_order_mark_is_skipped(tmp_path):
    (tmp_path / "bom.ini").write_bytes(b"\xef\xbb\xbfduration = 0.2\n")
    r = run(["-q", "--config", "bom.ini", "--print-scene"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert "duration = 0.2" in r.stdout


def rods_of(stdout):
    return int(re.search(r"abrods: (\d+) rods", stdout).group(1))


def test_area_fraction_is_honoured_with_a_trap(tmp_path):
    """The box's area over the rod's, times phi: 0.05 and 0.2 give rod counts in
    the ratio 1:4, and neither is the fill-1.2 count; the species' own key wins."""
    counts = {}
    for args in (["--area-fraction", "0.05"], ["--area-fraction", "0.2"], ["--A.area-fraction", "0.2"],
                 []):
        r = run(["-q", "--duration", "0.02", *args], tmp_path)
        assert r.returncode == 0, r.stderr
        counts[" ".join(args)] = rods_of(r.stdout)
    fill = counts[""]
    a, b = counts["--area-fraction 0.05"], counts["--area-fraction 0.2"]
    assert abs(b - 4 * a) <= 2, counts
    assert counts["--A.area-fraction 0.2"] == b
    assert a != fill and b != fill
    # And in a scene file that has a trap section.
    (tmp_path / "af.ini").write_text("area-fraction = 0.2\n[trap]\ntheta = 90\n")
    r = run(["-q", "--duration", "0.02", "--config", "af.ini"], tmp_path)
    assert r.returncode == 0 and rods_of(r.stdout) == b, r.stderr


def test_the_time_series_goes_to_stdout(tmp_path):
    r = run(["--duration", "5", "-q", "--output.timeseries", "/dev/stdout"], tmp_path)
    assert r.returncode == 0, r.stderr
    rows = [ln for ln in r.stdout.splitlines() if re.match(r"^\d", ln)]
    assert r.stdout.startswith("time[s],eta[1]")
    assert len(rows) == 5


def test_a_fifo_is_written_in_place(tmp_path):
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    reader = subprocess.Popen(["cat", str(fifo)], stdout=subprocess.PIPE)
    r = run(["-q", "--duration", "1", "--output.timeseries", str(fifo)], tmp_path)
    out = reader.communicate(timeout=30)[0].decode()
    assert r.returncode == 0, r.stderr
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert out.startswith("time[s],eta[1]")


def test_a_symlink_is_followed_and_kept(tmp_path):
    (tmp_path / "data").mkdir()
    os.symlink("data/target.csv", tmp_path / "link.csv")
    r = run(["-q", "--duration", "1", "--output.timeseries", "link.csv"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert os.path.islink(tmp_path / "link.csv")
    assert (tmp_path / "data" / "target.csv").read_text().startswith("time[s]")


def test_sigint_keeps_the_frames_and_says_so(tmp_path):
    (tmp_path / "f000.png").write_bytes(b"an earlier frame")
    p = subprocess.Popen([BINARY, "-q", "--duration", "200", "--output.png", "f%03d.png",
                          "--output.png-every", "5", "--output.png-size", "100"], cwd=tmp_path,
                         stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (tmp_path / "f001.png").exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    err = p.communicate(timeout=60)[1]
    assert p.returncode == 130, err
    assert "kept" in err and "PNG frame" in err, err
    assert (tmp_path / "f000.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "f001.png").exists()


def test_python_run_makes_the_command_lines_checks():
    abrods = pytest.importorskip("abrods")
    try:
        abrods.Simulation
    except ImportError:
        pytest.skip("the module's extension is not built (scripts/sanitize builds none)")
    sim = abrods.Simulation(abrods.Scene(count=10))
    for bad in (1e17, 1e20, -1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="run: seconds"):
            sim.run(bad)
    with pytest.warns(UserWarning, match="simulating 1 steps"):
        sim.run(0.011)
    assert sim.step_count == 1
    sim.run(0.04)
    sim.finish()
    with pytest.raises(ValueError, match="finished"):
        sim.run(0.02)
