# Boost.Spirit X3 grammars. The grammar definitions are instantiated in a single
# translation unit each, so no other file pays for them.
add_library(ltl2cbf_grammar STATIC src/ltl_grammar.cpp src/mission_grammar.cpp)
add_library(ltl2cbf::grammar ALIAS ltl2cbf_grammar)
target_include_directories(ltl2cbf_grammar PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:include>)
set_target_properties(ltl2cbf_grammar PROPERTIES EXPORT_NAME grammar)
target_compile_features(ltl2cbf_grammar PUBLIC cxx_std_20)
target_link_libraries(ltl2cbf_grammar PRIVATE Boost::headers)
