# aglib's actor functions from Python, bad calls among them (docs/aglib.md).
import pytest

from test_aglib import refused


def test_vhnew_makes_the_test_actor_or_a_solid_one(ag):
    ann = ag.vhnew()
    assert ag.voname(ann) == "vh0"
    bob = ag.vhnew("bob", "SOLID", 1000, -500, 1, 0)
    assert ag.vogetpos(bob) == [1000.0, -500.0, 1.0, 0.0, 0.0, 0.0]
    assert ag.vogetglobalmat(ann, "Head")  # the articulated one has joints
    refused(ValueError, "vhnew: name 'bob' is taken by vo 1", ag.vhnew, "bob")
    refused(ValueError, "vhnew: inffile 'sports-man' is not an actor somod has: '' is the test actor, 'SOLID' a "
            "solid (kinematic) one", ag.vhnew, "cid", "sports-man")
    refused(TypeError, "vhnew: argument 'px' must be a number, not str", ag.vhnew, "cid", "", "0")
    refused(TypeError, "vhnew: takes at most 6 arguments (7 given): vhnew([name, inffile, px, pz, ox, oz])",
            ag.vhnew, "cid", "", 0, 0, 0, 1, 0)


def test_vhwalk_walks_and_vhwalking_tells(ag):
    bob = ag.vhnew("bob", "SOLID")
    assert not ag.vhwalking(bob)
    ag.vhwalk(bob, 0, 1200, 1, 0)   # and face +x there
    assert ag.vhwalking(bob)        # asked for: it starts at the next frame
    ag.update(26)
    assert ag.vhwalking(bob)
    while ag.vhwalking(bob):
        ag.update()
    assert ag.vogetpos(bob)[:4] == pytest.approx([0, 1200, 1, 0])
    ag.vhwalk(vh=bob, pz=0, px=0)
    ag.update(5)
    ag.vhwalk(bob, 3000, 0)         # a new walk replaces the one on the way
    ag.update(200)
    assert ag.vogetpos(bob)[:2] == pytest.approx([3000, 0])
    door = ag.sonew("door", "autodoor/autodoor.so")
    refused(ValueError, "vhwalk: vh 1 is not a virtual human (it is the smart object 'door')", ag.vhwalk, door, 0, 0)
    refused(ValueError, "vhwalk: vh 7 does not exist (the ids are 0 to 1)", ag.vhwalk, 7, 0, 0)
    refused(TypeError, "vhwalk: argument 'vh' must be an integer, not str", ag.vhwalk, "bob", 0, 0)
    refused(TypeError, "vhwalking: argument 'vh' is missing: vhwalking(vh)", ag.vhwalking)


def test_vhstop_stops_a_walk(ag):
    bob = ag.vhnew("bob", "SOLID")
    ag.vhwalk(bob, 0, 5000)
    ag.update(10)
    assert ag.vhstop(bob, "walk")
    stopped = ag.vogetpos(bob)
    ag.update(10)
    assert ag.vogetpos(bob) == stopped and not ag.vhwalking(bob)
    assert not ag.vhstop(bob, "walk")
    assert not ag.vhstop(bob, "dance", 0.5)  # not going on: 0
    refused(TypeError, "vhstop: argument 'action_name' must be a string, not int", ag.vhstop, bob, 1)


def test_vhwalkspeed_is_millimetres_and_degrees_a_second(ag):
    slow = ag.vhnew("slow", "SOLID")
    fast = ag.vhnew("fast", "SOLID", 1000, 0)
    ag.vhwalkspeed(fast, 2400)
    ag.vhwalkspeed(fast, 0, 90)  # 0 keeps the walking speed
    ag.vhwalk(slow, 0, 2400)
    ag.vhwalk(fast, 1000, 2400)
    ag.update(26)
    assert ag.vhwalking(slow) and not ag.vhwalking(fast)
    refused(ValueError, "vhwalkspeed: lin -1 is negative (mm per second; 0 keeps the speed)", ag.vhwalkspeed, fast, -1)
    refused(ValueError, "vhwalkspeed: ang -5 is negative (degrees per second; 0 keeps the speed)",
            ag.vhwalkspeed, fast, 0, -5)


