"""Buildings laid by `asmc build`, checked against the walls' real solids by IfcOpenShell
(building_oracle.py): every unit inside its own wall's solid, no two units of different walls
intersecting, and the units filling each wall.

Each case is a folder `tests/building/<case>/` holding an `asmrep.toml` (the model and the rules
per wall). The building tests skip, saying why, only while the binary has no `build`
subcommand; the oracle's own tests show on walls laid alone (`asmc compile --all`) that it sees
what it must.

Run by .ci/run after `cargo build` (ASMC names the binary; default target/debug/asmc)."""
import os
import pathlib
import json
import subprocess
import tomllib

import numpy as np
import pytest

import building_oracle as oracle

ROOT = pathlib.Path(__file__).resolve().parents[2]
ASMC = os.environ.get("ASMC", str(ROOT / "target" / "debug" / "asmc"))
CASES = sorted(p.parent.name for p in (ROOT / "tests" / "building").glob("*/asmrep.toml"))
CORNER_WALLS = ROOT / "tests" / "fixtures" / "ifc" / "corner_walls.ifc"
HALF_BRICK = ROOT / "examples" / "b_running_wall_center.asm"

# The fill: laid volume over the wall's own solid, at least MORTAR_SHARE of what the rules can
# fill at best: (l / (l + j_h)) · (h / (h + j_b)) along and up the face, times the rows' share
# of the rows and the collar joints between them (a one-brick wall of two 115 mm leaves and a
# 10 mm collar joint: 230 / 240). NF 240 x 115 x 71 with 10 mm head and 12 mm bed joints in one leaf: 0.82.
# The gauge rod's wider bed joints (up to 16 mm) at sills, heads and the top, a levelling
# course, head joints opened to 14 mm beside cut pieces and the joints at jambs and wall ends
# cost 3 to 5 % more: 0.95 of it (0.78 for the half-brick wall). A thin-bed wall (joints of 1 to
# 3 mm) loses only its cuts' and levelling's share: 0.90.
MORTAR_SHARE = 0.95
THIN_BED_FILL = 0.90
THIN_BED_MAX_JOINT = 3.0  # mm


def asmc(*args):
    return subprocess.run([ASMC, *map(str, args)], check=True, capture_output=True, text=True).stdout


def has_build():
    run = subprocess.run([ASMC, "build", "--help"], capture_output=True, text=True)
    return run.returncode == 0 or "unrecognized subcommand" not in run.stderr


