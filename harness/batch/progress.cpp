#include "progress.hpp"

#include <fmt/format.h>

#include <cmath>

#include <unistd.h>

namespace grader {

namespace {

constexpr int bar_width = 24;

}  // namespace

std::string duration_text(double seconds)
{
    long const s = std::lround(seconds);
    if (s < 60)
        return fmt::format("{} s", s);
    if (s < 3600)
        return fmt::format("{} min {:02} s", s / 60, s % 60);
    return fmt::format("{} h {:02} min", s / 3600, s % 3600 / 60);
}

Progress::Progress(std::size_t total, std::FILE* out, std::size_t rescored)
    : total_(total), rescored_(rescored), out_(out), terminal_(isatty(fileno(out)) != 0)
{
    if (terminal_)
        draw();
}

void Progress::draw()
{
    double const elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    int const filled = total_ ? int(bar_width * count_ / total_) : bar_width;
    std::string rate = "", left = "";
    if (count_ > 0 && elapsed > 0) {
        rate = fmt::format("  {:.1f}/min", 60 * count_ / elapsed);
        left = count_ < total_ ? "  about " + duration_text(elapsed / count_ * (total_ - count_)) + " left" : "";
    }
    fmt::print(out_, "\r\033[K[{}{}] {}/{}{}{}", std::string(filled, '#'), std::string(bar_width - filled, '.'), count_,
               total_, rate, left);
    std::fflush(out_);
}

void Progress::done(const std::string& line)
{
    std::lock_guard const lock(mutex_);
    ++count_;
    if (terminal_) {
        fmt::print(out_, "\r\033[K{}\n", line);
        draw();
    } else {
        fmt::print(out_, "[{}/{}] {}\n", count_, total_, line);
        std::fflush(out_);
    }
}

void Progress::finish()
{
    std::lock_guard const lock(mutex_);
    if (terminal_)
        fmt::print(out_, "\r\033[K");
    double const elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (total_ == 0 && rescored_ > 0)
        fmt::print(out_, "nothing to run: only points changed, and {} submission{} {} re-scored from their reports "
                         "(--regrade to grade them again)\n",
                   rescored_, rescored_ == 1 ? "" : "s", rescored_ == 1 ? "was" : "were");
    else if (total_ == 0)
        fmt::print(out_, "nothing to grade: every submission is as it was at the last run (--regrade to grade it again)\n");
    else
        fmt::print(out_, "went through {} submission{} in {}\n", count_, count_ == 1 ? "" : "s", duration_text(elapsed));
}

}  // namespace grader
