#pragma once
// Whether users other than a file's owner can change it: whoever can write a plugin file, or a
// folder on the search path, can make every mechsim run execute their code.
#include <filesystem>
#include <string>

namespace mechsim::host {

// "" if only the owner (and root) can write `path`, else who else can, e.g. "writable by every user"
// or "writable by group 'staff'". A group is harmless only when it is the owner's private group
// (their primary group, named as they are, as Debian creates one per user).
std::string writableByOthers(const std::filesystem::path& path);

}  // namespace mechsim::host
