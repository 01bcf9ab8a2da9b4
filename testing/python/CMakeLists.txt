# pvpython tests: load the built plugin and drive it as a user's script would.
find_program(PVPYTHON_EXECUTABLE NAMES pvpython REQUIRED)
set(python_tests
  TestRaystagePipeline
  TestRaystageVsStockVolume
  TestRaystageMultiComponent
  TestRaystageSeparateOpacity
  TestRaystageGradientFilter
  TestRaystageShaderModules
  TestRaystageShaderOverrides
  TestRaystageSpeedFeatures
  TestRaystageResize
  TestRaystageCropping
  TestRaystagePanel
  TestRaystageRayTrace
  TestRaystageRayTraceTable
  TestRaystageDepthProperty
  TestRaystageStages
  TestRaystagePythonModule
  TestRaystageTransfer2DSwitch
  TestRaystageTransfer2DVsVolume
  TestRaystageShade
  TestRaystageMessages
  TestRaystageMagnitudeComponents
  TestRaystageTranslucentSurfaces
  TestRaystageMovedProxy)
set(temporary "${CMAKE_BINARY_DIR}/Testing/Temporary/python")
file(MAKE_DIRECTORY "${temporary}")

# What the tests of this folder share: raystage_testing.py on the Python path,
# PASSED printed at the end and no traceback or error; further properties in ARGN.
function (raystage_python_test_properties test)
  set_tests_properties(${test} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}"
    PASS_REGULAR_EXPRESSION "PASSED"
    FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError;AssertionError"
    ${ARGN})
endfunction ()

# python.<test>: pvpython runs <test>.py with the plugin and the arguments after
# ARGS, the test's further properties (as TIMEOUT 300) before them.
function (raystage_add_pvpython_test test)
  cmake_parse_arguments(PARSE_ARGV 1 test "" "" "ARGS")
  add_test(NAME python.${test}
    COMMAND "${PVPYTHON_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py" --plugin "$<TARGET_FILE:Raystage>" ${test_ARGS})
  raystage_python_test_properties(python.${test} ${test_UNPARSED_ARGUMENTS})
endfunction ()

foreach (test IN LISTS python_tests)
  raystage_add_pvpython_test(${test}
    ARGS --baselines "${PROJECT_SOURCE_DIR}/testing/baselines" --temp "${temporary}")
endforeach ()

# The same plugin under MPI: pvbatch on 2 ranks against the one-process baseline.
find_program(MPIEXEC_EXECUTABLE NAMES mpiexec mpirun)
find_program(PVBATCH_EXECUTABLE NAMES pvbatch)
find_program(PVSERVER_EXECUTABLE NAMES pvserver)
if (MPIEXEC_EXECUTABLE AND PVBATCH_EXECUTABLE)
  add_test(NAME python.TestRaystageMPI
    COMMAND "${MPIEXEC_EXECUTABLE}" --allow-run-as-root --oversubscribe -np 2
      "${PVBATCH_EXECUTABLE}" --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestRaystageMPI.py"
      --plugin "$<TARGET_FILE:Raystage>"
      --baselines "${PROJECT_SOURCE_DIR}/testing/baselines"
      --temp "${temporary}" --ranks 2)
  raystage_python_test_properties(python.TestRaystageMPI TIMEOUT 300)
endif ()

# A pvpython test that renders its scene under pvbatch serially and on several
# ranks (mpiexec) and compares the images; its files go to ${temporary}/<folder>.
function (raystage_add_ranks_test test folder timeout)
  raystage_add_pvpython_test(${test} TIMEOUT ${timeout}
    ARGS --temp "${temporary}/${folder}"
      --pvbatch "${PVBATCH_EXECUTABLE}" --mpiexec "${MPIEXEC_EXECUTABLE}")
endfunction ()

# Every compositing mode on 1, 2 and 3 ranks (pvbatch under mpiexec): equal images.
if (MPIEXEC_EXECUTABLE AND PVBATCH_EXECUTABLE)
  raystage_add_ranks_test(TestRaystageMPIModes mpi-modes 900)
endif ()

# Reader-split pieces (XMLImageDataReader of a .vti, and ../shared/data where
# present): every compositing mode on 2 and 3 ranks of pvbatch and 2 of pvserver
# equals the serial image; stock Volume's figures printed beside.
if (MPIEXEC_EXECUTABLE AND PVBATCH_EXECUTABLE AND PVSERVER_EXECUTABLE)
  raystage_add_pvpython_test(TestRaystageMPIReaderPieces TIMEOUT 1200
    ARGS --temp "${temporary}/mpi-reader-pieces"
      --pvbatch "${PVBATCH_EXECUTABLE}" --mpiexec "${MPIEXEC_EXECUTABLE}"
      --pvserver "${PVSERVER_EXECUTABLE}" --pvpython "${PVPYTHON_EXECUTABLE}"
      --ranks 2,3 --server-ranks 2)
endif ()

# Multi-component volumes (direct RGBA, luminance-alpha, independent components,
# a separate opacity array) on 1, 2 and 3 ranks: equal images.
if (MPIEXEC_EXECUTABLE AND PVBATCH_EXECUTABLE)
  raystage_add_ranks_test(TestRaystageMPIComponents mpi-components 600)
