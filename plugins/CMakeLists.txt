# One folder per plugin; each is one vn_add_plugin().
add_subdirectory(envs/pendulum)
add_subdirectory(agents/random)
add_subdirectory(buffers/er)
add_subdirectory(rewards/env_reward)
