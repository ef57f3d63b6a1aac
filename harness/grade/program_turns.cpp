#include "program_turns.hpp"

namespace grader {

ProgramTurns::ProgramTurns(bool taken, std::filesystem::path lock_file) : taken_(taken), lock_file_(std::move(lock_file)) {}

ProgramTurns::Turn ProgramTurns::alone()
{
    Turn turn;
    if (!taken_)
        return turn;
    turn.local_ = std::unique_lock<std::shared_mutex>(local_);
    if (!lock_file_.empty())
        turn.batch_ = FileLock(lock_file_, FileLock::Mode::exclusive);
    return turn;
}

ProgramTurns::Turn ProgramTurns::beside_others()
{
    Turn turn;
    if (!taken_)
        return turn;
    turn.local_ = std::shared_lock<std::shared_mutex>(local_);
    if (!lock_file_.empty())
        turn.batch_ = FileLock(lock_file_, FileLock::Mode::shared);
    return turn;
}

}  // namespace grader
