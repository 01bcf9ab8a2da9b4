// The entry points of VTK's dynamic object factories (vtkObjectFactory::LoadDynamicFactories):
// vtkLoad() returns a vtkRaystageObjectFactory, which overrides vtkGPUVolumeRayCastMapper
// with vtkRaystageMapper. Loaded from VTK_AUTOLOAD_PATH when VTK's factories are first
// initialised, it is registered before the modules' own factories, so its override wins.
#include "vtkRaystageObjectFactory.h"

#include "vtkVersionMacros.h"

VTK_FACTORY_INTERFACE_IMPLEMENT(vtkRaystageObjectFactory)
