#include "live_processes.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace grader {

std::vector<LiveProcess> live_processes_of_users(unsigned first, unsigned count)
{
    std::vector<LiveProcess> found;
    std::error_code ec;
    for (auto const& entry : std::filesystem::directory_iterator("/proc", ec)) {
        std::string const name = entry.path().filename().string();
        if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos)
            continue;
        std::ifstream status(entry.path() / "status");
        bool zombie = false;
        for (std::string line; std::getline(status, line);) {
            if (line.rfind("State:", 0) == 0)
                zombie = line.find('Z') != std::string::npos || line.find('X') != std::string::npos;
            else if (line.rfind("Uid:", 0) == 0) {
                std::istringstream ids(line.substr(4));
                unsigned real = 0;
                ids >> real;
                if (!zombie && real >= first && real - first < count)
                    found.push_back({std::stoi(name), real});
                break;
            }
        }
    }
    return found;
}

}  // namespace grader
