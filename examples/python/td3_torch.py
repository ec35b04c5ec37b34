"""TD3 in PyTorch on a VizNav task through viznav: the peer of `vnhost run` on the same config.

sfujim/TD3's algorithm (Fujimoto et al. 2018), written here in one file, trained on the task
of a features-only experiment config (configs/quickstart.yaml by default) with the config's
own hyperparameters, read from it as vnhost resolves it: TD3's (batch, γ, τ, learning rates,
hidden sizes, target smoothing, delayed updates, the pre-tanh penalty, feature scaling),
PER's (α, β₀ rising to 1, ε), the run's (episodes, steps, learn_start, updates) and the
exploration's (ε-greedy over the config's guide, e.g. the scripted pilot, Gaussian noise of
σ × half the range, clipped). Training episodes fly vnhost's episode seeds and worlds; the
final evaluation flies vnhost's evaluation episodes, so the two are measured alike.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/td3_torch.py \\
        --config configs/quickstart.yaml --seed 1 --out runs/torch_td3/seed_1

It writes episodes.csv (the columns vnhost writes, so `vnhost plot` reads it), eval.csv and
summary.json (eval_success_rate, eval_return_mean, wall_time_s: the keys of vnhost's). Needs
PyTorch (scripts/install-deps.sh peers). What differs from vnhost's td3, on purpose or not:
PyTorch's default initialisation, its Adam, and its random streams (exploration noise and
PER's draws are numpy's, seeded by --seed): the same algorithm, not the same numbers.
"""
import argparse
import csv
import json
import os
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

import viznav


class Actor(nn.Module):
    def __init__(self, state, action, hidden):
        super().__init__()
        sizes = [state] + hidden
        self.body = nn.ModuleList(nn.Linear(a, b) for a, b in zip(sizes, sizes[1:]))
        self.head = nn.Linear(sizes[-1], action)

    def preactivation(self, s):
        for layer in self.body:
            s = F.relu(layer(s))
        return self.head(s)

    def forward(self, s):
        return torch.tanh(self.preactivation(s))


class Critic(nn.Module):
    def __init__(self, state, action, hidden):
        super().__init__()
        sizes = [state + action] + hidden
        self.body = nn.ModuleList(nn.Linear(a, b) for a, b in zip(sizes, sizes[1:]))
        self.head = nn.Linear(sizes[-1], 1)

    def forward(self, s, a):
        x = torch.cat([s, a], 1)
        for layer in self.body:
            x = F.relu(layer(x))
        return self.head(x)


class FeatureScaler:
    """(x − mean) / (std + 1e-3), clipped to ±10, the statistics updated from each sampled
    batch's states (vnhost's normalize_features; libs/actor_critic/feature_normalizer.hpp)."""

    def __init__(self, n, on):
        self.on, self.count = on, 0.0
        self.mean, self.m2 = np.zeros(n), np.zeros(n)

    def update(self, batch):
        if not self.on:
            return
        n = len(batch)
        mean, m2 = batch.mean(0), ((batch - batch.mean(0)) ** 2).sum(0)
        total = self.count + n
        delta = mean - self.mean
        self.mean += delta * n / total
        self.m2 += m2 + delta**2 * self.count * n / total
        self.count = total

    def __call__(self, x):
        if not self.on or self.count < 2:
            return x
        std = np.sqrt(self.m2 / self.count)
        return np.clip((x - self.mean) / (std + 1e-3), -10, 10).astype(np.float32)


class PrioritizedReplay:
    """Proportional prioritised replay (Schaul et al. 2016): new transitions at the largest
    priority, P(i) ∝ p_i^α by stratified draws, weights (N·P(i))^−β / max_j w_j with β rising
    from β₀ to 1 over beta_steps samples, priorities |δ| + ε. Cumulative sums over numpy
    arrays: a sum tree would be faster, and this is fast enough for 100,000 transitions."""

    def __init__(self, capacity, state, action, alpha, beta0, beta_steps, epsilon, rng):
        self.capacity, self.alpha, self.beta0, self.beta_steps, self.eps = capacity, alpha, beta0, beta_steps, epsilon
        self.s = np.zeros((capacity, state), np.float32)
        self.a = np.zeros((capacity, action), np.float32)
        self.r = np.zeros(capacity, np.float32)
        self.s2 = np.zeros((capacity, state), np.float32)
        self.done = np.zeros(capacity, np.float32)
        self.v = np.zeros(capacity)  # p^α
        self.size = self.next = self.samples = 0
        self.max_priority = 1.0
        self.rng = rng

    def add(self, s, a, r, s2, terminated):
        i = self.next
        self.s[i], self.a[i], self.r[i], self.s2[i], self.done[i] = s, a, r, s2, float(terminated)
        self.v[i] = self.max_priority**self.alpha
        self.next = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, n):
        v = self.v[: self.size]
        cumulative = np.cumsum(v)
        targets = (np.arange(n) + self.rng.random(n)) * (cumulative[-1] / n)
        idx = np.minimum(np.searchsorted(cumulative, targets, side="right"), self.size - 1)
        beta = min(1.0, self.beta0 + (1 - self.beta0) * self.samples / self.beta_steps)
        weights = (v[idx] / v.min()) ** -beta
        self.samples += 1
        return idx, self.s[idx], self.a[idx], self.r[idx], self.s2[idx], self.done[idx], weights.astype(np.float32)

    def update(self, idx, td_errors):
        p = np.abs(td_errors) + self.eps
        self.v[idx] = p**self.alpha
        self.max_priority = max(self.max_priority, float(p.max()))


