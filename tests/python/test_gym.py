"""The Gymnasium environments pass Gymnasium's own checker."""
import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import sarnwalk.gym

ENV_IDS = [f"sarnwalk/{name}" for name in sarnwalk.gym.ENVIRONMENTS]


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize("action_mode", ["motors", "modulation"])
@pytest.mark.parametrize("env_id", ENV_IDS)
def test_check_env(env_id, action_mode):
    env = gymnasium.make(env_id, action_mode=action_mode, render_mode="rgb_array", duration=1.0)
    check_env(env.unwrapped)
    env.close()


def test_episode_reward_render_and_truncation():
    env = gymnasium.make("sarnwalk/AmosFlat-v0", action_mode="modulation",
                         render_mode="rgb_array", duration=2.0)
    obs, info = env.reset(seed=3)
    assert obs.shape == (38,) and env.observation_space.contains(obs)
    total, steps, truncated, terminated = 0.0, 0, False, False
    while not (truncated or terminated):
        obs, reward, terminated, truncated, info = env.step(np.array([0.06, 1.0]))
        total += reward
        steps += 1
    assert truncated and not terminated and info["outcome"] == "time_up"
    assert steps == round(2.0 / 0.0372)
    assert total > 0  # the neural controller walks forward
    image = env.render()
    assert image.shape == (360, 480, 3) and image.std() > 5
    env.close()


def test_bad_environment_arguments():
    with pytest.raises(ValueError, match="action_mode must be one of: motors, modulation"):
        sarnwalk.gym.AmosEnv("flat", action_mode="torques")
    with pytest.raises(ValueError, match="duration must be in"):
        sarnwalk.gym.AmosEnv("flat", duration=-2)
    env = sarnwalk.gym.AmosEnv("flat", action_mode="modulation")
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"mi must be in \[0, 0.5\], got 0.9"):
        env.step(np.array([0.9, 1.0]))
