# The Python module `arena` (docs/python.md): the extension arena._arena (pybind11) and the package's files,
# staged as <build>/python/arena so that PYTHONPATH=<build>/python imports the build's module, and installed with
# the library. Debian's python3 unless -DPython3_EXECUTABLE says otherwise (a pyenv python3 on PATH lacks
# Debian's numpy).
if(ARENA_SANITIZE)
  # python3 is not built with ASan, which must come first in a process: a sanitized module cannot be imported.
  message(STATUS "arena: the Python module is not built with the sanitizers")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(WARNING "arena: no Python 3 with pybind11 (Debian python3-dev, pybind11-dev): the Python module is not "
                  "built (scripts/setup.sh installs them)")
  return()
endif()

option(ARENA_PYTHON_BUNDLE "Look for libarena beside the module (a pip install copies it there)" OFF)

set(ARENA_PYTHON_STAGE ${PROJECT_BINARY_DIR}/python/arena)
file(GLOB ARENA_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_arena MODULE NO_EXTRAS ${ARENA_PYTHON_SOURCES})
target_compile_options(_arena PRIVATE -Wall -Wextra)
target_compile_definitions(_arena PRIVATE ARENA_VERSION="${PROJECT_VERSION}")
target_link_libraries(_arena PRIVATE arena nlohmann_json::nlohmann_json)
set_target_properties(_arena PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARENA_PYTHON_STAGE})

# The package's Python files beside the module (copied again whenever they change).
file(GLOB ARENA_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arena/*.py ${CMAKE_CURRENT_SOURCE_DIR}/arena/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/arena/py.typed)
foreach(file ${ARENA_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${ARENA_PYTHON_STAGE}/${name} COPYONLY)
endforeach()

# Installed where Debian's python3 looks under the prefix: <prefix>/lib/python3.X/dist-packages (site-packages for
# other Pythons), the module finding libarena in the prefix's libdir.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(int(any(p.endswith('dist-packages') for p in sys.path)))"
                OUTPUT_VARIABLE ARENA_PYTHON_DEBIAN OUTPUT_STRIP_TRAILING_WHITESPACE)
if(ARENA_PYTHON_DEBIAN)
  set(ARENA_PYTHON_PACKAGES dist-packages)
else()
  set(ARENA_PYTHON_PACKAGES site-packages)
endif()
set(ARENA_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${ARENA_PYTHON_PACKAGES}"
    CACHE STRING "Where the package arena is installed, relative to the prefix")
if(ARENA_PYTHON_BUNDLE)
  set_target_properties(_arena PROPERTIES INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON)
else()
  file(RELATIVE_PATH ARENA_PYTHON_TO_LIBDIR /prefix/${ARENA_PYTHON_INSTALL_DIR}/arena /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(_arena PROPERTIES INSTALL_RPATH "$ORIGIN/${ARENA_PYTHON_TO_LIBDIR}")
endif()
install(TARGETS _arena LIBRARY DESTINATION ${ARENA_PYTHON_INSTALL_DIR}/arena)
install(FILES ${ARENA_PYTHON_FILES} DESTINATION ${ARENA_PYTHON_INSTALL_DIR}/arena)

# The module's tests (tests/python, pytest), run by ctest with the staged package and the build's command line.
if(ARENA_BUILD_TESTS AND TARGET arena_cli)
  add_test(NAME python
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 1200
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;ARENA_CLI=$<TARGET_FILE:arena_cli>;ARENA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
