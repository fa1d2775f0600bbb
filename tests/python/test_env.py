"""mocaman.Env keeps Gymnasium's contract (without Gymnasium installed), is deterministic under a
seed, commands the robot side (a stiffer-damped admittance moves the handle slower under the same
push), renders, steps N copies on threads exactly as one at a time, and survives 1000 random
steps without crashing or growing."""
import numpy as np
import pytest

import mocaman
from support import src

EXTERNAL = src("scenarios/external.yaml")


def rss_kb():
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))


def test_the_hand_environment_keeps_the_reset_step_contract():
    env = mocaman.Env(EXTERNAL, action="hand", max_time_s=0.5)
    for space in (env.observation_space, env.action_space):
        assert hasattr(space, "shape") and hasattr(space, "low") and hasattr(space, "high")
        assert space.low.shape == space.high.shape == space.shape
    assert env.action_space.shape == (len(mocaman.env.HAND_ACTION),)
    obs, info = env.reset(seed=3)
    assert isinstance(info, dict) and info["seed"] == 3
    assert obs.shape == env.observation_space.shape == (len(env.observation_names),) and obs.dtype == np.float64
    steps, truncated, terminated = 0, False, False
    while not (terminated or truncated):
        a = env.action_space.sample()
        assert env.action_space.contains(a)
        obs, reward, terminated, truncated, info = env.step(a)
        assert isinstance(reward, float) and np.isfinite(reward)
        assert isinstance(terminated, bool) and isinstance(truncated, bool)
        assert env.observation_space.contains(obs)
        steps += 1
    assert truncated and not terminated and steps == 50  # 0.5 s at 100 Hz, the first tick in reset
    assert info["status"] in ("ok", "expectation_failed") and "human.mean_force_N" in info["metrics"]
    with pytest.raises(mocaman.RunError):
        env.step(env.action_space.sample())  # the episode ended: reset first


def test_the_reward_is_minus_the_hand_force_over_its_scale_per_second():
    env = mocaman.Env(EXTERNAL, action="hand", max_time_s=1.0)
    env.reset(seed=1)
    push = np.zeros(env.action_space.shape)
    push[0] = 20.0
    _, reward, *_ = env.step(push)  # the hand's force is what the action set: 20 N for 0.01 s
    assert reward == pytest.approx(-20.0 / mocaman.env.EFFORT_FORCE_N * 0.01, rel=1e-9)


def test_a_scripted_scenario_refuses_the_hand_action():
    with pytest.raises(mocaman.ConfigError, match="human.kind: external"):
        mocaman.Env(src("scenarios/push.yaml"), action="hand").reset(seed=1)


def episode(env, seed, steps):
    obs, _ = env.reset(seed=seed)
    env.action_space.seed(seed)
    out, rewards = [obs], []
    for _ in range(steps):
        obs, r, term, trunc, _ = env.step(env.action_space.sample())
        out.append(obs)
        rewards.append(r)
        if term or trunc:
            break
    return np.array(out), np.array(rewards)


def test_one_seed_gives_one_episode_and_another_seed_another():
    a = episode(mocaman.Env(EXTERNAL, max_time_s=1.0), 7, 60)
    b = episode(mocaman.Env(EXTERNAL, max_time_s=1.0), 7, 60)
    c = episode(mocaman.Env(EXTERNAL, max_time_s=1.0), 8, 60)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[0], c[0])


def peak_speed(damping_log2):
    """push.yaml's scripted 10 N push against the admittance with its damping scaled 2**x."""
    env = mocaman.Env(src("scenarios/push.yaml"), action="robot", max_time_s=3.0)
    env.reset(seed=1)
    speed = []
    done = False
    while not done:
        obs, _, term, trunc, _ = env.step([0.0, damping_log2])
        speed.append(np.linalg.norm(obs[3:6]))
        done = term or trunc
    return max(speed)


def test_the_robot_side_action_scales_the_admittance_damping():
    # Against a damping-dominated admittance the push's speed is about F / D: doubling D about
    # halves it, halving D about doubles it (up to the inertia's lag and the estimator's filter).
    base, stiff, light = peak_speed(0.0), peak_speed(1.0), peak_speed(-1.0)
    assert 0.4 < stiff / base < 0.65, (base, stiff)
    assert 1.4 < light / base < 2.5, (base, light)


def test_render_draws_the_scene_as_rgb():
    env = mocaman.Env(EXTERNAL, max_time_s=0.2, render_mode="rgb_array", render_size=(160, 120))
    env.reset(seed=1)
    env.step(env.action_space.sample())
    img = env.render()
    assert img.shape == (120, 160, 3) and img.dtype == np.uint8
    assert img.std() > 5  # a scene, not a blank buffer
    assert mocaman.Env(EXTERNAL).render() is None  # no render_mode


def test_n_environments_on_threads_step_as_each_does_alone():
    vec = mocaman.VecEnv(EXTERNAL, 3, max_time_s=0.3)
    obs, infos = vec.reset(seed=11)
    assert obs.shape == (3, len(mocaman.env.OBSERVATION)) and [i["seed"] for i in infos] == [11, 12, 13]
    actions = [np.stack([vec.action_space.sample() for _ in range(3)]) for _ in range(40)]
    batched, batched_infos = [obs], [infos]
    finals = 0
    for a in actions:
        obs, r, term, trunc, infos = vec.step(a)
        batched.append(obs)
        batched_infos.append(infos)
        finals += sum("final_observation" in i for i in infos)
    vec.close()
    assert finals >= 3  # each ended at least once (at 0.3 s, 30 steps, or earlier on a reflex) and was reset
    for i in range(3):
        env = mocaman.Env(EXTERNAL, max_time_s=0.3)
        o, _ = env.reset(seed=11 + i)
        assert np.array_equal(o, batched[0][i])
        for k, a in enumerate(actions):
            o, _, term, trunc, _ = env.step(a[i])
            if term or trunc:  # alone it ends here; batched, its last observation went to infos
                assert np.array_equal(o, batched_infos[k + 1][i]["final_observation"]), (i, k)
                break
            assert np.array_equal(o, batched[k + 1][i]), (i, k)
        else:
            raise AssertionError(f"environment {i} never ended in {len(actions)} steps")


def test_a_thousand_random_steps_neither_crash_nor_grow():
    env = mocaman.Env(EXTERNAL, max_time_s=1.0)
    env.reset(seed=5)

    def steps(n):
        episodes = 0
        for _ in range(n):
            _, r, term, trunc, _ = env.step(env.action_space.sample())
            assert np.isfinite(r)
            if term or trunc:
                env.reset()
                episodes += 1
        return episodes

    steps(200)  # warm up: the first episodes' allocations
    before = rss_kb()
    assert steps(1000) >= 9
    grown_mb = (rss_kb() - before) / 1024
    assert grown_mb < 30, grown_mb
