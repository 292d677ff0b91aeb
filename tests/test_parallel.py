"""The one pool of worker processes (hylear_sumo/parallel): answers in order or as they finish, jobs to
one worker, weights sent once per version, a failed job for a worker that raises, dies or overruns (and
a fresh worker in its place), SIGINT ignored and stderr to the log in the workers, and no worker left
when the process that made the pool is killed with SIGKILL."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pool_jobs as jobs
import pytest

from hylear_sumo.parallel import ProcessPool, Weights, WorkerFailed, WorkerSettings

TESTS = Path(__file__).resolve().parent


def _alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.fixture(scope="module")
def pool():
    with ProcessPool(2, jobs.Counter, lambda i: (f"w{i}",), load_weights=jobs.load) as p:
        yield p


def test_map_keeps_the_jobs_order_and_each_worker_keeps_its_state(pool):
    answers = pool.map(jobs.echo, range(8))
    assert [a["job"] for a in answers] == list(range(8))
    assert {a["tag"] for a in answers} <= {"w0", "w1"} and len({a["pid"] for a in answers}) <= 2
    per = {}
    for a in answers:  # each worker's job counter only grows: one state object per process, kept
        assert a["jobs"] > per.get(a["pid"], 0)
        per[a["pid"]] = a["jobs"]


def test_a_job_for_one_worker_goes_to_it(pool):
    for w in (0, 1, 1, 0):
        assert pool.submit(jobs.echo, w, worker=w).result()["tag"] == f"w{w}"
    with pytest.raises(ValueError, match="no worker 5"):
        pool.submit(jobs.echo, 0, worker=5)


def test_weights_go_to_each_worker_once_per_version(pool):
    for version in (1, 1, 2, 2, 2):
        pool.publish(Weights(version, {"x": __import__("numpy").zeros(3)}))
        assert [pool.submit(jobs.weights_sum, None, worker=w).result() for w in (0, 1)] == [version, version]
    loads = [pool.submit(jobs.stats, None, worker=w).result()["loads"] for w in (0, 1)]
    assert all(seen[-2:] == [1, 2] and seen.count(1) == 1 and seen.count(2) == 1 for seen in loads)


def test_an_exception_a_death_and_an_overrun_fail_their_job_and_the_pool_goes_on(tmp_path):
    with ProcessPool(2, jobs.Counter, ("t",), timeout_s=3.0, job_name="episode") as p:
        handles = [p.submit(jobs.fail, 7), p.submit(jobs.crash, None), p.submit(jobs.sleep, 30), p.submit(jobs.echo, 1)]
        done = list(p.as_completed(handles))
        assert sorted(done, key=handles.index) == handles
        by = {h.fn.__name__: h for h in handles}
        assert by["fail"].failure.startswith("ValueError: bad job 7 (at pool_jobs.py:")
        assert by["crash"].failure == "WorkerDied: the worker process was killed by SIGSEGV during the episode"
        assert by["sleep"].failure == "Timeout: no result after 3 s; worker killed"
        assert by["echo"].failure is None and by["echo"].answer["job"] == 1
        assert p.replaced == 2  # the dead one and the overrunning one; a raising worker stays
        with pytest.raises(WorkerFailed, match="SIGSEGV"):
            by["crash"].result()
        assert p.map(jobs.echo, [5, 6])[1]["job"] == 6  # fresh workers took their places


def test_a_jobs_time_limit_runs_from_its_start_not_from_the_workers_start_up():
    with ProcessPool(1, jobs.SlowCounter, ("slow",), timeout_s=0.5) as p:
        first = p.submit(jobs.sleep, 0.1)
        assert first.result() == 0.1 and p.replaced == 0  # 1.5 s of start-up did not count
        late = p.submit(jobs.sleep, 5)
        assert list(p.as_completed([late])) == [late] and late.failure.startswith("Timeout: no result after 0.5 s")


def test_a_worker_that_cannot_start_fails_each_job_with_the_reason():
    with ProcessPool(1, jobs.broken_setup, ("x",)) as p:
        with pytest.raises(WorkerFailed, match="could not start: RuntimeError: cannot build x"):
            p.submit(jobs.echo, 1).result()


def test_workers_ignore_sigint_and_write_stderr_to_the_log(tmp_path):
    log = tmp_path / "logs" / "sumo.log"
    with ProcessPool(1, jobs.Counter, ("t",), settings=WorkerSettings(log_file=str(log))) as p:
        assert p.submit(jobs.sigint_ignored, None).result() is True
        assert p.submit(jobs.stderr_line, "a line for the log").result()
    assert "a line for the log" in log.read_text()


def test_no_worker_outlives_a_killed_parent():
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(TESTS), *sys.path])}
    proc = subprocess.Popen(
        [sys.executable, str(TESTS / "pool_jobs.py")],
        stdout=subprocess.PIPE,
        text=True,
        env=env,
        start_new_session=True,
    )
    try:
        pids = [int(x) for x in proc.stdout.readline().split()]
        assert len(pids) == 2 and all(_alive(p) for p in pids)
        os.kill(proc.pid, signal.SIGKILL)  # the parent only: its workers must follow it
        proc.wait(timeout=30)
        deadline = time.monotonic() + 20
        while any(_alive(p) for p in pids) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(_alive(p) for p in pids), "a worker outlived the process that made its pool"
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


def test_a_trainer_chooses_its_pool_by_executor_name():
    from hylear_sumo.parallel import make_pool

    with make_pool("local", 1, jobs.Counter, ("t",)) as p:
        assert isinstance(p, ProcessPool) and p.submit(jobs.echo, 3).result()["job"] == 3
    with pytest.raises(ValueError, match="unknown executor 'slurm': choose local or ray"):
        make_pool("slurm", 1, jobs.Counter, ("t",))
    with pytest.raises(ValueError, match="goes with the ray executor"):
        make_pool("local", 1, jobs.Counter, ("t",), address="auto")
