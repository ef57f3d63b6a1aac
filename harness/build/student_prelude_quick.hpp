// What a student's file is compiled with first: the prelude (student_prelude.hpp) without C++17's
// special mathematical functions of <cmath> (std::beta, std::legendre, std::riemann_zeta...).
// A precompiled header saves the parsing, not the templates its headers' inline functions use,
// which every file instantiates again at its end: those functions' are 23 ms of the 143 an empty
// file takes, 10 % of compiling a solution (README.md, "Speed"). A file that does not compile
// with it (one that calls them, and any file with an error) is compiled again with the whole
// prelude, whose messages it is given (build/build_test_program.cpp): no correct file is refused.
// libstdc++ alone has these functions behind this switch.
#if __has_include(<bits/c++config.h>)
#include <bits/c++config.h>
#undef _GLIBCXX_USE_STD_SPEC_FUNCS
#endif

#include "student_prelude.hpp"
