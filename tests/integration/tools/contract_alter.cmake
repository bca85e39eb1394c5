# Copies the IDL of IN to OUT with one alteration (tests/integration/contract.cmake):
#   ALTERATION=field:   VehicleState gains a field, z_m, between y_m and yaw_rad; nothing else
#                       changes (the version neither);
#   ALTERATION=version: CONTRACT_VERSION 2, and ComponentHealth gains a last field, as a later
#                       version's might: its health is longer than version 1's.
#   cmake -DIN=<idl dir> -DOUT=<dir> -DALTERATION=field|version -P contract_alter.cmake
file(GLOB files ${IN}/*.idl)
file(MAKE_DIRECTORY ${OUT})
# alter(TEXT_VAR REGEX REPLACEMENT): a replacement that must change the text.
function(alter var regex replacement)
  string(REGEX REPLACE "${regex}" "${replacement}" altered "${${var}}")
  if(altered STREQUAL "${${var}}")
    message(FATAL_ERROR "contract_alter.cmake: '${regex}' found nothing to alter")
  endif()
  set(${var} "${altered}" PARENT_SCOPE)
endfunction()
foreach(file ${files})
  get_filename_component(name ${file} NAME)
  file(READ ${file} text)
  if(ALTERATION STREQUAL "field" AND name STREQUAL "VehicleState.idl")
    alter(text "(\n[ \t]*double y_m;[^\n]*\n)" "\\1  double z_m;\n")
  elseif(ALTERATION STREQUAL "version" AND name STREQUAL "Common.idl")
    alter(text "CONTRACT_VERSION = 1;" "CONTRACT_VERSION = 2;")
  elseif(ALTERATION STREQUAL "version" AND name STREQUAL "ComponentHealth.idl")
    alter(text "(\n[ \t]*string<128> detail;[^\n]*\n)" "\\1  unsigned long long restarts;\n")
  endif()
  file(WRITE ${OUT}/${name} "${text}")
endforeach()
