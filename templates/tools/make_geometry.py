#!/usr/bin/env python3
"""Writes the Open Inventor part files of the templates (templates/<name>/*.iv) and of the
component templates (templates/components/<name>/*.iv).

The shapes are boxes and cylinders placed to agree with each .so file: its part matrices, action
centres and translations, positions and gesture hand matrices (docs/geometry.md, "Template
geometry", says where each number comes from). Run it again after changing a shape:

    python3 templates/tools/make_geometry.py            # writes into templates/
    python3 templates/tools/make_geometry.py --check    # exits 1 when a written file differs

Units are millimetres, y is up, as in the .so files. Parts without a matrix are modelled in
object coordinates; the lift's button is modelled in its own frame, which its matrices scale.
"""
import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]

WOOD = (0.55, 0.36, 0.20)
DARK_WOOD = (0.40, 0.25, 0.14)
METAL = (0.70, 0.72, 0.75)
STEEL = (0.50, 0.52, 0.56)
GLASS = (0.60, 0.80, 0.90)
WALL = (0.85, 0.83, 0.78)
RED = (0.80, 0.10, 0.10)
PAPER = (0.95, 0.93, 0.85)
BLUE = (0.15, 0.25, 0.60)
BLACK = (0.08, 0.08, 0.08)


def fmt(value):
    text = f"{value:.3f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


class Shape:
    """One Inventor scene: a list of solids, each a Separator with material, placement, shape."""

    def __init__(self, comment):
        self.comment = comment
        self.solids = []

    def box(self, lo, hi, color, transparency=0.0):
        centre = [(a + b) / 2 for a, b in zip(lo, hi)]
        size = [b - a for a, b in zip(lo, hi)]
        assert all(s > 0 for s in size), (lo, hi)
        self.solids.append((color, transparency, f"Translation {{ translation {' '.join(fmt(c) for c in centre)} }}",
                            f"Cube {{ width {fmt(size[0])} height {fmt(size[1])} depth {fmt(size[2])} }}"))

    def cylinder(self, centre, radius, height, axis, color):
        """A cylinder along axis 'x', 'y' or 'z' centred on `centre`."""
        rotation = {"y": "", "x": "RotationXYZ { axis Z angle 1.5707963 }",
                    "z": "RotationXYZ { axis X angle 1.5707963 }"}[axis]
        place = f"Translation {{ translation {' '.join(fmt(c) for c in centre)} }} {rotation}".strip()
        self.solids.append((color, 0.0, place, f"Cylinder {{ radius {fmt(radius)} height {fmt(height)} }}"))

    def text(self):
        lines = ["#Inventor V2.1 ascii", "", f"# {self.comment}",
                 "# Written by templates/tools/make_geometry.py; millimetres, y up.", "", "Separator {"]
        for color, transparency, place, shape in self.solids:
            material = f"Material {{ diffuseColor {' '.join(fmt(c) for c in color)}"
            if transparency:
                material += f" transparency {fmt(transparency)}"
            material += " }"
            lines.append(f"  Separator {{ {material} {place} {shape} }}")
        lines.append("}")
        return "\n".join(lines) + "\n"


def autodoor():
    """A sliding door in the plane x = 0: people pass along x (pos_in at x < 0, pos_out at
    x > 0, z from 150 to 740). The opening is z 0..1654; both panels slide towards -z into a
    pocket (trans1 -827, trans2 -1651.75), part1 from z 0..827, part2 from 827..1654."""
    frame = Shape("autodoor_main.iv: frame, pocket walls and lintel of the sliding door")
    frame.box((-90, 2100, -900), (90, 2350, 1780), WALL)        # lintel over opening and pocket
    frame.box((-90, 0, 1654), (90, 2100, 1780), WALL)           # jamb at the closed side
    frame.box((-90, 0, -900), (-40, 2100, 0), WALL)             # pocket, outer skins either side
    frame.box((40, 0, -900), (90, 2100, 0), WALL)
    frame.box((-90, 0, -1000), (90, 2100, -900), WALL)          # pocket end
    frame.box((-60, 2060, -900), (60, 2100, 1654), STEEL)       # track
    part1 = Shape("autodoor_p1.iv: the inner panel (slides 827 mm towards -z)")
    part1.box((-30, 5, 0), (-8, 2055, 827), GLASS, 0.3)
    part1.box((-32, 5, 0), (-6, 2055, 30), STEEL)               # leading and trailing stiles
    part1.box((-32, 5, 797), (-6, 2055, 827), STEEL)
    part2 = Shape("autodoor_p2.iv: the outer panel (slides 1651.75 mm towards -z)")
    part2.box((8, 5, 827), (30, 2055, 1654), GLASS, 0.3)
    part2.box((6, 5, 827), (32, 2055, 857), STEEL)
    part2.box((6, 5, 1624), (32, 2055, 1654), STEEL)
    return {"autodoor/autodoor_main.iv": frame, "autodoor/autodoor_p1.iv": part1, "autodoor/autodoor_p2.iv": part2}


