vn_add_plugin(random agent random.cpp)
