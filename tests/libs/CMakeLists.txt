# Tests of the libraries the plugins share, one folder each as under libs/.
add_subdirectory(nn)
add_subdirectory(actor_critic)
add_subdirectory(uav)