def desk():
    """A desk facing +z (pos1..3 stand at z = 750 looking towards -z), top surface at y = 960,
    front at z = 540. Drawers on the left slide +200 in z (translate); their handles sit under
    gest1 (-500, 894, 566) and gest2 (-464, 722, 558). The cabinet door on the right hinges at
    x = 801 (open_door's centre), its handle under gest3 (338, 894, 577). The lamp turns about
    the vertical through (-625, *, 15) (move_lamp), its shade under gestlamp (-451, 1283, 383).
    The book lies on the top; its cover hinges along z at x = -91, y = 984 (open_book), its free
    edge under gestbook (92, 1049, 385)."""
    main = Shape("desk_main.iv: top, drawer pedestal, door cabinet and modesty panel")
    main.box((-880, 930, -320), (880, 960, 560), WOOD)          # top
    main.box((-800, 0, -300), (-780, 930, 540), DARK_WOOD)      # left pedestal: sides, back, bottom
    main.box((-220, 0, -300), (-200, 930, 540), DARK_WOOD)
    main.box((-780, 0, -300), (-220, 930, -280), DARK_WOOD)
    main.box((-780, 0, -280), (-220, 80, 540), DARK_WOOD)
    main.box((-780, 815, -280), (-220, 825, 540), DARK_WOOD)    # rail between the drawers
    main.box((-780, 80, -280), (-220, 615, 540), DARK_WOOD)     # lower block under the drawers
    main.box((290, 0, -300), (305, 930, 540), DARK_WOOD)        # right cabinet: sides, back, bottom
    main.box((796, 0, -300), (815, 930, 540), DARK_WOOD)
    main.box((305, 0, -300), (796, 930, -280), DARK_WOOD)
    main.box((305, 0, -280), (796, 90, 540), DARK_WOOD)
    main.box((305, 500, -280), (796, 515, 520), DARK_WOOD)      # shelf
    main.box((-200, 500, -300), (290, 930, -280), DARK_WOOD)    # modesty panel
    main.cylinder((801, 510, 548), 6, 820, "y", METAL)          # hinge pin of the door

    def drawer(name, lo_y, hi_y, handle_x, handle_y):
        shape = Shape(f"{name}: a drawer that slides 200 mm towards +z")
        shape.box((-778, lo_y, 535), (-222, hi_y, 555), WOOD)   # front
        shape.box((-760, lo_y + 10, 120), (-740, hi_y - 15, 535), DARK_WOOD)  # sides
        shape.box((-260, lo_y + 10, 120), (-240, hi_y - 15, 535), DARK_WOOD)
        shape.box((-740, lo_y + 10, 120), (-260, hi_y - 15, 140), DARK_WOOD)  # back
        shape.box((-740, lo_y + 5, 140), (-260, lo_y + 15, 535), DARK_WOOD)   # bottom
        shape.cylinder((handle_x, handle_y, 575), 7, 120, "x", METAL)        # handle bar
        shape.box((handle_x - 55, handle_y - 6, 555), (handle_x - 45, handle_y + 6, 575), METAL)
        shape.box((handle_x + 45, handle_y - 6, 555), (handle_x + 55, handle_y + 6, 575), METAL)
        return shape

    door = Shape("desk_door.iv: the cabinet door, hinged at x = 801")
    door.box((306, 95, 540), (795, 925, 558), WOOD)
    door.cylinder((345, 865, 572), 7, 110, "y", METAL)          # handle bar
    door.box((339, 805, 558), (351, 817, 572), METAL)
    door.box((339, 913, 558), (351, 925, 572), METAL)

    lamp = Shape("desk_lamp.iv: a desk lamp turning about its base at (-625, 15)")
    lamp.cylinder((-625, 972, 15), 85, 24, "y", BLACK)          # base
    lamp.cylinder((-625, 1080, 15), 10, 200, "y", METAL)        # upright
    lamp.box((-630, 1172, 15), (-445, 1188, 355), METAL)        # arm towards the front
    lamp.cylinder((-451, 1210, 372), 60, 90, "y", RED)          # shade, its top at 1255
    lamp.cylinder((-451, 1258, 372), 18, 6, "y", BLACK)         # knob the hand takes

    book = Shape("desk_book.iv: the book's pages and back cover, on the desk top")
    book.box((-91, 960, 255), (91, 964, 505), BLUE)             # back cover
    book.box((-88, 964, 258), (88, 984, 502), PAPER)            # pages
    book.box((-91, 960, 255), (-87, 984, 505), BLUE)            # spine
    cover = Shape("desk_book_cover.iv: the front cover, hinged along z at x = -91, y = 984")
    cover.box((-91, 984, 255), (91, 988, 505), BLUE)

    return {"desk/desk_main.iv": main,
            "desk/desk_drawer1.iv": drawer("desk_drawer1.iv", 825, 925, -500, 880),
            "desk/desk_drawer2.iv": drawer("desk_drawer2.iv", 620, 812, -465, 712),
            "desk/desk_door.iv": door, "desk/desk_lamp.iv": lamp, "desk/desk_book.iv": book,
            "desk/desk_book_cover.iv": cover}


