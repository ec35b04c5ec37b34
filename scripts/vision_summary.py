#!/usr/bin/env python3
"""Rows of docs/results/vision_summary.csv from run folders (their summary.json and config.yaml).

    scripts/vision_summary.py VARIANT WORLD RUN_DIR [RUN_DIR ...] >> docs/results/vision_summary.csv

One row per run: variant,world,seed,episodes,eval_success,eval_collision_rate,wall_time_s, with
the header first when --header is given. The eval figures are the final policy's
(summary.json's eval_*, the run.eval_episodes deterministic episodes on the held-out worlds).
"""
import json
import pathlib
import sys

HEADER = "variant,world,seed,episodes,eval_success,eval_collision_rate,wall_time_s"


def seed_of(run: pathlib.Path) -> str:
    # config.yaml is vnhost's resolved config: 'seed: N' under 'run:', two spaces in.
    in_run = False
    for line in (run / "config.yaml").read_text().splitlines():
        if not line.startswith(" "):
            in_run = line.startswith("run:")
        elif in_run and line.strip().startswith("seed:"):
            return line.split(":", 1)[1].strip()
    raise SystemExit(f"{run}/config.yaml names no run.seed")


def main(argv: list[str]) -> None:
    if argv and argv[0] == "--header":
        print(HEADER)
        argv = argv[1:]
    if len(argv) < 3:
        raise SystemExit(__doc__)
    variant, world, runs = argv[0], argv[1], argv[2:]
    for folder in runs:
        run = pathlib.Path(folder)
        summary_file = run / "summary.json"
        if not summary_file.is_file() or summary_file.stat().st_size == 0:
            raise SystemExit(f"{run} is not a finished run (no summary.json): finish or resume it first")
        s = json.loads(summary_file.read_text())
        print(f"{variant},{world},{seed_of(run)},{s['episodes']},{s['eval_success_rate']:.4g},"
              f"{s['eval_collision_rate']:.4g},{s['wall_time_s']:.1f}")


if __name__ == "__main__":
    main(sys.argv[1:])
