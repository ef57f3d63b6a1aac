// The prerequisite server (prerequisite_wire.hpp): the reference functions that dependent
// exercises call (each exercise's NAME_prerequisite_server.cpp), linked with the references and
// run by the grader beside the student's test program; it reads calls on file descriptor 3 and
// answers on 4 until the calls end. A call it cannot answer is refused, and ends the calls.
#include "prerequisite_server.hpp"

namespace {

using namespace grader::prerequisites;

void answer_one(const std::vector<ServedFunction>& served, Reader& in, Writer& out)
{
    std::string const name = in.function();
    for (ServedFunction const& function : served)
        if (name == function.name)
            return function.answer(in, out);
    throw std::runtime_error("no such function: " + name.substr(0, 40));
}

}  // namespace

int main()
{
    std::vector<ServedFunction> const served = served_functions();
    Reader in(3);
    while (true) {
        Writer out;
        try {
            answer_one(served, in, out);
        } catch (Ended const&) {
            return 0;  // the calls ended: the test program has
        } catch (std::exception const& refusal) {  // bad_alloc too
            out.bytes.clear();
            out.value(refused);
            std::string const message = refusal.what();
            out.array(std::vector<char>(message.begin(), message.end()));
            try {
                write_all(4, out.bytes);
            } catch (std::exception const&) {
                return 0;
            }
            return 1;  // what follows the refused call cannot be read
        }
        try {
            write_all(4, out.bytes);
        } catch (std::exception const&) {
            return 0;
        }
    }
}
