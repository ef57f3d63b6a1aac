// Precompiled once when the harness is built, and included first in every student file: parsing
// GLM is most of the cost of compiling a small file, and a precompiled header halves it. The
// whole prelude: the quick one (student_prelude_quick.hpp), which a file is compiled with first,
// is it less <string> and C++17's special mathematical functions.
#include "student_prelude_common.hpp"

#include <string>
