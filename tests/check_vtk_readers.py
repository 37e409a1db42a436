"""Reads our four VTK formats with VTK's own reader (what ParaView uses) and with meshio,
and checks that every format gives the same points and point data, bit for bit.

    pip install vtk meshio
    SPH_KEEP_VTK=1 cargo test -p sph-runtime --lib vtk
    python3 tests/check_vtk_readers.py [folder, default: the system's temporary folder]

The Rust tests check `binary`, `compressed` and `ascii` with the vtkio crate, which does
not read `raw`; this script covers all four with the readers users open the files in.
"""
import os
import sys
import tempfile

import meshio
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

FORMATS = ["ascii", "binary", "compressed", "raw"]
folder = sys.argv[1] if len(sys.argv) > 1 else tempfile.gettempdir()
reference = None
for name in FORMATS:
    path = os.path.join(folder, f"block_{name}.vtu")
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    points = vtk_to_numpy(grid.GetPoints().GetData())
    data = grid.GetPointData()
    arrays = {
        data.GetArrayName(i): vtk_to_numpy(data.GetArray(i))
        for i in range(data.GetNumberOfArrays())
    }
    print(f"VTK {vtk.vtkVersion.GetVTKVersion()}: {name}: {grid.GetNumberOfPoints()} points, "
          f"{grid.GetNumberOfCells()} cells, arrays {sorted(arrays)}")
    if reference is None:
        reference = (points, arrays)
        continue
    assert np.array_equal(reference[0], points), f"{name}: points differ"
    assert sorted(arrays) == sorted(reference[1]), f"{name}: arrays differ"
    for key, values in reference[1].items():
        assert np.array_equal(values, arrays[key]), f"{name}: {key} differs"
for name in FORMATS:
    mesh = meshio.read(os.path.join(folder, f"block_{name}.vtu"))
    assert np.array_equal(mesh.points, reference[0]), f"meshio {name}: points differ"
    for key, values in reference[1].items():
        read = np.asarray(mesh.point_data[key]).ravel()
        assert np.array_equal(read, values.ravel()), f"meshio {name}: {key} differs"
    print(f"meshio {meshio.__version__}: {name}: {len(mesh.points)} points, same values")
print("every format reads back the same in VTK and meshio")
