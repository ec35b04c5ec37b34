vn_add_plugin(er buffer er.cpp)
