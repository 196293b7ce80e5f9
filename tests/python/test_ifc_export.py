"""The IFC export, read by IfcOpenShell: each of the paper's four configurations written into
examples/wall_opening_column.ifc opens, validates (schema and EXPRESS rules), holds one part
per unit with its kind and sequence index, places each part where its unit is (world
coordinates, within 0.1 mm), keeps every entity of the input, and is written byte for byte the
same a second time.

Run by .ci/run after `cargo build` (ASMC names the binary; default target/debug/asmc)."""
import json
import os
import pathlib
import subprocess

import ifcopenshell
import ifcopenshell.geom
import ifcopenshell.util.element
import ifcopenshell.validate
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ASMC = os.environ.get("ASMC", str(ROOT / "target" / "debug" / "asmc"))
MODEL = ROOT / "examples" / "wall_opening_column.ifc"
CONFIGURATIONS = ["a_stack_wall_center", "b_running_wall_center", "c_running_opening_center", "d_running_finish_face"]
OBJECT_TYPES = {"whole": "brick", "lintel": "lintel"}


def asmc(*args):
    return subprocess.run([ASMC, *map(str, args)], check=True, capture_output=True, text=True).stdout


def export(spec_path, out, model=MODEL, *extra):
    asmc("export", spec_path, "--format", "ifc", "--model", model, "-o", out, *extra)
    return out


@pytest.fixture(scope="module", params=CONFIGURATIONS)
def laid(request, tmp_path_factory):
    tmp = tmp_path_factory.mktemp(request.param)
    spec_path = tmp / "spec.json"
    asmc("compile", ROOT / "examples" / f"{request.param}.asm", "--ifc", MODEL, "-o", spec_path)
    spec = json.loads(spec_path.read_text())
    out = export(spec_path, tmp / "laid.ifc")
    return spec_path, spec, out, ifcopenshell.open(str(out))


def errors_of(model, express_rules=True):
    logger = ifcopenshell.validate.json_logger()
    ifcopenshell.validate.validate(model, logger, express_rules=express_rules)
    return [(s["message"], str(s.get("instance"))) for s in logger.statements]


def test_the_export_validates(laid):
    _, _, _, model = laid
    assert model.schema == "IFC4"
    assert errors_of(model) == []


def test_one_part_per_unit_with_its_kind_and_sequence_index(laid):
    _, spec, _, model = laid
    wall = model.by_guid(spec["wall"]["id"])
    parts = [p for rel in wall.IsDecomposedBy for p in rel.RelatedObjects]
    assert len(parts) == len(spec["units"]) == len(model.by_type("IfcBuildingElementPart"))
    by_id = {u["id"]: u for u in spec["units"]}
    for part in parts:
        unit = by_id[part.Name]
        properties = ifcopenshell.util.element.get_psets(part)["asmrep_Unit"]
        assert properties["Id"] == unit["id"]
        assert properties["Course"] == unit["course"]
        assert properties["Kind"] == unit["kind"]
        assert properties["SequenceIndex"] == spec["sequence"].index(unit["id"])
        closer = unit.get("cut") in ("closer", "queen_closer")
        assert part.ObjectType == OBJECT_TYPES.get(unit["kind"], "closer" if closer else "cut brick")
        assert part.PredefinedType == "USERDEFINED"
        assert part.ObjectPlacement.PlacementRelTo == wall.ObjectPlacement
        if unit["kind"] == "cut":
            assert properties["CutLength"] > 0
    material = ifcopenshell.util.element.get_material(parts[0])
    if spec["asmrep"]["block"]["material"] is None:
        assert material is None
    else:
        assert material.Name == spec["asmrep"]["block"]["material"]


