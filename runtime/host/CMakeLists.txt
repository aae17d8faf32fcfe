# The runtime's host part: what only hosts use beside the embeddable headers
# (runtime/include), never compiled into firmware.
#  - ltl2cbf::runtime_host (header-only): status names (to_string) and the
#    rows backend that picks dense or sparse rows by team size;
#  - ltl2cbf::sparse_qp: the sparse control-step QP for large teams, over
#    SuiteSparse's CHOLMOD, and the ADMM guess its cold starts begin from.
add_library(ltl2cbf_runtime_host INTERFACE)
add_library(ltl2cbf::runtime_host ALIAS ltl2cbf_runtime_host)
target_include_directories(ltl2cbf_runtime_host INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(ltl2cbf_runtime_host INTERFACE ltl2cbf::runtime)
set_target_properties(ltl2cbf_runtime_host PROPERTIES EXPORT_NAME runtime_host)

find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(ltl2cbf_sparse_qp STATIC src/sparse_qp.cpp src/admm_guess.cpp)
add_library(ltl2cbf::sparse_qp ALIAS ltl2cbf_sparse_qp)
target_include_directories(ltl2cbf_sparse_qp PRIVATE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(ltl2cbf_sparse_qp PUBLIC ltl2cbf::runtime_host PRIVATE ${CHOLMOD_LIBRARY})
target_compile_features(ltl2cbf_sparse_qp PUBLIC cxx_std_20)
# (position-independent: the Python module links it)
set_target_properties(ltl2cbf_sparse_qp PROPERTIES EXPORT_NAME sparse_qp POSITION_INDEPENDENT_CODE ON)
