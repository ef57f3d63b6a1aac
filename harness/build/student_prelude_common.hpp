// What both preludes hold (student_prelude.hpp, student_prelude_quick.hpp): GLM, and the
// standard headers the exercises' own headers use and those a small file commonly needs.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <utility>
#include <vector>
