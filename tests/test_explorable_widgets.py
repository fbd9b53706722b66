"""The explorables' Python side (quatbook.explorables), without a browser.

* each explorable's module parses in Node as an ES module (a name of the runtime or of a figure that
  clashes with a compiled formula, such as ``dot``, is a SyntaxError there);
* a cell that shows one offers the widget (for JupyterLab, Notebook 7, VS Code, Colab) and the
  page's figure as text/html (for the HTML book), started on the widget's state;
* the state is the widget's traits, which a notebook can read and set, and a bad value is refused
  with a message that names it, keeping the old value;
* the readout computed by the Python core, at the edges: no NaN, no −0.000.
"""

from __future__ import annotations

import json
import re
import shutil
import subprocess

import pytest
import traitlets

from quatbook.explorables import (AxisAngleExplorable, ComplexOperations, HalfAngleExplorable, PowersOfI, ProductOrderExplorable,
                                  RotorExplorable, SlerpExplorable, SquadExplorable, GimbalExplorable, SameMotionExplorable,
                                  DoubleCoverExplorable, SlerpOnS3Explorable, SquadOnS3Explorable, FibreExplorable,
                                  TwoPlanesExplorable, SpinExplorable)
from quatbook.explorables.base import Explorable
from quatbook.explorables.javascript import FORMULA_NAMES, explorable_module, formulas_module

NODE = shutil.which("node") or pytest.fail("Node is needed to check the explorables' modules: `make install` installs it")
ALL = [ComplexOperations, PowersOfI, RotorExplorable, ProductOrderExplorable, HalfAngleExplorable, AxisAngleExplorable, SlerpExplorable, SquadExplorable, GimbalExplorable,
       SameMotionExplorable, DoubleCoverExplorable, SlerpOnS3Explorable, SquadOnS3Explorable, FibreExplorable,
       TwoPlanesExplorable, SpinExplorable]


