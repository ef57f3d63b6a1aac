#include "program_turns.hpp"

#include "files/text_files.hpp"

namespace grader {

ProgramTurns::ProgramTurns(bool taken, std::filesystem::path lock_file, std::filesystem::path waits_file)
    : taken_(taken), lock_file_(std::move(lock_file)), waits_file_(std::move(waits_file))
{
}

double ProgramTurns::seconds_waited() const
{
    std::lock_guard<std::mutex> const lock(waits_mutex_);
    return seconds_waited_;
}

void ProgramTurns::waited_since(std::chrono::steady_clock::time_point start)
{
    std::lock_guard<std::mutex> const lock(waits_mutex_);
    seconds_waited_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!waits_file_.empty()) {
        try {
            write_text(waits_file_, std::to_string(seconds_waited_) + "\n");
        } catch (std::exception const&) {
            // the batch then gives no extra time: the wait counts, as before
        }
    }
}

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
    auto const start = std::chrono::steady_clock::now();
    turn.local_ = std::unique_lock<std::shared_mutex>(local_);
    if (!lock_file_.empty()) {
        // flock serves no one first: while other graders' programs keep a shared turn going, an
        // exclusive one could wait for ever. The intent, held while it waits, stops new shared
        // turns (beside_others) until it has its own; dependents queue on the intent in turn.
        FileLock const intent(intent_file(), FileLock::Mode::exclusive);
        turn.batch_ = FileLock(lock_file_, FileLock::Mode::exclusive);
    }
    waited_since(start);
    return turn;
}

ProgramTurns::Turn ProgramTurns::beside_others()
{
    Turn turn;
    if (!taken_)
        return turn;
    auto const start = std::chrono::steady_clock::now();
    turn.local_ = std::shared_lock<std::shared_mutex>(local_);
    if (!lock_file_.empty()) {
        FileLock const no_dependent_waits(intent_file(), FileLock::Mode::shared);
        turn.batch_ = FileLock(lock_file_, FileLock::Mode::shared);
    }
    waited_since(start);
    return turn;
}

}  // namespace grader
