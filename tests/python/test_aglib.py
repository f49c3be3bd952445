# aglib's simulation, ids, places, matrices and view functions from Python, bad calls among them
# (docs/aglib.md). Actors are in test_actors.py, smart objects in test_smartobjects.py.
import math
import pathlib
import re
import sys

import pytest


def refused(kind, message, call, *args, **kwargs):
    """The call raises `kind` with exactly `message`."""
    with pytest.raises(kind) as raised:
        call(*args, **kwargs)
    assert str(raised.value) == message


def test_every_function_is_called_by_a_test():
    import aglib
    public = {name for name in dir(aglib) if not name.startswith("_")}
    called = set()
    for test in pathlib.Path(__file__).parent.glob("test_*.py"):
        called |= set(re.findall(r"\bag\.(\w+)\b", test.read_text()))
    assert public - called == set()
    assert len(public) == 45  # the 43 of the issue, reset() and PythonFuncTimeout


def test_cmdline_is_the_arguments_after_the_script(ag):
    assert ag.cmdline() == " ".join(sys.argv[1:])
    refused(TypeError, "cmdline: takes at most 0 arguments (1 given): cmdline()", ag.cmdline, 1)


def test_update_plays_frames_and_lastframe_counts_them(ag):
    assert ag.lastframe() == 0
    ag.update()
    ag.update(3)
    ag.update(n=0)
    assert ag.lastframe() == 4
    refused(ValueError, "update: n must be 0 or more, not -1", ag.update, -1)
    refused(TypeError, "update: argument 'n' must be an integer, not float", ag.update, 1.5)
    refused(TypeError, "update: argument 'n' must be an integer, not str", ag.update, "2")
    refused(ValueError, "update: n 1180591620717411303424 is out of range", ag.update, 2 ** 70)


def test_the_current_y_places_what_is_made_after(ag):
    assert ag.getcury() == 0
    ag.setcury(250)
    assert ag.getcury() == 250.0
    vh = ag.vhnew("bob", "SOLID", 1000, 2000)
    assert ag.vogetpos(vh) == [1000.0, 2000.0, 0.0, 1.0, 250.0, 0.0]
    refused(ValueError, "setcury: y must be a finite number, not nan", ag.setcury, math.nan)
    refused(TypeError, "setcury: argument 'y' must be a number, not NoneType", ag.setcury, None)
    refused(TypeError, "setcury: argument 'y' is missing: setcury(y)", ag.setcury)


def test_actors_and_objects_share_one_id_space(ag):
    assert ag.numvos() == 0
    bob = ag.vhnew("bob", "SOLID")
    door = ag.sonew("door", "autodoor/autodoor.so")
    assert (bob, door, ag.numvos()) == (0, 1, 2)
    assert ag.vofind("door") == door and ag.vofind("nobody") == -1
    assert ag.voname(bob) == "bob"
    assert ag.voisvh(bob) and not ag.voisvh(door)
    assert ag.voisso(door) and not ag.voisso(bob)
    assert ag.voisvh(bob) == 1  # the thesis' 1 and 0
    refused(ValueError, "voname: vo 2 does not exist (the ids are 0 to 1)", ag.voname, 2)
    refused(ValueError, "voisvh: vo -1 does not exist (the ids are 0 to 1)", ag.voisvh, -1)
    refused(ValueError, "voisso: vo 1180591620717411303424 does not exist", ag.voisso, 2 ** 70)
    refused(TypeError, "vofind: argument 'name' must be a string, not int", ag.vofind, 3)
    refused(TypeError, "voname: argument 'vo' must be an integer, not bool", ag.voname, True)
    refused(ValueError, "vofind: argument 'name' holds a NUL character", ag.vofind, "a\0b")


def test_vosetpos_and_vogetpos_are_millimetres_and_a_facing(ag):
    ag.setcury(100)
    bob = ag.vhnew("bob", "SOLID")
    computer = ag.sonew("computer", "computer/computer.so")
    ag.vosetpos(computer, 1500, 1500, -1, 0)
    assert ag.vogetpos(computer) == [1500.0, 1500.0, -1.0, 0.0, 100.0, 0.0]
    ag.vosetpos(bob, 10, 20, 1, 0, 0)
    assert ag.vogetpos(bob) == [10.0, 20.0, 1.0, 0.0, 0.0, 0.0]
    ag.vosetpos(bob, -5, 7)  # the facing kept, the current y taken
    assert ag.vogetpos(bob) == [-5.0, 7.0, 1.0, 0.0, 100.0, 0.0]
    ag.vosetpos(vo=bob, x=0, z=0, y=None)
    assert ag.vogetpos(bob)[4] == 100.0
    refused(ValueError, "vosetpos: z 2000000000 mm is farther than 1000000000 mm from the origin",
            ag.vosetpos, bob, 0, 2e9)
    refused(ValueError, "vosetpos: ox must be a finite number, not inf", ag.vosetpos, bob, 0, 0, math.inf)
    refused(TypeError, "vosetpos: argument 'x' is given twice", ag.vosetpos, bob, 0, 0, x=1)
    refused(TypeError, "vosetpos: has no argument 'w': vosetpos(vo, x, z, [ox, oz, y, oy])",
            ag.vosetpos, bob, 0, 0, w=1)
    refused(TypeError, "vogetpos: argument 'vo' must be an integer, not str", ag.vogetpos, "bob")