@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_each_module_parses_as_an_es_module(cls, tmp_path):
    path = tmp_path / f"{cls.figure}.mjs"
    path.write_text(cls._esm, encoding="utf-8")
    result = subprocess.run([NODE, "--check", str(path)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert "export default { render }" in cls._esm and f"const LIMIT = {json.dumps(cls.limit)};" in cls._esm


def test_the_formulas_module_exports_every_formula(tmp_path):
    path = tmp_path / "formulas.mjs"
    path.write_text(formulas_module(), encoding="utf-8")
    listed = subprocess.run([NODE, "--input-type=module", "-e",
                             f"import * as m from {json.dumps(path.as_uri())}; console.log(JSON.stringify(Object.keys(m)))"],
                            capture_output=True, text=True, check=True)
    assert set(json.loads(listed.stdout)) == {"f", *FORMULA_NAMES}


@pytest.mark.parametrize("cls", ALL, ids=lambda c: c.__name__)
def test_a_cell_offers_the_widget_and_the_pages_figure(cls):
    widget = cls()
    data, metadata = widget._repr_mimebundle_()
    assert data["application/vnd.jupyter.widget-view+json"]["model_id"] == widget.model_id
    page = data["text/html"]
    assert page.count("<script") == 1 and "render({ model: pageModel(" in page
    start = json.loads(re.search(r"pageModel\((\{.*?\})\)", page).group(1))
    assert start == widget.state and start  # the page starts where the widget is


def test_the_page_cannot_be_closed_early_by_the_state_or_the_module():
    widget = ComplexOperations()
    page = widget.page_html()
    assert page.count("</script>") == 1  # the module's own text cannot end the script


def test_the_state_is_the_figures_traits_and_nothing_of_the_widgets_machinery():
    assert ComplexOperations().state == {"z1": [3.0, 1.0], "z2": [1.0, 2.0], "operation": "sum"}
    assert RotorExplorable(theta=90).state == {"theta": 90.0, "p": [2.0, 1.0]}
    assert PowersOfI(n=-3).state == {"n": -3, "z": [2.0, 1.0]}


@pytest.mark.parametrize("change, message", [
    ({"z1": [float("nan"), 1]}, "z1 must be finite"),
    ({"z1": [1, 2, 3]}, "z1 must be two numbers"),
    ({"z1": None}, "z1"),
    ({"z2": [6, 0]}, "outside the picture"),
    ({"operation": "power"}, "operation"),
])
def test_a_bad_value_is_refused_by_name_and_the_old_one_kept(change, message):
    widget = ComplexOperations()
    before = widget.state
    with pytest.raises((ValueError, traitlets.TraitError), match=message):
        (name, value), = change.items()
        setattr(widget, name, value)
    assert widget.state == before


@pytest.mark.parametrize("cls, state, message", [
    (PowersOfI, {"n": 9}, "from −8 to 8"), (PowersOfI, {"n": 1.5}, "int"),
    (RotorExplorable, {"theta": float("inf")}, "finite angle"), (RotorExplorable, {"theta": None}, "float"),
    (RotorExplorable, {"p": [3.5, 0]}, "outside the picture"),
    (AxisAngleExplorable, {"axis": [0, 0, 0]}, "no direction"), (AxisAngleExplorable, {"axis": [1, 2]}, "three numbers"),
    (AxisAngleExplorable, {"p": [0, float("nan"), 0]}, "finite"), (AxisAngleExplorable, {"p": [0, 0, 9]}, "outside the scene"),
    (AxisAngleExplorable, {"angle": float("nan")}, "finite angle"),
    (ProductOrderExplorable, {"axis_p": [0, 0, 0]}, "no direction"), (ProductOrderExplorable, {"alpha_q": float("nan")}, "finite angle"),
    (ProductOrderExplorable, {"axis_q": ["x", 0, 0]}, "three numbers"),
    (SlerpExplorable, {"t": 1.5}, r"t must lie in \[0, 1\]"), (SlerpExplorable, {"t": float("nan")}, "t must lie"),
    (SlerpExplorable, {"way": "sideways"}, "way"), (SlerpExplorable, {"axis2": [0, 0, 0]}, "no direction"),
    (SquadExplorable, {"u": 4.5}, r"u must lie in \[0, 4\]"), (SquadExplorable, {"keyframes": [[1, 0, 0, 0]] * 4}, "5 quaternions"),
    (SquadExplorable, {"keyframes": [[1, 0, 0, 0]] * 4 + [[0, 0, 0, 0]]}, "key q4 is the zero quaternion"),
    (SquadExplorable, {"keyframes": [[1, 0, 0, float("inf")]] * 5}, "key q0 .* must be finite"),
    (GimbalExplorable, {"pitch": 91}, r"pitch must be an angle in \[-90°, 90°\]"), (GimbalExplorable, {"yaw": float("nan")}, "yaw must be"),
    (SameMotionExplorable, {"a": -1}, r"a must be an angle in \[0°, 90°\]"),
    (DoubleCoverExplorable, {"theta": 721}, r"theta must be an angle in \[0°, 720°\]"), (DoubleCoverExplorable, {"axis": [0, 0, 0]}, "no direction"),
    (FibreExplorable, {"chi": -1}, "chi must be"), (SlerpOnS3Explorable, {"way": "round"}, "way"), (SquadOnS3Explorable, {"u": 9}, "u must be"),
    (HalfAngleExplorable, {"alpha": float("-inf")}, "finite angle"), (HalfAngleExplorable, {"axis": [0, 0, 0]}, "no direction"),
    (HalfAngleExplorable, {"p": [3, 0, 0]}, "outside the scene"),
    (TwoPlanesExplorable, {"axis": [0, 0, 0]}, "no direction"), (TwoPlanesExplorable, {"alpha": float("nan")}, "finite angle"),
    (SpinExplorable, {"omega": [2, 2, 0]}, r"too fast for the scene: \|ω\| = 2.83 rad/s, and it must be at most 2.5"),
    (SpinExplorable, {"omega": [0, float("nan"), 0]}, "omega must be finite"), (SpinExplorable, {"omega": [1, 2]}, "omega must be three numbers"),
    (SpinExplorable, {"t": 10.5}, r"t must be a time in \[0, 10\] seconds"), (SpinExplorable, {"t": float("nan")}, "t must be a time"),
    (SpinExplorable, {"dt": 0.3}, "dt must be one of 0.05, 0.1, 0.25, 0.5 seconds"), (SpinExplorable, {"dt": 0}, "dt must be one of"),
])
def test_a_bad_starting_state_is_refused_by_name(cls, state, message):
    with pytest.raises((ValueError, traitlets.TraitError), match=message):
        cls(**state)


@pytest.mark.parametrize("widget", [
    RotorExplorable(theta=0), RotorExplorable(theta=360), RotorExplorable(theta=180, p=[0, 0]),
    ComplexOperations(operation="quotient", z2=[0, 0]), ComplexOperations(operation="product", z1=[0, 0]),
    PowersOfI(n=-8, z=[0, 0]), PowersOfI(n=7),
    AxisAngleExplorable(angle=0), AxisAngleExplorable(angle=360), AxisAngleExplorable(angle=720, p=[0, 0, 0]),
    AxisAngleExplorable(axis=[1e-300, 0, 0], angle=180), AxisAngleExplorable(axis=[1e300, 1e300, 0], angle=90),
    ProductOrderExplorable(alpha_p=0), ProductOrderExplorable(alpha_q=180, axis_q=[0, 0, -1e300]),
    SlerpExplorable(t=0), SlerpExplorable(t=1, way="long"), SlerpExplorable(angle1=0, angle2=0),
    SlerpExplorable(axis1=[1, 0, 0], angle1=0, axis2=[1, 0, 0], angle2=360, t=0.5, way="long"),
    SquadExplorable(u=0), SquadExplorable(u=4), SquadExplorable(keyframes=[[1, 0, 0, 0]] * 5),
    GimbalExplorable(pitch=90), GimbalExplorable(pitch=-90, yaw=180, roll=-180), SameMotionExplorable(a=0, pitch=90),
    DoubleCoverExplorable(theta=360), DoubleCoverExplorable(theta=0), FibreExplorable(chi=0, tau=360), FibreExplorable(chi=180),
    SlerpOnS3Explorable(t=1, way="long"), SquadOnS3Explorable(u=4),
    HalfAngleExplorable(alpha=0), HalfAngleExplorable(alpha=180), HalfAngleExplorable(alpha=90, p=[0, 0, 0]),
    HalfAngleExplorable(alpha=90, p=[1, 0, 1]), HalfAngleExplorable(axis=[1e300, 0, 1e300]),
    TwoPlanesExplorable(alpha=0), TwoPlanesExplorable(alpha=360), TwoPlanesExplorable(alpha=180, p=[0, 0, 0]),
    TwoPlanesExplorable(axis=[1e-300, 0, 0], p=[0, 0, 0]), TwoPlanesExplorable(axis=[1e300, 1e300, 0], alpha=90),
    SpinExplorable(omega=[0, 0, 0]), SpinExplorable(t=0), SpinExplorable(t=10), SpinExplorable(t=10, dt=0.5, omega=[0, 0, 2.5]),
    SpinExplorable(t=10, dt=0.05, omega=[-1.5, 2.0, 0]), SpinExplorable(omega=[0, 0, 0], t=10, dt=0.5), SpinExplorable(t=0.1, dt=0.5),
], ids=repr)
def test_the_readout_at_the_edges_has_numbers_and_no_negative_zero(widget):
    text = " ".join(widget.describe())
    assert "nan" not in text.lower() and "−0.000" not in text and "-0.000" not in text, text


def test_the_readout_is_the_cores():
    assert RotorExplorable(theta=90).describe()[-1] == "p q = −1.000 + 2.000i"  # eq. 17: (2 + i) i = −1 + 2i
    assert ComplexOperations(operation="product").describe()[-1] == "z₁z₂ = 1.000 + 7.000i"  # (3 + i)(1 + 2i)
    assert ComplexOperations(operation="quotient", z2=[0, 0]).describe()[-1] == "z₁/z₂: none, since z₂ = 0"
    assert PowersOfI(n=-1).describe()[0] == "i⁻¹ = 0 − 1i"
    # a quarter turn about z takes x to y (eq. 88); 360° gives q = −1 and p back
    assert AxisAngleExplorable(angle=90, p=[1, 0, 0]).describe()[-1] == "p′ = q p q⁻¹ = (0.000, 1.000, 0.000)"
    assert AxisAngleExplorable(angle=360).describe()[1].endswith("[−1.000, 0.000, 0.000, 0.000]")
    # eq. 38 with a = sin 60° i, b = sin 45° j: pq − qp = [0, 2 a × b] = 2 (0.866)(0.707) k = 1.225 k
    assert ProductOrderExplorable().describe()[-1] == "pq − qp = [0, 2 a × b] = [0.000, 0.000, 0.000, 1.225]"
    # chapter 6's pair: q₁·q₂ = cos 135°; the short way turns 90°, eq. 98 as written 270°; at t = ¼, a quarter of each
    assert SlerpExplorable().describe()[3].endswith("turned 22.5° of 90.0°")
    assert SlerpExplorable(way="long").describe()[3].endswith("turned 67.5° of 270.0°")
    # the article's example at α = 45° (eq. 83, 86): qp = [−1, …] of vector length √3, turned 45°; q p q⁻¹ turned 90°
    qp, sandwich = HalfAngleExplorable().describe()[3:]
    assert qp == "qp: real part −1.000, |vector part| 1.732, turned about v̂ 45.0°"
    assert sandwich == "q p q⁻¹: real part 0.000, |vector part| 2.000, turned about v̂ 90.0°"


def test_the_signature_names_the_state():
    import inspect
    assert str(inspect.signature(RotorExplorable)) == "(*, theta=30.0, p=[2.0, 1.0])"


def test_a_new_explorable_needs_its_readout():
    class Bare(Explorable):
        pass
    with pytest.raises(NotImplementedError, match="Bare must say"):
        Bare().describe()


def test_a_constant_is_written_once_into_the_module():
    assert "const LIMIT = 7;" in explorable_module("rotor", {"LIMIT": 7})
