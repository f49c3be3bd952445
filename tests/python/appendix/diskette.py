
from aglib import *

setcamera ( 2578, 1354, 194, -2805, 497, 3242, 0, 45, -1 )

vh1 = vhnew ( "vh1" )
vo = sonew ( "computer", "computer/computer.so" )
vosetpos ( vo, 1500, 1500, -1, 0 );

sointeract ( vo, vh1, "eject_floppy" )
sowait ( vo )
sointeract ( vo, vh1, "take_floppy" )
sowait ( vo )
vhwalk ( vh1, 0, 0 )
update ( 50 )
sointeract ( vo, vh1, "put_floppy" )
sowait ( vo )
sointeract ( vo, vh1, "push_floppy" )
sowait ( vo )

