// What a confined process of a user of its own leaves behind, removed once it has ended: every
// process of that user (a daemon that left its session), and its files in the shared temporary
// folders. Both run as that user, so they can touch nothing of anyone else's. Root only.
#pragma once

namespace grader {

void kill_every_process_of(unsigned user);
void remove_temporary_files_of(unsigned user);  // in /tmp, /var/tmp and /dev/shm

}  // namespace grader
