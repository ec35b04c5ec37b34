"""The scripts docs/results.md runs on run folders: their figures, and one line for bad input."""
import json
import subprocess
import sys

from conftest import SOURCE

SCRIPTS = SOURCE / "scripts"


def script(name, *args):
    return subprocess.run([sys.executable, str(SCRIPTS / name), *map(str, args)], capture_output=True, text=True)


def runs(tmp_path, side, values, **extra):
    """Run folders with a summary.json each, eval_success_rate one of `values`."""
    folders = []
    for i, v in enumerate(values):
        folder = tmp_path / f"{side}{i}"
        folder.mkdir()
        (folder / "summary.json").write_text(json.dumps({"eval_success_rate": v, **extra}))
        folders.append(str(folder))
    return " ".join(folders)


def test_welch_gives_the_t_test_of_two_sets_of_runs(tmp_path):
    # a = {1, 2, 3} (variance 1), b = {4, 6, 8, 10} (variance 20/3): se = sqrt(1/3 + 5/3) = sqrt(2),
    # t = -5 / sqrt(2), Welch-Satterthwaite df = 4 / ((1/3)^2/2 + (5/3)^2/3) = 4.0755; the
    # two-sided p of t = 3.5355 at that df is 0.023377 (the host's welch(), tests/unit/sweep_test.cpp).
    done = script("welch.py", "eval_success_rate", runs(tmp_path, "a", [1, 2, 3]), runs(tmp_path, "b", [4, 6, 8, 10]))
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["2", "7", "t=-3.54", "df=4.08", "p=0.0234"]


def test_welch_says_in_one_line_which_folder_has_no_summary(tmp_path):
    a = runs(tmp_path, "a", [0.5, 0.6])
    done = script("welch.py", "eval_success_rate", a, a + " " + str(tmp_path / "still_running"))
    assert done.returncode == 1
    assert done.stderr == f"welch.py: {tmp_path / 'still_running' / 'summary.json'}: no such file: " \
                          f"is {tmp_path / 'still_running'} a finished run folder?\n"
    done = script("welch.py", "eval_succes", a, a)
    assert done.returncode == 1 and done.stderr.count("\n") == 1
    assert "has no 'eval_succes'; it has: eval_success_rate" in done.stderr
    done = script("welch.py", "eval_success_rate", a, a.split()[0])
    assert done.returncode == 1 and "at least two runs a side" in done.stderr
