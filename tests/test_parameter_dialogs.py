"""What a tool's parameter dialog reads from the XML.

- Leg's `damping[i]`, computed from parameters only, is a fixed calculatedParameter (an initial
  unknown, not an output);
- start and relaxed angles are bounded by the ranges of motion of the paper (Leg: Table II,
  Hand: Table IV), no Real parameter keeps the old generic bounds (+-7 rad, +-10 m, 1000 kg);
- the documentation page shows angles in degrees beside radians.
"""

from __future__ import annotations

import math
import zipfile

import pytest
from lxml import etree

# Table II ranges of motion in the Leg's joint coordinates (deg), Table I order.
LEG_ROM = [(-30, 45), (-45, 35), (-20, 120), (-140, 2), (-10, 15), (-35, 20), (-20, 10), (-30, 30)]
# Table IV, joints 1 (CMC1.1), 8 (PIP2) and 12 (PIP3) (rad).
HAND_ROM = {1: (0.000, 1.285), 8: (-0.066, 2.048), 12: (-0.126, 2.017)}


def xml(fmu):
    with zipfile.ZipFile(fmu) as z:
        return etree.fromstring(z.read("modelDescription.xml"))


def var(root, name):
    (v,) = root.xpath(f'ModelVariables/ScalarVariable[@name="{name}"]')
    return v


def index(root, name):
    names = [v.get("name") for v in root.xpath("ModelVariables/ScalarVariable")]
    return names.index(name) + 1


def test_leg_damping_is_a_calculated_parameter(fmu_path):
    root = xml(fmu_path("Leg"))
    for i in range(1, 9):
        v = var(root, f"damping[{i}]")
        assert (v.get("causality"), v.get("variability")) == ("calculatedParameter", "fixed")
        k = str(index(root, f"damping[{i}]"))
        assert k in root.xpath("ModelStructure/InitialUnknowns/Unknown/@index")
        assert k not in root.xpath("ModelStructure/Outputs/Unknown/@index")


@pytest.mark.parametrize("name", ["q_start", "q_relaxed"])
def test_leg_start_angles_are_bounded_by_table_ii(fmu_path, name):
    root = xml(fmu_path("Leg"))
    for i, (lo, hi) in enumerate(LEG_ROM, start=1):
        r = var(root, f"{name}[{i}]").find("Real")
        assert math.isclose(float(r.get("min")), math.radians(lo)) and math.isclose(float(r.get("max")), math.radians(hi))


@pytest.mark.parametrize("name", ["q_start", "q_relaxed"])
def test_hand_start_angles_are_bounded_by_table_iv(fmu_path, name):
    root = xml(fmu_path("Hand"))
    for j, (lo, hi) in HAND_ROM.items():
        r = var(root, f"{name}[{j}]").find("Real")
        assert (float(r.get("min")), float(r.get("max"))) == (lo, hi)


@pytest.mark.parametrize("model", ["Leg", "Hand"])
def test_no_generic_bounds_are_left(fmu_path, model):
    generic = []
    # A whole body's mass is not a segment's: its bound is ANSUR II's heaviest man (144.2 kg).
    population = {"body_mass"}
    for v in xml(fmu_path(model)).xpath('ModelVariables/ScalarVariable[@causality="parameter"]'):
        if v.get("name") in population:
            continue
        r = v.find("Real")
        if r is None or r.get("max") is None:
            continue
        unit = r.get("unit") or r.get("declaredType")
        if (unit in ("rad", "Angle") and float(r.get("max")) > 3.2) or (
            unit in ("m", "Length", "Position") and float(r.get("max")) > 5.0
        ) or (unit in ("kg", "Mass") and float(r.get("max")) > 100.0):
            generic.append(f"{v.get('name')}: max {r.get('max')}")
    assert not generic, generic


def test_the_page_shows_angles_in_degrees(fmu_path):
    with zipfile.ZipFile(fmu_path("Leg")) as z:
        page = z.read("documentation/index.html").decode()
    row = next(line for line in page.splitlines() if "<code>q_start[7]</code>" in line)
    assert "-18 deg (-0.31416 rad)" in row and "[-20, 10] deg" in row, row
    assert "1.5707963267948966E0" not in page
