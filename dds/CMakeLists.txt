# ROS 2 over plain Cyclone DDS (host only): the ROS 2 message types generated
# by Cyclone's idlc from dds/idl (ROS 2's DDS names and plain CDR), and
# ROS 2's conventions (topic names, QoS profiles, yaw, a loopback
# configuration) in ltl2cbf::dds.
enable_language(C)                              # idlc generates C
find_package(CycloneDDS 0.10 CONFIG REQUIRED)   # Debian: cyclonedds-dev, cyclonedds-tools (idlc)
idlc_generate(TARGET ltl2cbf_ros2_msgs FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/ros2_msgs.idl)

add_library(ltl2cbf_dds STATIC src/ros2.cpp src/node.cpp src/controller.cpp src/fleet.cpp src/monitor.cpp)
set_target_properties(ltl2cbf_dds PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(ltl2cbf::dds ALIAS ltl2cbf_dds)
target_include_directories(ltl2cbf_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(ltl2cbf_dds PUBLIC cxx_std_20)
# The generated type support is compiled once, into this library (idlc's
# target carries its sources to whoever links it); users get its header.
target_link_libraries(ltl2cbf_dds PUBLIC CycloneDDS::ddsc ltl2cbf::sim PRIVATE ltl2cbf_ros2_msgs nlohmann_json::nlohmann_json)
target_include_directories(ltl2cbf_dds PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
