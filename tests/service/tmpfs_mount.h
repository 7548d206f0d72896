#pragma once
// A small tmpfs mounted for a fault test (a full disk, a read-only store);
// unmounted when it goes. Mounting needs CAP_SYS_ADMIN (root): a test skips
// when mount() fails.
#include <sys/mount.h>

#include <filesystem>
#include <string>

namespace snowdem::test {

class TmpfsMount {
public:
    TmpfsMount() = default;
    TmpfsMount(const TmpfsMount&) = delete;
    TmpfsMount& operator=(const TmpfsMount&) = delete;
    ~TmpfsMount() {
        if (!mounted_) return;
        remount(false);  // a read-only tmpfs with files open may refuse to go
        ::umount(path_.c_str());
    }

    /// Mounts a tmpfs of `size` (e.g. "4m") at `path`, creating it; false when not permitted.
    bool mount(const std::string& path, const std::string& size) {
        path_ = path;
        options_ = "size=" + size;
        std::filesystem::create_directories(path_);
        mounted_ = ::mount("tmpfs", path_.c_str(), "tmpfs", 0, options_.c_str()) == 0;
        return mounted_;
    }
    /// Remounts it read-only or writable; false on failure (errno set).
    bool remount(bool read_only) {
        return ::mount("tmpfs", path_.c_str(), "tmpfs", MS_REMOUNT | (read_only ? MS_RDONLY : 0),
                       options_.c_str()) == 0;
    }
    const std::string& path() const { return path_; }

private:
    std::string path_, options_;
    bool mounted_ = false;
};

}  // namespace snowdem::test
