#!/usr/bin/env python3
"""Welch's t-test of one summary.json figure between two sets of run folders.

    scripts/welch.py KEY 'A_RUN ...' 'B_RUN ...'

Each folder is a run folder (its summary.json) or the --out folder of a `vnhost eval` (its
eval.json, whose figures read as the summary's eval_* keys: eval_success_rate is its
success_rate), so held-out evaluations of runs screened on validation worlds compare too.

Prints mean A, mean B, t, Welch-Satterthwaite degrees of freedom and the two-sided p-value
(the t distribution's tail integrated numerically: the standard library has no t CDF).
"""
import json
import math
import pathlib
import sys


def values(folders: str, key: str) -> list[float]:
    """KEY of each folder's summary.json (or eval.json); a folder without either, or a
    summary without KEY, is one line that says which (a run still under way has no
    summary.json yet)."""
    out = []
    for f in folders.split():
        summary = pathlib.Path(f) / "summary.json"
        evaluation = pathlib.Path(f) / "eval.json"
        if summary.is_file():
            figures = json.loads(summary.read_text())
        elif evaluation.is_file():
            figures = {"eval_" + k: v for k, v in json.loads(evaluation.read_text()).items()}
        else:
            raise SystemExit(f"welch.py: {summary}: no such file: is {f} a finished run folder?")
        if key not in figures:
            raise SystemExit(f"welch.py: {summary} has no '{key}'; it has: {', '.join(sorted(figures))}")
        out.append(float(figures[key]))
    if len(out) < 2:
        raise SystemExit(f"welch.py: '{folders}': a t-test needs at least two runs a side")
    return out


def t_tail(t: float, df: float) -> float:
    """P(|T| >= t) for Student's t with df degrees of freedom: Simpson on x = t + u/(1-u)."""
    c = math.gamma((df + 1) / 2) / (math.sqrt(df * math.pi) * math.gamma(df / 2))
    pdf = lambda x: c * (1 + x * x / df) ** (-(df + 1) / 2)
    n = 20000
    h = 1.0 / n
    total = 0.0
    for i in range(n + 1):
        u = min(i * h, 1 - 1e-12)
        f = pdf(t + u / (1 - u)) / (1 - u) ** 2
        total += f * (1 if i in (0, n) else 4 if i % 2 else 2)
    return 2 * total * h / 3


def main(key: str, a: str, b: str) -> None:
    xa, xb = values(a, key), values(b, key)
    ma, mb = sum(xa) / len(xa), sum(xb) / len(xb)
    va = sum((x - ma) ** 2 for x in xa) / (len(xa) - 1)
    vb = sum((x - mb) ** 2 for x in xb) / (len(xb) - 1)
    se2 = va / len(xa) + vb / len(xb)
    if se2 == 0:
        print(f"{ma:.4g} {mb:.4g} t=- df=- p={'1' if ma == mb else '0'} (no spread in either)")
        return
    t = (ma - mb) / math.sqrt(se2)
    df = se2 ** 2 / ((va / len(xa)) ** 2 / (len(xa) - 1) + (vb / len(xb)) ** 2 / (len(xb) - 1))
    print(f"{ma:.4g} {mb:.4g} t={t:.3g} df={df:.3g} p={t_tail(abs(t), df):.3g}")


if __name__ == "__main__":
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    main(*sys.argv[1:])
