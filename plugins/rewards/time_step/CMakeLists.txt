vn_add_plugin(time_step reward time_step.cpp)