def best_fill(spec):
    """The share of the wall a perfect layout of its rules fills: joints only (see MORTAR_SHARE)."""
    block, pattern = spec["asmrep"]["block"], spec["asmrep"]["pattern"]
    length, width, height = block["length"], block["width"], block["height"]
    joint, bed = pattern["head_joint"], pattern["bed_joint"]
    thickness = spec["wall"]["thickness"] * 1000.0
    # Only the collar joints between rows are excused, not rows too few for the wall: a
    # half-brick leaf in a 200 mm wall leaves most of it empty and must fail.
    rows = max(1, int((thickness + joint) // (width + joint) + 1e-9))
    across = rows * width / (rows * width + (rows - 1) * joint)
    return length / (length + joint) * height / (height + bed) * across


def problems(units, solids, specs, joined=None):
    """What the oracle finds, as lines to read; `joined` gives the walls each wall meets."""
    found = [f"unit {u} of wall {w} is outside its wall's solid, up to {d * 1000:.1f} mm"
             for u, w, d in oracle.outside_units(units, solids, joined)]
    found += [f"unit {a.id} of wall {a.wall} intersects unit {b.id} of wall {b.wall}"
              for a, b in oracle.collisions(units)]
    for wall, spec in specs.items():
        pattern = spec["asmrep"]["pattern"]
        thin = max(pattern["head_joint"], pattern["bed_joint"]) <= THIN_BED_MAX_JOINT
        need = THIN_BED_FILL if thin else MORTAR_SHARE * best_fill(spec)
        got = oracle.fill(wall, units, solids)
        if got < need:
            found.append(f"wall {wall} is filled {got:.3f}, less than {need}")
    return found


@pytest.fixture(scope="module")
def corner_walls_laid_alone(tmp_path_factory):
    out = tmp_path_factory.mktemp("corner_walls")
    asmc("compile", HALF_BRICK, "--ifc", CORNER_WALLS, "--all", "--out-dir", out)
    units, specs = oracle.read_specs(out)
    return units, specs, oracle.wall_solids(CORNER_WALLS)


def test_walls_laid_alone_collide_at_their_corners(corner_walls_laid_alone):
    """Today's known fault, the proof that the oracle sees collisions: the pentagon's walls,
    each laid alone to its axis's end, put units into each other at every corner, and only
    there."""
    units, specs, solids = corner_walls_laid_alone
    assert oracle.outside_units(units, solids) == []
    pairs = oracle.collisions(units)
    ends = {w: (np.array(s["wall"]["origin"]), np.array(s["wall"]["origin"]) + s["wall"]["length"] * np.array(s["wall"]["x_axis"]))
            for w, s in specs.items()}
    corners = set()
    for a, b in pairs:
        # The corner both units are at: an end of one wall that is an end of the other.
        shared = [p for p in ends[a.wall] if min(np.linalg.norm(p - q) for q in ends[b.wall]) < 1e-5]
        assert len(shared) == 1, f"{a.id} of {a.wall} and {b.id} of {b.wall} collide away from a corner"
        for unit in (a, b):
            assert np.linalg.norm(unit.centre[:2] - shared[0][:2]) < 0.5
        corners.add(tuple(np.round(shared[0], 4)))
    assert len(corners) == 5


def test_a_half_brick_leaf_does_not_fill_a_200_mm_wall(corner_walls_laid_alone):
    """The pentagon's walls are 200 mm thick: one 115 mm leaf fills about 115/200 of what it
    would fill of a 115 mm wall, (240/250)·(71/83)·(115/200) = 0.47, a little more with the
    corners the neighbours' solids share."""
    units, specs, solids = corner_walls_laid_alone
    found = [line for line in problems(units, solids, specs) if "is filled" in line]
    assert len(found) == len(specs) == 5
    for wall in specs:
        assert 0.45 < oracle.fill(wall, units, solids) < 0.6


def test_a_unit_moved_out_of_its_wall_is_outside(corner_walls_laid_alone):
    units, specs, solids = corner_walls_laid_alone
    wall = next(iter(specs))
    spec = specs[wall]
    mine = [u for u in units if u.wall == wall]
    y = np.array(spec["wall"]["y_axis"])
    moved = dict(spec["units"][0], position=list(np.array(spec["units"][0]["position"]) - 0.1 * y), id="moved")
    # A unit in the middle of the window opening: its corners on the jambs' lines, its centre in
    # the void.
    opening = spec["wall"]["openings"][0]
    o, x, z = (np.array(spec["wall"][k]) for k in ("origin", "x_axis", "z_axis"))
    centre = o + x * (opening["x_min"] + opening["x_max"]) / 2 + y * spec["wall"]["thickness"] / 2 + z * (opening["z_min"] + opening["z_max"]) / 2
    width = opening["x_max"] - opening["x_min"]
    hole = dict(spec["units"][0], position=list(centre), size=[width, 0.115, 0.071], id="in-the-window")
    found = oracle.outside_units(mine + [oracle.Unit(wall, moved), oracle.Unit(wall, hole)], solids)
    assert [(u, w) for u, w, _ in found] == [("moved", wall), ("in-the-window", wall)]
    assert abs(found[0][2] - (0.1 - (0.2 - 0.115) / 2)) < 1e-6


def test_a_cut_unit_keeps_the_part_behind_its_plane():
    record = {"id": "u", "position": [1.0, 2.0, 3.0], "orientation": [0, 0, 0.3826834, 0.9238795], "size": [0.24, 0.115, 0.071]}
    x = oracle._rotation(record["orientation"])[:, 0]
    whole = oracle.Unit("w", record)
    cut = oracle.Unit("w", dict(record, cut_planes=[{"point": [1.0, 2.0, 3.0], "normal": list(x)}]))
    assert len(cut.vertices) == 8
    assert abs(cut.volume / whole.volume - 0.5) < 1e-9
    assert ((cut.vertices - record["position"]) @ x <= 1e-9).all()
    # The halves of the unit cut at its middle both ways touch and do not intersect.
    other = oracle.Unit("v", dict(record, cut_planes=[{"point": [1.0, 2.0, 3.0], "normal": list(-x)}]))
    assert not oracle.intersect(cut, other)
    assert oracle.intersect(whole, other)


@pytest.mark.parametrize("case", CASES)
def test_a_building_lies_in_its_walls(case, tmp_path):
    if not has_build():
        pytest.skip(f"{ASMC} has no `build` subcommand yet")
    project = ROOT / "tests" / "building" / case / "asmrep.toml"
    asmc("build", project, "--out-dir", tmp_path)
    model = project.parent / tomllib.loads(project.read_text())["model"]
    units, specs = oracle.read_specs(tmp_path / "walls")
    solids = oracle.wall_solids(model)
    assert specs, "no wall was laid"
    assert set(specs) <= set(solids), "specs of walls the model does not have"
    # A unit may lie in the solid of a wall its wall meets (a bonded corner's quoin), and nowhere
    # else; the collision check keeps two walls from both filling it.
    joined = {}
    for j in json.loads((tmp_path / "building.json").read_text())["junctions"]:
        a, b = j["walls"]
        joined.setdefault(a, set()).add(b)
        joined.setdefault(b, set()).add(a)
    found = problems(units, solids, specs, joined)
    assert found == [], f"{len(found)} problem(s):\n" + "\n".join(found[:40])
