# The versioned wire contract (docs/system.md, "The wire contract"): a node built from an
# altered IDL against the real ones. The alteration (tools/contract_alter.cmake) gives VehicleState
# one more field; the altered copy gets its own wire types and contract header
# (leanguard_idl_library, cmake/LeanGuardIdl.cmake), its own DDS layer compiled from the same
# sources (components/common/dds) against them, and contract_sender_altered on top: the same
# main as contract_sender, the node of the real IDL. Included by tests/integration/CMakeLists.txt.
set(altered_root ${CMAKE_BINARY_DIR}/contract_altered)
set(altered_idl "")
set(real_idl "")
foreach(type ${LEANGUARD_IDL_TYPES})
  list(APPEND altered_idl ${altered_root}/idl/${type}.idl)
  list(APPEND real_idl ${PROJECT_SOURCE_DIR}/idl/${type}.idl)
endforeach()
add_custom_command(
  OUTPUT ${altered_idl}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/idl -DOUT=${altered_root}/idl
          -P ${CMAKE_CURRENT_LIST_DIR}/tools/contract_alter.cmake
  DEPENDS ${real_idl} ${CMAKE_CURRENT_LIST_DIR}/tools/contract_alter.cmake
  COMMENT "contract test: the IDL with VehicleState altered"
  VERBATIM)
leanguard_idl_library(NAME leanguard_idl_altered IDL_DIR ${altered_root}/idl
                      GEN_ROOT ${altered_root}/gen TYPES ${LEANGUARD_IDL_TYPES}
                      DEPENDS ${altered_idl})

# leanguard_dds again, from its own sources and dependencies, on the altered types.
get_target_property(dds_sources leanguard_dds SOURCES)
get_target_property(dds_dir leanguard_dds SOURCE_DIR)
list(TRANSFORM dds_sources PREPEND ${dds_dir}/)
get_target_property(dds_deps leanguard_dds LINK_LIBRARIES)
list(TRANSFORM dds_deps REPLACE "^leanguard_idl$" leanguard_idl_altered)
leanguard_library(leanguard_dds_altered SOURCES ${dds_sources} PUBLIC_DEPS ${dds_deps})

set(sender ${CMAKE_CURRENT_LIST_DIR}/tools/contract_sender_main.cpp)
leanguard_executable(contract_sender SOURCES ${sender} DEPS leanguard_dds)
leanguard_executable(contract_sender_altered SOURCES ${sender} DEPS leanguard_dds_altered)
target_compile_definitions(contract_sender_altered PRIVATE LEANGUARD_CONTRACT_ALTERED)

# The contract headers of both copies, for the test's comparison of their hashes.
leanguard_script_test(contract_mismatch ${CMAKE_CURRENT_LIST_DIR}/contract.sh TIMEOUT 180
  LABELS contract
  ARGS ${CMAKE_BINARY_DIR}/gen/leanguard_idl/contract.h
       ${altered_root}/gen/leanguard_idl/contract.h ${LEANGUARD_CONTRACT_SCRIPT})
