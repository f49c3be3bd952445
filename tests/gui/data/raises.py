# soview --script headless exits 1 with this traceback (gui.soview.AScriptThatRaisesExitsOne).
from aglib import *

vh = vhnew("bob")
update(10)
print("walking", lastframe())
vhwalk(3, 0, 0)
