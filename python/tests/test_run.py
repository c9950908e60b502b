"""cobeam.run and cobeam.read_run: the same results as the command line, progress, Ctrl-C and
the callback's errors, checkpoints resumed, the GIL released, and every result read back."""
import filecmp
import json
import os
import signal
import threading
import time

import numpy as np
import pytest

import cobeam
from conftest import cli


def summary_cte(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        return json.load(f)["cte"]


def test_a_python_run_is_the_command_lines_run(tmp_path, small_silica):
    run = cobeam.run(small_silica, tmp_path / "py", threads=2, quiet=True)
    args = small_silica.command_line().split()[1:]
    args = [a.strip("'") for a in args]
    cmd = cli(*args, "--out", str(tmp_path / "cli"), "--threads", "2", "--quiet")
    assert cmd.returncode == 0, cmd.stderr
    assert run.summary["cte"] == summary_cte(tmp_path / "cli")  # every bit
    assert filecmp.cmp(tmp_path / "py" / "series.csv", tmp_path / "cli" / "series.csv", shallow=False)
    assert run.summary["case"] == cobeam.read_run(tmp_path / "cli").summary["case"]


def test_a_stopped_dict_case_resumes_from_the_command_line(tmp_path, small_silica):
    whole = cobeam.run(small_silica, tmp_path / "whole", quiet=True)
    case = cobeam.Case.from_dict(small_silica.to_dict())
    with pytest.raises(cobeam.RunInterrupted) as err:
        cobeam.run(case, tmp_path / "parts", stop_at_step=300, quiet=True)
    assert err.value.out == str(tmp_path / "parts")
    assert isinstance(err.value, KeyboardInterrupt)
    assert (tmp_path / "parts" / "case.toml").is_file()  # the case the run read, standalone
    cmd = cli("resume", str(tmp_path / "parts"), "--quiet")
    assert cmd.returncode == 0, cmd.stderr
    assert summary_cte(tmp_path / "parts") == whole.summary["cte"]


def test_progress_is_heard_to_the_last_step(tmp_path, small_silica):
    heard = []
    run = cobeam.run(small_silica, tmp_path / "r", progress=heard.append, progress_interval=0.0, quiet=True)
    assert [p.done for p in heard] == list(range(1, run.summary["steps"] + 1))  # interval 0: every step
    assert all(p.stage == "explicit" and p.total == run.summary["steps"] for p in heard)
    assert heard[-1].simulated_time == pytest.approx(run.summary["simulated_time"], rel=1e-12)
    static = []
    cobeam.run(small_silica.copy().set("solver", "static"), tmp_path / "s", progress=static.append, quiet=True)
    increments = small_silica.get("static.increments")
    assert [(p.stage, p.done, p.total) for p in static] == [("static", k, increments) for k in range(1, increments + 1)]


def test_an_error_in_the_callback_stops_at_a_checkpoint_that_resumes(tmp_path, small_silica):
    whole = cobeam.run(small_silica, tmp_path / "whole", quiet=True)

    def fail(p):
        if p.done >= 200:
            raise ValueError("enough")

    with pytest.raises(ValueError, match="enough"):
        cobeam.run(small_silica, tmp_path / "r", progress=fail, progress_interval=0.0, quiet=True)
    assert not (tmp_path / "r" / "summary.json").exists()
    resumed = cobeam.resume(tmp_path / "r", quiet=True)
    assert resumed.summary["cte"] == whole.summary["cte"]


def test_ctrl_c_stops_an_explicit_run_at_a_checkpoint_and_python_keeps_its_handler(tmp_path, small_silica):
    def interrupt(p):
        if p.done == 100:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(cobeam.RunInterrupted, match="signal 2"):
        cobeam.run(small_silica, tmp_path / "r", progress=interrupt, progress_interval=0.0, quiet=True)
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with pytest.raises(KeyboardInterrupt):  # Ctrl-C is Python's again
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)
    assert cobeam.resume(tmp_path / "r", quiet=True).summary["steps"] > 100


