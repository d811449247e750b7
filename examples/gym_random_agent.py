"""A random agent in the Gymnasium environments: random motor commands, or random modulation
of the neural controller (MI and reflex gain); prints the return of each episode.

    python examples/gym_random_agent.py --env sarnwalk/AmosRough-v0 --mode modulation
"""
import argparse

import gymnasium

import sarnwalk.gym  # noqa: F401  (registers sarnwalk/Amos*-v0)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--env", default="sarnwalk/AmosFlat-v0", choices=[
    f"sarnwalk/{name}" for name in sarnwalk.gym.ENVIRONMENTS])
parser.add_argument("--mode", default="motors", choices=sarnwalk.gym.ACTION_MODES)
parser.add_argument("--episodes", type=int, default=3)
parser.add_argument("--duration", type=float, default=5.0, help="s per episode")
args = parser.parse_args()

env = gymnasium.make(args.env, action_mode=args.mode, duration=args.duration)
env.action_space.seed(0)
for episode in range(args.episodes):
    obs, info = env.reset(seed=episode + 1)
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        done = terminated or truncated
    print(f"episode {episode + 1}: return {total:8.3f}, {info['ticks']} ticks, "
          f"x {info['x']:.3f} m, ended: {info['outcome']}")
env.close()
