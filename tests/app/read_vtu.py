"""reads a .vtu with vtk's own xml reader and prints what the test checks, as json."""
import json
import sys

import vtk
from vtk.util.numpy_support import vtk_to_numpy

reader = vtk.vtkXMLUnstructuredGridReader()
reader.SetFileName(sys.argv[1])
reader.Update()
grid = reader.GetOutput()
out = {"points": grid.GetNumberOfPoints(), "cells": grid.GetNumberOfCells(), "point": {}, "cell": {}}
for data, key in ((grid.GetPointData(), "point"), (grid.GetCellData(), "cell")):
    for i in range(data.GetNumberOfArrays()):
        array = data.GetArray(i)
        out[key][array.GetName()] = {
            "components": array.GetNumberOfComponents(),
            "values": vtk_to_numpy(array).tolist(),
        }
out["bounds"] = list(grid.GetBounds())
print(json.dumps(out))
