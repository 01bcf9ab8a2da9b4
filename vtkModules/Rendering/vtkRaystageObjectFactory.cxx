#include "vtkRaystageObjectFactory.h"

#include "vtkRaystageMapper.h"

#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkObjectFactoryCollection.h"
#include "vtkSmartPointer.h"
#include "vtkVersionMacros.h"

vtkStandardNewMacro(vtkRaystageObjectFactory);

namespace
{
const char* const OverriddenClass = "vtkGPUVolumeRayCastMapper";

vtkObject* CreateDropInMapper()
{
  vtkRaystageMapper* mapper = vtkRaystageMapper::New();
  mapper->UseStockDefaults();
  return mapper;
}

// The registered Raystage factory, if any.
vtkObjectFactory* FindRegistered()
{
  vtkObjectFactoryCollection* factories = vtkObjectFactory::GetRegisteredFactories();
  vtkCollectionSimpleIterator it;
  factories->InitTraversal(it);
  while (vtkObjectFactory* factory = factories->GetNextObjectFactory(it))
  {
    if (vtkRaystageObjectFactory::SafeDownCast(factory))
    {
      return factory;
    }
  }
  return nullptr;
}
} // namespace

vtkRaystageObjectFactory::vtkRaystageObjectFactory()
{
  this->RegisterOverride(OverriddenClass, "vtkRaystageMapper",
    "Raystage: GPU volume ray casting assembled from GLSL modules", 1, CreateDropInMapper);
}

const char* vtkRaystageObjectFactory::GetVTKSourceVersion()
{
  return VTK_SOURCE_VERSION;
}

const char* vtkRaystageObjectFactory::GetDescription()
{
  return "Raystage's vtkGPUVolumeRayCastMapper override (vtkRaystageMapper)";
}

bool vtkRaystageObjectFactory::RegisterAsDefault()
{
  if (!FindRegistered())
  {
    vtkObjectFactory::RegisterFactory(vtkSmartPointer<vtkRaystageObjectFactory>::New());
  }
  vtkObjectFactory::SetAllEnableFlags(0, OverriddenClass);
  vtkObjectFactory::SetAllEnableFlags(1, OverriddenClass, "vtkRaystageMapper");
  vtkSmartPointer<vtkGPUVolumeRayCastMapper> probe =
    vtkSmartPointer<vtkGPUVolumeRayCastMapper>::Take(vtkGPUVolumeRayCastMapper::New());
  return vtkRaystageMapper::SafeDownCast(probe) != nullptr;
}

void vtkRaystageObjectFactory::UnregisterDefault()
{
  if (vtkObjectFactory* factory = FindRegistered())
  {
    vtkObjectFactory::UnRegisterFactory(factory);
  }
  vtkObjectFactory::SetAllEnableFlags(1, OverriddenClass);
}

void vtkRaystageObjectFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
