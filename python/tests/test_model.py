"""The model from Python: built-in and file models, parameters read and edited with the
loader's rules (an edit that breaks one raises uvms.InputError naming the key and is undone), and
a Data that no longer fits its model refused."""

import gc

import numpy as np
import pytest

import uvms
from conftest import small_model


def test_builtin_and_file_models(tmp_path):
    m = uvms.Model.default()
    assert (m.name, m.narms, m.njoints, m.nv, m.nthrusters) == ("paper_uvms", 2, 6, 12, 6)
    assert "paper_uvms" in uvms.builtin_model_names()
    assert uvms.load_model("paper_uvms").total_mass() == pytest.approx(m.total_mass())
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\nvehicle:\n  mass: -3\n")
    with pytest.raises(uvms.InputError) as e:
        uvms.load_model(str(bad))
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(bad)
    assert e.value.line > 0
    assert str(e.value).startswith(f"{bad}:")


def test_an_edit_that_breaks_a_rule_is_refused_and_undone():
    m = uvms.Model.default()
    link = m.bodies[1]
    mass = link.mass
    with pytest.raises(uvms.InputError, match=r"bodies\[1\]\(right_link_1\)\.mass: must be > 0") as e:
        link.mass = -1.0
    assert e.value.key == "bodies[1](right_link_1).mass"
    assert link.mass == mass
    with pytest.raises(uvms.InputError, match="inertia"):
        link.inertia = -np.eye(3)
    with pytest.raises(uvms.InputError, match="axis: must be a unit vector"):
        m.joints[0].axis = [1.0, 1.0, 0.0]
    with pytest.raises(ValueError, match="3 x 3 matrix"):
        link.inertia = np.eye(2)
    link.added_mass = 2 * np.asarray(link.added_mass)
    assert np.all(m.bodies[1].added_mass == link.added_mass)


def test_a_stale_or_foreign_data_is_refused():
    m = uvms.Model.default()
    data = uvms.Data(m)
    s = uvms.State(m)
    u = np.zeros(m.nv)
    uvms.forward_dynamics(m, data, s, u)
    m.bodies[2].mass = 3.0
    with pytest.raises(ValueError, match="before the model's parameters were last edited"):
        uvms.forward_dynamics(m, data, s, u)
    # the environment and effects are read at every call: no new Data needed
    fresh = uvms.Data(m)
    m.effects.drag = False
    m.environment.fluid_density = 1025.0
    uvms.forward_dynamics(m, fresh, s, u)
    other = small_model()
    with pytest.raises(ValueError, match="built for another model"):
        uvms.forward_dynamics(other, fresh, uvms.State(other), np.zeros(other.nv))


def test_lifetimes():
    """A Data, a view or a body outliving the Python names of their owners stays valid: the
    objects keep their owners alive."""
    m = uvms.Model.default()
    s = uvms.State(m)
    data = uvms.Data(m)
    view = uvms.forward_dynamics(m, data, s, np.zeros(m.nv))
    body = m.bodies[1]
    phi = s.phi
    expected = view.copy()
    del data, s, m
    gc.collect()
    np.testing.assert_array_equal(view, expected)  # the view keeps its Data
    assert body.mass > 0  # the body keeps its model
    body.mass = 4.0
    phi[0] = 1.0  # the view keeps its State
    # a Data outliving its model cannot be used with another model object, a copy included
    m2 = uvms.Model.default()
    d2 = uvms.Data(m2)
    copy_of_m2 = m2.copy()
    del m2
    gc.collect()
    with pytest.raises(ValueError, match="built for another model object"):
        uvms.forward_dynamics(copy_of_m2, d2, uvms.State(copy_of_m2), np.zeros(12))
