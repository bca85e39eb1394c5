# Integration tests: real executables in separate processes, driven by shell scripts that use
# launch_scripts/lib/processes.sh (start and stop by PID, cleanup on exit). Each script is one
# ctest test with a DDS domain of its own. Components register theirs in <component>.cmake.
add_subdirectory(tools)
set(scripts ${CMAKE_CURRENT_SOURCE_DIR})

leanguard_script_test(node_flags ${scripts}/node_flags.sh TIMEOUT 300)
leanguard_script_test(node_shutdown ${scripts}/node_shutdown.sh TIMEOUT 120)
# No node polls: idle, their main threads do not wake; riding, only when their own work is due.
leanguard_script_test(idle_wakeups ${scripts}/idle_wakeups.sh TIMEOUT 120)
leanguard_script_test(state_roundtrip ${scripts}/state_roundtrip.sh TIMEOUT 180)
leanguard_script_test(recorder ${scripts}/recorder.sh TIMEOUT 180)
# The layer lint (launch_scripts/lint_layers.sh) on this tree and on copies with an upward include.
leanguard_script_test(lint_layers ${scripts}/lint_layers_test.sh TIMEOUT 60)
# The build's side of the same rule: a target's include root holds only what it links.
leanguard_script_test(include_roots ${scripts}/include_roots_test.sh TIMEOUT 120)
leanguard_script_test(loopback_capture ${scripts}/loopback_capture.sh TIMEOUT 180)
# The capture test watches the machine's interfaces for this test's ports only, but keep it
# from overlapping the other network-heavy tests so its positive control is unambiguous.
set_tests_properties(loopback_capture PROPERTIES RUN_SERIAL TRUE)
# The pipeline over two hosts (network namespaces the test makes and removes, joined by veth
# pairs): lan multicast, then a Discovery Server on a third host; lockstep equals the batch and
# nothing reaches the machine's own interfaces. Root only (skips elsewhere, fails in CI).
leanguard_script_test(two_hosts ${scripts}/two_hosts.sh TIMEOUT 300 LABELS network)
# ROS 2 naming: the pipeline under rt/ topics and leanguard_msgs type names, read by a plain
# Fast DDS subscriber with the ROS names and rclcpp's default QoS.
leanguard_script_test(ros2_naming ${scripts}/ros2_naming.sh TIMEOUT 180)
# The same two hosts over a link made worse (nftables loss and a partition, netem delay where
# the kernel has it): lockstep still equals the batch, realtime's losses and UNAVAILABLE bounded.
leanguard_script_test(impaired_network ${scripts}/impaired_network.sh TIMEOUT 420 LABELS network fault)

file(GLOB component_tests ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(file ${component_tests})
  include(${file})
endforeach()
