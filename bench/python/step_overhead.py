"""What Python costs a step, and what two threads give: the 64x64 RGB + depth neighbourhood
under random actions (resets included), stepped from C++ (bench_envs'
BM_NeighborhoodRandomSteps, the same env with its defaults) and from Python through viznav,
then viznav.VectorEnv(n=2), synchronous and asynchronous (batch_size=1, send/recv), against
one env, beside two C++ threads (the ceiling). Medians of --repetitions runs, in one shell:

    PYTHONPATH=build/python /usr/bin/python3 bench/python/step_overhead.py [--repetitions 5] [--steps 300]

Issue target: a Python step costs at most 5% more than the C++ step; VectorEnv(n=2) on
2 cores gives at least 1.7x one env's steps/s.
"""
import argparse
import json
import os
import statistics
import subprocess
import time

import numpy as np

import viznav

HERE = os.path.dirname(os.path.abspath(__file__))
BENCH_ENVS = os.path.join(HERE, "..", "..", "build", "bin", "bench_envs")


def cpp_median(name, repetitions, key="real_time"):
    out = subprocess.run([BENCH_ENVS, f"--benchmark_filter=^{name}/", f"--benchmark_repetitions={repetitions}",
                          "--benchmark_format=json"], capture_output=True, text=True, check=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    return statistics.median(b[key] for b in runs)


def neighborhood(i=0):
    # The env's defaults as bench_envs makes it, with one cheap reward term (a Python env
    # composes its reward; bench_envs computes none).
    return viznav.make("neighborhood", rewards=[{"plugin": "collision"}])


def python_step_ms(steps, repetitions):
    env = neighborhood()
    rng = np.random.default_rng(3)
    low, high = env.action_space.low, env.action_space.high
    times = []
    episode = 0
    env.reset(seed=episode)
    for _ in range(repetitions):
        start = time.perf_counter()
        for _ in range(steps):
            _, _, terminated, truncated, _ = env.step(rng.uniform(low, high).astype(np.float32))
            if terminated or truncated:
                episode += 1
                env.reset(seed=episode)
        times.append((time.perf_counter() - start) / steps * 1e3)
    return statistics.median(times)


def vector_steps_per_s(n, steps, repetitions, batch_size=None):
    """Steps/s of n envs: step() all of them at once, or with a batch_size, EnvPool's way:
    recv() the envs done first, send() them their next actions."""
    vector = viznav.VectorEnv(neighborhood, n, batch_size=batch_size)
    rng = np.random.default_rng(3)
    low, high = vector.single_action_space.low, vector.single_action_space.high
    if batch_size is None:
        vector.reset(seed=0)
        calls, step = steps, lambda: vector.step(rng.uniform(low, high, size=(n, low.size)).astype(np.float32))
    else:
        vector.async_reset(seed=0)

        def step():
            env_id = vector.recv()[4]["env_id"]
            vector.send(rng.uniform(low, high, size=(env_id.size, low.size)).astype(np.float32), env_id)
        calls = n * steps // batch_size
    rates = []
    for _ in range(repetitions):
        start = time.perf_counter()
        for _ in range(calls):
            step()
        rates.append(n * steps / (time.perf_counter() - start))
    vector.close()
    return statistics.median(rates)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--steps", type=int, default=300)
    args = parser.parse_args()
    cpp = cpp_median("BM_NeighborhoodRandomSteps", args.repetitions)  # ms per step
    cpp_two = cpp_median("BM_NeighborhoodRandomStepsTwoThreads", args.repetitions, "steps_per_s")
    py = python_step_ms(args.steps, args.repetitions)
    print(f"one step, C++ (bench_envs):   {cpp:.3f} ms (median of {args.repetitions})")
    print(f"one step, Python (viznav):    {py:.3f} ms (median of {args.repetitions} x {args.steps} steps)")
    print(f"Python's overhead:            {100 * (py / cpp - 1):+.1f}%  (target <= 5%)")
    one = vector_steps_per_s(1, args.steps, args.repetitions)
    two = vector_steps_per_s(2, args.steps, args.repetitions)
    two_async = vector_steps_per_s(2, args.steps, args.repetitions, batch_size=1)
    print(f"VectorEnv n=1: {one:.1f} steps/s, n=2: {two:.1f} steps/s: {two / one:.2f}x")
    print(f"VectorEnv n=2, batch_size=1 (send/recv): {two_async:.1f} steps/s: {two_async / one:.2f}x  (target >= 1.7x)")
    print(f"C++, two envs in two threads: {cpp_two:.1f} steps/s: {cpp_two * cpp / 1e3:.2f}x one C++ env")


if __name__ == "__main__":
    main()
