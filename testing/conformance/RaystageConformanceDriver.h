/**
 * @file    RaystageConformanceDriver.h
 * @brief   The include of the conformance driver: VTK's rendering test driver, and a
 *          line saying which class vtkGPUVolumeRayCastMapper::New() makes in this run.
 *
 * create_test_sourcelist takes one EXTRA_INCLUDE; this header gives it VTK's
 * vtkTestingObjectFactory.h (the testing interactor of vtkTestingRenderingDriver.cmake)
 * and RaystageConformanceReportMapper(), which the driver calls before the test so
 * that run_conformance.py can tell a stock run from an overridden one by its output.
 */
#ifndef RaystageConformanceDriver_h
#define RaystageConformanceDriver_h

#include "vtkGPUVolumeRayCastMapper.h"
#include "vtkNew.h"
#include "vtkTestingObjectFactory.h"

#include <iostream>

inline void RaystageConformanceReportMapper()
{
  vtkGPUVolumeRayCastMapper* mapper = vtkGPUVolumeRayCastMapper::New();
  std::cout << "conformance: vtkGPUVolumeRayCastMapper::New() makes a "
            << (mapper ? mapper->GetClassName() : "(null)") << std::endl;
  if (mapper)
  {
    mapper->Delete();
  }
}

#endif
