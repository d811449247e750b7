"""NARMA-10 with the SARN reservoir, the ReservoirPy way: make the data, fit a ridge readout,
run, score; then the same with the online RLS readout, and with intrinsic plasticity first.
The numbers are those of `sarnwalk reservoir-bench --task narma10` (same seed, same data).

    python examples/narma10.py --units 100
"""
import argparse

import sarnwalk

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--units", type=int, default=30)
parser.add_argument("--seed", type=int, default=1)
args = parser.parse_args()

u, y = sarnwalk.benchmark_data("narma10", seed=args.seed)  # 200 washout + 2000 train + 2000 test
train, test = slice(0, 2200), slice(2200, None)

esn = sarnwalk.SARN(args.units, preset="benchmark", seed=args.seed, ridge=1e-6)
esn.fit(u[train], y[train], warmup=200)
print(f"ridge:     NRMSE {sarnwalk.nrmse(esn.run(u[test]), y[test]):.4f}")

esn = sarnwalk.SARN(args.units, preset="benchmark", seed=args.seed)
esn.train(u[train], y[train], warmup=200)  # RLS, one update per step
print(f"RLS:       NRMSE {sarnwalk.nrmse(esn.run(u[test]), y[test]):.4f}")

esn = sarnwalk.SARN(args.units, preset="benchmark", seed=args.seed)
report = esn.pretrain(u[train], ip=True, timescale=False)
esn.fit(u[train], y[train], warmup=200)
print(f"IP+ridge:  NRMSE {sarnwalk.nrmse(esn.run(u[test]), y[test]):.4f}  "
      f"(KL to the IP target {report['kl_before']:.3f} -> {report['kl_after']:.3f})")

cli = sarnwalk.run_benchmark("narma10", units=args.units, seed=args.seed, readout="ridge")
print(f"reservoir-bench --readout ridge: NRMSE {cli['nrmse']:.4f}")