def test_ctrl_c_stops_a_static_run_after_its_increment(tmp_path, small_silica):
    case = small_silica.copy().update({"solver": "static", "static.increments": 3})
    with pytest.raises(KeyboardInterrupt) as err:
        cobeam.run(case, tmp_path / "r", progress=lambda p: os.kill(os.getpid(), signal.SIGINT), quiet=True)
    assert not isinstance(err.value, cobeam.RunInterrupted)  # a static run has no checkpoint
    assert not (tmp_path / "r" / "summary.json").exists()


def test_the_gil_is_released_while_a_run_computes(tmp_path, small_silica):
    case = small_silica.copy().set("packing.ls.particles", 3000)
    worker = threading.Thread(target=cobeam.run, args=(case, tmp_path / "r"), kwargs={"quiet": True})
    ticks = [time.perf_counter()]
    worker.start()
    while worker.is_alive():
        time.sleep(0.005)
        ticks.append(time.perf_counter())
    worker.join()
    duration = ticks[-1] - ticks[0]
    assert duration > 0.5, "the run took too short a time to tell"
    # Python ran throughout: a GIL held by the run would stall this loop for the whole run (the
    # bound leaves room for a loaded machine's scheduling delays).
    assert max(np.diff(ticks)) < 0.3 * duration


def test_frames_series_and_probes_read_back(tmp_path, small_silica):
    meshio = pytest.importorskip("meshio")
    run = cobeam.run(small_silica, tmp_path / "r", quiet=True)
    frames = run.frames
    assert len(frames) >= 2 and frames[0].time == 0 and frames[-1].time == pytest.approx(run.summary["simulated_time"])
    first, last = frames[0], frames[-1]
    assert np.all(first.displacement == 0)
    assert np.allclose(last.positions - last.displacement, first.positions, rtol=0, atol=1e-15)
    assert np.all(last.temperature == 10.0) and np.all(first.temperature == 0.0)  # ramp_to, held
    assert last.stress.shape == (len(last.positions), 3, 3) and last.alive.all()
    trace = np.trace(last.stress, axis1=1, axis2=2)
    assert np.allclose(trace, last.arrays["stress_first_invariant"], rtol=1e-12, atol=1e-6)
    other = meshio.read(last.path)  # an independent reader of the same file
    assert np.array_equal(other.points, last.positions)
    for name in ("displacement", "stress", "phase", "alive", "radius"):
        assert np.array_equal(other.point_data[name].reshape(last.arrays[name].shape), last.arrays[name]), name
    series = run.series
    assert list(series["step"])[-1] == run.summary["steps"]
    assert series["cte_x_per_K"].iloc[-1] == pytest.approx(run.summary["cte"]["x"], rel=1e-9)
    assert run.probes == {}
    assert np.array_equal(run.cte, [run.summary["cte"][a] for a in "xyz"])


def test_series_without_pandas_is_a_dict_of_arrays(tmp_path, small_silica, monkeypatch):
    pandas = pytest.importorskip("pandas")
    run = cobeam.run(small_silica, tmp_path / "r", quiet=True)
    frame = run.series
    import builtins

    real_import = builtins.__import__

    def no_pandas(name, *args, **kwargs):
        if name == "pandas":
            raise ImportError("no pandas here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_pandas)
    arrays = cobeam.read_run(tmp_path / "r").series
    assert isinstance(arrays, dict) and list(arrays) == list(frame.columns)
    for name in frame.columns:
        assert np.array_equal(arrays[name], frame[name].to_numpy(dtype=float), equal_nan=True), name
    del pandas


def test_a_folder_without_a_finished_run_is_an_error(tmp_path):
    with pytest.raises(cobeam.Error, match="no summary.json"):
        cobeam.read_run(tmp_path)
