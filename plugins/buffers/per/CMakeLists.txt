vn_add_plugin(per buffer per.cpp)
