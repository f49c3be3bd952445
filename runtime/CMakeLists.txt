# The runtime library comes with the runtime issue; for now this folder holds sotool.
add_subdirectory(sotool)
