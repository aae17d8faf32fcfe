# ROS 2 over plain Cyclone DDS (host only): the ROS 2 message types generated
# by Cyclone's idlc from dds/idl (ROS 2's DDS names and plain CDR), and
# ROS 2's conventions (topic names, QoS profiles, yaw, a loopback
# configuration) in ltl2cbf::dds.
enable_language(C)                              # idlc generates C
find_package(CycloneDDS 0.10 CONFIG REQUIRED)   # Debian: cyclonedds-dev, cyclonedds-tools (idlc)
idlc_generate(TARGET ltl2cbf_ros2_msgs FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/ros2_msgs.idl)

add_library(ltl2cbf_dds STATIC src/ros2.cpp src/node.cpp src/controller.cpp src/fleet.cpp src/monitor.cpp
                               ${CMAKE_CURRENT_BINARY_DIR}/ros2_msgs.c)
add_dependencies(ltl2cbf_dds ltl2cbf_ros2_msgs_generate)
set_target_properties(ltl2cbf_dds PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME dds)
add_library(ltl2cbf::dds ALIAS ltl2cbf_dds)
# The generated type support (ros2_msgs.c/.h, idlc's output here) is compiled
# into this library once; only dds/src includes its header, so the installed
# library needs none of it.
target_include_directories(ltl2cbf_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:include>
                                       PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_features(ltl2cbf_dds PUBLIC cxx_std_20)
target_link_libraries(ltl2cbf_dds PUBLIC CycloneDDS::ddsc ltl2cbf::sim PRIVATE nlohmann_json::nlohmann_json)
