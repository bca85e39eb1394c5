# The versioned wire contract (docs/system.md, "The wire contract"): nodes built from an
# altered IDL against the real ones. Each variant (tools/contract_alter.cmake) gets its own
# wire types and contract header (leanguard_idl_library, cmake/LeanGuardIdl.cmake), its own DDS
# layer compiled from the same sources (components/common/dds) against them, and
# contract_sender_<variant> on top: the same main as contract_sender, the node of the real
# IDL. Included by tests/integration/CMakeLists.txt.
#   altered: VehicleState with one more field, the same version;
#   v2:      CONTRACT_VERSION 2, ComponentHealth with one more (last) field.
set(real_idl "")
foreach(type ${LEANGUARD_IDL_TYPES})
  list(APPEND real_idl ${PROJECT_SOURCE_DIR}/idl/${type}.idl)
endforeach()
get_target_property(dds_sources leanguard_dds SOURCES)
get_target_property(dds_dir leanguard_dds SOURCE_DIR)
list(TRANSFORM dds_sources PREPEND ${dds_dir}/)
get_target_property(dds_deps leanguard_dds LINK_LIBRARIES)
set(sender ${CMAKE_CURRENT_LIST_DIR}/tools/contract_sender_main.cpp)

function(leanguard_contract_variant variant alteration after)
  set(root ${CMAKE_BINARY_DIR}/contract_${variant})
  set(idl "")
  foreach(type ${LEANGUARD_IDL_TYPES})
    list(APPEND idl ${root}/idl/${type}.idl)
  endforeach()
  add_custom_command(
    OUTPUT ${idl}
    COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/idl -DOUT=${root}/idl
            -DALTERATION=${alteration} -P ${CMAKE_CURRENT_LIST_DIR}/tools/contract_alter.cmake
    DEPENDS ${real_idl} ${CMAKE_CURRENT_LIST_DIR}/tools/contract_alter.cmake
    COMMENT "contract test: the IDL with its ${alteration} altered (${variant})"
    VERBATIM)
  leanguard_idl_library(NAME leanguard_idl_${variant} IDL_DIR ${root}/idl GEN_ROOT ${root}/gen
                        TYPES ${LEANGUARD_IDL_TYPES} DEPENDS ${idl} AFTER ${after})
  # leanguard_dds again, from its own sources and dependencies, on the variant's types.
  set(deps ${dds_deps})
  list(TRANSFORM deps REPLACE "^leanguard_idl$" leanguard_idl_${variant})
  leanguard_library(leanguard_dds_${variant} SOURCES ${dds_sources} PUBLIC_DEPS ${deps})
  leanguard_executable(contract_sender_${variant} SOURCES ${sender}
                       DEPS leanguard_dds_${variant})
  string(TOUPPER ${variant} upper)
  target_compile_definitions(contract_sender_${variant} PRIVATE
                             LEANGUARD_CONTRACT_${upper})
endfunction()

leanguard_executable(contract_sender SOURCES ${sender} DEPS leanguard_dds)
leanguard_contract_variant(altered field leanguard_idl)
leanguard_contract_variant(v2 version leanguard_idl_altered)

# The contract headers of the real IDL and the variants, for the test's comparisons.
leanguard_script_test(contract_mismatch ${CMAKE_CURRENT_LIST_DIR}/contract.sh TIMEOUT 180
  LABELS contract
  ARGS ${CMAKE_BINARY_DIR}/gen/leanguard_idl/contract.h
       ${CMAKE_BINARY_DIR}/contract_altered/gen/leanguard_idl/contract.h
       ${CMAKE_BINARY_DIR}/contract_v2/gen/leanguard_idl/contract.h
       ${LEANGUARD_CONTRACT_SCRIPT})