def rotation(q):
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def test_each_part_is_its_units_box_in_world_coordinates(laid):
    _, spec, _, model = laid
    settings = ifcopenshell.geom.settings()
    settings.set("use-world-coords", True)
    by_name = {p.Name: p for p in model.by_type("IfcBuildingElementPart")}
    units = spec["units"]
    # A sample, every kind included: the geometry kernel takes a few ms a part.
    sample = units[::25] + [u for u in units if u["kind"] != "whole"][:10] + units[-1:]
    for unit in sample:
        shape = ifcopenshell.geom.create_shape(settings, by_name[unit["id"]])
        vertices = np.array(shape.geometry.verts).reshape(-1, 3)
        # In the unit's own frame the part is the box ±size/2.
        local = (vertices - np.array(unit["position"])) @ rotation(unit["orientation"])
        half = np.array(unit["size"]) / 2
        assert local.min(axis=0) == pytest.approx(-half, abs=1e-4), unit["id"]
        assert local.max(axis=0) == pytest.approx(half, abs=1e-4), unit["id"]


def values(entity):
    """An entity's attributes, references as ids, so that two files compare."""
    def plain(v):
        if isinstance(v, ifcopenshell.entity_instance):
            return ("#", v.id()) if v.id() else (v.is_a(), plain(v.wrappedValue))
        if isinstance(v, tuple):
            return tuple(plain(x) for x in v)
        return v
    return entity.is_a(), tuple(plain(v) for v in entity)


def test_the_input_is_kept_and_a_second_export_is_the_same(laid, tmp_path):
    spec_path, _, out, model = laid
    before = ifcopenshell.open(str(MODEL))
    for entity in before:
        assert values(model.by_id(entity.id())) == values(entity)
    assert export(spec_path, tmp_path / "again.ifc").read_bytes() == out.read_bytes()
    assert "asmrep" in model.header.file_name.preprocessor_version


def test_the_laying_order_as_tasks_and_an_ifc2x3_model(tmp_path):
    spec_path = tmp_path / "spec.json"
    asmc("compile", ROOT / "examples" / "c_running_opening_center.asm", "--ifc", MODEL, "-o", spec_path)
    spec = json.loads(spec_path.read_text())
    model = ifcopenshell.open(str(export(spec_path, tmp_path / "tasks.ifc", MODEL, "--tasks")))
    # The EXPRESS rules are checked on the four exports above: here the schema only, for time.
    assert errors_of(model, express_rules=False) == []
    tasks = model.by_type("IfcTask")
    assert len(tasks) == len(spec["units"])
    for rel in model.by_type("IfcRelSequence"):
        assert rel.SequenceType == "FINISH_START"
        assert int(rel.RelatedProcess.Identification) == int(rel.RelatingProcess.Identification) + 1
    first = next(t for t in tasks if t.Identification == "0")
    assert first.OperatesOn[0].RelatedObjects[0].Name == spec["sequence"][0]

    old = ROOT / "tests" / "fixtures" / "ifc" / "wall_opening_column_ifc2x3.ifc"
    old_spec = tmp_path / "old.json"
    asmc("compile", ROOT / "examples" / "c_running_opening_center.asm", "--ifc", old, "-o", old_spec)
    model = ifcopenshell.open(str(export(old_spec, tmp_path / "old.ifc", old)))
    assert model.schema == "IFC2X3"
    # The fixture has errors of its own (an IfcRelFillsElement without its OwnerHistory): the
    # export adds none.
    assert errors_of(model, express_rules=False) == errors_of(ifcopenshell.open(str(old)), express_rules=False)
    assert len(model.by_type("IfcBuildingElementPart")) == len(json.loads(old_spec.read_text())["units"])


def test_several_walls_of_one_model(tmp_path):
    corner = ROOT / "tests" / "fixtures" / "ifc" / "corner_walls.ifc"
    asmc("compile", ROOT / "examples" / "c_running_opening_center.asm", "--ifc", corner, "--all", "--out-dir", tmp_path / "specs")
    spec_paths = sorted((tmp_path / "specs").glob("*.json"))
    assert len(spec_paths) == 5
    out = tmp_path / "walls.ifc"
    asmc("export", *spec_paths, "--format", "ifc", "--model", corner, "-o", out)
    model = ifcopenshell.open(str(out))
    assert errors_of(model, express_rules=False) == []
    for path in spec_paths:
        spec = json.loads(path.read_text())
        wall = model.by_guid(spec["wall"]["id"])
        parts = [p for rel in wall.IsDecomposedBy for p in rel.RelatedObjects]
        assert sorted(p.Name for p in parts) == sorted(u["id"] for u in spec["units"])
