// The procedural meshes and rays of the BVH tests live with the sheet's tests, which are
// shipped alone (tests/sheet/bvh_meshes.h); the framework's tests include them from there.
#pragma once

#include "sheet/bvh_meshes.h"
