# One folder per plugin kind, one folder per plugin; each plugin is one vn_add_plugin().
add_subdirectory(envs)
add_subdirectory(agents)
add_subdirectory(buffers)
add_subdirectory(rewards)
