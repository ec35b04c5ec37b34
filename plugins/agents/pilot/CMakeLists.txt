vn_add_plugin(pilot agent pilot.cpp)