def lift():
    """A lift shaft between two floors: floor 1 at y = 0 with its landing at +z, floor 2 at
    y = 5400 with its landing at -z. The cabin (x 1000..2100, z -1300..1300, containing every
    pos_cabine) rises 5400 (ac_up). The landing doors slide 550 in x (ac_openr +, ac_openl -).
    The button file is modelled in the button's own frame; its matrices scale it by about 0.18
    and put it on the walls at z = +1500 (button1) and z = -1500 (button2), where the press
    gestures reach; it is symmetric in z, since button1 is pressed towards -z and button2
    towards +z by the same file."""
    main = Shape("lift_main.iv: the shaft, its walls with the two landing openings, and the landings")
    top = 8200
    main.box((500, -200, -1600), (600, top, 1600), WALL)        # side walls
    main.box((2400, -200, -1600), (2500, top, 1600), WALL)
    # front wall (z 1400..1500) with the floor-1 opening x 1000..2100, y 0..2200
    main.box((600, -200, 1400), (1000, top, 1500), WALL)
    main.box((2100, -200, 1400), (2400, top, 1500), WALL)
    main.box((1000, 2200, 1400), (2100, top, 1500), WALL)
    main.box((1000, -200, 1400), (2100, 0, 1500), WALL)
    # back wall (z -1500..-1400) with the floor-2 opening x 1000..2100, y 5400..7600
    main.box((600, -200, -1500), (1000, top, -1400), WALL)
    main.box((2100, -200, -1500), (2400, top, -1400), WALL)
    main.box((1000, 7600, -1500), (2100, top, -1400), WALL)
    main.box((1000, -200, -1500), (2100, 5400, -1400), WALL)
    main.box((500, top, -1600), (2500, top + 100, 1600), WALL)  # roof
    main.box((500, -300, -1600), (2500, -200, 1600), STEEL)     # pit floor
    main.box((0, -100, 1500), (3000, 0, 3200), STEEL)            # landing of floor 1
    main.box((0, 5300, -3200), (3000, 5400, -1500), STEEL)       # landing of floor 2
    main.box((1050, -200, -1390), (1070, top, -1370), STEEL)     # guide rails
    main.box((2030, -200, -1390), (2050, top, -1370), STEEL)

    cabin = Shape("lift_cabine.iv: the cabin, open towards both landings; its floor is at y = 0")
    cabin.box((1000, -120, -1300), (2100, 0, 1300), STEEL)       # floor
    cabin.box((1000, 2350, -1300), (2100, 2400, 1300), STEEL)    # roof
    cabin.box((1000, 0, -1300), (1030, 2350, 1300), METAL)       # side walls
    cabin.box((2070, 0, -1300), (2100, 2350, 1300), METAL)
    cabin.box((1030, 900, -1300), (1040, 950, 1300), STEEL)      # hand rails
    cabin.box((2060, 900, -1300), (2070, 950, 1300), STEEL)

    def door(name, x0, x1, y0, z0, z1, note):
        shape = Shape(f"{name}: {note}")
        shape.box((x0, y0, z0), (x1, y0 + 2200, z1), METAL)
        shape.box((x0 + 20, y0 + 1300, z0 - 2), (x1 - 20, y0 + 1900, z1 + 2), GLASS, 0.4)
        return shape

    button = Shape("lift_button.iv: a call button in its own frame (scaled about 0.18 by its matrix)")
    button.box((-360, -360, -60), (360, 360, 60), BLACK)         # plate
    button.cylinder((0, 0, 0), 200, 400, "z", RED)               # the button, pressed along z

    return {"lift/lift_main.iv": main, "lift/lift_cabine.iv": cabin,
            "lift/lift_door1l.iv": door("lift_door1l.iv", 1000, 1555, 0, 1340, 1380, "floor 1, slides -550 in x"),
            "lift/lift_door1r.iv": door("lift_door1r.iv", 1545, 2100, 0, 1320, 1360, "floor 1, slides +550 in x"),
            "lift/lift_door2r.iv": door("lift_door2r.iv", 1000, 1555, 5400, -1380, -1340, "floor 2, slides -550 in x"),
            "lift/lift_door2l.iv": door("lift_door2l.iv", 1545, 2100, 5400, -1360, -1320, "floor 2, slides +550 in x"),
            "lift/lift_button.iv": button}


