// make_skeleton: makes the students' exercise file from the reference solution (see
// source_filters.h for the rules). Instructors only.
//
//   make_skeleton REFERENCE.cpp SKELETON.cpp
//
// Unbalanced markers are an error (exit 1); the output is written only when the whole
// input is well-formed.
#include "source_filters.h"

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: make_skeleton REFERENCE.cpp SKELETON.cpp\n";
        return 2;
    }
    const std::string source = argv[1], target = argv[2];
    std::ifstream in(source);
    if (!in) {
        std::cerr << "make_skeleton: " << source << ": cannot open file\n";
        return 1;
    }
    std::ostringstream text;
    text << in.rdbuf();
    std::string skeleton;
    try {
        skeleton = cglib_tools::make_skeleton(text.str(), source);
    } catch (const cglib_tools::FilterError& error) {
        std::cerr << "make_skeleton: " << error.what() << "\n";
        return 1;
    }
    std::ofstream file(target, std::ios::trunc);
    file << skeleton;
    file.close();
    if (!file) {
        std::cerr << "make_skeleton: " << target << ": cannot write file\n";
        return 1;
    }
    return 0;
}
