vn_add_plugin(collision reward collision.cpp)
