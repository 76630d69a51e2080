#pragma once
// Where the shipped robots (robots/<name>/<name>.urdf and .yaml) are found at
// run time. No path is fixed at build time, so a build tree, an installed
// prefix and a relocated prefix all work alike:
//  1. the environment variable CATCHOPT_ROBOTS, when set and not empty;
//  2. share/catchopt/robots in the folder of the program or shared object
//     that holds this code (the catchopt program, a program linking the
//     library, the Python extension), or in one of its parent folders.
//     `cmake --install` puts the robots in PREFIX/share/catchopt/robots; the
//     build copies them to BUILD/share/catchopt/robots;
//  3. /usr/local/share/catchopt/robots, then /usr/share/catchopt/robots.

#include <string>

namespace catchopt {

/// The robots folder by the rules above. When none is found, the first
/// candidate (next to the program) is returned, so that the file that
/// cannot be opened is named in the error that follows.
std::string robotsFolderPath();

/// The folder of the program or shared object that holds this code.
std::string binaryFolderPath();

}  // namespace catchopt
