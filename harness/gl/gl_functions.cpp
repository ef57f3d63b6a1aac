#include "gl_functions.hpp"

namespace grader {

std::string GL::load(const std::function<void*(const char*)>& get_proc_address)
{
    std::string missing;
#define GRADER_GL_LOAD(type, name)                                                 \
    name = reinterpret_cast<type>(get_proc_address("gl" #name));                   \
    if (!name)                                                                     \
        missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
    GRADER_GL_FUNCTIONS(GRADER_GL_LOAD)
#undef GRADER_GL_LOAD
    return missing;
}

}  // namespace grader
