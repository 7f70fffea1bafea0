"""Compiled property access (gear_plugin/fdm/native.py) against JSBSim's own Python accessors: the
same values read, the values written seen by them, a layout it does not know refused, and a whole
run bit-identical on the compiled and the Python path."""
from __future__ import annotations

import numpy as np
import pytest

from gear_plugin import load_scenario
from gear_plugin.fdm import native
from gear_plugin.fdm.state import _SCALARS
from gear_plugin.jit import jit_enabled
from gear_plugin.paths import data_dir
from gear_plugin.simulation import Simulation

needs_native = pytest.mark.skipif(not (native.HAVE_NATIVE and jit_enabled()), reason="compiled path disabled")
RTO = data_dir("scenarios") / "paper" / "rto_eha.toml"


@pytest.fixture(scope="module")
def sim():
    s = Simulation(load_scenario(data_dir("scenarios") / "rto_calm_jsbsim.toml"))
    s.start()
    for _ in range(50):
        s.step()
    yield s
    s.close()


@needs_native
def test_compiled_read_is_the_python_accessors_value(sim):
    """Every state property, read in one compiled call, is the value ``get_double_value()`` returns."""
    reader = sim.state.reader
    assert reader.native is not None
    out = np.full(sim.state.width, np.nan)
    reader.read(reader.plan, out)
    assert out.tolist() == [n.get_double_value() for n in reader.nodes]
    assert len(set(out[:len(_SCALARS)].tolist())) > 10   # distinct properties, not one node read n times


@needs_native
def test_compiled_write_is_seen_by_the_python_accessors(sim):
    """Values written in one compiled call are what JSBSim's accessors then read, bit for bit."""
    paths = [f"gp/test/native-{i}" for i in range(4)]
    writer = native.NodeWriter(sim.aircraft.props, paths)
    assert writer.native is not None
    values = np.array([1.0 / 3.0, -2.5e-7, 123456.789, 0.0])
    writer.write(writer.plan, values)
    assert [sim.aircraft.props.get(p) for p in paths] == values.tolist()


def test_an_unknown_object_layout_is_refused(sim):
    """Objects that are not 32-byte FGPropertyNode wrappers give no addresses (nothing is called)."""
    assert native.node_addresses([1.0, 2.0], [1.0, 2.0]) is None
    props = sim.aircraft.props
    a, b = props.node(_SCALARS[0]), props.node(_SCALARS[1])
    assert native.node_addresses([a, b], [props.wrapper(_SCALARS[1]), props.wrapper(_SCALARS[0])]) is None  # swapped


@needs_native
def test_a_run_is_bit_identical_on_the_compiled_and_the_python_path(monkeypatch):
    """The paper EHA RTO (detailed gear: state read and force writes compiled) gives the same bits with
    every node accessed through Python."""
    def run():
        s = Simulation(load_scenario(RTO))
        try:
            return s.run(progress=False), s.state.reader.native is not None
        finally:
            s.close()

    compiled, was_native = run()
    monkeypatch.setattr(native, "native_nodes", lambda nodes, again: None)
    python, now_native = run()
    assert was_native and not now_native
    assert compiled.summary["accelerate_stop_distance_m"] == python.summary["accelerate_stop_distance_m"]
    for name in ("along_cg_m", "lateral_accel_cg_mps2", "left_main_0_temperature_k", "left_main_0_fx_n"):
        np.testing.assert_array_equal(compiled.timeseries[name], python.timeseries[name])
