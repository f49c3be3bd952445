# Runs the script cmdline() names, lets what it asked for end, and prints where everything is as
# one JSON object: frame, and for each actor and smart object its place (vogetpos) and a smart
# object's variables. Run by `sotool script report.py SCRIPT.py` and `python3 report.py SCRIPT.py`.
import json
import runpy

from aglib import *

runpy.run_path(cmdline().split(" ")[0], run_name="__main__")
for vo in range(numvos()):
    if voisso(vo):
        sowait(vo)
    else:
        while vhwalking(vo):
            update()
report = {"frame": lastframe(), "objects": {}}
for vo in range(numvos()):
    state = {"place": [round(v, 3) + 0.0 for v in vogetpos(vo)]}
    if voisso(vo):
        state["variables"] = {sovarname(vo, v): sogetvar(vo, v) for v in range(sonumvars(vo))}
        state["interacting"] = sointeracting(vo)
    report["objects"][voname(vo)] = state
print(json.dumps(report, sort_keys=True))
