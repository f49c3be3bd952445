# The desk of python_desk.json in an aglib script: open_1's PythonFunc prints what it reads of the
# desk when the file is trusted (sotool script --trust), and sogetcur() is the desk afterwards.
from aglib import *

ann = vhnew('ann', 'SOLID', 0, 2000, 0, -1)
desk = sonew('desk', 'objects/pydesk/pydesk.so')
sointeract(desk, ann, 'open_1')
sowait(desk)
print('sogetcur', sogetcur())
