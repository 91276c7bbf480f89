# Which tree this is. The instructors' tree (this file says ON) has the framework's own SAH
# builder, iterative traversal and FFT, which answer tasks 2a, 2b and 3 in another form, and
# the instructors' tools, tests and benchmarks. The students' package, made by the target
# `handout`, replaces this file with one that says OFF and leaves all of that out.
set(CGLIB_INSTRUCTOR_EDITION ON)