def computer():
    """A desktop computer on a table, after the diskette script of thesis appendix 10.4. The
    actor stands at `front` (0, 0, 720) looking towards -z; the case's front is at z = 300, its
    drive slot at y = 1050. The diskette lies in the drive (z 210..300) and `eject` slides it
    60 mm towards +z; take_floppy and put_floppy grip its free edge from above (the wrist at
    (0, 1075, 470), fingers towards -z), push_floppy's flat hand pushes that edge back in. The
    eject button sits under press_eject's fingertips at (110, 1050, 300)."""
    case = Shape("computer_case.iv: the table, the case with its drive slot, and the monitor")
    case.box((-550, 720, -350), (550, 750, 420), WOOD)          # table top and legs
    for x in (-520, 490):
        for z in (-320, 390):
            case.box((x, 0, z), (x + 30, 720, z + 30), DARK_WOOD)
    case.box((-220, 750, -200), (220, 1035, 300), WALL)         # the case, below the slot
    case.box((-220, 1065, -200), (220, 1160, 300), WALL)        # and above it
    case.box((-220, 1035, -200), (-50, 1065, 300), WALL)        # either side of the slot
    case.box((50, 1035, -200), (220, 1065, 300), WALL)
    case.box((-50, 1035, -200), (50, 1065, 200), WALL)          # the drive behind the diskette
    case.box((-200, 1160, -180), (200, 1460, 120), BLACK)       # monitor
    floppy = Shape("computer_floppy.iv: the diskette in its drive (slides 60 mm towards +z)")
    floppy.box((-45, 1048, 210), (45, 1052, 300), BLUE)
    floppy.box((-20, 1052, 270), (20, 1053, 300), METAL)        # the shutter
    button = Shape("computer_button.iv: the eject button beside the slot")
    button.cylinder((110, 1050, 305), 8, 10, "z", BLACK)
    return {"computer/computer_case.iv": case, "computer/computer_floppy.iv": floppy,
            "computer/computer_button.iv": button}


