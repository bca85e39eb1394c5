# Copies the IDL of IN to OUT with one alteration: VehicleState gains a field, z_m, between y_m
# and yaw_rad (tests/integration/contract.cmake). Nothing else changes: version, other types.
#   cmake -DIN=<idl dir> -DOUT=<dir> -P contract_alter.cmake
file(GLOB files ${IN}/*.idl)
file(MAKE_DIRECTORY ${OUT})
foreach(file ${files})
  get_filename_component(name ${file} NAME)
  file(READ ${file} text)
  if(name STREQUAL "VehicleState.idl")
    string(REGEX REPLACE "(\n[ \t]*double y_m;[^\n]*\n)" "\\1  double z_m;\n" altered "${text}")
    if(altered STREQUAL text)
      message(FATAL_ERROR "${file}: no 'double y_m;' line to add z_m after")
    endif()
    set(text "${altered}")
  endif()
  file(WRITE ${OUT}/${name} "${text}")
endforeach()
