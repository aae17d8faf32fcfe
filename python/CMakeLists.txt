# The Python module `ltl2cbf` (pybind11 + numpy): the compiled part
# _ltl2cbf next to the package's pure-Python files, in ${build}/python, so
# that PYTHONPATH=build/python imports it from the build tree.
set(LTL2CBF_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} PARENT_SCOPE)
pybind11_add_module(_ltl2cbf src/module.cpp src/dds_binding.cpp)
target_link_libraries(_ltl2cbf PRIVATE ltl2cbf::compiler ltl2cbf::sim ltl2cbf::dds)
# ltl2cbf.__version__: the project's one version (python/setup.py reads the same line).
target_compile_definitions(_ltl2cbf PRIVATE LTL2CBF_VERSION="${PROJECT_VERSION}")
set_target_properties(_ltl2cbf PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/ltl2cbf)
# The pure-Python files, copied at every build (edits show without reconfiguring).
set(python_sources ${CMAKE_CURRENT_SOURCE_DIR}/ltl2cbf/__init__.py ${CMAKE_CURRENT_SOURCE_DIR}/ltl2cbf/portable.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/ltl2cbf/dds.py)
add_custom_target(ltl2cbf_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/ltl2cbf
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${python_sources} ${CMAKE_CURRENT_BINARY_DIR}/ltl2cbf/
  SOURCES ${python_sources})
add_dependencies(_ltl2cbf ltl2cbf_python_files)
