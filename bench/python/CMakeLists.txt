# The Python package smoothbench: the extension module smoothbench._core (pybind11, this folder's
# .cpp files) and the package's Python files (smoothbench/), laid out in the build tree as
# <build>/python/smoothbench/ (PYTHONPATH=<build>/python python3 -c "import smoothbench") and
# installed by `cmake --install` into the site-packages directory of the interpreter it is built
# for (SMOOTHBENCH_PYTHON_INSTALL_DIR).
set(package_dir ${CMAKE_BINARY_DIR}/python/smoothbench)
pybind11_add_module(smoothbench_python MODULE NO_EXTRAS module.cpp python_json.cpp python_solver.cpp)
target_link_libraries(smoothbench_python PRIVATE
  smoothbench_cli smoothbench_baselines smoothbench_build_info smoothbench_warnings)
set_target_properties(smoothbench_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The Python files are symbolic links into the source tree (an edit needs no build).
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/smoothbench/*.py)
file(MAKE_DIRECTORY ${package_dir})
foreach(source ${package_files})
  get_filename_component(file_name ${source} NAME)
  if(NOT EXISTS ${package_dir}/${file_name})
    file(CREATE_LINK ${source} ${package_dir}/${file_name} SYMBOLIC)
  endif()
endforeach()

execute_process(
  COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE python_site_packages OUTPUT_STRIP_TRAILING_WHITESPACE)
set(SMOOTHBENCH_PYTHON_INSTALL_DIR "${python_site_packages}" CACHE PATH
    "Where cmake --install puts the package smoothbench (default: the platlib directory of ${Python_EXECUTABLE})")
install(TARGETS smoothbench_python LIBRARY DESTINATION ${SMOOTHBENCH_PYTHON_INSTALL_DIR}/smoothbench)
install(FILES ${package_files} DESTINATION ${SMOOTHBENCH_PYTHON_INSTALL_DIR}/smoothbench)
