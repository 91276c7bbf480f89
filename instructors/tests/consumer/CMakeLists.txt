# A project outside cglib that finds the installed package: proves the install and export.
cmake_minimum_required(VERSION 3.20)
project(cglib_consumer LANGUAGES CXX)
find_package(cglib 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cglib::exercise cglib::cglib)
