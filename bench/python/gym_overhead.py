"""What a Gymnasium step costs over the same tick in the C++ trial loop.

Both sides run the same trial (course, seed, adaptive controller without forward models): the C++
side runs the trial loop of the core (TrialRun::Tick until the end, as RunTrial does) on its own
MuJoCo data; the Python side calls env.step() for the same number of ticks, in the modulation
action mode with the gait's own MI and reflex gain 1, so every tick is the same controller tick
and the same physics, plus what Gymnasium and the bindings add (the observation, the reward, the
info dict, the MjData shared with Python). Setup (compiling the world, the controller's pre-roll,
reset) is not timed. The rounds alternate C++ and Python; printed are the median over the rounds
of Python's time / C++'s, and the ratio of the fastest rounds (robust when other processes share
the cores: a round's time only grows with interference). The motors action mode (the controller does not step) is
timed too, against the same C++ loop.

    PYTHONPATH=build/python .venv/bin/python bench/python/gym_overhead.py [--rounds 7]
"""
import argparse
import json
import statistics
import time

import numpy as np

import sarnwalk.gym  # noqa: F401  (registers the environments)
from sarnwalk import _core
from sarnwalk._files import robot_xml
from sarnwalk.gym import AmosEnv
from sarnwalk.trial import _spec

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--course", default="flat")
parser.add_argument("--duration", type=float, default=20.0)
parser.add_argument("--rounds", type=int, default=15)
args = parser.parse_args()

params = dict(controller="adaptive", forward_model="none", duration=args.duration, seed=1)
xml = robot_xml()


def cpp_loop() -> tuple[float, int]:
    trial = _core.Trial(_spec(args.course, None, None, None, False, params), xml)
    t0 = time.perf_counter()
    ticks = trial.run_to_end()
    return time.perf_counter() - t0, ticks


def gym_steps(env, action, ticks) -> float:
    env.reset(seed=1)
    t0 = time.perf_counter()
    for _ in range(ticks):
        env.step(action)
    return time.perf_counter() - t0


mod_env = AmosEnv(args.course, action_mode="modulation", **params)
mot_env = AmosEnv(args.course, action_mode="motors", **params)
mi = mod_env.trial.mi  # the gait's
modulation = np.array([mi, 1.0])
motors = np.zeros(19)
gait = json.loads(mod_env.trial.summary_json())["gait"]
ratios, ratios_motors, cpp_times, gym_times, mot_times = [], [], [], [], []
for r in range(args.rounds):
    c, ticks = cpp_loop()
    g = gym_steps(mod_env, modulation, ticks)
    m = gym_steps(mot_env, motors, ticks)
    cpp_times.append(c)
    gym_times.append(g)
    mot_times.append(m)
    ratios.append(g / c)
    ratios_motors.append(m / c)
    print(f"round {r + 1}: {ticks} ticks  C++ loop {c * 1e6 / ticks:7.1f} us/tick  "
          f"env.step (modulation) {g * 1e6 / ticks:7.1f} us  ratio {g / c:.3f}  "
          f"env.step (motors) {m * 1e6 / ticks:7.1f} us  ratio {m / c:.3f}")
print(f"course {args.course}, gait {gait} (MI {mi}), {args.rounds} rounds")
print(f"median ratio env.step (modulation) / C++ tick: {statistics.median(ratios):.3f}")
print(f"median ratio env.step (motors) / C++ tick:     {statistics.median(ratios_motors):.3f}")
print(f"fastest rounds: C++ {min(cpp_times) * 1e6 / ticks:.1f} us/tick, env.step (modulation) "
      f"{min(gym_times) * 1e6 / ticks:.1f} us, ratio {min(gym_times) / min(cpp_times):.3f}; "
      f"env.step (motors) {min(mot_times) * 1e6 / ticks:.1f} us, "
      f"ratio {min(mot_times) / min(cpp_times):.3f}")
