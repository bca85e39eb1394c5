# Integration tests: real executables in separate processes, through the launch scripts' helpers.
add_subdirectory(tools)
