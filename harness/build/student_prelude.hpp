// Precompiled once when the harness is built, and included first in every student file: parsing
// GLM is most of the cost of compiling a small file, and a precompiled header halves it.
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
