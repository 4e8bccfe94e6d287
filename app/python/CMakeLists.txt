# The Python module `easel` (docs/python.md): the native part `easel._easel` (pybind11) over the same model,
# renderer and headless code as the `easel` executable, and the pure-Python package around it. The build
# lays the package out in ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH=<build>/app/python); `cmake --install`
# puts it into the interpreter's site-packages folder (EASEL_PYTHON_INSTALL_DIR).
#
# The interpreter is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise: numpy and pytest
# come from Debian's packages, which are that interpreter's (another python3 on PATH, a pyenv build for
# example, would build a module those packages cannot load into).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the easel module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "EASEL_PYTHON: the Python module needs python3-dev and pybind11-dev "
                      "(apt-get install python3-dev pybind11-dev python3-numpy python3-pytest, or run "
                      "third_party/bootstrap.sh); -DEASEL_PYTHON=OFF builds without it")
endif()
set(EASEL_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")

set(EASEL_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/easel)
file(GLOB EASEL_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (the libraries it links are not built for it) and no stripping.
pybind11_add_module(easel_python MODULE NO_EXTRAS ${EASEL_PYTHON_SOURCES})
set_target_properties(easel_python PROPERTIES OUTPUT_NAME _easel LIBRARY_OUTPUT_DIRECTORY ${EASEL_PYTHON_PACKAGE})
target_link_libraries(easel_python PRIVATE easel_headless easel_render)
# The static libraries' symbols stay inside the module: another extension in the same python3 that links
# its own OpenMesh, glm or nlohmann code never binds to ours.
target_link_options(easel_python PRIVATE -Wl,--exclude-libs,ALL)
easel_target_warnings(easel_python)

# The pure-Python files, copied beside the native module (a change re-runs the copy at the next build).
file(GLOB EASEL_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/easel/*.py)
foreach(f ${EASEL_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${EASEL_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# Where `cmake --install` puts the package: the interpreter's platform library folder, relative to the
# install prefix when it lies under it (Debian: /usr/local/lib/python3.11/dist-packages).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE easel_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${easel_platlib}" NORMALIZE easel_under_prefix)
if(easel_under_prefix)
  cmake_path(RELATIVE_PATH easel_platlib BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE easel_platlib)
else()
  set(easel_platlib lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(EASEL_PYTHON_INSTALL_DIR ${easel_platlib} CACHE STRING
    "Where cmake --install puts the Python package easel (relative to CMAKE_INSTALL_PREFIX, or absolute)")
install(TARGETS easel_python LIBRARY DESTINATION ${EASEL_PYTHON_INSTALL_DIR}/easel COMPONENT python)
install(FILES ${EASEL_PYTHON_FILES} DESTINATION ${EASEL_PYTHON_INSTALL_DIR}/easel COMPONENT python)
