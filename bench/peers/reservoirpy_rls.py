"""Times ReservoirPy 0.4.2's online RLS loop: Reservoir >> RLS trained step by step by
Model.partial_fit (OnlineNode._learning_step at every time step), 1 input, 3 outputs.

The task is the one of sarnwalk_rls_loop.cc: u(t) = sin(0.05 t), targets (u, 0.5 u, -u),
leak 0.1, recurrent connectivity 0.2, input scaling 0.1, RLS with P(0) = I / 1e-4, no
forgetting (ReservoirPy's RLS has no bound on P and overflows to NaN within the 22,500 steps
with forgetting 0.99 on this input), no readout bias. The best of --repeats runs, each from a
fresh model, is reported. Prints one JSON line.
"""

import argparse
import json
import time

import numpy as np
import reservoirpy
from reservoirpy.nodes import RLS, Reservoir


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--units", type=int, default=30)
    parser.add_argument("--steps", type=int, default=22500)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()

    t = np.arange(args.steps, dtype=float)
    u = np.sin(0.05 * t)[:, None]  # (steps, 1)
    y = np.stack([u[:, 0], 0.5 * u[:, 0], -u[:, 0]], axis=1)  # (steps, 3)

    best = float("inf")
    for _ in range(args.repeats):
        reservoir = Reservoir(args.units, lr=0.1, sr=0.95, rc_connectivity=0.2,
                              input_scaling=0.1, input_connectivity=1.0, seed=args.seed)
        readout = RLS(alpha=1e-4, forgetting=1.0, fit_bias=False)
        model = reservoir >> readout
        start = time.perf_counter()
        pred = model.partial_fit(u, y)
        best = min(best, time.perf_counter() - start)
    elapsed = best

    late = slice(args.steps - 1000, args.steps)
    mse = float(np.mean((pred[late] - y[late]) ** 2))
    print(json.dumps({"impl": "reservoirpy " + reservoirpy.__version__, "units": args.units,
                      "steps": args.steps, "seconds": elapsed,
                      "ns_per_step": 1e9 * elapsed / args.steps, "mse_last_1000": mse}))


if __name__ == "__main__":
    main()
