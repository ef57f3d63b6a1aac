// What a confined process of a user of its own leaves behind, removed once it has ended: every
// process of that user (a daemon that left its session), its files in the folders every user may
// write (shared_folders), and its System V shared memory, message queues and semaphores. The
// first two run as that user, so they can touch nothing of anyone else's. Root only.
#pragma once

namespace grader {

bool kill_every_process_of(unsigned user);  // whether none is left (false: not root, or one outlived 50 rounds)
// In shared_folders, at any depth; only once none of the user's processes is left: find runs as
// the user, and from its exec on its saved uid is the user's, so that a process of the user's
// could stop it (and the grader's thread that waits for it). None can start once all have gone.
void remove_temporary_files_of(unsigned user);
void remove_ipc_objects_of(unsigned user);

// The folders of the host that every user may write: /tmp, /var/tmp, /dev/shm, /run/lock, /dev/mqueue
// (those that exist), and within them the world-writable folders (/tmp/.X11-unix).
inline constexpr char const* shared_folders[] = {"/tmp", "/var/tmp", "/dev/shm", "/run/lock", "/dev/mqueue"};

}  // namespace grader
