// Precompiled once when the harness is built, and included first in every student file: parsing
// GLM is most of the cost of compiling a small file, and a precompiled header halves it.
//
// What a precompiled header cannot save is the templates its headers' inline functions use,
// instantiated again at the end of every file. C++17's special mathematical functions of <cmath>
// (std::beta, std::legendre, std::riemann_zeta...) are a fifth of that: 23 ms of the 143 an empty
// file took, 10 % of compiling a solution (README.md, "Speed"). No exercise
// needs them, so they are left out. libstdc++ alone has them behind this switch.
#if __has_include(<bits/c++config.h>)
#include <bits/c++config.h>
#undef _GLIBCXX_USE_STD_SPEC_FUNCS
#endif

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>
