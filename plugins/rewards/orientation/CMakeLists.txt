vn_add_plugin(orientation reward orientation.cpp)
