vn_add_plugin(pendulum env pendulum.cpp)
