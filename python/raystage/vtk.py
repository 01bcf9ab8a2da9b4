"""Raystage's VTK classes for plain VTK Python (``vtkmodules``), no ParaView proxies.

    from raystage.vtk import vtkRaystageMapper
    mapper = vtkRaystageMapper()          # in place of vtkGPUVolumeRayCastMapper()
    mapper.SetInputConnection(reader.GetOutputPort())
    volume.SetMapper(mapper)

Works in pvpython, pvbatch and any Python 3.11 that imports ParaView's
``vtkmodules`` (Debian: /usr/bin/python3), with the build tree's
lib/python3.11/site-packages on PYTHONPATH, or in pvpython/pvbatch once the
Raystage plugin is loaded. Each compiled module (RaystageRendering, ...) may
also be imported on its own, as vtkmodules' are.
"""
from .RaystageVolume import *  # noqa: F401,F403
from .RaystageProxyGeometry import *  # noqa: F401,F403
from .RaystageFilters import *  # noqa: F401,F403
from .RaystageRendering import *  # noqa: F401,F403
from .RaystageReference import *  # noqa: F401,F403