class TD3:
    def __init__(self, state, action, p, rng):
        hidden = list(p["hidden"])
        self.actor = Actor(state, action, hidden)
        self.critics = nn.ModuleList([Critic(state, action, hidden), Critic(state, action, hidden)])
        self.actor_target = Actor(state, action, hidden)
        self.critic_targets = nn.ModuleList([Critic(state, action, hidden), Critic(state, action, hidden)])
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic_targets.load_state_dict(self.critics.state_dict())
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=p["actor_lr"])
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=p["critic_lr"])
        self.p, self.it, self.rng = p, 0, rng
        self.scaler = FeatureScaler(state, p["normalize_features"])

    def act(self, features):
        with torch.no_grad():
            return self.actor(torch.from_numpy(self.scaler(features[None]))).numpy()[0]

    def learn(self, buffer):
        p = self.p
        idx, s, a, r, s2, done, w = buffer.sample(p["batch_size"])
        self.scaler.update(s)
        s, s2 = torch.from_numpy(self.scaler(s)), torch.from_numpy(self.scaler(s2))
        a, r, done, w = map(torch.from_numpy, (a, r[:, None], done[:, None], w[:, None]))
        self.it += 1
        with torch.no_grad():  # Algorithm 2, lines 8-12
            noise = (torch.randn_like(a) * p["policy_noise"]).clamp(-p["noise_clip"], p["noise_clip"])
            a2 = (self.actor_target(s2) + noise).clamp(-1, 1)
            q2 = torch.min(self.critic_targets[0](s2, a2), self.critic_targets[1](s2, a2))
            y = r + p["gamma"] * (1 - done) * q2
        q1, q2 = self.critics[0](s, a), self.critics[1](s, a)  # lines 13-21
        critic_loss = (w * (q1 - y) ** 2).mean() + (w * (q2 - y) ** 2).mean()
        self.critic_opt.zero_grad()
        critic_loss.backward()
        self.critic_opt.step()
        buffer.update(idx, (y - q1).detach().numpy()[:, 0])
        if self.it % p["policy_freq"] == 0:  # lines 22-28
            z = self.actor.preactivation(s)
            actor_loss = -self.critics[0](s, torch.tanh(z)).mean() + p["preactivation_penalty"] * (z**2).sum(1).mean()
            self.actor_opt.zero_grad()
            actor_loss.backward()
            self.actor_opt.step()
            with torch.no_grad():
                for net, target in ((self.actor, self.actor_target), (self.critics, self.critic_targets)):
                    for x, t in zip(net.parameters(), target.parameters()):
                        t.mul_(1 - p["tau"]).add_(p["tau"] * x)


def epsilon(e, settings):
    start, end, decay, schedule = (settings[k] for k in ("start", "end", "decay_episodes", "schedule"))
    if schedule == "constant":
        return start
    if e >= decay:
        return end
    progress = e / decay
    if schedule == "step":
        return start
    if schedule == "exponential":
        return start * (end / start) ** progress
    return start + (end - start) * progress


def episode(env, choose, mode, index, discount, learn=None):
    """One episode of vnhost's (mode, index); choose(obs, t) -> action; learn(obs, a, r, obs2, terminated)."""
    obs, _ = env.reset(options={"vnhost_episode": (mode, index)})
    names = env.reward_names
    row = {"return": 0.0, "discounted_return": 0.0, **{"r_" + n: 0.0 for n in names}}
    g, t = 1.0, 0
    while True:
        t += 1
        a = choose(obs, t)
        obs2, r, terminated, truncated, info = env.step(a)
        row["return"] += r
        row["discounted_return"] += g * r
        g *= discount
        for n in names:
            row["r_" + n] += info["r_" + n]
        if learn:
            learn(obs, a, r, obs2, terminated)
        obs = obs2
        if terminated or truncated:
            break
    row.update(steps=t, success=int(info.get("reached", 0) != 0), collided=int(info.get("collided", 0) != 0),
               out_of_bounds=int(info.get("out_of_bounds", 0) != 0))
    return row