def test_matrices_of_objects_parts_and_joints(ag):
    ann = ag.vhnew("ann", "", 1000, 0, 1, 0)  # facing +x
    computer = ag.sonew("computer", "computer/computer.so", 0, 2000)
    placed = ag.vogetglobalmat(ann)
    assert len(placed) == 4 and all(len(row) == 4 for row in placed)
    assert placed[3] == [1000.0, 0.0, 0.0, 1.0]  # the translation in the last row
    assert placed[2][0] == pytest.approx(1)       # its z axis is the world's x
    assert ag.vogetlocalmat(ann) == placed
    floppy = ag.vogetglobalmat(computer, "floppy")
    assert floppy[3][2] == pytest.approx(2000)
    assert ag.vogetlocalmat(computer, 1)[3][:3] == pytest.approx([0, 0, 0])
    head = ag.vogetglobalmat(ann, "Head")
    assert 1500 < head[3][1] < 1800
    assert ag.vogetlocalmat(ann, 0) == ag.vogetlocalmat(ann, jointid="Hips")
    message = str(pytest.raises(ValueError, ag.vogetglobalmat, ann, "Tail").value)
    assert message.startswith("vogetglobalmat: jointid 'Tail' is not a joint of the virtual human 'ann'; it has "
                              "Hips, Spine, ")
    refused(ValueError, "vogetlocalmat: jointid 3 is out of range: the smart object 'computer' has 3 parts",
            ag.vogetlocalmat, computer, 3)
    refused(TypeError, "vogetlocalmat: argument 'jointid' must be a joint's index or name, not float",
            ag.vogetlocalmat, ann, 1.0)
    solid = ag.vhnew("solid", "SOLID")
    refused(ValueError, "vogetglobalmat: vo 2 is a solid actor: it has no joints", ag.vogetglobalmat, solid, 0)


def test_perception_is_range_and_field_of_view_around_the_facing(ag):
    bob = ag.vhnew("bob", "SOLID")  # at the origin, facing +z
    ahead = ag.vhnew("ahead", "SOLID", 0, 5000)
    aside = ag.vhnew("aside", "SOLID", 5000, 5000)
    behind = ag.sonew("behind", "autodoor/autodoor.so", 0, -1000)
    far = ag.sonew("far", "autodoor/autodoor.so", 0, 12000)
    assert ag.vhperceive(bob) == [ahead, aside]       # 10,000 mm and 120 degrees at first
    assert ag.vhperceive(bob, 20000, 60) == [ahead, far]
    assert ag.vhperceive(bob) == [ahead, far]         # -1: the last settings
    assert ag.vhperceive(bob, -1, 360) == [ahead, aside, behind, far]
    ag.voseeable(far, 0)
    assert ag.vhperceive(bob) == [ahead, aside, behind]
    ag.voseeable(far, True)
    assert far in ag.vhperceive(bob)
    refused(ValueError, "vhperceive: fov 400 is more than 360 degrees", ag.vhperceive, bob, 1, 400)
    refused(TypeError, "voseeable: argument 'state' must be 0 or 1 (or False or True), not str",
            ag.voseeable, far, "yes")


def test_view_functions_are_kept_headless(ag):
    ag.viewfloor(1)
    ag.viewaxis(0)
    ag.setcamera(2578, 1354, 194, -2805, 497, 3242)
    ag.setcamera(2578, 1354, 194, -2805, 497, 3242, 0, 45, -1)
    ag.setlight(1, 0, -1, 0, 1, 1, 0.5)
    refused(ValueError, "setlight: id 2 is not a light (the ids are 0 and 1)", ag.setlight, 2, 0, -1, 0, 1, 1, 1)
    refused(ValueError, "setlight: b 1.5 is not between 0 and 1", ag.setlight, 0, 0, -1, 0, 1, 1, 1.5)
    refused(ValueError, "setlight: x, y, z give no direction (all three are 0)", ag.setlight, 0, 0, 0, 0, 1, 1, 1)
    refused(TypeError, "viewfloor: argument 'onoff' must be 0 or 1 (or False or True), not float",
            ag.viewfloor, 1.0)
    refused(TypeError, "setcamera: argument 'fz' is missing: setcamera(vx, vy, vz, fx, fy, fz, [roll, fovx, fovy])",
            ag.setcamera, 1, 2, 3, 4, 5)
    refused(TypeError, "viewaxis: argument 'onoff' is missing: viewaxis(onoff)", ag.viewaxis)


def test_reset_starts_an_empty_world(ag):
    ag.vhnew("bob", "SOLID")
    ag.update(3)
    ag.reset()
    assert (ag.numvos(), ag.lastframe(), ag.vofind("bob")) == (0, 0, -1)
