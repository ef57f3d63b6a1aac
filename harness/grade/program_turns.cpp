#include "program_turns.hpp"

namespace grader {

ProgramTurns::ProgramTurns(bool taken, std::filesystem::path lock_file) : taken_(taken), lock_file_(std::move(lock_file)) {}

std::filesystem::path ProgramTurns::intent_file() const
{
    std::filesystem::path intent = lock_file_;
    return intent += ".intent";
}

ProgramTurns::Turn ProgramTurns::alone()
{
    Turn turn;
    if (!taken_)
        return turn;
    turn.local_ = std::unique_lock<std::shared_mutex>(local_);
    if (!lock_file_.empty()) {
        // flock serves no one first: while other graders' programs keep a shared turn going, an
        // exclusive one could wait for ever. The intent, held while it waits, stops new shared
        // turns (beside_others) until it has its own; dependents queue on the intent in turn.
        FileLock const intent(intent_file(), FileLock::Mode::exclusive);
        turn.batch_ = FileLock(lock_file_, FileLock::Mode::exclusive);
    }
    return turn;
}

ProgramTurns::Turn ProgramTurns::beside_others()
{
    Turn turn;
    if (!taken_)
        return turn;
    turn.local_ = std::shared_lock<std::shared_mutex>(local_);
    if (!lock_file_.empty()) {
        FileLock const no_dependent_waits(intent_file(), FileLock::Mode::shared);
        turn.batch_ = FileLock(lock_file_, FileLock::Mode::shared);
    }
    return turn;
}

}  // namespace grader
