// A test's visibility by name (rubric.hpp), apart from the rubric's reading: the viewer, which
// reads reports, names it too.
#include "rubric.hpp"

namespace grader {

const char* to_string(Visibility visibility)
{
    switch (visibility) {
    case Visibility::visible: return "visible";
    case Visibility::hidden: return "hidden";
    case Visibility::after_due_date: return "after_due_date";
    case Visibility::after_published: return "after_published";
    }
    return "visible";
}

}  // namespace grader
