# The shell tests' world: Bob faces the desk and the computer; the chair is behind him.
from aglib import *

bob = vhnew("bob", "", 0, 3000, 0, -1)
desk = sonew("desk", "desk/desk.so", 0, 0)
computer = sonew("computer", "computer/computer.so", -2500, 0)
chair = sonew("chair", "chair/chair.so", 0, 5000)
