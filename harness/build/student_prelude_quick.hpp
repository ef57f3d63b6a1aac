// What a student's file is compiled with first: the prelude (student_prelude.hpp) without
// <string> (and what it brings: <cstdio>, <cwchar>, <cctype>, the locales, the stream classes'
// names) and without C++17's special mathematical functions of <cmath> (std::beta, std::legendre,
// std::riemann_zeta...). A precompiled header saves the parsing, not the templates its headers'
// inline functions use, which every file instantiates again at its end: <string>'s are 25 ms and
// the special functions' 23 ms of what an empty file costs (README.md, "Speed"). A file that does
// not compile with it (and any file with an error) is compiled again with the whole prelude, whose
// messages it is given, and a file that names anything the whole prelude declares and this one
// does not (a function, a type, a macro: build/quick_prelude_leaves_out.cpp lists them when the
// harness is built) is compiled with the whole prelude alone (build/build_test_program.cpp): no
// correct file is refused, and none calls another function than g++ would with the whole prelude.
// libstdc++ alone has the special functions behind this switch.
#if __has_include(<bits/c++config.h>)
#include <bits/c++config.h>
#undef _GLIBCXX_USE_STD_SPEC_FUNCS
#endif

#include "student_prelude_common.hpp"
