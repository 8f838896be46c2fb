"""particles.vtkhdf read back by VTK's own reader (the one ParaView uses)."""
import numpy as np
import pytest

import taichi_slosh as ts
from taichi_slosh.output.paraview import GHOST, REPULSIVE, ParaviewWriter

from helpers import hydrostatic_case

vtk = pytest.importorskip("vtk")
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def test_vtk_reads_every_snapshot_with_the_fluid_fields_and_the_walls(tmp_path):
    case = hydrostatic_case(preset="improved", dx=0.04, t_end=0.02)   # eddy viscosity on
    case.numerics.snapshot_interval = 0.01
    sim = ts.Simulation(case)
    path = tmp_path / "particles.vtkhdf"
    sim.listeners.append(ParaviewWriter(path, sim))
    kept = []
    sim.listeners.append(lambda s, event: event == "snapshot" and kept.append((s.t, s.snapshot_arrays())))
    sim.run()
    fluid = sim.solver.fluid.n
    walls, kind = sim.wall_positions()

    reader = vtk.vtkHDFReader()
    reader.SetFileName(str(path))
    reader.UpdateInformation()
    assert reader.GetNumberOfSteps() == len(kept) == 3
    times = reader.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS())
    assert np.allclose(times, [t for t, _ in kept])
    for step, (t, snap) in enumerate(kept):
        reader.SetStep(step)
        reader.Update()
        out = reader.GetOutput()
        assert out.GetNumberOfPoints() == out.GetNumberOfVerts() == fluid + len(walls)
        data = out.GetPointData()
        names = {data.GetArrayName(i) for i in range(data.GetNumberOfArrays())}
        assert names == {"velocity", "pressure", "density", "eddy_viscosity", "kind", "particle_id"}
        array = lambda name: vtk_to_numpy(data.GetArray(name))   # noqa: E731
        points = vtk_to_numpy(out.GetPoints().GetData())
        assert np.allclose(points[:fluid, :2], snap["position"], atol=1e-6)
        assert np.allclose(points[fluid:, :2], walls, atol=1e-6)
        assert np.allclose(array("pressure")[:fluid], snap["pressure"], rtol=1e-6, atol=1e-3)
        assert np.allclose(array("velocity")[:fluid, :2], snap["velocity"], atol=1e-6)
        assert np.allclose(array("eddy_viscosity")[:fluid], snap["eddy_viscosity"], rtol=1e-5, atol=1e-12)
        assert np.array_equal(array("kind"), np.concatenate([np.zeros(fluid), np.where(kind == 0, REPULSIVE, GHOST)]))
        assert array("pressure")[fluid:].max() > 0.5 * 1000 * 9.81 * 0.3   # walls carry their pressure
