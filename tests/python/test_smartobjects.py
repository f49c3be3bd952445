# aglib's smart object functions from Python, bad calls among them (docs/aglib.md).
import pytest

from conftest import OBJECTS
from test_aglib import refused

INTERACTIONS = "eject_floppy, take_floppy, put_floppy, push_floppy"


def test_sonew_finds_files_on_the_path_then_in_the_scripts_folder(ag):
    door = ag.sonew("", "autodoor/autodoor.so")  # the templates are the first path
    assert ag.voname(door) == "autodoor"
    assert ag.voname(ag.sonew("", "autodoor/autodoor.so", 3000, 0, 1, 0)) == "autodoor_1"
    ag.sopath(str(OBJECTS))
    counter = ag.sonew("counter", "counter.so")
    assert ag.voisso(counter)
    ag.sopath(OBJECTS / "..")  # a path-like object too
    assert ag.voisso(ag.sonew("signal", "objects/signal.so"))
    refused(ValueError, "sonew: name 'counter' is taken by vo 2", ag.sonew, "counter", "counter.so")
    message = str(pytest.raises(ValueError, ag.sonew, "", "nothing.so").value)
    assert message.startswith("sonew: sofile 'nothing.so' was found neither in ")
    message = str(pytest.raises(ValueError, ag.sonew, "", str(OBJECTS / "broken.so")).value)
    assert message.startswith(f"sonew: sofile '{OBJECTS / 'broken.so'}' is not valid: {OBJECTS / 'broken.so'}:")
    assert ": error: " in message
    refused(ValueError, "sopath: path 'nothing here' is not a folder", ag.sopath, "nothing here")
    refused(TypeError, "sonew: argument 'sofile' is missing: sonew(name, sofile, [px, pz, ox, oz])", ag.sonew, "x")


def test_sointeract_by_name_by_index_or_the_first_available(ag):
    vh1 = ag.vhnew("vh1", "SOLID")
    vo = ag.sonew("computer", "computer/computer.so")
    ag.vosetpos(vo, 1500, 1500, -1, 0)
    ag.sointeract(vo, vh1)                        # the first available: eject_floppy
    assert ag.sointeracting(vo) and ag.sointeracting(vo, vh1)
    ag.sowait(vo)
    assert not ag.sointeracting(vo)
    assert ag.sogetvar(vo, -1, "floppy") == 1     # ejected
    ag.sointeract(vo, vh1, "", 1)                 # by index: take_floppy
    ag.sowait(vo)
    ag.sointeract(vo, vh1, bhname="put_floppy")
    ag.sowait(vo)
    ag.sointeract(vo, vh1, "take_floppy", 3)      # the index wins: push_floppy
    ag.sowait(vo)
    assert ag.sogetvar(vo, 0) == 0                # inside
    assert ag.vogetpos(vh1)[:4] == pytest.approx([780, 1500, 1, 0])
    refused(ValueError, f"sointeract: bhname 'fly' is not an interaction of 'computer'; it offers: {INTERACTIONS}",
            ag.sointeract, vo, vh1, "fly")
    refused(ValueError, f"sointeract: bhindex 4 is out of range: 'computer' has 4 interactions ({INTERACTIONS})",
            ag.sointeract, vo, vh1, "", 4)
    refused(ValueError, "sointeract: vh -1 is not a virtual human (soexec asks for an interaction of the object "
            "alone)", ag.sointeract, vo, -1)
    refused(ValueError, "sointeract: so 0 is not a smart object (it is the virtual human 'vh1')",
            ag.sointeract, vh1, vh1)
    refused(ValueError, "sointeracting: vh 1 is not a virtual human (it is the smart object 'computer')",
            ag.sointeracting, vo, vo)
    refused(TypeError, "sointeract: argument 'bhindex' must be an integer, not float", ag.sointeract, vo, vh1, "", 1.0)


def test_soexec_asks_the_object_alone(ag):
    door = ag.sonew("door", "autodoor/autodoor.so")
    computer = ag.sonew("computer", "computer/computer.so")
    ag.soexec(computer)                       # the first available
    assert ag.sointeracting(computer)
    ag.sowait(computer)
    assert ag.sogetvar(computer, -1, "floppy") == 1
    ag.soexec(computer, -1, "push_floppy")
    ag.sowait(computer)
    assert ag.sogetvar(computer, -1, "floppy") == 0
    ag.soexec(door, 0)
    ag.sowait(door)
    refused(ValueError, "soexec: bhname 'open' is not an interaction of 'door' (it is a private or object control "
            "behavior); it offers: enter", ag.soexec, door, -1, "open")


def test_sowait_gives_up_on_an_interaction_that_never_ends(ag):
    ag.sopath(str(OBJECTS))
    bob = ag.vhnew("bob", "SOLID")
    signal = ag.sonew("signal", "signal.so")
    ag.sointeract(signal, bob, "wait_for_signal")
    refused(RuntimeError, "sowait: 'signal' still has interactions running after 15000 frames; sowait gave up waiting",
            ag.sowait, signal)
    assert ag.lastframe() == 15000
    refused(ValueError, "vosetpos: vo 0 is in an interaction; it can be moved once that has ended",
            ag.vosetpos, bob, 0, 0)
    refused(ValueError, "sowait: so 0 is not a smart object (it is the virtual human 'bob')", ag.sowait, bob)


def test_behaviors_and_variables_are_counted_and_named(ag):
    computer = ag.sonew("computer", "computer/computer.so")
    assert ag.sonumbhs(computer) == 4
    assert [ag.sobhname(computer, b) for b in range(4)] == INTERACTIONS.split(", ")
    assert ag.sonumvars(computer) == 4
    assert [ag.sovarname(computer, v) for v in range(4)] == ["floppy", "inside", "ejected", "in_hand"]
    assert [ag.sogetvar(computer, v) for v in range(4)] == [0.0, 0.0, 1.0, 2.0]
    assert ag.sogetvar(computer, -1, varname="in_hand") == 2.0
    refused(ValueError, "sobhname: bhid 4 is out of range: 'computer' has 4 interactions", ag.sobhname, computer, 4)
    refused(ValueError, "sovarname: varid -1 is out of range: 'computer' has 4 variables", ag.sovarname, computer, -1)
    refused(ValueError, "sogetvar: varname 'nothing' is not a variable of 'computer'; it has floppy, inside, ejected, "
            "in_hand", ag.sogetvar, computer, -1, "nothing")
    refused(ValueError, "sogetvar: varname must name a variable when varid is negative", ag.sogetvar, computer, -1)
    refused(ValueError, "sonumbhs: so 9 does not exist (the ids are 0 to 0)", ag.sonumbhs, 9)
    refused(ValueError, "sonumvars: so -3 does not exist (the ids are 0 to 0)", ag.sonumvars, -3)


def test_a_pythonfuncs_budget_raises_what_except_exception_lets_through(ag):
    assert issubclass(ag.PythonFuncTimeout, BaseException)
    assert not issubclass(ag.PythonFuncTimeout, Exception)


def test_sogetcur_is_none_until_a_pythonfunc_runs(ag):
    ag.sopath(str(OBJECTS))
    greeter = ag.sonew("greeter", "python.so")
    ag.soexec(greeter)
    ag.sowait(greeter)
    assert ag.sogetcur() == -1  # plain python3's world trusts no file: PythonFunc is skipped
    assert ag.sogetvar(greeter, -1, "after") == 1
