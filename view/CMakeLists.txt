# Looking at plans and runs (host only, inside the CLI; not installed):
# figures of a run (the only library that links Cairo) and the plan viewer's
# HTML page (the only library that links Graphviz). Neither depends on the
# simulator: a run is ltl2cbf/run/run.hpp.
add_library(ltl2cbf_figures STATIC src/figures/figures.cpp)
add_library(ltl2cbf::figures ALIAS ltl2cbf_figures)
target_include_directories(ltl2cbf_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ltl2cbf_figures PUBLIC ltl2cbf::compiler PRIVATE PkgConfig::CAIRO)

add_library(ltl2cbf_view STATIC src/view/view.cpp src/view/viewer_page.cpp)
add_library(ltl2cbf::view ALIAS ltl2cbf_view)
target_include_directories(ltl2cbf_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ltl2cbf_view PUBLIC ltl2cbf::compiler PRIVATE PkgConfig::GVC nlohmann_json::nlohmann_json)