def chair():
    """A chair facing +z: the seat's top at y = 450 (x and z -225..225), the backrest at
    z = -225. sit_down puts the pelvis at (0, 560, -20), 110 mm above the seat; the actor
    stands at `front` (0, 0, 350) with its back to it."""
    chair = Shape("chair.iv: four legs, the seat and the backrest")
    for x in (-215, 185):
        for z in (-215, 185):
            chair.box((x, 0, z), (x + 30, 420, z + 30), DARK_WOOD)
    chair.box((-225, 420, -225), (225, 450, 225), WOOD)         # seat
    chair.box((-215, 450, -225), (-185, 900, -195), DARK_WOOD)  # backrest posts and panel
    chair.box((185, 450, -225), (215, 900, -195), DARK_WOOD)
    chair.box((-185, 650, -222), (185, 880, -198), WOOD)
    return {"chair/chair.iv": chair}


def components():
    """The component templates (templates/components/*/): a hinged door, a drawer, a button."""
    door_frame = Shape("door_frame.iv: a door frame in the plane z = 0, opening x 0..900, y 0..2050")
    door_frame.box((-100, 0, -60), (0, 2150, 60), WALL)
    door_frame.box((900, 0, -60), (1000, 2150, 60), WALL)
    door_frame.box((0, 2050, -60), (900, 2150, 60), WALL)
    door_leaf = Shape("door_leaf.iv: the leaf, hinged on the vertical through x = 0, z = 0")
    door_leaf.box((2, 2, -20), (898, 2046, 20), WOOD)
    door_leaf.cylinder((800, 1000, 45), 8, 120, "x", METAL)      # handle on the +z side
    door_leaf.cylinder((800, 1000, -45), 8, 120, "x", METAL)     # and on the -z side
    door_leaf.box((736, 994, 20), (746, 1006, 45), METAL)
    door_leaf.box((736, 994, -45), (746, 1006, -20), METAL)

    cabinet = Shape("drawer_cabinet.iv: a small cabinet, front at z = 0")
    cabinet.box((-260, 0, -500), (-240, 600, 0), DARK_WOOD)
    cabinet.box((240, 0, -500), (260, 600, 0), DARK_WOOD)
    cabinet.box((-260, 600, -500), (260, 620, 0), DARK_WOOD)
    cabinet.box((-240, 0, -500), (240, 20, 0), DARK_WOOD)
    cabinet.box((-240, 20, -500), (240, 600, -480), DARK_WOOD)
    drawer = Shape("drawer_box.iv: the drawer, sliding 300 mm towards +z")
    drawer.box((-238, 420, 0), (238, 590, 20), WOOD)
    drawer.box((-230, 430, -460), (-215, 580, 0), DARK_WOOD)
    drawer.box((215, 430, -460), (230, 580, 0), DARK_WOOD)
    drawer.box((-215, 430, -460), (215, 580, -445), DARK_WOOD)
    drawer.box((-215, 430, -445), (215, 440, 0), DARK_WOOD)
    drawer.cylinder((0, 505, 40), 7, 120, "x", METAL)
    drawer.box((-55, 499, 20), (-45, 511, 40), METAL)
    drawer.box((45, 499, 20), (55, 511, 40), METAL)

    panel = Shape("button_panel.iv: a wall panel, its face at z = 0")
    panel.box((-100, 1000, -20), (100, 1300, 0), STEEL)
    cap = Shape("button_cap.iv: the button, pressed 10 mm towards -z")
    cap.cylinder((0, 1150, 12), 25, 24, "z", RED)

    return {"components/door/door_frame.iv": door_frame, "components/door/door_leaf.iv": door_leaf,
            "components/drawer/drawer_cabinet.iv": cabinet, "components/drawer/drawer_box.iv": drawer,
            "components/button/button_panel.iv": panel, "components/button/button_cap.iv": cap}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare instead of writing")
    parser.add_argument("--out", type=pathlib.Path, default=ROOT, help="the templates folder")
    args = parser.parse_args()
    files = {**autodoor(), **desk(), **lift(), **computer(), **chair(), **components()}
    differ = []
    for name, shape in sorted(files.items()):
        path = args.out / name
        text = shape.text()
        if args.check:
            if not path.exists() or path.read_text() != text:
                differ.append(name)
            continue
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    if differ:
        print("differ from the generator: " + ", ".join(differ), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