def main():
    parser = argparse.ArgumentParser(description="TD3 in PyTorch on a VizNav config's task (viznav)")
    parser.add_argument("--config", default="configs/quickstart.yaml")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", required=True, help="the run folder to write")
    parser.add_argument("--threads", type=int, default=1, help="torch threads (vnhost's runs use 1)")
    parser.add_argument("--set", action="append", default=[], help="a --set of the config, as vnhost's")
    args = parser.parse_args()

    sets = args.set + [f"run.seed={args.seed}"]
    config = viznav.resolved_config(args.config, sets)
    run, ex, p, bp = config["run"], config["exploration"], config["agent"]["params"], config["buffer"]["params"]
    if config["buffer"]["plugin"] not in ("per", "er"):
        raise SystemExit(f"td3_torch.py has PER and ER buffers, not {config['buffer']['plugin']!r}")
    if ex["epsilon_per"] != "step":
        raise SystemExit("td3_torch.py takes its ε per step (exploration.epsilon_per: step)")
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    rng = np.random.default_rng(args.seed)

    env = viznav.make_from_config(args.config, sets)
    if isinstance(env.observation_space, viznav.spaces.Dict):
        raise SystemExit("td3_torch.py learns from the features alone: set env.params.images=false")
    guide = viznav.make_agent(args.config, "exploration.guide", sets) if ex["guide"] else None
    low, high = env.action_space.low.astype(np.float64), env.action_space.high.astype(np.float64)
    mid, half = (high + low) / 2, (high - low) / 2
    n_s, n_a = env.observation_space.shape[0], env.action_space.shape[0]
    agent = TD3(n_s, n_a, p, rng)
    alpha = bp.get("alpha", 0.0) if config["buffer"]["plugin"] == "per" else 0.0
    buffer = PrioritizedReplay(bp["capacity"], n_s, n_a, alpha, bp.get("beta0", 1.0), bp.get("beta_steps", 1),
                               bp.get("epsilon", 1e-6), rng)
    steps = 0

    def learn(obs, a, r, obs2, terminated):
        nonlocal steps
        buffer.add(obs, (a - mid) / half, r, obs2, terminated)
        steps += 1
        if buffer.size >= run["learn_start"] and steps % run["train_freq"] == 0:
            for _ in range(run["gradient_steps"]):
                agent.learn(buffer)

    os.makedirs(args.out, exist_ok=True)
    columns = ["episode", "steps", "return", "discounted_return", "success", "collided", "epsilon", "wall_time_s",
               "world_seed"] + ["r_" + n for n in env.reward_names]
    start = time.perf_counter()
    with open(os.path.join(args.out, "episodes.csv"), "w", newline="") as f:
        out = csv.DictWriter(f, columns, extrasaction="ignore")
        out.writeheader()
        for e in range(run["episodes"]):
            eps = epsilon(e, ex["epsilon"])
            if guide:
                guide.begin_episode(e)

            def choose(obs, t):
                if rng.random() < eps:  # Algorithm 1, lines 14-16
                    a = guide(obs) if guide else rng.uniform(mid - ex["random_scale"] * half,
                                                             mid + ex["random_scale"] * half)
                else:
                    a = mid + half * agent.act(obs)
                return np.clip(a + rng.normal(size=n_a) * ex["noise_sigma"] * half, low, high).astype(np.float32)

            row = episode(env, choose, "train", e, run["discount"], learn)
            world = env.vnhost_episode("train", e)[1]
            row.update(episode=e + 1, epsilon=eps, wall_time_s=time.perf_counter() - start,
                       world_seed="" if world is None else world)
            out.writerow({k: (format(v, ".9g") if isinstance(v, float) else v) for k, v in row.items()})
            if (e + 1) % 100 == 0:
                print(f"episode {e + 1}/{run['episodes']}  eps {eps:.3f}  return {row['return']:.2f}", flush=True)
    wall = time.perf_counter() - start

    evals = [episode(env, lambda obs, t: (mid + half * agent.act(obs)).astype(np.float32), "eval", i,
                     run["discount"]) for i in range(run["eval_episodes"])]
    with open(os.path.join(args.out, "eval.csv"), "w", newline="") as f:
        out = csv.DictWriter(f, ["episode", "steps", "return", "success", "collided"], extrasaction="ignore")
        out.writeheader()
        for i, row in enumerate(evals):
            out.writerow(dict(row, episode=i + 1))
    n = len(evals)
    summary = {"run": "td3_torch", "config": os.fspath(args.config), "seed": args.seed, "episodes": run["episodes"],
               "total_steps": steps, "wall_time_s": wall, "torch_threads": args.threads,
               "eval_episodes": n, "eval_return_mean": sum(r["return"] for r in evals) / n,
               "eval_success_rate": sum(r["success"] for r in evals) / n,
               "eval_collision_rate": sum(r["collided"] for r in evals) / n,
               "eval_out_of_bounds_rate": sum(r["out_of_bounds"] for r in evals) / n}
    with open(os.path.join(args.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print(f"trained {run['episodes']} episodes ({steps} steps) in {wall:.0f} s; "
          f"eval success {100 * summary['eval_success_rate']:.0f}%, return {summary['eval_return_mean']:.2f}")


if __name__ == "__main__":
    main()
