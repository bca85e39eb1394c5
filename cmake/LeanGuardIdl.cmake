# leanguard_idl_library(NAME <target> IDL_DIR <dir> GEN_ROOT <dir> TYPES <type...>
#                       [DEPENDS <file...>] [AFTER <target>])
# The C++ wire types of one copy of the IDL: fastddsgen's code into <GEN_ROOT>/leanguard_idl/,
# compiled into the static library <target>, and the contract header of that IDL
# (<GEN_ROOT>/leanguard_idl/contract.h, cmake/LeanGuardContract.cmake). idl/ builds the real
# one; the contract test builds others from altered copies (tests/integration/contract.cmake).
# No -typeobject: with it subscribers crashed in type discovery and Cyclone DDS rejected the
# readers (docs/toolchain.md).
set(LEANGUARD_CONTRACT_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/LeanGuardContract.cmake)
set(LEANGUARD_HEALTH_TYPE ComponentHealth)

function(leanguard_idl_library)
  cmake_parse_arguments(ARG "" "NAME;IDL_DIR;GEN_ROOT;AFTER" "TYPES;DEPENDS" ${ARGN})
  set(gen_dir ${ARG_GEN_ROOT}/leanguard_idl)
  file(MAKE_DIRECTORY ${gen_dir})  # the generator's working directory must exist beforehand
  set(idl_files "")
  set(gen_sources "")
  set(gen_headers "")
  foreach(type ${ARG_TYPES})
    list(APPEND idl_files ${ARG_IDL_DIR}/${type}.idl)
    list(APPEND gen_sources ${gen_dir}/${type}.cxx ${gen_dir}/${type}PubSubTypes.cxx)
    list(APPEND gen_headers ${gen_dir}/${type}.h ${gen_dir}/${type}PubSubTypes.h)
  endforeach()

  # Run in the output folder, each copy of the IDL in its own: in a clean parallel build a copy
  # once came out with its Common.h empty of types while another copy's fastddsgen ran (both
  # from tests/integration's folder). The copies are also generated one after the other
  # (leanguard_idl_library's AFTER).
  add_custom_command(
    OUTPUT ${gen_sources} ${gen_headers}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${FASTDDSGEN} -replace -cs -d ${gen_dir} -I ${ARG_IDL_DIR} ${idl_files}
    DEPENDS ${idl_files} ${ARG_DEPENDS}
    WORKING_DIRECTORY ${ARG_GEN_ROOT}
    COMMENT "fastddsgen: generating the wire types of ${ARG_IDL_DIR}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${gen_dir}/contract.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${ARG_IDL_DIR} "-DTYPES=${ARG_TYPES}"
            -DHEALTH_TYPE=${LEANGUARD_HEALTH_TYPE} -DOUTPUT=${gen_dir}/contract.h
            -P ${LEANGUARD_CONTRACT_SCRIPT}
    DEPENDS ${idl_files} ${ARG_DEPENDS} ${LEANGUARD_CONTRACT_SCRIPT}
    COMMENT "contract: the version and hashes of ${ARG_IDL_DIR}"
    VERBATIM)
  list(APPEND gen_headers ${gen_dir}/contract.h)

  add_library(${ARG_NAME} STATIC ${gen_sources} ${gen_dir}/contract.h)
  # Generated code is not ours to fix: no project warnings; its headers are system headers so
  # that our -Werror does not trip over them either.
  target_include_directories(${ARG_NAME} SYSTEM PUBLIC $<BUILD_INTERFACE:${ARG_GEN_ROOT}>)
  target_link_libraries(${ARG_NAME} PUBLIC fastcdr fastrtps)
  set_target_properties(${ARG_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(ARG_AFTER)
    add_dependencies(${ARG_NAME} ${ARG_AFTER})
  endif()
  set(${ARG_NAME}_HEADERS ${gen_headers} PARENT_SCOPE)
endfunction()
