vn_add_plugin(progress reward progress.cpp)
