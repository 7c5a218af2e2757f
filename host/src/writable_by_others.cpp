#include "writable_by_others.hpp"

#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <vector>

namespace mechsim::host {

namespace {

// getpwuid_r/getgrgid_r want a buffer; sysconf may not know the size (-1).
std::vector<char> lookupBuffer(int name) {
  const long size = sysconf(name);
  return std::vector<char>(size > 0 ? static_cast<std::size_t>(size) : 16384);
}

bool isPrivateGroupOf(gid_t group, uid_t owner) {
  std::vector<char> userBuffer = lookupBuffer(_SC_GETPW_R_SIZE_MAX), groupBuffer = lookupBuffer(_SC_GETGR_R_SIZE_MAX);
  passwd user{};
  passwd* u = nullptr;
  ::group g{};
  ::group* found = nullptr;
  if (getpwuid_r(owner, &user, userBuffer.data(), userBuffer.size(), &u) != 0 || u == nullptr) return false;
  if (getgrgid_r(group, &g, groupBuffer.data(), groupBuffer.size(), &found) != 0 || found == nullptr) return false;
  return u->pw_gid == group && std::string(found->gr_name) == u->pw_name;
}

std::string groupName(gid_t group) {
  std::vector<char> buffer = lookupBuffer(_SC_GETGR_R_SIZE_MAX);
  ::group g{};
  ::group* found = nullptr;
  if (getgrgid_r(group, &g, buffer.data(), buffer.size(), &found) != 0 || found == nullptr)
    return std::to_string(group);
  return found->gr_name;
}

}  // namespace

std::string writableByOthers(const std::filesystem::path& path) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) return {};  // a missing path is reported by the loader
  if (s.st_mode & S_IWOTH) return "writable by every user";
  if ((s.st_mode & S_IWGRP) && !isPrivateGroupOf(s.st_gid, s.st_uid)) return "writable by group '" + groupName(s.st_gid) + "'";
  return {};
}

}  // namespace mechsim::host
