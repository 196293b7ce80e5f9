"""The exports, read by the tools they are for: Pixar's USD library opens the stage, a JSON
Schema validator checks the ROS document, and the CSV's totals are recounted.

Run by .ci/run after `cargo build` (ASMC names the binary; default target/debug/asmc)."""
import csv
import io
import json
import os
import pathlib
import subprocess

import jsonschema
import pytest
from pxr import Gf, Usd, UsdGeom

ROOT = pathlib.Path(__file__).resolve().parents[2]
ASMC = os.environ.get("ASMC", str(ROOT / "target" / "debug" / "asmc"))
MODEL = ROOT / "examples" / "wall_opening_column.ifc"
CONFIGURATIONS = ["a_stack_wall_center", "b_running_wall_center", "c_running_opening_center", "d_running_finish_face"]


def asmc(*args):
    return subprocess.run([ASMC, *map(str, args)], check=True, capture_output=True, text=True).stdout


@pytest.fixture(scope="module", params=CONFIGURATIONS)
def compiled(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp(request.param)
    elem = tmp / "elem.json"
    elem.write_text(asmc("elem", MODEL))
    spec_path = tmp / "spec.json"
    asmc("compile", ROOT / "examples" / f"{request.param}.asm", "--elem", elem, "-o", spec_path)
    spec = json.loads(spec_path.read_text())
    by_id = {u["id"]: u for u in spec["units"]}
    return tmp, spec_path, spec, [by_id[i] for i in spec["sequence"]]


def test_usd_stage_opens_with_one_prim_per_unit(compiled):
    tmp, spec_path, spec, in_order = compiled
    stage_path = tmp / "wall.usda"
    stage_path.write_text(asmc("export", spec_path, "--format", "usda", "--with-wall"))
    stage = Usd.Stage.Open(str(stage_path))
    assert stage, "USD could not open the stage"
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert stage.GetDefaultPrim().GetPath() == "/Wall"
    units = [p for p in stage.GetPrimAtPath("/Wall").GetChildren() if p.GetName().startswith("Unit_")]
    assert len(units) == len(spec["units"])
    for index in [0, 1, len(units) // 2, len(units) - 1]:
        prim, unit = units[index], in_order[index]
        assert prim.GetAttribute("asmrep:id").Get() == unit["id"]
        assert prim.GetAttribute("asmrep:sequenceIndex").Get() == index
        world = UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        assert world.ExtractTranslation() == pytest.approx(Gf.Vec3d(*unit["position"]), abs=1e-9)
        q = world.ExtractRotationQuat()
        x, y, z, w = unit["orientation"]
        # q and -q are the same rotation.
        sign = 1 if q.GetReal() * w >= 0 else -1
        assert [sign * q.GetReal(), *(sign * c for c in q.GetImaginary())] == pytest.approx([w, x, y, z], abs=1e-6)
        cube = UsdGeom.Cube(prim.GetChild("Brick"))
        # A unit cube scaled to the unit's size: in the unit's frame its box is the unit's size.
        box = UsdGeom.BBoxCache(Usd.TimeCode.Default(), [UsdGeom.Tokens.default_]).ComputeLocalBound(cube.GetPrim())
        size = box.ComputeAlignedRange().GetSize()
        assert list(size) == pytest.approx(unit["size"], abs=1e-6)


def test_ros_document_validates_against_its_schema(compiled):
    _, spec_path, spec, in_order = compiled
    document = json.loads(asmc("export", spec_path, "--format", "ros"))
    schema = json.loads(asmc("schema", "ros"))
    jsonschema.validate(document, schema)
    assert [u["id"] for u in document["units"]] == spec["sequence"]
    assert document["poses"][0]["position"] == dict(zip("xyz", in_order[0]["position"]))


@pytest.mark.parametrize("strategy", ["centre_out", "leads_first", "reach_windows"])
def test_ros_document_of_each_strategy_keeps_its_precedence(strategy, tmp_path):
    rules = tmp_path / "rules.asm"
    rules.write_text((ROOT / "examples" / "c_running_opening_center.asm").read_text() + f"\nsequence {{\n    strategy = {strategy}\n}}\n")
    spec_path = tmp_path / "spec.json"
    asmc("compile", rules, "--ifc", MODEL, "-o", spec_path)
    spec = json.loads(spec_path.read_text())
    document = json.loads(asmc("export", spec_path, "--format", "ros"))
    jsonschema.validate(document, json.loads(asmc("schema", "ros")))
    assert document["laying"] == spec["laying"] and document["laying"]["strategy"] == strategy
    units = document["units"]
    assert [u["id"] for u in units] == spec["sequence"]
    for u in units:
        # The poses are in laying order, one topological order of the precedence graph.
        assert all(before < u["index"] for before in u["after"]), u["id"]
        assert sorted(units[i]["id"] for i in u["after"]) == sorted(spec["precedence"][u["id"]])


def test_csv_totals_agree_with_the_spec(compiled):
    _, spec_path, spec, _ = compiled
    text = asmc("export", spec_path, "--format", "csv")
    rows_text, totals_text = text.split("\n\n")
    rows = list(csv.DictReader(io.StringIO("\n".join(rows_text.splitlines()[1:]))))
    assert len(rows) == len(spec["units"])
    totals = list(csv.DictReader(io.StringIO("\n".join(totals_text.splitlines()[1:]))))
    per_size = {}
    for row in rows:
        key = (row["kind"], row["length_mm"], row["width_mm"], row["height_mm"])
        per_size[key] = per_size.get(key, 0) + 1
    listed = {(t["kind"], t["length_mm"], t["width_mm"], t["height_mm"]): int(t["count"]) for t in totals if t["kind"] in ("whole", "cut", "lintel")}
    assert listed == per_size
    count = {t["kind"]: int(t["count"]) for t in totals}
    assert count["all units"] == len(spec["units"])
    assert count["all cut"] == sum(1 for u in spec["units"] if u["kind"] == "cut")
    assert count.get("all lintel", 0) == sum(1 for u in spec["units"] if u["kind"] == "lintel")


@pytest.mark.parametrize("case", ["l_corner", "cross", "two_storey"])
def test_building_stage_opens_with_one_xform_per_wall_in_the_buildings_order(case, tmp_path):
    out = tmp_path / case
    subprocess.run([ASMC, "build", f"tests/building/{case}/asmrep.toml", "--out-dir", out], cwd=ROOT, check=True, capture_output=True)
    building = json.loads((out / "building.json").read_text())
    stage_path = tmp_path / "building.usda"
    asmc("export", out / "building.json", "--format", "usda", "-o", stage_path)
    stage = Usd.Stage.Open(str(stage_path))
    assert stage, "USD could not open the stage"
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0 and UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    root = stage.GetDefaultPrim()
    assert root.GetPath() == "/Building" and Usd.ModelAPI(root).GetKind() == "assembly"
    assert stage.GetRootLayer().customLayerData["asmrep:project"] == building["source"]["project"]
    storey = {w: s["name"] for s in building["storeys"] for w in s["walls"]}
    laid = [w for w in building["walls"] if w["spec"]]
    prims = {p.GetAttribute("asmrep:wallId").Get(): p for p in root.GetChildren()}
    assert len(prims) == len(root.GetChildren()) == len(laid)
    specs = {}
    placed = {}
    for wall in laid:
        spec = json.loads((out / wall["spec"]).read_text())
        specs[wall["id"]] = spec
        prim = prims[wall["id"]]
        assert prim.IsA(UsdGeom.Xform) and prim.GetName().startswith("Wall_")
        assert prim.GetAttribute("asmrep:storey").Get() == storey[wall["id"]]
        units = [p for p in prim.GetChildren() if p.GetName().startswith("Unit_")]
        assert len(units) == len(spec["units"]) == wall["units"]
        by_id = {u["id"]: u for u in spec["units"]}
        for p in units:
            index = p.GetAttribute("asmrep:buildingSequenceIndex").Get()
            assert index not in placed
            placed[index] = (wall["id"], p.GetAttribute("asmrep:id").Get())
        p, unit = units[len(units) // 2], by_id[units[len(units) // 2].GetAttribute("asmrep:id").Get()]
        world = UsdGeom.Xformable(p).ComputeLocalToWorldTransform(Usd.TimeCode.Default())
        assert world.ExtractTranslation() == pytest.approx(Gf.Vec3d(*unit["position"]), abs=1e-9)
    assert sorted(placed) == list(range(len(placed)))
    # The building's order: each step one course of one wall, in the wall's own order.
    course = {(w, u["id"]): u["course"] for w, spec in specs.items() for u in spec["units"]}
    expected = [(step["wall"], i) for step in building["sequence"]
                for i in specs[step["wall"]]["sequence"] if course[(step["wall"], i)] == step["course"]]
    assert [placed[i] for i in range(len(placed))] == expected
