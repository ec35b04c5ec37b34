#!/usr/bin/env python3
"""Rows of docs/results/vision_summary.csv from run folders (their summary.json and config.yaml).

    scripts/vision_summary.py [--header] [--eval SUB] VARIANT WORLD RUN_DIR [RUN_DIR ...] \
        >> docs/results/vision_summary.csv

One row per run: variant,world,seed,episodes,eval_success,eval_collision_rate,wall_time_s, with
the header first when --header is given. The eval figures are the final policy's
(summary.json's eval_*, the run.eval_episodes deterministic episodes on the run's eval worlds).
With --eval SUB they are those of RUN_DIR/SUB/eval.json instead, a `vnhost eval` of the run's
final checkpoint with --out RUN_DIR/SUB: the held-out figures of a run that was evaluated on
validation worlds while it trained (episodes and wall time stay the run's).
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
    header = bool(argv) and argv[0] == "--header"
    if header:
        argv = argv[1:]
    eval_sub = None
    if argv and argv[0] == "--eval":
        if len(argv) < 2:
            raise SystemExit("--eval wants the folder, under each run, that vnhost eval wrote (e.g. heldout)")
        eval_sub, argv = argv[1], argv[2:]
    if len(argv) < 3:
        raise SystemExit(__doc__)
    variant, world, runs = argv[0], argv[1], argv[2:]
    # Every row is read before any is printed: a folder that stops the script leaves nothing
    # half-appended to the CSV it is redirected to.
    rows = [HEADER] if header else []
    for folder in runs:
        run = pathlib.Path(folder)
        summary_file = run / "summary.json"
        if not summary_file.is_file() or summary_file.stat().st_size == 0:
            raise SystemExit(f"{run} is not a finished run (no summary.json): finish or resume it first")
        s = json.loads(summary_file.read_text())
        success, collided = s["eval_success_rate"], s["eval_collision_rate"]
        if eval_sub is not None:
            eval_file = run / eval_sub / "eval.json"
            if not eval_file.is_file():
                raise SystemExit(f"{eval_file} is missing: run vnhost eval {run} --checkpoint {run} "
                                 f"--out {run / eval_sub} first")
            evaluated = json.loads(eval_file.read_text())
            success, collided = evaluated["success_rate"], evaluated["collision_rate"]
        rows.append(f"{variant},{world},{seed_of(run)},{s['episodes']},{success:.4g},{collided:.4g},"
                    f"{s['wall_time_s']:.1f}")
    print("\n".join(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
