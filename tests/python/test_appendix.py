# The three scripts of thesis appendix 10.4 (appendix/, file names changed to our templates), run
# by sotool script and by plain python3 with the extension module: where they end (report.py).
import json
import os
import subprocess
import sys

import pytest

from conftest import HERE, sotool

EXPECTED = {
    # 13 walks round a circle of 2 m; the last one ends at the angle 6.5 (radians).
    "walk_in_circles": {"frame": 310, "objects": {"bob": {"place": [430.24, 1953.175, 0.999, 0.033, 0.0, 0.0]}}},
    # Both actors come from the +x side through the door, which closes behind them.
    "door": {"frame": 96, "objects": {
        "autodoor": {"interacting": False, "place": [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
                     "variables": {"false": 0.0, "one": 1.0, "state_open": 0.0, "state_passing": 0.0, "tmp": 2.0,
                                   "true": 1.0}},
        "vh0": {"place": [-645.0, 600.0, -1.0, 0.0, 0.0, 0.0]},
        "vh1": {"place": [-645.0, 150.0, -1.0, 0.0, 0.0, 0.0]}}},
    # The diskette back inside; the actor before the computer (its front position), facing it.
    "diskette": {"frame": 263, "objects": {
        "computer": {"interacting": False, "place": [1500.0, 1500.0, -1.0, 0.0, 0.0, 0.0],
                     "variables": {"ejected": 1.0, "floppy": 0.0, "in_hand": 2.0, "inside": 0.0}},
        "vh1": {"place": [780.0, 1500.0, 1.0, 0.0, 0.0, 0.0]}}},
}


@pytest.mark.parametrize("script", sorted(EXPECTED))
def test_sotool_script_plays_the_appendix_script(script):
    status, out, err = sotool("script", "report.py", f"appendix/{script}.py")
    assert (status, err) == (0, "")
    assert json.loads(out) == EXPECTED[script]


@pytest.mark.parametrize("script", sorted(EXPECTED))
def test_python3_plays_it_the_same_with_the_module(script):
    done = subprocess.run([sys.executable, "report.py", f"appendix/{script}.py"], cwd=HERE, capture_output=True,
                          text=True, timeout=120, env=dict(os.environ))
    assert (done.returncode, done.stderr) == (0, "")
    assert json.loads(done.stdout) == EXPECTED[script]
