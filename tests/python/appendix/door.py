
from aglib import *

vh1 = vhnew ( "", "", 1000, 0 )
vh2 = vhnew ( "", "", 1200, 0 )
sol = sonew ( "", "autodoor/autodoor.so" )

sointeract ( sol, vh1 )
sointeract ( sol, vh2 )

