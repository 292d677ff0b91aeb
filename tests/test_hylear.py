"""HyLEAR: the mix schedule, the interposed collector, collector + learner processes, kill and resume."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from training_helpers import children, group_gone, small_training_args, wait_for_checkpoint_with_updates

from hylear_sumo.checkpoint import read_meta
from hylear_sumo.learning.navsac import NavSACConfig
from hylear_sumo.learning.replay import ReplayBuffer
from hylear_sumo.observation.encoder import VECTOR_SIZE
from hylear_sumo.scenarios.scenes import Scene
from hylear_sumo.training.train_hylear import (
    ORIGINAL_MIX,
    GivenPlan,
    HyLEARConfig,
    InterposedCollector,
    MixSchedule,
    choose_action,
    stratified_sample,
)

CLI = [sys.executable, "-m", "hylear_sumo.cli.main"]


def test_the_mix_follows_its_schedule():
    mix = MixSchedule(start=1.0, floor=0.1, anneal_steps=1000)
    assert [mix.beta(s) for s in (0, 250, 500, 1000, 5000)] == pytest.approx([1.0, 0.775, 0.55, 0.1, 0.1])
    assert ORIGINAL_MIX.beta(0) == ORIGINAL_MIX.beta(10**9) == 1.0
    assert mix.planner_policy(2) == pytest.approx([0.1, 0.1, 0.8])
    pi = np.array([0.7, 0.2, 0.1])
    assert mix.probabilities(2, pi, 500) == pytest.approx(0.55 * np.array([0.1, 0.1, 0.8]) + 0.45 * pi)
    with pytest.raises(ValueError):
        MixSchedule(floor=1.5)


@pytest.mark.parametrize("steps", [0, 600, 2000])
def test_the_executed_actions_are_distributed_as_the_mix(steps):
    mix = MixSchedule(start=1.0, floor=0.1, anneal_steps=1200)
    pi = np.array([0.05, 0.15, 0.8])
    rng = np.random.default_rng(7)
    n = 40_000
    asked = []
    draws = [choose_action(mix, 0, lambda: asked.append(1) or pi, steps, rng) for _ in range(n)]
    counts = np.bincount(draws, minlength=3)
    expected = mix.probabilities(0, pi, steps)
    assert counts / n == pytest.approx(expected, abs=0.01)  # 4 standard errors at n = 40,000
    # the student's network runs only on the draws where the student acts: a (1 - beta) share of them
    assert len(asked) / n == pytest.approx(1.0 - mix.beta(steps), abs=0.01)


def test_the_student_is_not_asked_while_the_planner_alone_drives():
    def never():
        raise AssertionError("pi asked at beta = 1")

    rng = np.random.default_rng(0)
    assert {choose_action(ORIGINAL_MIX, a, never, 10**6, rng) for a in (0, 1, 2) for _ in range(200)} == {0, 1, 2}
    only_pi = MixSchedule(start=0.0, floor=0.0)
    assert {choose_action(only_pi, 0, lambda: np.array([0.0, 0.0, 1.0]), 0, rng) for _ in range(200)} == {2}


def test_stratified_batches_hold_the_rare_brake_labels():
    cfg = NavSACConfig(batch_size=64, buffer_size=1000)
    buf = ReplayBuffer(1000, cfg.image.shape, VECTOR_SIZE, seed=0)
    o = {"image": np.zeros(cfg.image.shape, np.uint8), "vector": np.zeros(VECTOR_SIZE, np.float32)}
    for i in range(1000):
        buf.add(o, 0, 0.0, o, False, label=2 if i % 50 == 0 else 0)  # 2 % brake labels
    shares = [np.mean(stratified_sample(buf, 64, 0.25)["label"] == 2) for _ in range(50)]
    assert min(shares) >= 0.25 and np.mean([np.mean(buf.sample(64)["label"] == 2) for _ in range(50)]) < 0.1


def test_the_collector_plans_once_per_step_and_the_teacher_uses_that_plan():
    cfg = NavSACConfig()
    collector = InterposedCollector(cfg, HyLEARConfig(), seed=0)
    calls = []
    plan = collector.paths.plan
    collector.paths.plan = lambda obs: calls.append(obs.step) or plan(obs)
    assert isinstance(collector.teacher.paths, GivenPlan)
    ep = collector.episode(Scene("01", ped_speed=1.5, trigger=25.0), 0)
    assert calls == list(range(ep.env_steps))  # one plan per step, none for the final state
    k = cfg.decision_period
    assert len(ep.action) == -(-ep.env_steps // k) and set(ep.label) <= {0, 1, 2}
    assert np.array_equal(ep.next_image[:-1], ep.image[1:]) and ep.terminal[:-1].sum() == 0
    assert ep.terminal[-1] == float(ep.crash or ep.goal)
    # β = 1 at the start: the executed action is the teacher's in about 80 % of decisions
    assert np.mean(ep.action == ep.label) > 0.6


def test_the_collector_skips_what_only_traces_read_and_collects_the_same_transitions():
    """The collector reads only the plan's path, blocked and stop_s: with the path source's trace-only
    work off (its default: the risk refresh between replans, the candidates' drawn points) it collects
    the very transitions of a collector with it on, and its plans carry neither."""
    import torch

    episodes, risks = [], []
    for refresh in (True, False):
        torch.manual_seed(0)  # the same untrained student on both sides
        collector = InterposedCollector(NavSACConfig(), HyLEARConfig(mix=MixSchedule(start=0.5, floor=0.5)), seed=1)
        assert collector.paths.for_traces is False
        collector.paths.for_traces = refresh
        plan = collector.paths.plan
        seen = []
        collector.paths.plan = lambda obs, plan=plan, seen=seen: seen.append(plan(obs)) or seen[-1]
        episodes.append(collector.episode(Scene("01", ped_speed=1.5, trigger=25.0), 0))
        risks.append([(p.info["replanned"], p.risk, "candidates" in p.info) for p in seen])
    on, off = episodes
    for name in ("image", "vector", "action", "label", "reward", "next_image", "next_vector", "terminal"):
        assert np.array_equal(getattr(on, name), getattr(off, name)), name
    assert (on.env_steps, on.crash, on.goal, on.ret) == (off.env_steps, off.crash, off.goal, off.ret)
    assert all(r is not None for _, r, _ in risks[0]) and any(drawn for _, _, drawn in risks[0])
    assert all(r is None for replanned, r, _ in risks[1] if not replanned) and not any(d for _, _, d in risks[1])
    assert any(not replanned for replanned, _, _ in risks[1])


def test_the_labels_are_what_the_every_step_is_despot_decides_at_those_states():
    """Issue 21 item 2: the teacher decides every 5 steps, but at each decision state its label is the
    action the ``is-despot`` row's agent (deciding every step) takes in that state, given the actions the
    ego executed: an every-step IS-DESPOT fed the same observations, plans and executed actions agrees
    at every decision."""
    from hylear_sumo.agents.despot import make_is_despot

    cfg = NavSACConfig()
    hcfg = HyLEARConfig(mix=MixSchedule(start=0.5, floor=0.5))  # half the executed actions the learner's
    collector = InterposedCollector(cfg, hcfg, seed=3)
    every_step = make_is_despot("lane", **hcfg.despot_options)
    every_step.paths = collector.given
    assert every_step.options["period"] == 1 and collector.teacher.options["period"] == cfg.decision_period
    shadow: dict[int, int] = {}
    teacher_reset, teacher_act, acted = collector.teacher.reset, collector.teacher.act, collector.feed.acted

    def reset(ctx):
        teacher_reset(ctx)
        every_step.reset(ctx)

    def act(ob):
        shadow[ob.step] = int(every_step.act(ob).action)
        return teacher_act(ob)

    def executed(action):
        every_step.executed(action)
        acted(action)

    collector.teacher.reset, collector.teacher.act, collector.feed.acted = reset, act, executed
    ep = collector.episode(Scene("07", ped_speed=1.5, trigger=25.0), 0)
    labels = [shadow[t] for t in range(0, ep.env_steps, cfg.decision_period)]
    assert len(labels) == len(ep.label) > 20
    assert labels == ep.label.tolist()
    assert (ep.action != ep.label).any()  # the learner's actions did drive some of it
    assert len(set(labels)) > 1


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie of this test's own child does not count
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split()[2] != "Z"
    except OSError:
        return False


@pytest.mark.slow
def test_collector_and_learner_move_transitions_and_weights_survive_a_kill_and_stop_cleanly(tmp_path):
    out = tmp_path / "run"
    args = small_training_args("hylear", out, "--anneal-steps", "2000", "--set", "warmup_decisions=20")
    proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        wait_for_checkpoint_with_updates(out, 180)
        pids = children(proc.pid)
        assert pids, "no collector process"
    finally:
        os.kill(proc.pid, signal.SIGKILL)  # the learner only: its collectors must notice and exit
        proc.wait(timeout=30)
    end = time.monotonic() + 30
    while any(_alive(p) for p in pids) and time.monotonic() < end:
        time.sleep(0.5)
    assert not any(_alive(p) for p in pids), "a collector outlived its killed learner"
    before = read_meta(out / "last.pt", "navsac")
    assert before["env_steps"] > 0 and before["decisions"] > 0 and before["weights_version"] >= 1
    resumed = subprocess.Popen(
        args + ["--resume", "--max-steps", str(before["env_steps"] + 400)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    _, stderr = resumed.communicate(timeout=400)
    assert resumed.returncode == 0, stderr[-2000:]
    assert group_gone(resumed.pid), "a collector did not stop with its learner's run"
    after = read_meta(out / "last.pt", "navsac")
    assert after["env_steps"] > before["env_steps"] and after["updates"] > before["updates"]
    assert after["weights_version"] >= 2  # weights went out to the collectors again after the resume
    assert after["method"] == "hylear" and after["extra_config"]["hylear"]["mix"]["anneal_steps"] == 2000
    rows = (out / "train.csv").read_text().splitlines()
    assert "beta" in rows[0] and "brake_label_pct" in rows[0]