def test_vhlook_turns_the_head_until_stopped(ag):
    ann = ag.vhnew("ann")  # facing +z
    ag.update()
    assert ag.vogetglobalmat(ann, "Head")[2][0] < 0.2
    ag.vhlook(ann, 3000, 0)  # y 1600 unless given
    ag.update(20)
    assert ag.vogetglobalmat(ann, "Head")[2][0] > 0.5
    assert ag.vhstop(ann, "look")
    assert not ag.vhstop(ann, "look")
    ag.vhlook(ann, 0, 3000, y=500)
    refused(ValueError, "vhlook: y must be a finite number, not nan", ag.vhlook, ann, 0, 0, float("nan"))


def test_keyframes_are_loaded_played_and_stopped(ag):
    ann = ag.vhnew("ann")
    ag.vhloadkf(ann, "steps", "walkfwd.bvh")  # from the script's folder, then the actor's resources
    assert not ag.vhplaying(ann, "steps")
    ag.vhplay(ann, "steps")
    assert ag.vhplaying(ann, "steps")
    assert not ag.vhplaying(ann, "walkfwd")  # the clip the actor has, not played
    ag.update(5)
    assert ag.vhstop(ann, "steps")
    assert not ag.vhplaying(ann, "steps")
    ag.vhplay(ann, "walkfwd")
    ag.update(250)  # it ends, and the actor stands again
    assert not ag.vhplaying(ann, "walkfwd")
    refused(ValueError, "vhplay: keyframe_name 'dance' is not loaded for vh 0 (vhloadkf loads one)",
            ag.vhplay, ann, "dance")
    refused(ValueError, "vhplaying: keyframe_name 'dance' is not loaded for vh 0 (vhloadkf loads one)",
            ag.vhplaying, ann, "dance")
    message = str(pytest.raises(ValueError, ag.vhloadkf, ann, "x", "nothing.bvh").value)
    assert message.startswith("vhloadkf: trk_file 'nothing.bvh' was found neither in ")
    ag.vhwalk(ann, 0, 2000)
    ag.update()
    refused(ValueError, "vhplay: vh 0 is walking or in an interaction; it plays a keyframe when it is free",
            ag.vhplay, ann, "steps")
    solid = ag.vhnew("solid", "SOLID")
    refused(ValueError, "vhloadkf: vh 1 is a solid actor: it has no body to play keyframes",
            ag.vhloadkf, solid, "steps", "walkfwd.bvh")
    assert not ag.vhplaying(solid, "anything")


def test_avoidwalkcol_holds_a_follower_back(ag):
    def closest(avoid):
        ag.reset()
        ag.avoidwalkcol(avoid)
        leader = ag.vhnew("leader", "SOLID", 0, 1000)
        follower = ag.vhnew("follower", "SOLID", 0, 0)
        ag.vhwalkspeed(leader, 600)
        ag.vhwalk(leader, 0, 6000)
        ag.vhwalk(follower, 0, 5000)
        gap = 10000
        while ag.vhwalking(leader) or ag.vhwalking(follower):
            ag.update()
            gap = min(gap, ag.vogetpos(leader)[1] - ag.vogetpos(follower)[1])
        return gap

    assert closest(0) < 0      # overtaken, walking through the leader
    assert closest(1) > 900    # kept behind until the leader stood at its goal
    ag.avoidwalkcol(1, 2000, 20, 500, 1, 10)
    ag.avoidwalkcol(onoff=0)
    refused(ValueError, "avoidwalkcol: freq 0 is not 1 or more (frames between looks)", ag.avoidwalkcol, 1, 1400, 10,
            700, 0)
    refused(TypeError, "avoidwalkcol: argument 'onoff' must be 0 or 1 (or False or True), not str",
            ag.avoidwalkcol, "on")


def test_souselook_is_a_switch(ag):
    ag.souselook(0)
    ann = ag.vhnew("ann")
    computer = ag.sonew("computer", "computer/computer.so", 0, 1500)
    ag.sointeract(computer, ann, "eject_floppy")
    ag.sowait(computer)
    ag.souselook(True)
    refused(TypeError, "souselook: argument 'yes_or_no' must be 0 or 1 (or False or True), not NoneType",
            ag.souselook, None)