endif ()

# Client/server: a pvpython client against `mpiexec -np 2 pvserver`, which the
# test starts and stops itself on a free localhost port, compared with a builtin
# session. (Separate pvdataserver/pvrenderserver are not tested: ParaView 5.11
# does not deliver image data to a render server, even for its own Volume.)
if (MPIEXEC_EXECUTABLE AND PVSERVER_EXECUTABLE)
  raystage_add_pvpython_test(TestRaystageClientServer TIMEOUT 240
    ARGS --temp "${temporary}" --ranks 2
      --pvpython "${PVPYTHON_EXECUTABLE}" --mpiexec "${MPIEXEC_EXECUTABLE}"
      --pvserver "${PVSERVER_EXECUTABLE}")
endif ()

# The GUI itself: paraview runs a script and exits (the plugin, its panel and a render).
find_program(PARAVIEW_EXECUTABLE NAMES paraview)
if (PARAVIEW_EXECUTABLE)
  add_test(NAME python.TestRaystageGUI
    COMMAND "${PARAVIEW_EXECUTABLE}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/TestRaystageGUI.py"
      --exit)
  set_tests_properties(python.TestRaystageGUI PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};RAYSTAGE_PLUGIN=$<TARGET_FILE:Raystage>;RAYSTAGE_TEMP=${temporary}"
    PASS_REGULAR_EXPRESSION "GUI PASSED"
    FAIL_REGULAR_EXPRESSION "GUI FAILED;Traceback"
    TIMEOUT 300)
endif ()

# Plain VTK Python (issue 20): `from raystage.vtk import vtkRaystageMapper` with the
# build's site-packages on PYTHONPATH, no plugin and no paraview.simple, in python3
# (ParaView's vtkmodules), pvpython and pvbatch; the image equals the C++ result
# (RaystageCxxTests TestRaystageBox, rendered by the test in the same run).
find_package(Python3 COMPONENTS Interpreter)
set(raystage_vtk_python_args
  "${CMAKE_CURRENT_SOURCE_DIR}/TestRaystageVTKPython.py"
  --cxx-driver "$<TARGET_FILE:RaystageCxxTests>" --temp "${temporary}/vtk-python")
set(raystage_vtk_python_interpreters)
if (Python3_Interpreter_FOUND)
  list(APPEND raystage_vtk_python_interpreters "python3=${Python3_EXECUTABLE}")
endif ()
list(APPEND raystage_vtk_python_interpreters "pvpython=${PVPYTHON_EXECUTABLE}")
if (PVBATCH_EXECUTABLE)
  list(APPEND raystage_vtk_python_interpreters "pvbatch=${PVBATCH_EXECUTABLE}")
endif ()
foreach (entry IN LISTS raystage_vtk_python_interpreters)
  string(REGEX REPLACE "=.*" "" interpreter "${entry}")
  string(REGEX REPLACE "^[^=]*=" "" executable "${entry}")
  add_test(NAME python.TestRaystageVTKPython.${interpreter}
    COMMAND "${executable}" ${raystage_vtk_python_args}/${interpreter})
  set_tests_properties(python.TestRaystageVTKPython.${interpreter} PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${RAYSTAGE_PYTHON_SITE}"
    PASS_REGULAR_EXPRESSION "PASSED"
    FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError;AssertionError"
    TIMEOUT 120)
endforeach ()

# The same script with the object-factory override, the script unchanged but for the
# flag that says which mapper to expect: .autoload (VTK_AUTOLOAD_PATH at the
# RaystageFactory library's folder, set before the interpreter starts: pvpython's VTK
# reads it at start-up) and, in python3, .register (RegisterAsDefault() from Python).
if (TARGET RaystageFactory)
  set(factory_env "VTK_AUTOLOAD_PATH=$<TARGET_FILE_DIR:RaystageFactory>")
  if (Python3_Interpreter_FOUND)
    list(APPEND raystage_vtk_python_interpreters "register")
  endif ()
  foreach (entry IN LISTS raystage_vtk_python_interpreters)
    string(REGEX REPLACE "=.*" "" interpreter "${entry}")
    string(REGEX REPLACE "^[^=]*=" "" executable "${entry}")
    set(mode autoload)
    set(env "${factory_env}")
    if (interpreter STREQUAL "register")
      set(interpreter python3)
      set(executable "${Python3_EXECUTABLE}")
      set(mode register)
      set(env)
    endif ()
    set(test python.TestRaystageVTKPython.${interpreter}.${mode})
    add_test(NAME ${test}
      COMMAND "${executable}" ${raystage_vtk_python_args}/${interpreter}-${mode} --factory ${mode})
    set_tests_properties(${test} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${RAYSTAGE_PYTHON_SITE};${env}"
      PASS_REGULAR_EXPRESSION "PASSED"
      FAIL_REGULAR_EXPRESSION "Traceback;RuntimeError;AssertionError"
      TIMEOUT 120)
  endforeach ()
endif ()
