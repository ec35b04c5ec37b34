# A reward-term plugin written outside the VizNav tree, against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/viznav/is/installed
#   cmake --build build
#   vn-conform build/reward_upright_bonus.so
cmake_minimum_required(VERSION 3.25)
project(upright_bonus LANGUAGES CXX)

find_package(VizNav REQUIRED)
vn_add_plugin(upright_bonus reward upright_bonus.cpp)
