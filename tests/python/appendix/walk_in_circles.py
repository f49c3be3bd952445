from math import *
from aglib import *

vh1 = vhnew("bob")

radius = 2000
ang = 0

while ang<=6.4:
    if vhwalking(vh1)==0:
        ang = ang+0.5
        vhwalk ( vh1, radius*sin(ang), radius*cos(ang) )
    update()
