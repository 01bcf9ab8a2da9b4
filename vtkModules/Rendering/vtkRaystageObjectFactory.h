/**
 * @class   vtkRaystageObjectFactory
 * @brief   Makes vtkGPUVolumeRayCastMapper::New() return a vtkRaystageMapper.
 *
 * Overrides vtkGPUVolumeRayCastMapper (and so vtkSmartVolumeMapper's GPU
 * path, which creates one) with a vtkRaystageMapper set to the stock mapper's
 * defaults (vtkRaystageMapper::UseStockDefaults): no jittering, VTK's sample
 * distance, the stock early ray termination. Two ways in:
 *
 * - vtkRaystageMapper::RegisterAsDefault() from code: registers this factory
 *   and disables every other factory's override of vtkGPUVolumeRayCastMapper
 *   (the stock OpenGL one, registered by vtkRenderingVolumeOpenGL2's module
 *   initialisation), so that the next New() returns Raystage's.
 * - With no change to the application: the library RaystageFactory
 *   (build/lib/raystage-factory/) exports vtkLoad, so that VTK_AUTOLOAD_PATH
 *   set to its folder loads it when VTK's factories are initialised, before
 *   the modules' own factories are added: the first override found wins.
 */
#ifndef vtkRaystageObjectFactory_h
#define vtkRaystageObjectFactory_h

#include "RaystageRenderingModule.h" // for export macro
#include "vtkObjectFactory.h"

class RAYSTAGERENDERING_EXPORT vtkRaystageObjectFactory : public vtkObjectFactory
{
public:
  static vtkRaystageObjectFactory* New();
  vtkTypeMacro(vtkRaystageObjectFactory, vtkObjectFactory);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /**
   * Registers a vtkRaystageObjectFactory (once) and leaves its override the
   * only enabled one of vtkGPUVolumeRayCastMapper. Returns whether
   * vtkGPUVolumeRayCastMapper::New() now makes a vtkRaystageMapper.
   */
  static bool RegisterAsDefault();
  /// Enables the other factories' overrides again and unregisters Raystage's.
  static void UnregisterDefault();

protected:
  vtkRaystageObjectFactory();
  ~vtkRaystageObjectFactory() override = default;

private:
  vtkRaystageObjectFactory(const vtkRaystageObjectFactory&) = delete;
  void operator=(const vtkRaystageObjectFactory&) = delete;
};

#endif
