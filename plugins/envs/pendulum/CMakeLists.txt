vn_add_plugin(pendulum env pendulum.cpp)
# Gymnasium's pendulum has no terminal state: only the step limit ends an episode.
vn_conform(vn_env_pendulum --never-terminates)
