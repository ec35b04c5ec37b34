vn_add_plugin(distance reward distance.cpp)
